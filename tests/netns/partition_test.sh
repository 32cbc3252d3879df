#!/usr/bin/env bash
# Network partitions on the namespace bed (issue 18, item 2), one vendor set: ROLE's host is cut
# off (bed.sh --partition: every frame to and from its bridge port dropped) in the middle of a run.
#   short  (0.5 s, below the 1 s heartbeat timeout): the run heals and completes, timeseries.csv
#          byte for byte the clean namespace run's, nothing rejected;
#   long   (4 s): the run aborts (result.json written) within 2 s of the heartbeat timeout,
#          counted from the cut, naming ROLE; every process leaves; the recording of what was
#          run is readable.
# Usage: partition_test.sh EXE SCENARIOS WORK DOMAIN DDS ROLE
set -euo pipefail
exe="$1"; scenarios="$2"; work="$3"; domain="$4"; dds="$5"; role="$6"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/lib.sh"
heartbeat_timeout=1.0  # the coordinator's default (--heartbeat-timeout)

require_netns
command -v nft >/dev/null || { echo "SKIP: nft (Debian nftables) not installed"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
# 20 s of simulated time: about 7 s of wall time in the bed, long enough to cut a node off in it.
short_slope "$scenarios/slope-climb-case2.json" "$work/slope.json" 20

# bed NAME [bed options...]: one bed run; sets CODE; fails on a bed error or leftovers.
bed() {
  local name="$1"; shift
  local prefix="rc${domain}-$$-$name"
  CODE=0
  bash "$here/bed.sh" --exe "$exe" --scenario "$work/slope.json" --out "$work/$name" --domain "$domain" \
    --dds "$dds" --prefix "$prefix" "$@" >"$work/$name.bed" 2>&1 || CODE=$?
  [ "$CODE" != 77 ] || exit 77
  nothing_left "$prefix" "$domain"
  [ "$CODE" != 3 ] || { cat "$work/$name.bed"; for f in "$work/$name"/logs/*.log; do echo "--- $f"; tail -5 "$f"; done; fail "$name: bed failure"; }
}
logs() { for f in "$work/$1"/logs/*.log; do echo "--- $f"; tail -5 "$f"; done; }
cut_at() { sed -nE "s/^$2 ([0-9.]+)$/\1/p" "$work/$1/partition"; }

bed clean
[ "$CODE" = 0 ] || { logs clean; fail "clean run: coordinator exit $CODE"; }
echo "$dds: clean namespace run, wall $(cat "$work/clean/wall_s") s"

bed short --partition "$role,0.3,0.5"
[ -n "$(cut_at short end)" ] || { logs short; fail "short: the partition never happened (the run ended first?)"; }
[ "$CODE" = 0 ] || { logs short; fail "short partition of $role (0.5 s): coordinator exit $CODE"; }
[ "$(json_get "$work/short/run/summary.json" status)" = completed ] || fail "short: run not completed"
[ "$(json_get "$work/short/run/summary.json" rejected_samples)" = 0 ] || fail "short: samples rejected"
same_series "$work/clean/run/timeseries.csv" "$work/short/run/timeseries.csv"
echo "$dds: $role cut off for 0.5 s: healed, completed, series equal to the clean run, wall $(cat "$work/short/wall_s") s"

bed long --partition "$role,0.3,4"
start="$(cut_at long start)"
[ -n "$start" ] || { logs long; fail "long: the partition never started"; }
[ "$CODE" = 1 ] || { logs long; fail "long partition of $role (4 s): coordinator exit $CODE, expected 1 (aborted)"; }
failed="$(json_get "$work/long/coordinator/result.json" failed_node)"
reason="$(json_get "$work/long/coordinator/result.json" reason)"
[ "$failed" = "$role" ] || fail "long: the coordinator blamed '$failed' ($reason), expected $role"
# The abort is when the coordinator wrote result.json; it exits later (a Cyclone DDS
# coordinator lingers up to about 2 s deleting writers the cut-off node never acknowledged).
aborted_at="$(stat -c %.9Y "$work/long/coordinator/result.json")"
after="$(awk -v a="$start" -v b="$aborted_at" 'BEGIN { printf "%.2f", b - a }')"
exited="$(awk -v a="$start" -v b="$(cat "$work/long/t_end")" 'BEGIN { printf "%.2f", b - a }')"
awk -v d="$after" -v t="$heartbeat_timeout" 'BEGIN { exit !(d <= t + 2.0) }' ||
  fail "long: the coordinator aborted $after s after the cut, more than the heartbeat timeout + 2 s"
# The recording of the steps that ran is readable (the logger closed it, or it was cut short).
mcap="$(ls "$work/long/run"/*.mcap 2>/dev/null | head -1)"
[ -n "$mcap" ] || fail "long: no recording in $work/long/run"
"$exe" telemetry info "$mcap" >"$work/long.info" 2>&1 || { cat "$work/long.info"; fail "long: recording not readable"; }
echo "$dds: $role cut off for 4 s: aborted $after s after the cut (coordinator exit $exited s), blaming $role ($reason); recording readable"
echo "PASS: $dds partitions of $role: a short one heals, a long one aborts naming it"
