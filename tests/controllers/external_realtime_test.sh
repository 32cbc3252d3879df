#!/usr/bin/env bash
# End to end (issue 6): the example external controller (examples/external_controller) drives a
# distributed real-time run with controller.mode "external" to completion, and its commands are
# the ones the plant applied and the logger recorded.
#
# Usage: external_realtime_test.sh ROVERCOSIM CONTROLLER SCENARIOS WORK DDS DOMAIN LAUNCH
#   LAUNCH = run:   `rovercosim run --mode distributed --realtime` (the launcher starts
#                   coordinator, plant, terrain, logger; the controller is ours)
#            nodes: the same four processes started one by one with `rovercosim node`, as on
#                   several hosts (no launcher)
# Fails if the run does not complete, if the example did not take part (no commands of its own
# applied and recorded), if any of its commands was rejected, if the run was not paced, or if a
# process is left behind.
source "$(dirname "$0")/../distributed/lib.sh" "$1" "$3" "$4"
CONTROLLER="$2"; DDS="$5"; DOMAIN="$6"; LAUNCH="$7"

DURATION_S=2.0      # simulated time of the run [s]
START_S=0.5         # the example's loop acts from this simulation time [s] (settle is 0.3 s)
RATE_HZ=200         # the example's own rate; the plant steps at 1 kHz
RUN_BOUND_S=90      # wall-clock bound on the run (the coordinator waits up to 60 s for roles)

slope_work external "$DURATION_S" 'j.controller = {mode: "external"};'

pids=()  # the run's processes besides the example (LAUNCH nodes)
# The controller first: it waits for the run's durable RunConfig (and so for the coordinator).
"$CONTROLLER" --domain "$DOMAIN" --rate "$RATE_HZ" --start-time "$START_S" --timeout "$RUN_BOUND_S" \
  --idle-timeout 3 2>"$WORK/controller.log" &
ctl=$!
track "$ctl"

run_rc=0
case "$LAUNCH" in
  run)
    "$ROVERCOSIM" run "$scenario" --mode distributed --realtime --dds "$DDS" --domain "$DOMAIN" --out "$out" \
      2>"$WORK/run.log" &
    launcher=$!
    track "$launcher"
    # The launcher must not start an in-run controller beside ours (they would both answer).
    never_starts controller "$DOMAIN" "$launcher" "controller.mode is external"
    wait_bounded "$launcher" "$RUN_BOUND_S" || run_rc=$?
    ;;
  nodes)
    mkdir -p "$out"
    vendor="$DDS"
    for role in logger terrain plant; do
      extra=()
      [ "$role" = logger ] && extra=(--out "$out")
      [ "$role" = plant ] && extra=(--realtime)
      "$ROVERCOSIM" node --role "$role" --domain "$DOMAIN" --dds "$vendor" --coordinator-timeout 1.5 "${extra[@]}" \
        2>"$WORK/$role.log" &
      track $!
      pids+=($!)
    done
    "$ROVERCOSIM" node --role coordinator --domain "$DOMAIN" --dds "$vendor" --scenario "$scenario" --out "$out" \
      --heartbeat-timeout 1 --ready-timeout 30 2>"$WORK/coordinator.log" &
    coordinator=$!
    track "$coordinator"
    wait_bounded "$coordinator" "$RUN_BOUND_S" || run_rc=$?
    # The nodes leave on STOP; the logger may still be drawing plots.
    for p in "${pids[@]}"; do
      wait_bounded "$p" 60 || [ $? -ne 124 ] || fail "a node process ($p) did not end after the run"
    done
    ;;
  *) fail "LAUNCH = $LAUNCH: allowed run, nodes" ;;
esac

ctl_rc=0
wait_bounded "$ctl" 10 || ctl_rc=$?
show_logs
[ "$run_rc" -eq 0 ] || fail "run exit $run_rc (124: still running after $RUN_BOUND_S s)"
[ "$ctl_rc" -eq 0 ] || fail "example controller exit $ctl_rc (124: did not stop within 10 s of the run's end)"
[ -s "$out/summary.json" ] || fail "$out/summary.json missing"
status="$(json_get "$out/summary.json" status)"
[ "$status" = completed ] || fail "summary status $status ($(json_get "$out/summary.json" reason))"

