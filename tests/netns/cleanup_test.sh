#!/usr/bin/env bash
# The test bed removes everything it created when it is stopped mid-run: SIGTERM to bed.sh while
# the nodes run leaves no namespace and no node process, and bed.sh exits 143.
# Usage: cleanup_test.sh EXE SCENARIOS WORK DOMAIN
set -euo pipefail
exe="$1"; scenarios="$2"; work="$3"; domain="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/lib.sh"

require_netns
mkdir -p "$work"
short_slope "$scenarios/slope-climb-case2.json" "$work/slope.json"
prefix="rc${domain}-$$-term"
# If this test fails half-way, still leave the machine clean (the bed's own clean-up is what
# is tested, so this runs only after the checks).
leftovers() {
  local ns pid
  for ns in $(ip netns list | awk '{ print $1 }' | grep -F -- "$prefix-" || true); do
    for pid in $(ip netns pids "$ns"); do kill -KILL "$pid" 2>/dev/null || true; done
    ip netns del "$ns" || true
  done
}
trap leftovers EXIT
bash "$here/bed.sh" --exe "$exe" --scenario "$work/slope.json" --out "$work/term" --domain "$domain" \
  --dds cyclonedds --prefix "$prefix" --hold-s 30 >"$work/term.log" 2>&1 &
bed=$!
# Bounded: wait until every node runs inside its namespace. A node is counted once its process
# is rovercosim itself: on its way there it is `ip netns exec`, then `env`, and while it execs
# its command line can read empty, so a bare `pgrep -f` count goes 5, 4, 5 on a loaded machine
# (CI once failed here with every node still starting).
running_nodes() {
  local pid n=0
  for pid in $(pgrep -f -- "node --role [a-z]+ --domain $domain " || true); do
    [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = rovercosim ] && n=$((n + 1))
  done
  echo "$n"
}
started=0
for _ in $(seq 200); do
  [ "$(running_nodes)" = 5 ] && { started=1; break; }
  kill -0 "$bed" 2>/dev/null || { cat "$work/term.log"; fail "bed.sh ended before the nodes ran"; }
  sleep 0.05
done
if [ "$started" != 1 ]; then
  pgrep -fa -- "node --role [a-z]+ --domain $domain " || true
  kill "$bed"; wait "$bed" || true
  cat "$work/term.log"; tail -n 5 "$work"/term/logs/*.log 2>/dev/null || true
  fail "nodes did not start"
fi
[ -n "$(ip netns list | grep -F -- "$prefix-coordinator" || true)" ] || { kill "$bed"; fail "no coordinator namespace"; }
t0=$(date +%s.%N)
kill -TERM "$bed"
for _ in $(seq 100); do kill -0 "$bed" 2>/dev/null || break; sleep 0.05; done
kill -0 "$bed" 2>/dev/null && { kill -KILL "$bed"; fail "bed.sh still running 5 s after SIGTERM"; }
set +e; wait "$bed"; code=$?; set -e
t1=$(date +%s.%N)
[ "$code" = 143 ] || { cat "$work/term.log"; fail "bed.sh exit $code after SIGTERM, expected 143"; }
nothing_left "$prefix" "$domain"
echo "SIGTERM mid-run: bed.sh exit $code, everything removed after $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }') s"
