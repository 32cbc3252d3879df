#!/usr/bin/env bash
# CTest fixture: the runs every telemetry test reads. Two identical runs of a short scenario
# (run_a, run_b) and the torque-step scenario (plots). Usage: run_fixture.sh EXE SRC_DIR WORK_DIR
set -euo pipefail
exe=$1 src=$2 work=$3
rm -rf "$work/run_a" "$work/run_b" "$work/run_ts"
"$exe" run "$src/tests/telemetry/short.json" --mode monolithic --out "$work/run_a"
"$exe" run "$src/tests/telemetry/short.json" --mode monolithic --out "$work/run_b"
"$exe" run "$src/scenarios/torque-step.json" --mode monolithic --out "$work/run_ts"
for d in run_a run_b run_ts; do
  test -s "$work/$d/telemetry.mcap" || { echo "no $d/telemetry.mcap"; exit 1; }
done
