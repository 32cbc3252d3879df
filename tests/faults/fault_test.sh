#!/usr/bin/env bash
# One case of the process-fault matrix (issue 8, item 3): ROLE fails by MODE at a step drawn
# from a generator seeded with DOMAIN (reproducible, printed). The test-only fault injection
# ROVERCOSIM_FAULT=MODE:ROLE:STEP (services/distributed/src/fault.hpp) makes the process exit
# with code 3 (exit), SIGKILL itself (kill) or SIGSTOP itself (stop: hung) when its step
# reaches STEP. Checks: the abort is visible (result.json / summary.json) within 2 s of the
# fault, names ROLE and a step near STEP (failed_step), the launcher exits non-zero, the MCAP
# recording reads back (closed unless the logger itself died), no process is left behind.
#
#   fault_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN ROLE MODE
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"; role="$6"; mode="$7"

slope_scenario "$WORK/long.json" 60
# Fault step: uniform in [200, 1200) from bash's generator seeded with the domain id.
RANDOM="$domain"
step=$((200 + RANDOM % 1000))
echo "case: $mode $role on $dds, domain $domain, fault at step $step (seed $domain)"

out="$WORK/run"
start_faulty "$mode:$role:$step" "$WORK/long.json" "$out" "$dds" "$domain"
launcher=$LAUNCHER
# First appearance of the run's result: the coordinator's result.json or a summary.json
# (the logger's, or the launcher's when nobody else wrote one).
t_result=""
while kill -0 "$launcher" 2>/dev/null; do
  if [ -z "$t_result" ] && { [ -e "$out/result.json" ] || [ -e "$out/summary.json" ]; }; then
    t_result=$(date +%s.%N)
  fi
  sleep 0.02
done
wait_launcher "$launcher"
code=$CODE; t_end=$T_END
[ -n "$t_result" ] || t_result="$t_end"
tail -4 "$out.log"

line="$(grep -m1 '^ROVERCOSIM_FAULT: ' "$out.log" || true)"
[ -n "$line" ] || fail "the fault was never injected (run ended first?)"
t_fault="$(sed -E 's/.*unix time ([0-9.]+)\).*/\1/' <<<"$line")"
at_step="$(sed -E 's/.* at step ([0-9]+) .*/\1/' <<<"$line")"
detect=$(node -e "console.log((${t_result} - ${t_fault}).toFixed(2))")
cleanup=$(node -e "console.log((${t_end} - ${t_fault}).toFixed(2))")
echo "$role $mode at step $at_step: result after $detect s, launcher exit $code after $cleanup s"

[ "$code" -ne 0 ] || fail "exit code 0 after $mode of $role"
[ -s "$out/summary.json" ] || fail "no summary.json"
expect_status "$out" aborted
got="$(json_get "$out/summary.json" failed_node)"
[ "$got" = "$role" ] || fail "summary.json failed_node = $got, expected $role"
json_get "$out/summary.json" reason | grep -q "$role" || fail "summary.json reason does not name $role"
if [ "$role" != coordinator ]; then
  # The coordinator's own verdict, from heartbeats alone (on several hosts there is no launcher
  # to correct it). A dead node can silence others for a while (services/distributed/src/
  # silence.hpp); the coordinator waits such a shared silence out and must still name the victim.
  [ -s "$out/result.json" ] || fail "no result.json from the coordinator"
  [ "$(json_get "$out/result.json" status)" = aborted ] || fail "result.json status is not aborted"
  got="$(json_get "$out/result.json" failed_node)"
  [ "$got" = "$role" ] || fail "result.json failed_node = $got, expected $role ($(json_get "$out/result.json" reason))"
fi
# The step named: the failed role's last report (heartbeats every 100 ms, so a little behind
# the fault), or, for the coordinator, where the nodes last heard of it.
fstep="$(json_get "$out/summary.json" failed_step)"
[[ "$fstep" =~ ^[0-9]+$ ]] || fail "summary.json failed_step = '$fstep', not a step"
# The coordinator's STEP is the plant's step as it last heard it (a heartbeat behind), so the
# nodes may have gone on a little past it.
lo=$((at_step - 400)); hi=$((at_step + $([ "$role" = coordinator ] && echo 400 || echo 0)))
[ "$fstep" -ge "$lo" ] && [ "$fstep" -le "$hi" ] || fail "failed_step $fstep not near the fault step $at_step ([$lo, $hi])"
echo "failed_step $fstep (fault at $at_step); reason: $(json_get "$out/summary.json" reason)"
[ ! -s "$out/result.json" ] || echo "shared silence: $(json_get "$out/result.json" shared_silence_max_s) s at most (two or more roles silent at once)"

# The recording reads back; only a dead logger may leave it cut (up to its last chunk).
mcap="$out/telemetry.mcap"
[ -s "$mcap" ] || fail "no $mcap"
"$ROVERCOSIM" telemetry info "$mcap" --json >"$WORK/info.json" 2>"$WORK/info.err" || { cat "$WORK/info.err"; fail "telemetry info cannot read $mcap"; }
cut="$(node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); console.log(j.truncated ? "cut" : "closed")' "$WORK/info.json")"
echo "recording: $cut"
if [ "$role" != logger ]; then [ "$cut" = closed ] || fail "recording not closed although the logger lived"; fi

node -e "process.exit(${detect} <= 2.0 ? 0 : 1)" || fail "abort took $detect s after the fault (> 2 s)"
node -e "process.exit(${cleanup} <= 8.0 ? 0 : 1)" || fail "clean-up took $cleanup s (> 8 s)"
no_orphans "$domain"
left="$(ps -eo stat=,args= | awk -v d="--domain $domain " '$1 ~ /^T/ && index($0, d)' || true)"
[ -z "$left" ] || fail "stopped processes left: $left"
echo "PASS: $mode $role"
