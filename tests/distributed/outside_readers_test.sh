#!/usr/bin/env bash
# Outside readers (issue 18, item 1): a reader of the step topics that is not one of the run's
# roles cannot slow a real-time run by more than 10 % nor stall it, and the run stays lossless.
# One vendor set; per kind of reader one real-time run, next to a run without any:
#   every    reads every topic and takes everything (a monitoring tool)
#   slow     reads every topic, takes one sample a second, keeps at most 8 (stops acknowledging)
#   stopped  reads every topic, SIGSTOPped once it matched the step writers, until the run ends
# Each reader starts before the run, so it matches the run's writers before START: readiness
# counts roles, not readers, and an outside reader must change nothing. Each run must complete,
# its logger recording every step with nothing rejected, in at most 1.1 times the wall time of
# the runs without a reader just before and just after it (summary.json wall_time_s; the mean of
# the two: a loaded machine's speed drifts, and both neighbours saw about the same load).
#
#   outside_readers_test.sh ROVERCOSIM SCENARIOS WORK READER DDS DOMAIN [KINDS...]
# READER: the security_intruder tool. DDS mixed: the readers alternate vendors.
source "$(dirname "$0")/lib.sh" "$1" "$2" "$3"
reader="$4"; dds="$5"; domain="$6"; shift 6
kinds=(every slow stopped)
[ $# -eq 0 ] || kinds=("$@")
limit_ratio=1.10

rm -rf "${WORK:?}"/*
slope_scenario "$WORK/rt.json" 4.0
run_mono "$WORK/rt.json" "$WORK/mono"

wall() { json_get "$1/summary.json" wall_time_s; }
# lossless OUT: the logger recorded every step and nothing was rejected. (Not the monolithic
# series byte for byte: a real-time run holds a command that misses its deadline, which on a
# loaded machine happens with or without an outside reader.)
steps="$(json_get "$WORK/mono/summary.json" steps)"
lossless() {
  local rows rejected
  rows=$(($(wc -l <"$1/timeseries.csv") - 1))
  rejected="$(json_get "$1/summary.json" rejected_samples)"
  [ "$rows" = "$steps" ] && [ "$(json_get "$1/summary.json" steps)" = "$steps" ] ||
    fail "$1: $rows rows / $(json_get "$1/summary.json" steps) steps recorded, $steps expected"
  [ "$rejected" = 0 ] || fail "$1: $rejected samples rejected ($(json_get "$1/summary.json" first_rejections | head -c 300))"
}
run_rt() { run_dist "$WORK/rt.json" "$WORK/$1" "$dds" "$domain" --realtime; }

# reader_vendor I: the vendor of the I-th reader (mixed: alternate).
reader_vendor() {
  if [ "$dds" = mixed ]; then (( $1 % 2 )) && echo cyclonedds || echo fastdds; else echo "$dds"; fi
}

# base NAME: a real-time run without an outside reader; its wall time in BASE_WALL.
base() {
  run_rt "$1" || { tail -20 "$WORK/$1.log"; fail "$dds real-time run without a reader failed"; }
  expect_status "$WORK/$1" completed
  lossless "$WORK/$1"
  BASE_WALL="$(wall "$WORK/$1")"
  echo "$dds, no outside reader ($1): wall time $BASE_WALL s"
}
base base-0
before_wall="$BASE_WALL"

i=0
for kind in "${kinds[@]}"; do
  rv="$(reader_vendor $i)"; i=$((i + 1))
  case "$kind" in
    every) flags=(--seconds 60) ;;
    slow) flags=(--seconds 60 --take-every 1 --history 8) ;;
    stopped) flags=(--seconds 60) ;;
    *) fail "unknown reader kind '$kind' (every, slow, stopped)" ;;
  esac
  # The reader first: it is on the domain before any node, and matches their writers as they
  # appear, before START (the run that once lost 72 samples to a reader counted as a peer).
  "$reader" --domain "$domain" --dds "$rv" "${flags[@]}" >"$WORK/$kind.reader" 2>"$WORK/$kind.reader.err" &
  rpid=$!
  track "$rpid"
  run_rt "$kind" &
  run=$!
  track "$run"
  if [ "$kind" = stopped ]; then
    # Stop it once it matched the plant's, terrain's and controller's step writers.
    for _ in $(seq 1 200); do grep -q '^intruder: matched' "$WORK/$kind.reader" && break; sleep 0.05; done
    grep -q '^intruder: matched' "$WORK/$kind.reader" || { cat "$WORK/$kind.reader.err"; fail "$kind reader: no match in 10 s"; }
    kill -STOP "$rpid"
  fi
  wait_launcher "$run"
  if [ "$kind" = stopped ]; then kill -KILL "$rpid" 2>/dev/null; kill -CONT "$rpid" 2>/dev/null || true;
  else kill -TERM "$rpid" 2>/dev/null || true; fi
  set +e; wait "$rpid"; rcode=$?; set -e
  [ "$CODE" -eq 0 ] || { tail -20 "$WORK/$kind.log"; fail "$dds run with a '$kind' $rv reader: exit $CODE"; }
  expect_status "$WORK/$kind" completed
  lossless "$WORK/$kind"
  if [ "$kind" != stopped ]; then
    [ "$rcode" -eq 0 ] || { cat "$WORK/$kind.reader.err"; fail "$kind reader failed (exit $rcode)"; }
    read -r n <<<"$(sed -nE 's/^intruder: samples ([0-9]+) .*/\1/p' "$WORK/$kind.reader")"
    [ "${n:-0}" -gt 0 ] || { cat "$WORK/$kind.reader"; fail "$kind reader received nothing: it tested nothing"; }
    grep -q '^intruder: matched' "$WORK/$kind.reader" ||
      { cat "$WORK/$kind.reader" "$WORK/$kind.reader.err"; fail "$kind reader never matched the step writers: it tested nothing"; }
  fi
  w="$(wall "$WORK/$kind")"
  base "base-$i"
  ratio="$(node -e 'console.log((2 * Number(process.argv[1]) / (Number(process.argv[2]) + Number(process.argv[3]))).toFixed(3))' "$w" "$before_wall" "$BASE_WALL")"
  echo "$dds with a '$kind' $rv reader: wall time $w s, $ratio x the runs without before and after ($(head -c 160 "$WORK/$kind.reader" | tr '\n' ' '))"
  before_wall="$BASE_WALL"
  node -e 'process.exit(Number(process.argv[1]) <= Number(process.argv[2]) ? 0 : 1)' "$ratio" "$limit_ratio" ||
    fail "$dds: a '$kind' outside reader slowed the run to $ratio x (limit $limit_ratio)"
done
no_orphans "$domain"
echo "PASS: $dds outside readers (${kinds[*]}): every run complete, lossless, within $limit_ratio x"
