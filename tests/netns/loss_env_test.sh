#!/usr/bin/env bash
# ROVERCOSIM_FASTDDS_TEST_DROP_*_PCT: a bad value is refused naming the variable (exit 2); a
# valid one gives a working lossy Fast DDS participant over loopback (a short launcher run,
# equal to the monolithic run). No root needed. Usage: loss_env_test.sh EXE SCENARIOS WORK DOMAIN
set -euo pipefail
exe="$1"; scenarios="$2"; work="$3"; domain="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/lib.sh"
mkdir -p "$work"
for bad in 150 -1 abc 5.5; do
  code=0
  ROVERCOSIM_FASTDDS_TEST_DROP_DATA_PCT="$bad" "$exe" node --role plant --domain "$domain" --dds fastdds \
    --coordinator-timeout 1 >"$work/bad.log" 2>&1 || code=$?
  [ "$code" = 2 ] || { cat "$work/bad.log"; fail "DROP_DATA_PCT=$bad: exit $code, expected 2"; }
  grep -q "ROVERCOSIM_FASTDDS_TEST_DROP_DATA_PCT = \"$bad\"" "$work/bad.log" || { cat "$work/bad.log"; fail "message does not name the variable"; }
done
short_slope "$scenarios/slope-climb-case2.json" "$work/slope.json"
rm -rf "$work/mono" "$work/lossy"
"$exe" run "$work/slope.json" --mode monolithic --out "$work/mono" >"$work/mono.log" 2>&1 || fail "monolithic run"
ROVERCOSIM_FASTDDS_TEST_DROP_DATA_PCT=5 ROVERCOSIM_FASTDDS_TEST_DROP_ACKNACK_PCT=5 \
  "$exe" run "$work/slope.json" --mode distributed --dds fastdds --domain "$domain" --out "$work/lossy" \
  >"$work/lossy.log" 2>&1 || { tail -5 "$work/lossy.log"; fail "lossy loopback run"; }
same_series "$work/mono/timeseries.csv" "$work/lossy/timeseries.csv"
echo "bad values refused naming the variable; 5 % DATA+ACKNACK loss over loopback: equal to monolithic"
