#!/usr/bin/env bash
# Runs CTest labels again and again with CPU hogs beside them and counts the failures: the
# check that the multi-process tests do not flake under load (issue 18, item 5).
#
#   scripts/stress.sh [--rounds N] [--hogs N] [--labels REGEX] [--tests REGEX] [--jobs N]
#                     [--build-dir DIR]
#   --rounds N       how many times (default 10)
#   --hogs N         busy loops running meanwhile (default 2, one per core here)
#   --labels REGEX   ctest -L (default "distributed|faults|security|netns|controllers")
#   --tests REGEX    ctest -R instead of labels (e.g. one flaky test)
#   --jobs N         ctest -j (default 2, as scripts/test.sh)
#   --build-dir DIR  default: build (BUILD_DIR)
#   --log-dir DIR    where the round logs go (default: BUILD/stress)
# Prints per round how many ran and which failed, each with its signature (the test's first
# "FAIL:" line; the whole output is in the round's log, DIR/round-K.log), then the total and
# per failed test how often. Exit 0 only with no failure. A program or library of the build that
# changes during a round (a rebuild underneath the tests) voids that round: the script names the
# file and stops with exit 3. The hogs stop with the script, also on Ctrl-C. Environment (e.g.
# ROVERCOSIM_FASTDDS_SHM=1) reaches the tests.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rounds=10 hogs=2 jobs=2 labels="distributed|faults|security|netns|controllers" tests="" log_dir=""
build_dir="${BUILD_DIR:-$root/build}"
. "$root/scripts/lib/options.sh"
parse_options --rounds=rounds --hogs=hogs --labels=labels --tests=tests --jobs=jobs --build-dir=build_dir \
  --log-dir=log_dir -- "$@"
for v in rounds hogs jobs; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "stress: --$v '${!v}': a whole number" >&2; exit 2; }
done
[ "$rounds" -ge 1 ] || { echo "stress: --rounds must be at least 1" >&2; exit 2; }
[ -f "$build_dir/CTestTestfile.cmake" ] || { echo "stress: $build_dir is not a build folder (run scripts/setup.sh)" >&2; exit 2; }

hog_pids=()
stop_hogs() { for p in "${hog_pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap stop_hogs EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
for _ in $(seq 1 "$hogs"); do
  bash -c 'while :; do :; done' &
  hog_pids+=($!)
done

select_args=(-L "$labels")
[ -z "$tests" ] || select_args=(-R "$tests")
[ -n "$log_dir" ] || log_dir="$build_dir/stress"
mkdir -p "$log_dir"

# signature LOG TEST: the first "FAIL:" line (else the last line) of TEST's output in LOG.
signature() {
  awk -v t="$2" '
    /^ *Start +[0-9]+: / { inside = 0; next }
    /Test +#[0-9]+: / { inside = index($0, " " t " ") > 0 && /\*\*\*|Failed|Timeout|Exception/; next }
    inside && /FAIL: / && !found { sub(/^.*FAIL: /, ""); print substr($0, 1, 200); found = 1 }
    inside && NF { last = $0 }
    END { if (!found && last != "") print substr(last, 1, 200) }' "$1"
}
# rebuilt_since STAMP: the first program or library of the build newer than STAMP (test work
# folders and logs left out).
rebuilt_since() {
  find "$build_dir" \( -name work -o -name CMakeFiles -o -name Testing -o -name stress -o -name fault-cases \) -prune \
    -o -type f \( -perm -u+x -o -name '*.so*' \) -newer "$1" -print -quit
}
# foreign_load: processes outside this script that used more than a fifth of a core since they
# started a minute or more ago, one "PID ARGS (N % of a core)" per line. Between rounds nothing
# of the suite runs, so these are leftovers: an orphaned busy loop makes two hogs three.
foreign_load() {
  local ours=" ${hog_pids[*]} $$ "
  ps -eo pid=,pcpu=,etimes=,args= | awk -v ours="$ours" '
    $2 > 20 && $3 >= 60 && index(ours, " " $1 " ") == 0 {
      args = ""; for (i = 4; i <= NF; i++) args = args (i > 4 ? " " : "") $i
      printf "%s %s (%.0f %% of a core)\n", $1, substr(args, 1, 80), $2 }'
}
stamp="$log_dir/.round-start"
total_failed=0 total_ran=0
declare -A failed_names
t0=$SECONDS
echo "stress: $rounds rounds of ctest ${select_args[*]} -j$jobs beside $hogs CPU hogs (logs in $log_dir)"
for round in $(seq 1 "$rounds"); do
  log="$log_dir/round-$round.log"
  start=$SECONDS
  busy="$(foreign_load)"
  [ -z "$busy" ] || echo "round $round: also busy beside the hogs (the round is not under the stated load): ${busy//$'\n'/; }"
  touch "$stamp"
  # The container image build is not what this checks (and runs alone): keep its fixture out.
  (cd "$build_dir" && ctest "${select_args[@]}" -j"$jobs" -FS rovercosim_image --output-on-failure) >"$log" 2>&1 || true
  changed="$(rebuilt_since "$stamp")"
  if [ -n "$changed" ]; then
    echo "round $round: void, ${changed#"$build_dir"/} changed during it (a rebuild underneath the tests?)"
    echo "stress: stopped after $((round - 1)) complete rounds, $total_failed failures in $total_ran test runs before it"
    exit 3
  fi
  ran="$(sed -nE 's/.*tests passed, ([0-9]+) tests failed out of ([0-9]+)/\2/p' "$log" | tail -1)"
  mapfile -t fails < <(sed -nE 's/^[[:space:]]*[0-9]+ - ([^ ]+) \((Failed|Timeout|Exception|SEGFAULT|Child aborted|Not Run)\).*/\1/p' "$log")
  total_ran=$((total_ran + ${ran:-0}))
  total_failed=$((total_failed + ${#fails[@]}))
  for f in "${fails[@]}"; do failed_names[$f]=$((${failed_names[$f]:-0} + 1)); done
  echo "round $round: ${ran:-0} tests, ${#fails[@]} failed${fails:+: ${fails[*]}} ($((SECONDS - start)) s)"
  for f in "${fails[@]}"; do echo "  ! $f: $(signature "$log" "$f")"; done
done
echo "stress: $total_failed failures in $total_ran test runs, $rounds rounds, $(((SECONDS - t0) / 60)) min $(((SECONDS - t0) % 60)) s"
for f in "${!failed_names[@]}"; do echo "  $f: failed ${failed_names[$f]} of $rounds"; done
echo "stress: ROVERCOSIM_FASTDDS_SHM=${ROVERCOSIM_FASTDDS_SHM:-unset}"
[ "$total_failed" = 0 ]
