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
REJOIN_S=1.5        # the rejoining node's --rejoin-after
TERRAIN_AFTER_S=4   # the late role starts this late: after at least one rejoin

slope_scenario "$WORK/slope.json" 1.0
run_mono "$WORK/slope.json" "$WORK/mono"

# start_role OUT ROLE [EXTRA...]: one role of the run on DOMAIN, stderr to OUT/ROLE.log; sets STARTED.
start_role() {
  local out="$1" role="$2"; shift 2
  local extra=(--out "$out")
  [ "$role" = coordinator ] && extra+=(--scenario "$WORK/slope.json" --ready-timeout 40)
  "$ROVERCOSIM" node --role "$role" --domain "$domain" --dds "$dds" "${extra[@]}" "$@" 2>"$out/$role.log" &
  STARTED=$!
  track "$STARTED"
}

# late_run NAME LATE REJOINER PATTERN: every role but LATE starts now (REJOINER with
# --rejoin-after REJOIN_S), LATE comes TERRAIN_AFTER_S later; the run must complete bit for bit
# and REJOINER's log must show PATTERN (its rejoin) at least once.
late_run() {
  local name="$1" late="$2" rejoiner="$3" pattern="$4"
  local out="$WORK/$name" coordinator="" pids=() role
  rm -rf "$out"; mkdir -p "$out"
  for role in coordinator logger controller plant terrain; do
    [ "$role" = "$late" ] && continue
    if [ "$role" = "$rejoiner" ]; then start_role "$out" "$role" --rejoin-after "$REJOIN_S"; else start_role "$out" "$role"; fi
    if [ "$role" = coordinator ]; then coordinator=$STARTED; else pids+=("$STARTED"); fi
  done
  sleep "$TERRAIN_AFTER_S"
  start_role "$out" "$late"
  if [ "$late" = coordinator ]; then coordinator=$STARTED; else pids+=("$STARTED"); fi
  set +e
  wait "$coordinator"; local code=$?
  set -e
  for p in "${pids[@]}"; do wait_bounded "$p" 30 || [ $? -ne 124 ] || fail "$name: a node ($p) did not end after the run"; done
  local rejoins; rejoins="$(grep -c "$pattern" "$out/$rejoiner.log" || true)"
  echo "$name: coordinator exit $code, $rejoiner rejoined $rejoins times"
  [ "$code" -eq 0 ] || { tail -n 5 "$out"/*.log; fail "$name: coordinator exit $code"; }
  [ "$rejoins" -ge 1 ] || { cat "$out/$rejoiner.log"; fail "$name: the $rejoiner did not rejoin in ${TERRAIN_AFTER_S} s (--rejoin-after ${REJOIN_S})"; }
  expect_status "$out" completed
  same_series "$WORK/mono" "$out"
  no_orphans "$domain"
}

late_run late-terrain terrain plant "endpoints not matched $REJOIN_S s after the configuration"
# The logger starts long before the coordinator: no configuration within REJOIN_S, it joins
# again (a participant whose secure handshakes never finish heals the same way), and the run
# completes with the logger's recording.
late_run late-coordinator coordinator logger "no run configuration $REJOIN_S s after joining"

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
