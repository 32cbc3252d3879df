#!/usr/bin/env bash
# Every stopped or killed node, again and again beside CPU hogs: does the coordinator name the
# node that stopped, every time (issue 28)? Not part of the test suite (the 15 cases, two at a
# time beside two hogs, take about 50 s a round: 30 rounds about 25 minutes).
#
#   scripts/fault_cases.sh [--runs N] [--hogs N] [--cases REGEX] [--jobs N] [--build-dir DIR]
#   --runs N        runs of each case (default 30)
#   --hogs N        busy loops beside them (default 2, one per core here)
#   --cases REGEX   ctest -R (default: faults.kill.*, faults.stop.* and distributed.kill.*,
#                   every vendor set)
#   --jobs N        ctest -j (default 2, as the suite)
#   --build-dir DIR default: build (BUILD_DIR)
# Runs scripts/stress.sh with these cases, then prints per case how many runs passed, and of
# the failures those that named another node ("named X, expected Y"). Exit 0 only when every
# run of every case passed. ROVERCOSIM_FASTDDS_SHM and the rest of the environment reach the
# runs. Logs: BUILD/fault-cases/round-K.log.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs=30 hogs=2 jobs=2 cases='^(faults\.(kill|stop)\.|distributed\.kill\.)'
build_dir="${BUILD_DIR:-$root/build}"
. "$root/scripts/lib/options.sh"
parse_options --runs=runs --hogs=hogs --cases=cases --jobs=jobs --build-dir=build_dir -- "$@"
[ -f "$build_dir/CTestTestfile.cmake" ] || { echo "fault_cases: $build_dir is not a build folder (run scripts/setup.sh)" >&2; exit 2; }
mapfile -t names < <(cd "$build_dir" && ctest -N -R "$cases" | sed -nE 's/^ *Test +#[0-9]+: (.*)$/\1/p')
[ "${#names[@]}" -gt 0 ] || { echo "fault_cases: no test matches '$cases'" >&2; exit 2; }
log_dir="$build_dir/fault-cases"
rm -rf "$log_dir"
set +e
"$root/scripts/stress.sh" --rounds "$runs" --hogs "$hogs" --jobs "$jobs" --tests "$cases" \
  --build-dir "$build_dir" --log-dir "$log_dir" | tee "$log_dir.txt"
code=${PIPESTATUS[0]}
set -e
# Rounds that ran to their end (stress.sh stops early when the build changed underneath it).
done_rounds="$(grep -c -E '^round [0-9]+: [0-9]+ tests' "$log_dir.txt" || true)"
echo
printf '%-34s %8s %s\n' case passed "wrong node named"
for n in "${names[@]}"; do
  failed="$(grep -c "^  ! $n: " "$log_dir.txt" || true)"
  wrong="$(grep "^  ! $n: " "$log_dir.txt" | grep -c -E 'failed_node = [a-z]+, expected|failed_node [a-z]+, expected' || true)"
  printf '%-34s %5s/%-3s %s\n' "$n" "$((done_rounds - failed))" "$done_rounds" "$wrong"
done
exit "$code"
