#!/usr/bin/env bash
# CTest driver: installs @mcap/core + protobufjs (the lock file of tests/mcap_conformance) into
# the build tree and has check_run.mjs read a real run recording against its timeseries.csv.
# Usage: run_ts_reader.sh SOURCE_DIR WORK_DIR RUN_DIR
set -euo pipefail
src=$1 work=$2 run=$3
npmdir="$work/npm"
mkdir -p "$npmdir"
lock="$src/tests/mcap_conformance/package-lock.json"
if ! cmp -s "$lock" "$npmdir/package-lock.json" || [ ! -d "$npmdir/node_modules/@mcap/core" ]; then
  cp "$src/tests/mcap_conformance/package.json" "$lock" "$npmdir/"
  (cd "$npmdir" && npm ci --no-audit --no-fund --loglevel=error)
fi
cp "$src/tests/telemetry/check_run.mjs" "$npmdir/check_run.mjs"  # next to node_modules (ESM)
node "$npmdir/check_run.mjs" "$run/telemetry.mcap" "$run/timeseries.csv"
