#!/usr/bin/env bash
# Every number of docs/performance.md in one command: runs the benchmarks one after the other
# (they print their own ratios, measured side by side within each), keeps their output and
# draws the plot. Takes about 4 minutes on the 2-core machine; run it on an idle machine.
#
# Usage: scripts/performance.sh [OUT_DIR]     (default: out/performance)
# Environment: BUILD_DIR (default: build; scripts/setup.sh builds the benchmarks there).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
out="${1:-$root/out/performance}"
case "${1:-}" in -h | --help)
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
  ;;
esac
for b in bench_monolithic bench_dds_roundtrip bench_distributed bench_sweep; do
  [ -x "$build_dir/bench/$b" ] || { echo "performance: no $build_dir/bench/$b (build first: scripts/setup.sh)" >&2; exit 2; }
done
command -v gnuplot >/dev/null || { echo "performance: gnuplot is missing (scripts/setup.sh --no-build installs it)" >&2; exit 2; }
mkdir -p "$out"
echo "performance: machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); output in $out" >&2
run() { # NAME COMMAND...: prints and keeps the output
  local name=$1
  shift
  echo "performance: $name ..." >&2
  "$@" | tee "$out/$name.txt"
}
run monolithic "$build_dir/bench/bench_monolithic" --reps 7
run roundtrip "$build_dir/bench/bench_dds_roundtrip" --count 5000 --rounds 3
run distributed "$build_dir/bench/bench_distributed" --duration 10
run sweep "$build_dir/bench/bench_sweep" --rounds 2

# Plot data: steps/s per mode and vendor; the distributed step split into compute, transport
# (one round trip) and waiting (the rest), in microseconds.
field() { sed -n "s/.* $1=\([0-9.]*\).*/\1/p"; }  # " NAME=": not bound_NAME=
{
  echo "# mode steps_per_s"
  echo "monolithic $(sed -n 's/.*no recorders median \([0-9]*\).*/\1/p' "$out/monolithic.txt")"
  echo "monolithic+recorders $(sed -n 's/.*mcap+csv median \([0-9]*\).*/\1/p' "$out/monolithic.txt")"
  for v in fastdds cyclonedds mixed; do
    echo "distributed-$v $(grep "^distributed $v " "$out/distributed.txt" | field steps_per_s)"
  done
} >"$out/steps_per_s.dat"
{
  echo "# vendor compute_us transport_us waiting_us"
  for v in fastdds cyclonedds mixed; do
    line=$(grep "^distributed $v " "$out/distributed.txt")
    echo "$v $(echo "$line" | field compute_us) $(echo "$line" | field transport_us) $(echo "$line" | field waiting_us)"
  done
} >"$out/step_split.dat"
gnuplot <<EOF
set terminal pngcairo size 1100,460 font ",10"
set bmargin 6
set output "$out/performance.png"
set multiplot layout 1,2
set style data histograms
set style fill solid 0.8 border -1
set boxwidth 0.8
set grid ytics
set xtics rotate by -25
set title "steps per second (slope-climb-case2)"
set logscale y
set ylabel "steps/s"
plot "$out/steps_per_s.dat" using 2:xtic(1) notitle linecolor rgb "#4472c4"
unset logscale y
set title "distributed step, split (µs)"
set ylabel "µs per step"
set style histogram rowstacked
set key outside below
plot "$out/step_split.dat" using 2:xtic(1) title "compute (monolithic step)" linecolor rgb "#70ad47", \
     "" using 3 title "transport (one round trip)" linecolor rgb "#4472c4", \
     "" using 4 title "waiting (the rest)" linecolor rgb "#ed7d31"
unset multiplot
EOF
echo "performance: wrote $out/performance.png and the benchmarks' output ($out/*.txt)" >&2
