#!/usr/bin/env bash
# Installs the build into a temporary prefix and uses it from a folder outside the project, as a
# new user would: --help, a short run of an installed scenario (monolithic and distributed), and
# `reproduce` finding the installed suite rather than the source tree's.
# Usage: install_test.sh CMAKE BUILD_DIR PYTHON3 DOMAIN
set -euo pipefail
cmake_exe=$1 build=$2 python=$3 domain=$4
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
prefix="$tmp/prefix"
"$cmake_exe" --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }

exe="$prefix/bin/rovercosim"
data="$prefix/share/rovercosim"
[ -x "$exe" ] || fail "no executable $exe"
for f in scenarios/torque-step.json scenarios/study/paper.json scenarios/study/table6-slope1.json security/make_pki.sh \
         idl/rovercosim.idl; do
  [ -s "$data/$f" ] || fail "not installed: $data/$f"
done

# From a folder with no project above it: nothing may be found through the current folder.
cd "$tmp" && mkdir work && cd work
"$exe" --help >help.txt || fail "rovercosim --help"
grep -q reproduce help.txt || fail "--help lists no reproduce"

# An installed scenario, shortened to 2 s (its steady window moved inside the run).
"$python" - "$data/scenarios/torque-step.json" short.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["duration_s"] = 2.0
s["steady_state"] = {"start_s": 1.5, "end_s": 2.0}
json.dump(s, open(sys.argv[2], "w"))
PY
summary_status() { "$python" -c 'import json,sys; print(json.load(open(sys.argv[1]))["status"])' "$1"; }
"$exe" run short.json --mode monolithic --out mono >mono.log 2>&1 || { cat mono.log; fail "monolithic run"; }
[ "$(summary_status mono/summary.json)" = completed ] || fail "monolithic run not completed"
# The distributed default mode starts the installed executable again for each node.
"$exe" run short.json --domain "$domain" --out dist >dist.log 2>&1 || { cat dist.log; fail "distributed run"; }
[ "$(summary_status dist/summary.json)" = completed ] || fail "distributed run not completed"

# reproduce finds the installed suite (not the source tree it was built from).
found="$("$exe" reproduce --print-suite)" || fail "reproduce --print-suite"
[ "$(realpath "$found")" = "$(realpath "$data/scenarios/study")" ] || fail "reproduce uses $found, expected $data/scenarios/study"
echo "PASS: installed to $prefix, runs from $PWD"
