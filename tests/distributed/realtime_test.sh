#!/usr/bin/env bash
# --realtime with a deliberately slow controller (the in-run one, delayed 3 ms a step; the
# example external controller has its own test in tests/controllers): late commands are counted and held,
# the run still completes. Usage: realtime_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"
short_scenario "$SCENARIOS/slope-climb-case2.json" "$WORK/external.json" 1.0
out="$WORK/realtime-$dds"
rm -rf "$out"
t0=$(date +%s.%N)
run_dist "$WORK/external.json" "$out" "$dds" "$domain" --realtime --controller-delay-ms 3 || { cat "$out.log"; fail "realtime run exit $?"; }
expect_status "$out" completed
late="$(json_get "$out/summary.json" late_commands)"
misses="$(json_get "$out/summary.json" deadline_misses)"
wall="$(json_get "$out/summary.json" wall_time_s)"
echo "realtime: late_commands=$late deadline_misses=$misses wall_time_s=$wall"
[ "$late" -gt 0 ] || fail "no late commands recorded with a 3 ms controller at 1 ms steps"
node -e "process.exit(${wall} >= 0.95 ? 0 : 1)" || fail "1 s of simulated time in $wall s: not paced"
no_orphans "$domain"
