#!/usr/bin/env bash
# DDS Security (issue 8, item 6) for one vendor set: with credentials from security/make_pki.sh
# (ROVERCOSIM_SECURITY_DIR: each node its own certificate and permissions) a run completes and
# gives the same series as the monolithic run; during a secure run an intruder without
# credentials and one with a certificate of another CA receive nothing and match no writer;
# the same intruder without credentials does receive samples from a plain run (control: the
# eavesdropper works).
#
#   secure_test.sh ROVERCOSIM SCENARIOS WORK INTRUDER MAKE_PKI DDS DOMAIN
# (DDS mixed: intruders of both vendors.)
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$2" "$3"
intruder="$4"; make_pki="$5"; dds="$6"; domain="$7"
intruder_vendors="$dds"
[ "$dds" = mixed ] && intruder_vendors="fastdds cyclonedds"

rm -rf "$WORK/pki" "$WORK/foreign"
bash "$make_pki" "$WORK/pki" --days 2 >/dev/null || fail "make_pki.sh"
bash "$make_pki" "$WORK/foreign" --days 2 --ca-name "foreign CA" >/dev/null || fail "make_pki.sh (foreign)"
openssl verify -CAfile "$WORK/pki/ca.pem" "$WORK/foreign/plant/cert.pem" >/dev/null 2>&1 &&
  fail "the foreign certificate verifies against the run's CA"

# Loopback Cyclone configuration for an intruder that brings its own CYCLONEDDS_URI (the
# transport's built-in loopback domain would replace it), as the launcher does for nodes.
cyclone_loop='<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface address="127.0.0.1" multicast="true"/></Interfaces><AllowMulticast>spdp</AllowMulticast></General></Domain></CycloneDDS>'

# listen OUT CREDENTIALS(none|foreign) VENDOR [INTRUDER FLAGS...]: runs the intruder for 4 s
# in the background.
listen() {
  local out="$1" creds="$2" idds="$3"; shift 3
  if [ "$creds" = foreign ]; then
    FASTRTPS_DEFAULT_PROFILES_FILE="$WORK/foreign/plant/fastdds.xml" ROVERCOSIM_DDS_LOOPBACK=$([ "$idds" = cyclonedds ] && echo 0 || echo 1) \
      CYCLONEDDS_URI="$cyclone_loop,file://$WORK/foreign/plant/cyclonedds.xml" \
      "$intruder" --domain "$domain" --dds "$idds" --seconds 4 "$@" >"$out" 2>"$out.err" &
  else
    env -u FASTRTPS_DEFAULT_PROFILES_FILE -u CYCLONEDDS_URI \
      "$intruder" --domain "$domain" --dds "$idds" --seconds 4 "$@" >"$out" 2>"$out.err" &
  fi
}
samples_of() { sed -nE 's/^intruder: samples ([0-9]+) matched_writers ([0-9]+).*/\1 \2/p' "$1"; }

# 1. A secure run completes, bit for bit the monolithic result.
slope_scenario "$WORK/short.json" 1.0
run_mono "$WORK/short.json" "$WORK/mono"
ROVERCOSIM_SECURITY_DIR="$WORK/pki" run_dist "$WORK/short.json" "$WORK/secure" "$dds" "$domain" ||
  { tail -20 "$WORK/secure.log"; fail "secure $dds run failed"; }
expect_status "$WORK/secure" completed
same_series "$WORK/mono" "$WORK/secure"
echo "secure $dds run completed, same series as monolithic"

# 2. Intruders during a secure run (real-time pacing keeps it going while they listen).
slope_scenario "$WORK/rt.json" 5.0
ROVERCOSIM_SECURITY_DIR="$WORK/pki" run_dist "$WORK/rt.json" "$WORK/secure-rt" "$dds" "$domain" --realtime &
run=$!
sleep 0.5
pids=()
for v in $intruder_vendors; do
  for creds in none foreign; do
    listen "$WORK/$creds-$v.txt" "$creds" "$v"
    pids+=($!)
  done
done
for p in "${pids[@]}"; do wait "$p" || { cat "$WORK"/*.txt.err; fail "an intruder failed"; }; done
set +e; wait "$run"; code=$?; set -e
[ "$code" -eq 0 ] || { tail -20 "$WORK/secure-rt.log"; fail "secure real-time run with intruders: exit $code"; }
for v in $intruder_vendors; do
  for creds in none foreign; do
    cat "$WORK/$creds-$v.txt"
    read -r n w <<<"$(samples_of "$WORK/$creds-$v.txt")"
    [ "${n:-x}" = 0 ] && [ "${w:-x}" = 0 ] || fail "$v intruder ($creds credentials) got ${n:-?} samples, ${w:-?} matched writers"
  done
done

# 3. Control: the same eavesdropper on a plain run hears it. It taps NodeStatus only: tapping
# the keep-all step topics too, it could not keep up on a loaded machine and throttled the
# real-time run to ~10 steps/s, beyond the test's timeout (docs/NOTES.md).
run_dist "$WORK/rt.json" "$WORK/plain-rt" "$dds" "$domain" --realtime &
run=$!
sleep 0.5
listen "$WORK/control.txt" none "${intruder_vendors%% *}" --status-only
p1=$!
wait "$p1" || { cat "$WORK/control.txt.err"; fail "intruder (control) failed"; }
set +e; wait "$run"; code=$?; set -e
cat "$WORK/control.txt"
[ "$code" -eq 0 ] || fail "plain real-time run: exit $code"
read -r n_ctl w_ctl <<<"$(samples_of "$WORK/control.txt")"
[ "${n_ctl:-0}" -gt 0 ] || fail "control: the intruder heard nothing of a plain run (the check above proves nothing)"
echo "PASS: secure $dds: run completes; intruders 0 samples (none, foreign CA); plain-run control $n_ctl samples"
no_orphans "$domain"
