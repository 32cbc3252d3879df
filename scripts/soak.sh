#!/usr/bin/env bash
# Soak check (issue 18, item 6): a long distributed run, the resident memory (RSS) of every
# process sampled along it, and its growth between two points of simulated time.
#
#   scripts/soak.sh [--minutes M] [--from M0] [--dds fastdds|cyclonedds|mixed] [--limit PCT]
#                   [--every S] [--out DIR] [--build-dir DIR] [--keep-recording]
#   --minutes M   simulated minutes of the run (default 30; slope-climb-case2, unpaced)
#   --from M0     growth is measured from simulated minute M0 (default 5) to the end
#   --dds         vendor set (default fastdds)
#   --limit PCT   exit 1 when any process grew by PCT % or more (default 5)
#   --every S     sampling period in seconds of wall time (default 5)
#   --out DIR     run folder (default /tmp/rovercosim-soak)
#   --keep-recording  keeps DIR/run/telemetry.mcap (~4 kB per step: 14 GB for 30 minutes);
#                 by default it is deleted once the memory is reported
# Not part of the test suite: 30 simulated minutes take about 15-20 minutes here. Prints one
# line per sample (simulated time, each role's RSS in MiB), then per role the RSS at M0 and at
# the end of the run and the growth (and, apart, what a process held afterwards while writing
# its outputs). The run writes no CSV (--no-csv); MCAP and summary as usual. It also keeps each
# process's /proc/PID/smaps at M0 and at the last sample of the run (DIR/smaps/), and prints,
# per process, the mappings whose resident memory changed most in between ([heap], anonymous
# mappings, files): what grows, when something does.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
minutes=30 from=5 dds=fastdds limit=5 every=5 out=/tmp/rovercosim-soak keep_recording=0
build_dir="${BUILD_DIR:-$root/build}"
. "$root/scripts/lib/options.sh"
parse_options --minutes=minutes --from=from --dds=dds --limit=limit --every=every --out=out --build-dir=build_dir \
  --keep-recording=keep_recording! -- "$@"
exe="$build_dir/services/rovercosim"
[ -x "$exe" ] || { echo "soak: $exe not built (scripts/setup.sh)" >&2; exit 2; }
awk -v a="$from" -v b="$minutes" 'BEGIN { exit !(a >= 0 && b > a) }' || { echo "soak: need 0 <= --from < --minutes" >&2; exit 2; }

rm -rf "$out"
mkdir -p "$out"
node -e '
  const fs = require("fs");
  const [src, dst, minutes] = process.argv.slice(1);
  const j = JSON.parse(fs.readFileSync(src, "utf8"));
  j.duration_s = 60 * Number(minutes);
  j.steady_state = {start_s: 1, end_s: j.duration_s};
  fs.writeFileSync(dst, JSON.stringify(j, null, 1));
' "$root/scenarios/slope-climb-case2.json" "$out/soak.json" "$minutes"

domain=$((30 + RANDOM % 10))  # an automatic-pick id, as the launcher's
"$exe" run "$out/soak.json" --mode distributed --dds "$dds" --domain "$domain" --no-csv --out "$out/run" 2>"$out/run.log" &
run=$!
"$exe" monitor --domain "$domain" --json --interval 1 --timeout 60 >"$out/monitor.jsonl" 2>/dev/null &
mon=$!
trap 'kill "$run" "$mon" 2>/dev/null || true' EXIT

