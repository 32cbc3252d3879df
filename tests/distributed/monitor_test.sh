#!/usr/bin/env bash
# `rovercosim monitor` attached to a distributed run (issue 15, item 4).
#   monitor_test.sh ROVERCOSIM SCENARIOS WORK complete DDS MONITOR_DDS DOMAIN
#     a short run completes: the monitor exits 0, saw every role and a rising step count, and
#     its final result says completed with the steps of the run's summary.json.
#   monitor_test.sh ROVERCOSIM SCENARIOS WORK abort DDS MONITOR_DDS DOMAIN OTHER_DOMAIN
#     a monitor on OTHER_DOMAIN (no run there) gives up with exit 3 and prints nothing; then the
#     terrain node is killed mid-run: the monitor on DOMAIN exits 1 naming the terrain.
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
case_="$4"; dds="$5"; mdds="$6"; domain="$7"; other="${8:-}"

# check_updates FILE: every role in some update, the logger's step rising over the updates.
check_updates() {
  node -e '
    const lines = require("fs").readFileSync(process.argv[1], "utf8").split("\n").filter(Boolean).map(JSON.parse);
    const ups = lines.filter(l => l.event === "update");
    const seen = new Set(); ups.forEach(u => Object.keys(u.roles).forEach(r => seen.add(r)));
    const missing = ["coordinator", "plant", "terrain", "controller", "logger"].filter(r => !seen.has(r));
    if (missing.length) { console.error("roles never shown: " + missing); process.exit(1); }
    const steps = ups.filter(u => u.roles.logger).map(u => u.roles.logger.step);
    for (let i = 1; i < steps.length; ++i) if (steps[i] < steps[i - 1]) { console.error("step went back: " + steps); process.exit(1); }
    const distinct = new Set(steps.filter(s => s > 0)).size;
    if (distinct < 2) { console.error("no rising step count: " + steps); process.exit(1); }
    if (!ups.some(u => u.progress && u.progress.samples > 0 && isFinite(u.progress.nfd_N))) { console.error("no run_progress seen"); process.exit(1); }
    console.log(ups.length + " updates, logger steps " + steps[0] + " .. " + steps[steps.length - 1]);
  ' "$1"
}
# result_field FILE KEY: KEY of the monitor's last line (its result).
result_field() {
  node -e '
    const lines = require("fs").readFileSync(process.argv[1], "utf8").split("\n").filter(Boolean).map(JSON.parse);
    const r = lines[lines.length - 1];
    if (r.event !== "result") { console.error("last line is not a result"); process.exit(1); }
    console.log(r[process.argv[2]]);
  ' "$1" "$2"
}

start_run() {  # start_run: the distributed run in the background, its pid in $launcher
  set +e
  run_dist "$scenario" "$out" "$dds" "$domain" &
  launcher=$!
  track "$launcher"
  set -e
}

start_monitor() {  # start_monitor NAME DOMAIN [options]: MON_PID, output WORK/NAME.jsonl and .err
  local name="$1" d="$2"; shift 2
  "$ROVERCOSIM" monitor --domain "$d" --dds "$mdds" --json "$@" >"$WORK/$name.jsonl" 2>"$WORK/$name.err" &
  MON_PID=$!
  track "$MON_PID"
}

if [ "$case_" = complete ]; then
  slope_work run 15
  start_monitor monitor "$domain" --timeout 60 --interval 0.2
  mon=$MON_PID
  # A second monitor, stopped (SIGSTOP) once the run is going: a reader that never reads nor
  # acknowledges again must not slow or stop the run.
  start_monitor stopped "$domain" --timeout 60
  stopped=$MON_PID
  start_run
  for _ in $(seq 300); do
    grep -q '"event":"update"' "$WORK/stopped.jsonl" && break
    kill -0 "$launcher" 2>/dev/null || break
    sleep 0.05
  done
  kill -STOP "$stopped"
  rc=0; wait_bounded "$launcher" 90 || rc=$?
  [ "$rc" -eq 0 ] || { show_logs; fail "the run failed (exit $rc)"; }
  rc=0; wait_bounded "$mon" 15 || rc=$?
  [ "$rc" -eq 0 ] || { cat "$WORK/monitor.err"; tail -3 "$WORK/monitor.jsonl"; fail "monitor exit $rc, expected 0"; }
  check_updates "$WORK/monitor.jsonl" || fail "monitor updates"
  [ "$(result_field "$WORK/monitor.jsonl" status)" = completed ] || fail "monitor result not completed"
  want="$(json_get "$out/summary.json" steps)"
  got="$(result_field "$WORK/monitor.jsonl" steps)"
  [ "$got" = "$want" ] || fail "monitor says $got steps, summary.json $want"
  [ "$(result_field "$WORK/monitor.jsonl" run_id)" = "$(json_get "$out/summary.json" run_id)" ] || fail "another run id"
  kill -KILL "$stopped" 2>/dev/null || true
  echo "monitor ($mdds) on a $dds run: completed, $got steps, with a stopped monitor attached"
  no_orphans "$domain"
  exit 0
fi

[ "$case_" = abort ] || fail "unknown case $case_"
slope_work run 120
start_monitor monitor "$domain" --timeout 60 --interval 0.2
mon=$MON_PID
start_run
# The run is going once the monitor has shown some recorded steps.
for _ in $(seq 300); do
  grep -q '"samples":[1-9]' "$WORK/monitor.jsonl" && break
  kill -0 "$launcher" 2>/dev/null || { show_logs; fail "run ended early"; }
  sleep 0.1
done
grep -q '"samples":[1-9]' "$WORK/monitor.jsonl" || { show_logs; cat "$WORK/monitor.err"; fail "the monitor saw no progress"; }
# Another domain: nothing of this run, exit 3 after its timeout.
start_monitor other "$other" --timeout 3
rc=0; wait_bounded "$MON_PID" 20 || rc=$?
[ "$rc" -eq 3 ] || fail "monitor on domain $other: exit $rc, expected 3"
[ ! -s "$WORK/other.jsonl" ] || { head -3 "$WORK/other.jsonl"; fail "monitor on domain $other printed something"; }
grep -q "no run seen on DDS domain $other in 3 s" "$WORK/other.err" || { cat "$WORK/other.err"; fail "no timeout message"; }
kill -0 "$launcher" 2>/dev/null || { show_logs; fail "the run ended before the kill"; }
pid="$(pgrep -f -- "node --role terrain --domain $domain " | head -1)"
[ -n "$pid" ] || fail "no terrain process"
kill -KILL "$pid"
rc=0; wait_bounded "$mon" 20 || rc=$?
[ "$rc" -eq 1 ] || { cat "$WORK/monitor.err"; tail -2 "$WORK/monitor.jsonl"; fail "monitor exit $rc, expected 1"; }
[ "$(result_field "$WORK/monitor.jsonl" status)" = aborted ] || fail "monitor result not aborted"
[ "$(result_field "$WORK/monitor.jsonl" failed_node)" = terrain ] || fail "monitor does not name the terrain"
rc=0; wait_bounded "$launcher" 20 || rc=$?
[ "$rc" -ne 0 ] || fail "launcher exit 0 after the kill"
check_updates "$WORK/monitor.jsonl" || fail "monitor updates"
echo "monitor ($mdds) on a $dds run: other domain exit 3, silent; abort exit 1 naming terrain"
no_orphans "$domain"
