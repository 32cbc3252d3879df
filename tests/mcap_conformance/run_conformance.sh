#!/usr/bin/env bash
# CTest driver: installs @mcap/core + protobufjs (pinned by package-lock.json) into the BUILD
# tree, writes a known recording with our writer, decodes it with the official TypeScript
# readers, and has the C++ side compare every decoded value with what it wrote.
# Usage: run_conformance.sh WRITER_EXE SOURCE_DIR WORK_DIR
set -euo pipefail
writer=$1 src=$2 work=$3
npmdir="$work/npm"
mkdir -p "$npmdir"

# Reinstall only when the lock file changed (npm ci wipes node_modules every time).
if ! cmp -s "$src/package-lock.json" "$npmdir/package-lock.json" || [ ! -d "$npmdir/node_modules/@mcap/core" ]; then
  cp "$src/package.json" "$src/package-lock.json" "$npmdir/"
  (cd "$npmdir" && npm ci --no-audit --no-fund --loglevel=error)
fi
# check.mjs must sit next to node_modules for ESM resolution.
cp "$src/check.mjs" "$npmdir/check.mjs"

file="$work/conformance.mcap"
cut="$work/conformance_cut.mcap"
info=$("$writer" write "$file" "$cut")
echo "wrote: $info"
cut_messages=$(node -e 'console.log(JSON.parse(process.argv[1]).cut_messages)' "$info")

node "$npmdir/check.mjs" "$file" > "$work/decoded.json"
node "$npmdir/check.mjs" "$cut" --stream-only > "$work/decoded_cut.json"
"$writer" verify "$work/decoded.json" "$work/decoded_cut.json" "$cut_messages"

# The other direction: files from the official writer, read by our reader.
cp "$src/write_ts.mjs" "$npmdir/write_ts.mjs"
node "$npmdir/write_ts.mjs" "$work/ts"
"$writer" readts "$work/ts_chunked.mcap" chunked
"$writer" readts "$work/ts_unchunked.mcap"
