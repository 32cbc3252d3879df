#!/usr/bin/env bash
# Least privilege under DDS Security (issue 18, item 4), one vendor set: a participant with a
# valid certificate of the run's CA whose permissions allow only reading NodeStatus (make_pki.sh's
# `observer`) cannot publish actuator commands or wheel contacts into a run: the run completes,
# every step recorded, and the plant rejected nothing. Control: the same injector with the
# plant's credentials (allowed to publish everything) does reach the plant: the commands and
# contacts it writes for the steps ahead are rejected there. (Not the monolithic series byte for
# byte: a real-time run holds a command that misses its deadline, which a loaded machine causes.)
#
#   privilege_test.sh ROVERCOSIM SCENARIOS WORK INJECTOR MAKE_PKI DDS DOMAIN
# (DDS mixed: the injector alternates vendors between the two runs.)
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$2" "$3"
injector="$4"; make_pki="$5"; dds="$6"; domain="$7"
v1="$dds"; v2="$dds"
[ "$dds" = mixed ] && { v1=cyclonedds; v2=fastdds; }

rm -rf "${WORK:?}"/*
bash "$make_pki" "$WORK/pki" --days 2 >/dev/null || fail "make_pki.sh"
grep -q 'rovercosim/node_status' "$WORK/pki/observer/permissions.xml" || fail "make_pki.sh made no observer"

cyclone_loop='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface address="127.0.0.1" multicast="true"/></Interfaces><AllowMulticast>spdp</AllowMulticast></General></Domain></CycloneDDS>'
# inject IDENTITY VENDOR OUT: the injector with DIR/IDENTITY's credentials, in the background.
inject() {
  local id="$WORK/pki/$1"
  FASTRTPS_DEFAULT_PROFILES_FILE="$id/fastdds-loopback.xml" ROVERCOSIM_DDS_LOOPBACK=0 \
    CYCLONEDDS_URI="$cyclone_loop,file://$id/cyclonedds.xml" \
    "$injector" --domain "$domain" --dds "$2" --seconds 3 >"$3" 2>"$3.err" &
}
rejected() { json_get "$1/summary.json" rejected_samples; }

# 10 s: the injector must authenticate with the plant while the run lasts, and a Fast DDS 2.9
# secure pair now and then does not finish its handshake; the injector then joins again after 8 s
# (docs/security.md, "Known problems"), so the run outlasts one such retry.
slope_scenario "$WORK/rt.json" 10.0
run_mono "$WORK/rt.json" "$WORK/mono"
steps="$(json_get "$WORK/mono/summary.json" steps)"

# secure_run NAME IDENTITY VENDOR: a secure real-time run with the injector beside it.
secure_run() {
  ROVERCOSIM_SECURITY_DIR="$WORK/pki" run_dist "$WORK/rt.json" "$WORK/$1" "$dds" "$domain" --realtime &
  local run=$!
  track "$run"
  inject "$2" "$3" "$WORK/$1.injector"
  local ipid=$!
  track "$ipid"
  # Bounded: the injector gives up after 60 s without a plant heartbeat, waits at most 20 s for
  # the plant's readers to match its writers and writes for 3 s; the run lasts 10 s. A process still there after that hangs: its stacks go to the log (a stress
  # round with shared memory on timed out here once, 300 s, with no word of which one).
  local icode=0
  wait_bounded "$ipid" 90 || icode=$?
  cat "$WORK/$1.injector" "$WORK/$1.injector.err"
  if [ "$icode" -eq 124 ]; then stacks "$ipid"; fail "$1: the injector ($2 credentials, $3) did not end in 90 s"; fi
  [ "$icode" -eq 0 ] || fail "$1: the injector ($2 credentials, $3) failed: it must at least read the heartbeats"
  CODE=0
  wait_bounded "$run" 120 || CODE=$?
  if [ "$CODE" -eq 124 ] && kill -0 "$run" 2>/dev/null; then
    stacks $(pgrep -f -- "--domain $domain ")
    fail "$1: the secure run did not end in 120 s after the injector"
  fi
  [ "$CODE" -eq 0 ] || { tail -20 "$WORK/$1.log"; fail "$1: secure run exit $CODE"; }
  expect_status "$WORK/$1" completed
}

secure_run observer observer "$v1"
n="$(rejected "$WORK/observer")"
[ "$n" = 0 ] || fail "observer: the plant rejected $n samples: the observer's samples reached it ($(json_get "$WORK/observer/summary.json" first_rejections | head -c 300))"
rows=$(($(wc -l <"$WORK/observer/timeseries.csv") - 1))
[ "$rows" = "$steps" ] || fail "observer: $rows steps recorded, $steps expected"
echo "observer ($v1): run complete, every step recorded, nothing rejected"

secure_run control plant "$v2"
n="$(rejected "$WORK/control")"
[ "$n" -gt 0 ] || fail "control: with the plant's credentials the injector did not reach the plant either (the check above proves nothing)"
echo "control ($v2, plant credentials): $n samples rejected by the plant"
no_orphans "$domain"
echo "PASS: $dds least privilege: an observer identity reads heartbeats and cannot publish into a run"
