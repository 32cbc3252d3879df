#!/usr/bin/env bash
# The Docker image and the compose files, run for real with podman and podman-compose (label
# "containers"). Every compose run happens inside a network namespace this test makes, so the
# bridge podman creates for the compose network, its addresses and its DNS server stay there.
#
# Usage: containers_test.sh image   PROJECT                   base image + `podman build` of docker/Dockerfile
#        containers_test.sh compose PROJECT EXE SCENARIOS WORK DOMAIN FILE DDS [UID:GID]
#                                   docker/FILE runs a short slope climb; its summary.json and
#                                   timeseries.csv equal the monolithic run's (EXE, on the host);
#                                   with UID:GID the nodes run as that user (ROVERCOSIM_USER) and
#                                   what they write is owned by it
#        containers_test.sh kill    PROJECT EXE SCENARIOS WORK DOMAIN FILE DDS
#                                   `podman kill` of the terrain container mid-run: the result
#                                   names the terrain within 2 s, every container stops, compose
#                                   exits non-zero
#        containers_test.sh clean   PROJECT                   removes the image the test built
# Exit 77 (CTest SKIP) with a "SKIP:" line where podman cannot run; 1 on a failure.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$here/lib.sh"

what="$1" project="$2"
shift 2

build_image() {
  require_podman
  base_image_ready
  # Exactly the README's build command, with podman: the base image is local, the build's
  # apt-get reaches the mirror over the host's network.
  local t0=$SECONDS log="$store/build.log" cache=()
  # The host's compiler cache, filled by scripts/setup.sh's build of the same sources (the
  # Dockerfile's CCACHE_DIR): the image's compile becomes mostly cache hits.
  if command -v ccache >/dev/null && [ -d "$(ccache -k cache_dir)" ]; then
    cache=(-v "$(ccache -k cache_dir):/ccache" --build-arg CCACHE_DIR=/ccache)
  fi
  echo "podman build --network host --pull=never ${cache[*]} -f docker/Dockerfile -t $image ."
  (cd "$project" && podman build --network host --pull=never "${cache[@]}" -f docker/Dockerfile -t "$image" .) >"$log" 2>&1 ||
    { tail -30 "$log"; fail "the image does not build (podman build exit, log above)"; }
  echo "image $image built in $((SECONDS - t0)) s, $(podman image inspect -f '{{.Size}}' "$image" | awk '{ printf "%.1f GB", $1 / 1e9 }')"
  grep -m1 "setup: compiler cache" "$log" || true
  # The image's own entry point and binary.
  podman run --rm --network none "$image" >"$store/run.log" 2>&1 || { cat "$store/run.log"; fail "the image's CMD failed"; }
  grep -q "rovercosim" "$store/run.log" || fail "the image's CMD did not print rovercosim's help"
}

remove_image() {
  require_podman
  # The store is the tests' own: containers and networks a killed test left go too.
  podman rm -af -t 1 >/dev/null 2>&1 || true
  podman network prune -f >/dev/null 2>&1 || true
  podman rmi -f "$image" >/dev/null 2>&1 || true
  # Intermediate layers of the build (untagged); the base image stays as the cache.
  podman image prune -f >/dev/null
  podman image exists "$image" && fail "$image still there"
  echo "removed $image; kept $base_image ($store)"
}

case "$what" in
  image) build_image; exit 0 ;;
  clean) remove_image; exit 0 ;;
  compose|kill) ;;
  *) echo "containers_test.sh: unknown command '$what'" >&2; exit 2 ;;
esac

exe="$1" scenarios="$2" work="$3" domain="$4" file="$5" dds="$6" as_user="${7:-}"
require_podman
podman image exists "$image" || fail "$image is missing: containers.image builds it"

name="$(basename "$file" .yaml | tr . -)-$dds"
[ "$what" = kill ] && name="$name-kill"
out="$work/$name"
ns="rcpod-$$-$domain"
proj="rctest$$"
rm -rf "$out"
mkdir -p "$out"

