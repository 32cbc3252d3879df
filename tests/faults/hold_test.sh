#!/usr/bin/env bash
# A node that stays alive and heartbeating but stops stepping (ROVERCOSIM_FAULT=hold:ROLE:STEP,
# as when it waits for a sample that never comes). The logger holding after the plant finished:
# the coordinator aborts after its stall timeout (20 s) naming the logger and its step; before,
# such a run never ended. The logger says what its next step waited for.
#
#   hold_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"

# 2000 steps; the logger holds at 1900, so the plant (at most 128 steps ahead,
# messages::kLoggerWindowSteps) finishes.
slope_scenario "$WORK/hold.json" 2.0
out="$WORK/run"
start_faulty "hold:logger:1900" "$WORK/hold.json" "$out" "$dds" "$domain"
wait_launcher "$LAUNCHER"
tail -6 "$out.log"
# The hold comes at the first step >= 1900 the logger reaches: it records what has arrived in
# one go, so beside a loaded machine it may pass 1500 within one poll (1499 -> 1516 seen, shared
# memory on, two CPU hogs).
held="$(sed -nE 's/^ROVERCOSIM_FAULT: logger hold at step ([0-9]+) .*/\1/p' "$out.log" | head -1)"
[ -n "$held" ] || fail "the hold was never injected"
[ "$held" -ge 1900 ] && [ "$held" -lt 2000 ] || fail "the hold came at step $held, expected 1900..1999"
[ "$CODE" -ne 0 ] || fail "exit code 0 although the logger held"
[ -s "$out/result.json" ] || fail "no result.json from the coordinator"
[ "$(json_get "$out/result.json" status)" = aborted ] || fail "result.json status is not aborted"
[ "$(json_get "$out/result.json" failed_node)" = logger ] ||
  fail "result.json failed_node = $(json_get "$out/result.json" failed_node), expected logger"
json_get "$out/result.json" reason | grep -q "logger stalled at step $held for 20.00 s after the plant finished" ||
  fail "reason: $(json_get "$out/result.json" reason)"
grep -q "^logger: .*aborted by the coordinator at step $held (waiting for step $held of rovercosim/" "$out.log" ||
  fail "the logger did not say what it waited for"
no_orphans "$domain"
echo "PASS: a logger holding at step $held after the plant finished: aborted, named"
