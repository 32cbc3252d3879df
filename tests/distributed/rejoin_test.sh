#!/usr/bin/env bash
# A node whose endpoints do not match in time leaves the domain and joins again with a new
# participant (NodeProcessOptions::rejoin_after_s), and the run still completes bit for bit:
# the plant is started while no terrain exists, so it cannot match; it rejoins after
# REJOIN_S; the terrain comes later; the run then starts and completes, equal to monolithic
# (the controller and logger, matched with the first plant, match the new one).
# A logger that gets no run configuration in time (started before the coordinator) joins again
# too, and the run completes bit for bit. Also: a plant that never matches gives up after its 3
# rejoins (the coordinator names it).
# Usage: rejoin_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"
REJOIN_S=1.5        # the plant's --rejoin-after
TERRAIN_AFTER_S=4   # the terrain starts this late: after at least one rejoin of the plant

slope_scenario "$WORK/slope.json" 1.0
run_mono "$WORK/slope.json" "$WORK/mono"

out="$WORK/late-terrain"
rm -rf "$out"; mkdir -p "$out"
pids=()
"$ROVERCOSIM" node --role coordinator --domain "$domain" --dds "$dds" --scenario "$WORK/slope.json" --out "$out" \
  --ready-timeout 40 2>"$out/coordinator.log" &
coordinator=$!
track "$coordinator"
for role in logger controller plant; do
  extra=()
  [ "$role" = plant ] && extra=(--rejoin-after "$REJOIN_S")
  "$ROVERCOSIM" node --role "$role" --domain "$domain" --dds "$dds" --out "$out" "${extra[@]}" 2>"$out/$role.log" &
  track $!
  pids+=($!)
done
sleep "$TERRAIN_AFTER_S"
"$ROVERCOSIM" node --role terrain --domain "$domain" --dds "$dds" --out "$out" 2>"$out/terrain.log" &
track $!
pids+=($!)
set +e
wait "$coordinator"; code=$?
set -e
for p in "${pids[@]}"; do wait_bounded "$p" 30 || [ $? -ne 124 ] || fail "a node ($p) did not end after the run"; done
rejoins="$(grep -c 'joining the domain again' "$out/plant.log" || true)"
echo "late terrain: coordinator exit $code, plant rejoined $rejoins times"
[ "$code" -eq 0 ] || { tail -n 5 "$out"/*.log; fail "run with a late terrain: coordinator exit $code"; }
[ "$rejoins" -ge 1 ] || { cat "$out/plant.log"; fail "the plant did not rejoin in ${TERRAIN_AFTER_S} s (--rejoin-after ${REJOIN_S})"; }
expect_status "$out" completed
same_series "$WORK/mono" "$out"
no_orphans "$domain"

# The logger starts long before the coordinator: no configuration within REJOIN_S, it joins
# again (a participant whose secure handshakes never finish heals the same way), and the run
# completes with the logger's recording.
out="$WORK/late-coordinator"
rm -rf "$out"; mkdir -p "$out"
pids=()
for role in logger controller plant terrain; do
  extra=()
  [ "$role" = logger ] && extra=(--rejoin-after "$REJOIN_S")
  "$ROVERCOSIM" node --role "$role" --domain "$domain" --dds "$dds" --out "$out" "${extra[@]}" 2>"$out/$role.log" &
  track $!
  pids+=($!)
done
sleep "$TERRAIN_AFTER_S"
"$ROVERCOSIM" node --role coordinator --domain "$domain" --dds "$dds" --scenario "$WORK/slope.json" --out "$out" \
  --ready-timeout 40 2>"$out/coordinator.log" &
coordinator=$!
track "$coordinator"
set +e
wait "$coordinator"; code=$?
set -e
for p in "${pids[@]}"; do wait_bounded "$p" 30 || [ $? -ne 124 ] || fail "a node ($p) did not end after the run"; done
rejoins="$(grep -c "no run configuration $REJOIN_S s after joining; joining the domain again" "$out/logger.log" || true)"
echo "late coordinator: coordinator exit $code, logger rejoined $rejoins times without a configuration"
[ "$code" -eq 0 ] || { tail -n 5 "$out"/*.log; fail "run with a late coordinator: coordinator exit $code"; }
[ "$rejoins" -ge 1 ] || { cat "$out/logger.log"; fail "the logger did not rejoin without a configuration in ${TERRAIN_AFTER_S} s (--rejoin-after ${REJOIN_S})"; }
expect_status "$out" completed
same_series "$WORK/mono" "$out"
no_orphans "$domain"

# Without a terrain at all: the plant rejoins 3 times, then waits on until the coordinator's
# ready timeout names the roles that never got ready.
out="$WORK/no-terrain"
rm -rf "$out"; mkdir -p "$out"
"$ROVERCOSIM" node --role coordinator --domain "$domain" --dds "$dds" --scenario "$WORK/slope.json" --out "$out" \
  --ready-timeout 8 2>"$out/coordinator.log" &
coordinator=$!
track "$coordinator"
"$ROVERCOSIM" node --role plant --domain "$domain" --dds "$dds" --rejoin-after 1 2>"$out/plant.log" &
plant=$!
track "$plant"
set +e
wait "$coordinator"; code=$?
wait_bounded "$plant" 30; [ $? -ne 124 ] || fail "the plant did not end after the coordinator's abort"
set -e
rejoins="$(grep -c 'joining the domain again' "$out/plant.log" || true)"
echo "no terrain: coordinator exit $code, plant rejoined $rejoins times: $(tail -n 1 "$out/coordinator.log")"
[ "$code" -eq 1 ] || fail "no terrain: coordinator exit $code, expected 1"
[ "$rejoins" -eq 3 ] || { cat "$out/plant.log"; fail "no terrain: the plant rejoined $rejoins times, expected 3 (its limit)"; }
grep -q "not ready after 8.00 s: .*plant" "$out/coordinator.log" || fail "the coordinator did not name the plant"
no_orphans "$domain"
echo PASS