# podman-compose on this test's project, inside the test's namespace.
compose=(nsenter --net="/run/netns/$ns" podman-compose --no-ansi -p "$proj" -f "$project/docker/$file")
# The user's command (docs/deployment.md), bounded.
compose_up() { timeout 300 "${compose[@]}" up --abort-on-container-exit --exit-code-from coordinator; }
containers_of() { podman ps -a -q --filter "label=io.podman.compose.project=$proj"; }
roles=(coordinator plant terrain controller logger)
# The role containers still running (the discovery server never exits by itself).
running_of() {
  local role
  for role in "${roles[@]}"; do
    [ "$(podman inspect -f '{{.State.Running}}' "${proj}_${role}_1" 2>/dev/null)" = true ] && echo "$role"
  done
  return 0
}

cleanup() {
  local rc=$? c pid
  trap - EXIT HUP INT TERM
  if [ -e "/run/netns/$ns" ]; then
    for c in $(containers_of); do podman logs "$c" >"$out/logs/$(podman inspect -f '{{.Name}}' "$c").log" 2>&1 || true; done
    "${compose[@]}" down -t 2 >>"$out/logs/down.log" 2>&1 || true
    for c in $(containers_of); do podman rm -f "$c" >/dev/null 2>&1 || true; done
    for c in $(podman network ls -q --filter "label=io.podman.compose.project=$proj"); do
      podman network rm -f "$c" >/dev/null 2>&1 || true
    done
    # The DNS server podman started for the network (dnsmasq) lives in the namespace.
    for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null || true; done
    ip netns del "$ns" 2>/dev/null || true
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM
mkdir -p "$out/logs"
ip netns add "$ns"
ip -n "$ns" link set lo up

# The scenario goes into the data volume, where the coordinator reads it (/data/scenario.json).
duration=1.5
[ "$what" = kill ] && duration=60
short_slope "$scenarios/slope-climb-case2.json" "$out/scenario.json" "$duration"
export ROVERCOSIM_IMAGE="$image" ROVERCOSIM_DOMAIN="$domain" ROVERCOSIM_DDS="$dds" \
       ROVERCOSIM_SCENARIO=/data/scenario.json ROVERCOSIM_OUT="$out"
if [ -n "$as_user" ]; then
  # The user creates the folder and runs the nodes as themselves (docs/deployment.md).
  chown "$as_user" "$out"
  export ROVERCOSIM_USER="$as_user"
fi

# every_role_exited S: bounded wait until no role container runs.
every_role_exited() {
  local i
  for i in $(seq $(($1 * 10))); do
    [ -z "$(running_of)" ] && return 0
    sleep 0.1
  done
  return 1
}
exit_code_of() { podman inspect -f '{{.State.ExitCode}}' "${proj}_$1_1"; }

if [ "$what" = compose ]; then
  t0=$SECONDS
  set +e
  compose_up >"$out/logs/compose.log" 2>&1
  code=$?
  set -e
  every_role_exited 20 || fail "containers still running 20 s after compose returned: $(running_of | tr '\n' ' ')"
  for role in "${roles[@]}"; do
    rc="$(exit_code_of "$role")"
    [ "$rc" = 0 ] || { tail -20 "$out/logs/compose.log"; fail "$role exited $rc"; }
  done
  # podman-compose 1.0.3 returns 1 s after the first container exits, with the coordinator's
  # code if that one has exited by then (docs/deployment.md): say how far apart they ended.
  spread="$(for role in "${roles[@]}"; do podman inspect -f '{{.State.FinishedAt.UnixNano}}' "${proj}_${role}_1"; done |
            sort -n | sed -n '1p;$p' | tr '\n' ' ' | awk '{ printf "%.2f", ($2 - $1) / 1e9 }')"
  [ "$code" = 0 ] || { tail -20 "$out/logs/compose.log"; fail "podman-compose exit $code with every service exiting 0 (they ended within $spread s)"; }
  [ "$(json_get "$out/run/summary.json" status)" = completed ] || fail "run not completed: $(json_get "$out/run/summary.json" reason)"
  echo "$file ($dds): compose up exit 0 after $((SECONDS - t0)) s, $(json_get "$out/run/summary.json" steps) steps, the services ended within $spread s"
  if [ -n "$as_user" ]; then
    owners="$(find "$out/run" "$out/coordinator" -printf '%U:%G\n' | sort -u | tr '\n' ' ')"
    [ "$owners" = "$as_user " ] || fail "files in ROVERCOSIM_OUT owned by $owners, expected $as_user"
    echo "every file the nodes wrote is owned by $as_user (ROVERCOSIM_USER)"
  fi

  # Against the monolithic run of the same scenario on the host.
  "$exe" run "$out/scenario.json" --mode monolithic --out "$work/$name-mono" >"$out/logs/mono.log" 2>&1 ||
    { cat "$out/logs/mono.log"; fail "monolithic reference run"; }
  cmp "$work/$name-mono/timeseries.csv" "$out/run/timeseries.csv" || fail "timeseries.csv differs from the monolithic run's"
  # summary.json byte for byte without the lines that name the run (run_id, mode, dds), time it or
  # exist in distributed runs only (rejoins, shared_silence_max_s, ready_s).
  stable() { grep -v -E '^  "(run_id|mode|dds|wall_time_s|steps_per_s|deadline_misses|rejoins|shared_silence_max_s|ready_s)":' "$1"; }
  diff <(stable "$work/$name-mono/summary.json") <(stable "$out/run/summary.json") ||
    fail "summary.json differs from the monolithic run's (beyond run_id, mode, dds, timing)"
  echo "summary.json and timeseries.csv ($(wc -l <"$out/run/timeseries.csv") lines) equal the monolithic run's"
  "$exe" telemetry info "$out/run/telemetry.mcap" >"$out/logs/info.log" 2>&1 ||
    { cat "$out/logs/info.log"; fail "rovercosim telemetry info cannot read the recording"; }
  grep -q "$(json_get "$out/run/summary.json" run_id)" "$out/logs/info.log" || fail "telemetry info does not show the run id"
  echo "telemetry info reads $out/run/telemetry.mcap"
  exit 0
