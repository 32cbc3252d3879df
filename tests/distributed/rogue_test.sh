#!/usr/bin/env bash
# A rogue writer injects a NaN sample, a foreign run id and a stale step on the contacts topic:
# all rejected and reported in summary.json, never integrated (the series equals monolithic).
# Usage: rogue_test.sh ROVERCOSIM SCENARIOS WORK ROGUE DDS DOMAIN
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
rogue="$4"; dds="$5"; domain="$6"
slope_scenario "$WORK/rogue.json" 12
run_mono "$WORK/rogue.json" "$WORK/rogue-mono"
out="$WORK/rogue-$dds"
rm -rf "$out"
set +e
run_dist "$WORK/rogue.json" "$out" "$dds" "$domain" & launcher=$!
rogue_dds="$dds"; [ "$dds" = mixed ] && rogue_dds=cyclonedds
"$rogue" --domain "$domain" --dds "$rogue_dds"; rc=$?
wait "$launcher"; code=$?
set -e
[ "$rc" -eq 0 ] || { kill "$launcher" 2>/dev/null || true; fail "rogue writer failed"; }
[ "$code" -eq 0 ] || { cat "$out.log"; fail "run exit $code"; }
expect_status "$out" completed
rej="$(json_get "$out/summary.json" first_rejections)"
echo "rejected: $(json_get "$out/summary.json" rejected_samples); first: $rej" | head -c 600; echo
for what in "is not finite" "foreign run id" "out of order"; do
  grep -q "$what" <<<"$rej" || fail "no rejection reported with \"$what\""
done
grep -q "rovercosim/wheel_contacts" <<<"$rej" || fail "rejections do not name the topic"
same_series "$WORK/rogue-mono" "$out"
echo "rogue samples rejected and reported; series equal to monolithic"
no_orphans "$domain"