# The example's own account: its run, how it stopped, how many commands it sent.
line="$(grep '^external_controller: run ' "$WORK/controller.log" | tail -n 1)"
[ -n "$line" ] || fail "no end line from the example controller"
run_id="$(json_get "$out/summary.json" run_id)"
ctl_run="$(sed -E 's/^external_controller: run ([0-9]+):.*/\1/' <<<"$line")"
sent="$(sed -E 's/.* ([0-9]+) commands sent.*/\1/' <<<"$line")"
[ "$ctl_run" = "$run_id" ] || fail "the example served run $ctl_run, the run was $run_id"
grep -Eq ': (RunControl STOP|RunResult received);' <<<"$line" || fail "the example did not stop on the run's end: $line"
# At its own rate over the run's wall time it answers about RATE_HZ * DURATION_S readings.
min_sent="$(node -e "console.log(Math.floor(0.5 * $RATE_HZ * $DURATION_S))")"
[ "$sent" -ge "$min_sent" ] || fail "the example sent $sent commands, expected >= $min_sent"

steps="$(json_get "$out/summary.json" steps)"
late="$(json_get "$out/summary.json" late_commands)"
misses="$(json_get "$out/summary.json" deadline_misses)"
rejected="$(json_get "$out/summary.json" rejected_samples)"
wall="$(json_get "$out/summary.json" wall_time_s)"
torque="$(json_get "$out/summary.json" bogie_torque_Nm)"
echo "external controller ($LAUNCH, $DDS): commands_sent=$sent steps=$steps late_commands=$late" \
     "deadline_misses=$misses rejected_samples=$rejected wall_time_s=$wall mean_bogie_torque_Nm=$torque"

# Every command the example wrote carried the run id and an already published step: none dropped.
[ "$rejected" -eq 0 ] || fail "$rejected samples rejected: $(json_get "$out/summary.json" first_rejections)"
# A 200 Hz controller against a 1 kHz plant leaves most steps without a command of their own: the
# plant holds the last one and counts the step late. Fewer means another controller answered.
[ "$late" -ge $((steps / 2)) ] && [ "$late" -le "$steps" ] || fail "late_commands $late: expected in [$((steps / 2)), $steps]"
node -e "process.exit($wall >= 0.95 * $DURATION_S ? 0 : 1)" || fail "$DURATION_S s simulated in $wall s: not paced"

# The commands applied and recorded are the example's: its law (the same PI torque on both side
# bogies, none on the rear) starts at START_S and moves; without it the torque stays 0.
node -e '
  const [csv, start, torque] = process.argv.slice(1);
  const rows = require("fs").readFileSync(csv, "utf8").trim().split("\n");
  const head = rows[0].split(",");
  const col = (n) => { const i = head.indexOf(n); if (i < 0) throw new Error("no column " + n); return i; };
  const t = col("time_s"), s = col("starboard_torque_cmd_Nm"), p = col("port_torque_cmd_Nm");
  const r = col("rear_torque_cmd_Nm"), applied = col("starboard_torque_Nm");
  const distinct = new Set();
  let bad = [], peak = 0, peak_applied = 0;
  for (const row of rows.slice(1)) {
    const v = row.split(",").map(Number);
    if (v[s] !== v[p] || v[r] !== 0) bad.push("step " + v[0] + ": side torques differ or rear torque set");
    if (v[t] < Number(start) - 1e-9 && v[s] !== 0) bad.push("step " + v[0] + ": torque before the start time");
    distinct.add(v[s]);
    peak = Math.max(peak, Math.abs(v[s]));
    peak_applied = Math.max(peak_applied, Math.abs(v[applied]));
  }
  const mean = JSON.parse(torque);
  console.log("recorded commands: " + distinct.size + " distinct torques, peak " + peak + " N m; applied peak " + peak_applied + " N m");
  if (bad.length) { console.error(bad.slice(0, 5).join("\n")); process.exit(1); }
  if (distinct.size < 20) { console.error("only " + distinct.size + " distinct commanded torques: the free-running law did not drive the run"); process.exit(1); }
  if (!(peak > 5 && peak_applied > 5)) { console.error("torque never above 5 N m (commanded " + peak + ", applied " + peak_applied + ")"); process.exit(1); }
  if (!(Math.abs(mean[0]) > 1 && Math.abs(mean[1]) > 1 && mean[2] === 0)) { console.error("mean applied bogie torque " + torque); process.exit(1); }
' "$out/timeseries.csv" "$START_S" "$torque" || fail "the recorded commands are not the example controller's"

# Nothing left behind: neither the run's processes nor the controller.
sleep 0.2
left="$(pgrep -af -- "(node --role [a-z]+|rovercosim_external_controller) --domain $DOMAIN " || true)"
[ -z "$left" ] || fail "processes left on domain $DOMAIN: $left"
echo "PASS"
