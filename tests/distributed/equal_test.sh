#!/usr/bin/env bash
# Distributed == monolithic bit for bit, slope-climb and torque-step (short copies), one vendor
# setting. Usage: equal_test.sh ROVERCOSIM SCENARIOS WORK DDS DOMAIN
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
dds="$4"; domain="$5"
for name in slope torque; do
  "${name}_scenario" "$WORK/$name.json"
  run_mono "$WORK/$name.json" "$WORK/$name-mono"
  run_dist "$WORK/$name.json" "$WORK/$name-$dds" "$dds" "$domain" || { cat "$WORK/$name-$dds.log"; fail "distributed $dds run of $name"; }
  expect_status "$WORK/$name-$dds" completed
  same_series "$WORK/$name-mono" "$WORK/$name-$dds"
  [ "$(json_get "$WORK/$name-$dds/summary.json" nfd_N)" = "$(json_get "$WORK/$name-mono/summary.json" nfd_N)" ] || fail "$name: nfd_N differs"
  [ "$(json_get "$WORK/$name-$dds/summary.json" rejected_samples)" = 0 ] || fail "$name: samples rejected"
  echo "$name $dds: equal to monolithic ($(wc -l <"$WORK/$name-mono/timeseries.csv") lines), $(json_get "$WORK/$name-$dds/summary.json" steps_per_s) steps/s"
done
no_orphans "$domain"
