#!/usr/bin/env bash
# SIGKILL of one role mid-run: the run aborts within 2 s naming it, exits non-zero, leaves no
# process behind. Usage: kill_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN ROLE
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"; role="$6"
slope_scenario "$WORK/long.json" 60
out="$WORK/kill-$role"
rm -rf "$out"
set +e
run_dist "$WORK/long.json" "$out" "$dds" "$domain" &
launcher=$!
set -e
# Mid-run: the logger has flushed rows (the CSV buffer is 64 KiB, a few hundred steps).
for _ in $(seq 600); do
  [ -s "$out/timeseries.csv" ] && break
  kill -0 "$launcher" 2>/dev/null || { cat "$out.log"; fail "run ended before the kill"; }
  sleep 0.05
done
[ -s "$out/timeseries.csv" ] || { kill "$launcher"; fail "the run did not get going"; }
pid="$(pgrep -f -- "node --role $role --domain $domain " | head -1)"
[ -n "$pid" ] || { kill "$launcher"; fail "no $role process"; }
rm -f "$out/summary.json" "$out/result.json"
t0=$(date +%s.%N)
kill -KILL "$pid"
# The abort: the run's result (the logger's summary.json or the coordinator's result.json).
for _ in $(seq 400); do
  [ -e "$out/summary.json" ] || [ -e "$out/result.json" ] && break
  sleep 0.02
done
t1=$(date +%s.%N)
wait_launcher "$launcher"
code=$CODE; t2=$T_END
elapsed=$(node -e "console.log((${t1} - ${t0}).toFixed(2))")
cleanup=$(node -e "console.log((${t2} - ${t0}).toFixed(2))")
echo "killed $role (pid $pid): run aborted after $elapsed s, launcher exit $code after $cleanup s"
cat "$out.log" | tail -3
[ "$code" -ne 0 ] || fail "exit code 0 after killing $role"
expect_status "$out" aborted
[ "$(json_get "$out/summary.json" failed_node)" = "$role" ] || fail "failed_node $(json_get "$out/summary.json" failed_node), expected $role"
json_get "$out/summary.json" reason | grep -q "$role" || fail "reason does not name $role"
node -e "process.exit(${elapsed} <= 2.0 ? 0 : 1)" || fail "abort took $elapsed s (> 2 s)"
node -e "process.exit(${cleanup} <= 6.0 ? 0 : 1)" || fail "clean-up took $cleanup s (> 6 s)"
no_orphans "$domain"
