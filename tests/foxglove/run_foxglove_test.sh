#!/usr/bin/env bash
# CTest driver of the Foxglove checks (issue 15), with Foxglove's own npm packages (pinned by
# package-lock.json, installed into the build tree):
#   schemas  idl/foxglove/ equals what @foxglove/schemas generates
#   mcap     the recording's foxglove.* schemas have the generated types' fields, and every scene
#            message decodes with them (@mcap/core reads the file)
#   live     @foxglove/ws-protocol's client decodes >= 100 messages of every channel it stays
#            subscribed to (the six streamed ones; the run header, sent once on subscribing, is
#            taken and unsubscribed from); summary and time series equal the run's without --live
#   stall    a viewer that subscribes and is then stopped (SIGSTOP) does not slow a real-time run
#            by more than 10 %
# Usage: run_foxglove_test.sh ROVERCOSIM SOURCE_DIR WORK_DIR CHECK
set -euo pipefail
exe=$1 src=$2 work=$3 check=$4
here="$src/tests/foxglove"
npmdir="$work/npm"
mkdir -p "$npmdir"
# One installer at a time (the checks are separate CTest tests sharing node_modules).
exec 9>"$work/npm.lock"
flock 9
if ! cmp -s "$here/package-lock.json" "$npmdir/package-lock.json" || [ ! -d "$npmdir/node_modules/@foxglove/ws-protocol" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$npmdir/"
  (cd "$npmdir" && npm ci --no-audit --no-fund --loglevel=error)
fi
cp "$here"/*.mjs "$npmdir/"  # next to node_modules for ESM resolution
gen="$work/generated-$check"
rm -rf "$gen" && node "$npmdir/generate_protos.mjs" "$gen" >/dev/null
flock -u 9

tmp=$(mktemp -d "$work/run-$check.XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -CONT "$p" 2>/dev/null || true; kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
scenario="$src/scenarios/slope-climb-case2.json"
# slope-climb-case2 cut to 5 s: in real time, 150 frames at 30 frames/s.
short=(--set duration_s=5 --set settle_s=1 --set steady_state.start_s=3 --set steady_state.end_s=5)

# Starts a real-time monolithic run with --live on a free port in the background; sets run_pid
# and port (read from its stderr).
start_live_run() {
  local out=$1
  "$exe" run "$scenario" "${short[@]}" --mode monolithic --realtime --live 127.0.0.1:0 --out "$out" 2>"$out.log" &
  run_pid=$!
  pids+=("$run_pid")
  port=""
  for _ in $(seq 100); do
    port=$(sed -n 's#^live: Foxglove WebSocket server on ws://127.0.0.1:\([0-9]*\).*#\1#p' "$out.log" 2>/dev/null | head -1)
    [ -n "$port" ] && return 0
    sleep 0.1
  done
  echo "FAIL: the live run said no port:"; cat "$out.log"; return 1
}

# summary.json without the fields that differ from run to run (identity, wall-clock timing).
stable_summary() {
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))
for k in ("run_id","wall_time_s","steps_per_s","deadline_misses","shared_silence_max_s","ready_s"): d.pop(k,None)
print(json.dumps(d,sort_keys=True))' "$1"
}

case "$check" in
schemas)
  diff -r -x README.md "$gen/foxglove" "$src/idl/foxglove" || { echo "FAIL: idl/foxglove differs from @foxglove/schemas"; exit 1; }
  echo "ok: idl/foxglove holds exactly the $(ls "$gen/foxglove" | wc -l) files @foxglove/schemas generates"
  ;;
mcap)
  "$exe" run "$scenario" "${short[@]}" --mode monolithic --no-csv --out "$tmp/rec" 2>"$tmp/rec.log" || { cat "$tmp/rec.log"; exit 1; }
  node "$npmdir/check_mcap.mjs" "$tmp/rec/telemetry.mcap" "$gen"
  ;;
live)
  # A HOST that is no address of this machine is refused before the run, naming the option.
  set +e; "$exe" run "$scenario" --mode monolithic --live nohost:8765 --out "$tmp/bad" 2>"$tmp/bad.log"; rc=$?; set -e
  { [ "$rc" = 2 ] && grep -q -- "--live nohost:8765" "$tmp/bad.log"; } || { echo "FAIL: --live nohost:8765: exit $rc"; cat "$tmp/bad.log"; exit 1; }
  [ ! -e "$tmp/bad/summary.json" ] || { echo "FAIL: a run with a bad --live ran"; exit 1; }
  "$exe" run "$scenario" "${short[@]}" --mode monolithic --realtime --out "$tmp/plain" 2>"$tmp/plain.log" || { cat "$tmp/plain.log"; exit 1; }
  start_live_run "$tmp/live"
  node "$npmdir/live_client.mjs" "ws://127.0.0.1:$port" > "$tmp/client.json"
  wait "$run_pid" || { echo "FAIL: the live run failed"; cat "$tmp/live.log"; exit 1; }
  cat "$tmp/client.json"
  python3 - "$tmp/client.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
bad = list(r["problems"])
streamed = ["rovercosim/wheel_kinematics", "rovercosim/wheel_contacts", "rovercosim/sensor_readings",
            "rovercosim/actuator_commands", "rovercosim/scene", "rovercosim/tf"]
for t in streamed:
    if r["counts"].get(t, 0) < 100: bad.append(f"{t}: {r['counts'].get(t, 0)} messages decoded, expected >= 100")
if r["counts"].get("rovercosim/run_header", 0) != 1: bad.append("run header: expected exactly 1")
if r["unsubscribed"] != ["rovercosim/run_header"]: bad.append(f"unsubscribed {r['unsubscribed']}, expected the run header only")
if not r["steps_increasing"]: bad.append("kinematics steps do not increase")
for e in ("body@body", "wheels@ground", "normal_forces@ground", "bogies@ground", "soil@ground"):
    if e not in r["entities"]: bad.append(f"scene entity {e} missing: {r['entities']}")
if r["transforms"] != ["ground->body", "world->ground"]: bad.append(f"transforms {r['transforms']}")
if not (r["server"] or "").startswith("rovercosim "): bad.append(f"server name {r['server']}")
for b in bad: print("FAIL: " + b)
sys.exit(1 if bad else 0)
PY
  [ "$(stable_summary "$tmp/live/summary.json")" = "$(stable_summary "$tmp/plain/summary.json")" ] ||
    { echo "FAIL: summary.json differs with --live"; diff <(stable_summary "$tmp/live/summary.json") <(stable_summary "$tmp/plain/summary.json"); exit 1; }
  cmp "$tmp/live/timeseries.csv" "$tmp/plain/timeseries.csv" || { echo "FAIL: timeseries.csv differs with --live"; exit 1; }
  echo "ok: live: every streamed channel decoded >= 100 times; summary and time series equal the run without --live"
  ;;
stall)
  "$exe" run "$scenario" "${short[@]}" --mode monolithic --realtime --no-csv --out "$tmp/plain" 2>"$tmp/plain.log" || { cat "$tmp/plain.log"; exit 1; }
  start_live_run "$tmp/live"
  node "$npmdir/live_client.mjs" "ws://127.0.0.1:$port" --stall > "$tmp/client.out" &
  client=$!
  pids+=("$client")
  for _ in $(seq 100); do grep -q subscribed "$tmp/client.out" && break; sleep 0.1; done
  grep -q subscribed "$tmp/client.out" || { echo "FAIL: the viewer did not subscribe"; cat "$tmp/live.log"; exit 1; }
  kill -STOP "$client"
  wait "$run_pid" || { echo "FAIL: the live run failed"; cat "$tmp/live.log"; exit 1; }
  python3 - "$tmp/plain/summary.json" "$tmp/live/summary.json" <<'PY'
import json, sys
plain, live = (json.load(open(p))["wall_time_s"] for p in sys.argv[1:3])
print(f"real-time 5 s run: {plain:.2f} s without a viewer, {live:.2f} s with a stopped viewer ({live / plain:.3f}x)")
sys.exit(0 if live <= 1.10 * plain else 1)
PY
  ;;
*) echo "unknown check $check"; exit 2 ;;
esac