fi

# --- kill: podman kill of the terrain mid-run ---------------------------------------------------
set +e
compose_up >"$out/logs/compose.log" 2>&1 &
up=$!
set -e
# Mid-run: the logger has flushed rows of the CSV.
for _ in $(seq 1200); do
  [ -s "$out/run/timeseries.csv" ] && break
  kill -0 "$up" 2>/dev/null || { tail -20 "$out/logs/compose.log"; fail "compose ended before the kill"; }
  sleep 0.05
done
[ -s "$out/run/timeseries.csv" ] || fail "the run did not get going in 60 s"
t0=$(date +%s.%N)
podman kill "${proj}_terrain_1" >/dev/null
for _ in $(seq 500); do
  [ -e "$out/coordinator/result.json" ] && break
  sleep 0.01
done
t1=$(date +%s.%N)
[ -e "$out/coordinator/result.json" ] || fail "no result.json 5 s after the kill"
elapsed=$(python3 -c "print(f'{$t1 - $t0:.2f}')")
set +e
wait "$up"
code=$?
set -e
every_role_exited 10 || fail "containers still running 10 s after the kill: $(running_of | tr '\n' ' ')"
stopped=$(python3 -c "import time; print(f'{time.time() - $t0:.1f}')")
echo "killed the terrain container: result after $elapsed s, every container stopped within $stopped s, compose exit $code"
[ "$code" != 0 ] || fail "podman-compose exit 0 after the terrain was killed"
[ "$(exit_code_of coordinator)" != 0 ] || fail "coordinator exit 0 after the terrain was killed"
[ "$(json_get "$out/coordinator/result.json" status)" = aborted ] || fail "result status $(json_get "$out/coordinator/result.json" status)"
[ "$(json_get "$out/coordinator/result.json" failed_node)" = terrain ] || fail "failed_node $(json_get "$out/coordinator/result.json" failed_node), expected terrain"
json_get "$out/coordinator/result.json" reason | grep -q terrain || fail "reason does not name the terrain"
echo "result: $(json_get "$out/coordinator/result.json" reason)"
python3 -c "import sys; sys.exit(0 if $elapsed <= 2.0 else 1)" || fail "the result came $elapsed s after the kill (> 2 s)"