roles=(coordinator plant terrain controller logger)
pid_of() { pgrep -f -- "node --role $1 --domain $domain " | head -1 || true; }
rss_of() {  # rss_of ROLE: VmRSS in kB of the node process of ROLE on our domain, or 0
  local pid
  pid="$(pid_of "$1")"
  [ -n "$pid" ] && awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null || echo 0
}
mkdir -p "$out/smaps"
smaps_of() {  # smaps_of ROLE NAME: a copy of the process's smaps as DIR/smaps/ROLE-NAME
  local pid
  pid="$(pid_of "$1")"
  [ -n "$pid" ] && cp "/proc/$pid/smaps" "$out/smaps/$1-$2.tmp" 2>/dev/null && mv "$out/smaps/$1-$2.tmp" "$out/smaps/$1-$2" || true
}
have_from=0
echo "soak: $minutes simulated minutes, $dds, domain $domain; samples every $every s (t = simulated s, RSS MiB)"
printf '%8s' "t_s"; printf ' %11s' "${roles[@]}"; echo
: >"$out/samples"
while kill -0 "$run" 2>/dev/null; do
  sleep "$every"
  t="$(tail -n 50 "$out/monitor.jsonl" 2>/dev/null | sed -nE 's/.*"time_s":([0-9.eE+-]+).*/\1/p' | tail -1)"
  [ -n "$t" ] || continue
  line="$t"
  for r in "${roles[@]}"; do line+=" $(rss_of "$r")"; done
  echo "$line" >>"$out/samples"
  # smaps at the start of the measured span, and at every later sample while the plant lives;
  # "end" is the one before the last ("last": the run may be ending while it is copied).
  if awk -v t="$t" -v f="$((from * 60))" 'BEGIN { exit !(t >= f) }' && [ "$(rss_of plant)" != 0 ]; then
    for r in "${roles[@]}"; do
      if [ "$have_from" = 0 ]; then
        smaps_of "$r" from
      else
        [ ! -s "$out/smaps/$r-last" ] || mv "$out/smaps/$r-last" "$out/smaps/$r-end"
        smaps_of "$r" last
      fi
    done
    have_from=1
  fi
  awk '{ printf "%8.0f", $1; for (i = 2; i <= NF; i++) printf " %11.1f", $i / 1024; print "" }' <<<"$line"
done
set +e; wait "$run"; code=$?; set -e
[ "$code" -eq 0 ] || { tail -5 "$out/run.log"; echo "soak: the run failed (exit $code)" >&2; exit 1; }
awk -v from="$((from * 60))" -v limit="$limit" -v names="${roles[*]}" '
  BEGIN { n = split(names, role, " ") }
  # Once the plant has left, the run is over and the logger is writing its outputs (it reads
  # the recording back for the plots): reported apart, not as growth.
  $3 == 0 { for (i = 2; i <= NF; i++) if ($i > after[i]) after[i] = $i; next }
  $1 >= from && !have_start { for (i = 2; i <= NF; i++) start[i] = $i; have_start = 1 }
  { for (i = 2; i <= NF; i++) last[i] = $i; t_end = $1 }
  END {
    if (!have_start) { print "soak: no sample after the start of the measured span"; exit 1 }
    bad = 0
    for (i = 2; i <= n + 1; i++) {
      g = start[i] > 0 ? 100 * (last[i] - start[i]) / start[i] : 0
      printf "soak: %-11s %7.1f MiB at %4.1f min, %7.1f MiB at %4.1f min: %+5.1f %%", role[i - 1], start[i] / 1024, from / 60, last[i] / 1024, t_end / 60, g
      if (after[i] > 0) printf " (after the run, writing its outputs: up to %.1f MiB)", after[i] / 1024
      printf "\n"
      if (g >= limit) bad = 1
    }
    if (bad) { printf "soak: growth of %s %% or more\n", limit; exit 1 }
    printf "soak: every process within %s %%\n", limit
  }' "$out/samples" || status=$?
# What grew: resident kB per mapping (by name; the anonymous ones together) from M0 to the end.
for r in "${roles[@]}"; do
  [ -s "$out/smaps/$r-from" ] && [ -s "$out/smaps/$r-end" ] || continue
  awk -v role="$r" '
    FNR == 1 { f++ }
    # Anonymous mappings merge and split as they grow, so they count as one: malloc arenas and
    # large blocks, thread stacks.
    /^[0-9a-f]+-[0-9a-f]+ / { name = NF >= 6 ? $6 : "[anonymous: arenas, large blocks, stacks]"; next }
    /^Rss:/ { rss[f, name] += $2; names[name] = 1 }
    END {
      for (n in names) { d = rss[2, n] - rss[1, n]; if (d != 0) printf "%+9d kB  %-40s (%d -> %d kB)\n", d, n, rss[1, n], rss[2, n] }
    }' "$out/smaps/$r-from" "$out/smaps/$r-end" | sort -rn -k1 | head -5 | sed "s/^/soak: $r: /"
done
# The recording is what the run had to write, not what the soak measures: three soaks left
# 42 GB in /tmp on 2026-12-25, and the next CI run on that machine failed for want of disk.
if [ "$keep_recording" = 0 ] && [ -f "$out/run/telemetry.mcap" ]; then
  echo "soak: deleted $out/run/telemetry.mcap ($(du -h "$out/run/telemetry.mcap" | cut -f1); --keep-recording keeps it)"
  rm -f "$out/run/telemetry.mcap"
fi
exit "${status:-0}"
