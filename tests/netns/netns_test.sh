#!/usr/bin/env bash
# One test-bed variant: the run with every node in its own network namespace (bed.sh) gives
# timeseries.csv bit for bit equal to the same scenario run in one namespace over loopback
# (`rovercosim run --mode distributed`, the launcher). With losses: each lossy run is equal too,
# and its slowdown against the clean namespace run is printed.
# Usage: netns_test.sh EXE SCENARIOS WORK DOMAIN DDS NET [nft|vendor PCT...]
#   NET: multicast | discovery (see bed.sh); nft PCT...: nftables loss; vendor PCT...: the
#   vendor's own loss injection. Exit 77 (CTest SKIP) where namespaces are not permitted.
set -euo pipefail
exe="$1"; scenarios="$2"; work="$3"; domain="$4"; dds="$5"; net="$6"; shift 6
loss_kind="${1:-}"; [ $# -gt 0 ] && shift
loss_pcts=("$@")
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/lib.sh"

require_netns
mkdir -p "$work"
# Lossy variants run 0.8 s (about 800 steps, still thousands of packets dropped at 5 %): at
# 20 % loss every step waits for repairs and a 1.5 s scenario took 30 s of wall time.
duration=1.5
[ -z "$loss_kind" ] || duration=0.8
short_slope "$scenarios/slope-climb-case2.json" "$work/slope.json" "$duration"

# Reference: one namespace, loopback (the default network setting), the launcher.
rm -rf "$work/ref"
ROVERCOSIM_DDS_LOOPBACK=1 "$exe" run "$work/slope.json" --mode distributed --dds "$dds" --domain "$domain" \
  --out "$work/ref" >"$work/ref.log" 2>&1 || { tail -20 "$work/ref.log"; fail "reference (loopback) run"; }
[ "$(json_get "$work/ref/summary.json" status)" = completed ] || fail "reference run not completed"

# bed_run NAME [bed options...]: one namespace run, equal to the reference, nothing left behind.
bed_run() {
  local name="$1"; shift
  local prefix="rc${domain}-$$-$name"
  local code=0
  bash "$here/bed.sh" --exe "$exe" --scenario "$work/slope.json" --out "$work/$name" --domain "$domain" \
    --dds "$dds" --net "$net" --prefix "$prefix" "$@" || code=$?
  [ "$code" != 77 ] || exit 77
  nothing_left "$prefix" "$domain"
  if [ "$code" != 0 ]; then
    for f in "$work/$name"/logs/*.log; do echo "--- $f"; tail -5 "$f"; done
    fail "$name: bed exit $code"
  fi
  [ "$(json_get "$work/$name/run/summary.json" status)" = completed ] || fail "$name: run not completed"
  [ "$(json_get "$work/$name/run/summary.json" rejected_samples)" = 0 ] || fail "$name: samples rejected"
  same_series "$work/ref/timeseries.csv" "$work/$name/run/timeseries.csv"
}

bed_run clean
clean_wall="$(cat "$work/clean/wall_s")"
echo "$dds $net: namespace run equal to loopback run ($(wc -l <"$work/ref/timeseries.csv") lines), wall $clean_wall s"

for pct in "${loss_pcts[@]}"; do
  case "$loss_kind" in
    nft) bed_run "nft$pct" --loss "$pct" ;;
    vendor) bed_run "vendor$pct" --vendor-loss "$pct" ;;
    *) fail "loss kind '$loss_kind', allowed nft or vendor" ;;
  esac
  name="$loss_kind$pct"
  wall="$(cat "$work/$name/wall_s")"
  dropped=""
  if [ "$loss_kind" = nft ]; then
    # The rule must really have dropped packets, or this run proves nothing.
    dropped="$(awk -F'loss_dropped=' '{ split($2, a, " "); s += a[1] } END { print s + 0 }' "$work/$name/drops")"
    [ "$dropped" -gt 0 ] || fail "$name: nftables dropped no packet"
    dropped=", $dropped UDP packets dropped"
  fi
  echo "$dds $net $loss_kind loss $pct %: equal to loopback run, wall $wall s, slowdown x$(awk -v a="$wall" -v b="$clean_wall" 'BEGIN { printf "%.2f", a / b }') vs clean namespace run$dropped"
done
