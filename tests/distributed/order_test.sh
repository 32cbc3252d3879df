#!/usr/bin/env bash
# Nodes started by hand in reverse order (coordinator first ... logger last) complete the run;
# two launcher runs at once on different domains both complete with their own results.
# Usage: order_test.sh ROVERCOSIM SCENARIOS WORK DOMAIN_A DOMAIN_B
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
da="$4"; db="$5"
slope_scenario "$WORK/slope.json"
torque_scenario "$WORK/torque.json"
run_mono "$WORK/slope.json" "$WORK/slope-mono"
run_mono "$WORK/torque.json" "$WORK/torque-mono"

# Reverse order of the launcher's (logger, terrain, controller, plant, coordinator), by hand.
out="$WORK/reverse"
rm -rf "$out"; mkdir -p "$out"
pids=()
"$ROVERCOSIM" node --role coordinator --domain "$da" --dds fastdds --scenario "$WORK/slope.json" --out "$out" 2>"$out/coordinator.log" &
coordinator=$!
for role in plant controller terrain logger; do
  sleep 0.3
  vendor=fastdds; [ "$role" = terrain ] && vendor=cyclonedds
  "$ROVERCOSIM" node --role "$role" --domain "$da" --dds "$vendor" --out "$out" 2>"$out/$role.log" &
  pids+=($!)
done
set +e
wait "$coordinator"; code=$?
for p in "${pids[@]}"; do wait "$p"; done
set -e
[ "$code" -eq 0 ] || { cat "$out"/*.log; fail "reverse-order run: coordinator exit $code"; }
expect_status "$out" completed
same_series "$WORK/slope-mono" "$out"
echo "reverse order: completed, equal to monolithic"
no_orphans "$da"

# Two runs at once.
set +e
run_dist "$WORK/slope.json" "$WORK/par-a" fastdds "$da" & a=$!
run_dist "$WORK/torque.json" "$WORK/par-b" cyclonedds "$db" & b=$!
wait "$a"; ca=$?
wait "$b"; cb=$?
set -e
[ "$ca" -eq 0 ] || { cat "$WORK/par-a.log"; fail "parallel run A exit $ca"; }
[ "$cb" -eq 0 ] || { cat "$WORK/par-b.log"; fail "parallel run B exit $cb"; }
same_series "$WORK/slope-mono" "$WORK/par-a"
same_series "$WORK/torque-mono" "$WORK/par-b"
[ "$(json_get "$WORK/par-a/summary.json" run_id)" != "$(json_get "$WORK/par-b/summary.json" run_id)" ] || fail "same run id"
echo "two runs at once: both completed with their own results"
no_orphans "$da"; no_orphans "$db"
