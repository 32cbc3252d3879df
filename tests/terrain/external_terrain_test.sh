#!/usr/bin/env bash
# End to end (issue 19): the example external terrain (examples/external_terrain) plays the
# terrain of a distributed real-time run with terrain.mode "external".
#
# Usage: external_terrain_test.sh ROVERCOSIM TERRAIN SCENARIOS WORK DDS DOMAIN KIND
#   KIND = good:      the run completes; the launcher started no terrain of its own; the forces
#                     the plant applied and the logger recorded are the example's soil law
#                     (Bekker's F_n(z) on every row, no pass counter); the example answered
#                     every step and stopped on the run's end.
#          malformed: from step 200 the example answers with a NaN normal force; the run must
#                     end aborted (exit 1) within its bound, with a reason naming the topic and
#                     the field, instead of stalling.
# Fails also if a process is left behind.
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$3" "$4"
TERRAIN="$2"; DDS="$5"; DOMAIN="$6"; KIND="$7"

DURATION_S=1.5      # simulated time of the run [s]
MALFORMED_FROM=200  # first step answered with a NaN (KIND malformed)
RUN_BOUND_S=90      # wall-clock bound on the run (the coordinator waits up to 60 s for roles)

slope_work external-terrain "$DURATION_S" 'j.terrain = {mode: "external"};'

knobs=()
[ "$KIND" = malformed ] && knobs=(--malformed-from "$MALFORMED_FROM")
[ "$KIND" = good ] || [ "$KIND" = malformed ] || fail "KIND = $KIND: allowed good, malformed"
"$TERRAIN" --domain "$DOMAIN" --timeout "$RUN_BOUND_S" --idle-timeout 5 "${knobs[@]}" 2>"$WORK/terrain.log" &
ext=$!
track "$ext"

"$ROVERCOSIM" run "$scenario" --mode distributed --realtime --dds "$DDS" --domain "$DOMAIN" --out "$out" \
  2>"$WORK/run.log" &
launcher=$!
track "$launcher"
never_starts terrain "$DOMAIN" "$launcher" "terrain.mode is external"
run_rc=0
wait_bounded "$launcher" "$RUN_BOUND_S" || run_rc=$?
ext_rc=0
wait_bounded "$ext" 10 || ext_rc=$?
show_logs
[ "$run_rc" -ne 124 ] || fail "the run was still going after $RUN_BOUND_S s"
[ "$ext_rc" -ne 124 ] || fail "the example terrain did not stop within 10 s of the run's end"
[ -s "$out/summary.json" ] || fail "$out/summary.json missing"
status="$(json_get "$out/summary.json" status)"
reason="$(json_get "$out/summary.json" reason)"
terrain="$(json_get "$out/summary.json" terrain)"
echo "external terrain ($KIND, $DDS): run exit $run_rc, status $status, terrain $terrain, reason: $reason"
[ "$(node -e 'console.log(JSON.parse(process.argv[1]).mode)' "$terrain")" = external ] ||
  fail "summary.json terrain $terrain does not say external"

if [ "$KIND" = malformed ]; then
  [ "$run_rc" -eq 1 ] || fail "run exit $run_rc with NaN contacts, expected 1 (aborted)"
  [ "$status" = aborted ] || fail "summary status $status, expected aborted"
  grep -q "wheel_contacts" <<<"$reason" || fail "the reason does not name the topic wheel_contacts: $reason"
  grep -q "force_normal_N" <<<"$reason" || fail "the reason does not name the field force_normal_N: $reason"
  steps="$(json_get "$out/summary.json" steps)"
  [ "$steps" -le "$MALFORMED_FROM" ] || fail "$steps steps run, but the contacts were NaN from step $MALFORMED_FROM"
else
  [ "$run_rc" -eq 0 ] || fail "run exit $run_rc: $reason"
  [ "$ext_rc" -eq 0 ] || fail "example terrain exit $ext_rc"
  [ "$status" = completed ] || fail "summary status $status ($reason)"
  line="$(grep '^external_terrain: run ' "$WORK/terrain.log" | tail -n 1)"
  [ -n "$line" ] || fail "no end line from the example terrain"
  run_id="$(json_get "$out/summary.json" run_id)"
  [ "$(sed -E 's/^external_terrain: run ([0-9]+):.*/\1/' <<<"$line")" = "$run_id" ] || fail "the example served another run: $line"
  grep -Eq ': (RunControl STOP|RunResult received);' <<<"$line" || fail "the example did not stop on the run's end: $line"
  answered="$(sed -E 's/.* ([0-9]+) steps answered.*/\1/' <<<"$line")"
  steps="$(json_get "$out/summary.json" steps)"
  [ "$answered" -ge "$steps" ] || fail "the example answered $answered steps of $steps"
  wall="$(json_get "$out/summary.json" wall_time_s)"
  node -e "process.exit($wall >= 0.95 * $DURATION_S ? 0 : 1)" || fail "$DURATION_S s simulated in $wall s: not paced"
  # The recorded contact forces are the example's law: F_n = (3 - n)/3 (k_c + b k_phi) sqrt(2r) z^((2n+1)/2)
  # with its defaults (soil A, n = 1, RCP wheel), and it keeps no pass counter.
  node -e '
    const rows = require("fs").readFileSync(process.argv[1], "utf8").trim().split("\n");
    const head = rows[0].split(",");
    const col = (n) => { const i = head.indexOf(n); if (i < 0) throw new Error("no column " + n); return i; };
    const wheels = ["FL", "FR", "ML", "MR", "RL", "RR"];
    const k = (2 / 3) * (1400 + 0.15 * 2e6) * Math.sqrt(0.35);
    let worst = 0, loaded = 0, bad = [];
    for (const row of rows.slice(1)) {
      const v = row.split(",").map(Number);
      for (const w of wheels) {
        const z = v[col(w + "_sinkage_m")], fn = v[col(w + "_normal_N")];
        const expect = z > 0 ? k * Math.pow(z, 1.5) : 0;
        worst = Math.max(worst, Math.abs(fn - expect));
        if (fn > 50) ++loaded;
        if (v[col(w + "_passes")] !== 0) bad.push("step " + v[0] + " " + w + ": passes " + v[col(w + "_passes")]);
      }
    }
    console.log("recorded normal forces against the example law: worst difference " + worst.toExponential(2) +
                " N over " + (rows.length - 1) + " rows, " + loaded + " wheel-steps above 50 N");
    if (bad.length) { console.error(bad.slice(0, 5).join("\n")); process.exit(1); }
    if (!(worst < 1e-6)) { console.error("the recorded normal forces are not the example law"); process.exit(1); }
    if (loaded < 3 * (rows.length - 1)) { console.error("the wheels carried too little load"); process.exit(1); }
  ' "$out/timeseries.csv" || fail "the recorded contacts are not the example terrain's"
fi

no_orphans "$DOMAIN"
pgrep -af -- "rovercosim_external_terrain --domain $DOMAIN " && fail "the example terrain is left on domain $DOMAIN"
echo "PASS"
