# Helpers shared by the distributed tests. Usage: source lib.sh ROVERCOSIM SCENARIOS_DIR WORK_DIR
set -euo pipefail
ROVERCOSIM="$1"; SCENARIOS="$2"; WORK="$3"
mkdir -p "$WORK"

fail() { echo "FAIL: $*" >&2; exit 1; }

# short_scenario SRC DST DURATION_S [node expression applied to the object j]
short_scenario() {
  node -e '
    const fs = require("fs");
    const [src, dst, dur, extra] = process.argv.slice(1);
    const j = JSON.parse(fs.readFileSync(src, "utf8"));
    j.duration_s = Number(dur);
    j.settle_s = 0.3;
    j.steady_state = {start_s: Math.min(0.5, j.duration_s / 2), end_s: j.duration_s};
    if (extra) eval(extra);
    fs.writeFileSync(dst, JSON.stringify(j, null, 1));
  ' "$1" "$2" "$3" "${4:-}"
}

# Short copies of the two study scenarios (torque steps moved into the window).
slope_scenario() { short_scenario "$SCENARIOS/slope-climb-case2.json" "$1" "${2:-1.5}" "${3:-}"; }
# slope_work NAME DURATION_S [EXPR]: WORK emptied, scenario=WORK/NAME.json (slope_scenario with
# EXPR), out=WORK/out.
slope_work() {
  rm -rf "$WORK"
  mkdir -p "$WORK"
  scenario="$WORK/$1.json"
  out="$WORK/out"
  slope_scenario "$scenario" "$2" "${3:-}"
}
torque_scenario() {
  short_scenario "$SCENARIOS/torque-step.json" "$1" "${2:-1.5}" \
    'j.controller.schedule = [{time_s: 0, torque_Nm: 0}, {time_s: 0.6, torque_Nm: 20}, {time_s: 1.0, torque_Nm: 50}]; j.steady_state = {start_s: 1.0, end_s: j.duration_s};'
}

json_get() { node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); const v = j[process.argv[2]]; console.log(typeof v === "object" ? JSON.stringify(v) : v);' "$1" "$2"; }

run_mono() { "$ROVERCOSIM" run "$1" --mode monolithic --out "$2" 2>"$2.log" || { cat "$2.log"; fail "monolithic run of $1"; }; }

# run_dist SCENARIO OUT DDS DOMAIN [extra run options...]
run_dist() {
  local scen="$1" out="$2" dds="$3" domain="$4"; shift 4
  "$ROVERCOSIM" run "$scen" --mode distributed --dds "$dds" --domain "$domain" --out "$out" "$@" 2>"$out.log"
}

# start_faulty FAULT SCENARIO OUT DDS DOMAIN: run_dist in the background with ROVERCOSIM_FAULT=FAULT
# (test-only fault injection), OUT and its log cleared first; LAUNCHER is the launcher's pid.
start_faulty() {
  local fault="$1" scen="$2" out="$3" dds="$4" domain="$5"
  rm -rf "$out" "$out.log"
  ROVERCOSIM_FAULT="$fault" run_dist "$scen" "$out" "$dds" "$domain" &
  LAUNCHER=$!
}

# Same series bit for bit (timeseries.csv prints shortest round-trip doubles).
same_series() {
  [ -s "$1/timeseries.csv" ] || fail "$1/timeseries.csv missing or empty"
  [ -s "$2/timeseries.csv" ] || fail "$2/timeseries.csv missing or empty"
  cmp -s "$1/timeseries.csv" "$2/timeseries.csv" || {
    diff <(head -c 2000 "$1/timeseries.csv") <(head -c 2000 "$2/timeseries.csv") | head -5 >&2 || true
    fail "$1 and $2: timeseries.csv differ ($(wc -l <"$1/timeseries.csv") vs $(wc -l <"$2/timeseries.csv") lines)"
  }
}

expect_status() {
  local got; got="$(json_get "$1/summary.json" status)"
  [ "$got" = "$2" ] || { cat "$1.log" >&2 || true; fail "$1: status $got, expected $2"; }
}

# wait_launcher PID: waits for the launcher; sets CODE (its exit code) and T_END (unix time, s).
wait_launcher() {
  set +e
  wait "$1"
  CODE=$?
  set -e
  T_END=$(date +%s.%N)
}

# No process of the run on DOMAIN is left (orphans).
no_orphans() {
  local left
  sleep 0.2
  left="$(pgrep -af -- "node --role [a-z]+ --domain $1 " || true)"
  [ -z "$left" ] || fail "processes left on domain $1: $left"
}

# Processes a test starts in the background: `track PID` records one; every recorded process
# is killed when the test exits, whatever happens.
TRACKED_PIDS=()
track() { TRACKED_PIDS+=("$1"); }
kill_tracked() {
  local p
  for p in "${TRACKED_PIDS[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  for p in "${TRACKED_PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap kill_tracked EXIT

# wait_bounded PID SECONDS: the exit code of PID, or 124 if still running after SECONDS.
wait_bounded() {
  local pid="$1" until=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null; do
    [ "$SECONDS" -lt "$until" ] || return 124
    sleep 0.1
  done
  local rc=0
  wait "$pid" || rc=$?
  return "$rc"
}

# stacks PID...: every thread's stack of each PID still alive (gdb, batch), for the log of a
# test whose process did not end: the signature of a hang.
stacks() {
  local p
  for p in "$@"; do
    kill -0 "$p" 2>/dev/null || continue
    echo "--- stacks of $p: $(tr '\0' ' ' <"/proc/$p/cmdline" 2>/dev/null | head -c 200)"
    timeout 60 gdb -p "$p" -batch -nx -ex "thread apply all bt 30" 2>/dev/null | grep -E '^(Thread|#)' | head -300 || true
  done
}

# never_starts ROLE DOMAIN LAUNCHER_PID WHY: fails if the launcher starts a ROLE node on DOMAIN
# within 3 s (or before it ends), e.g. a role an external program plays.
never_starts() {
  local _
  for _ in $(seq 1 30); do
    pgrep -f -- "node --role $1 --domain $2 " >/dev/null && fail "the launcher started a $1 process although $4"
    kill -0 "$3" 2>/dev/null || break
    sleep 0.1
  done
  return 0
}

# show_logs: the last lines of every WORK/*.log (what a failing check wants next to it).
show_logs() {
  local f
  for f in "$WORK"/*.log; do echo "== $(basename "$f")"; tail -n 5 "$f"; done
}
