#!/usr/bin/env bash
# Multi-host test bed: one network namespace per rovercosim node (like one host / container per
# service of docker/compose.yaml), joined by veth pairs to a bridge that lives in a namespace of
# its own, so a run is isolated from the host and from parallel runs. Each node runs exactly the
# command and environment of its compose service (docs/deployment.md). The hosts get addresses
# in 172.28.0.0/24 and know each other by service name (a hosts file per namespace, which
# `ip netns exec` mounts over /etc/hosts, as the compose network's DNS does for containers), so
# the project's configuration files in docker/ are used unchanged.
#
# Usage (as root):
#   bed.sh --exe PATH --scenario FILE --out DIR --domain N
#          [--dds fastdds|cyclonedds|mixed] [--net multicast|discovery]
#          [--loss PCT] [--vendor-loss PCT] [--timeout S] [--prefix NAME] [--hold-s S]
#   --net multicast  environment of docker/compose.yaml (SPDP multicast)
#   --net discovery  environment of docker/compose.discovery.yaml: a Fast DDS discovery server
#                    (`fastdds discovery`) in its own namespace, Fast DDS nodes are its clients,
#                    Cyclone DDS nodes use unicast peers; multicast is dropped by nftables.
#   --loss PCT       nftables in every namespace drops PCT % of outgoing UDP at random
#   --vendor-loss PCT  the vendors' own injection: Fast DDS test_UDPv4Transport drops PCT % of
#                    DATA, HEARTBEAT and ACKNACK (ROVERCOSIM_FASTDDS_TEST_DROP_*_PCT), Cyclone
#                    Internal/Test/XmitLossiness drops PCT % of everything it sends
#   --hold-s S       (tests) sleep S seconds after the nodes started instead of waiting
#   --partition ROLE,AFTER_S,FOR_S  cut ROLE's host off, both directions, for FOR_S seconds,
#                    AFTER_S seconds after the logger's first recorded row: nftables in the
#                    bridge's namespace drops every frame to and from ROLE's port (a silent
#                    wire cut: nobody's sendmsg fails). DIR/partition: "start UNIX_S", "end UNIX_S".
# Output: DIR/run (the logger's --out: timeseries.csv, summary.json, ...), DIR/coordinator
# (result.json), DIR/logs/ROLE.log, DIR/wall_s (seconds from the first node start to the
# coordinator's exit), DIR/t_end (unix time of the coordinator's exit), DIR/drops (packets
# dropped by nftables, per namespace).
# Exit: the coordinator's exit code (0 completed, 1 aborted); 77 when namespaces are not
# permitted here (SKIP); 3 on a bed failure (timeout, a node failed to start).
# Everything created (namespaces, links, bridge, processes) is removed on exit, also on failure
# or SIGHUP/SIGINT/SIGPIPE/SIGTERM (SIGKILL of bed.sh itself cannot be handled).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
project="$(cd "$here/../.." && pwd)"
docker_dir="$project/docker"

exe="" scenario="" out="" domain="" dds="fastdds" net="multicast" loss=0 vendor_loss=0
timeout_s=90 prefix="" hold_s="" partition="" loss_hook="${ROVERCOSIM_BED_LOSS_HOOK:-output}"
while [ $# -gt 0 ]; do
  case "$1" in
    --exe) exe="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --dds) dds="$2"; shift 2 ;;
    --net) net="$2"; shift 2 ;;
    --loss) loss="$2"; shift 2 ;;
    --vendor-loss) vendor_loss="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --prefix) prefix="$2"; shift 2 ;;
    --hold-s) hold_s="$2"; shift 2 ;;
    --partition) partition="$2"; shift 2 ;;
    *) echo "bed.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

usage_error() { echo "bed.sh: $*" >&2; exit 2; }
[ -x "$exe" ] || usage_error "--exe '$exe': not an executable"
[ -f "$scenario" ] || usage_error "--scenario '$scenario': no such file"
[ -n "$out" ] || usage_error "--out is required"
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || usage_error "--domain '$domain', allowed 0..232"
case "$dds" in fastdds|cyclonedds|mixed) ;; *) usage_error "--dds '$dds', allowed fastdds, cyclonedds, mixed" ;; esac
case "$net" in multicast|discovery) ;; *) usage_error "--net '$net', allowed multicast, discovery" ;; esac
for v in loss vendor_loss; do
  [[ "${!v}" =~ ^[0-9]+$ ]] && [ "${!v}" -le 100 ] || usage_error "--${v/_/-} '${!v}', allowed 0..100 (%)"
done
[[ "$timeout_s" =~ ^[0-9]+$ ]] && [ "$timeout_s" -ge 1 ] || usage_error "--timeout '$timeout_s', allowed integer >= 1 (s)"
part_role="" part_after="" part_for=""
if [ -n "$partition" ]; then
  IFS=, read -r part_role part_after part_for <<<"$partition"
  case "$part_role" in coordinator|plant|terrain|controller|logger) ;;
    *) usage_error "--partition '$partition': ROLE must be coordinator, plant, terrain, controller or logger" ;; esac
  for v in "$part_after" "$part_for"; do
    [[ "$v" =~ ^[0-9]+(\.[0-9]+)?$ ]] || usage_error "--partition '$partition': AFTER_S and FOR_S must be seconds >= 0"
  done
  command -v nft >/dev/null || skip "nft (Debian nftables) not installed"
fi
# A Fast DDS discovery server is not seen by Cyclone participants (docs/distributed.md).
[ "$net" = discovery ] && [ "$dds" = mixed ] && usage_error "--net discovery with --dds mixed: use --net multicast for mixed vendors"

skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "network namespaces need root (uid $(id -u))"
command -v ip >/dev/null || skip "ip (Debian iproute2) not installed"
need_nft=0
{ [ "$loss" -gt 0 ] || [ "$net" = discovery ]; } && need_nft=1
[ "$need_nft" = 0 ] || command -v nft >/dev/null || skip "nft (Debian nftables) not installed"
[ -n "$prefix" ] || prefix="rc${domain}-$$"

scenario="$(realpath "$scenario")"
mkdir -p "$out"
out="$(realpath "$out")"
rm -rf "$out/run" "$out/coordinator" "$out/logs" "$out/wall_s" "$out/t_end" "$out/drops" "$out/partition"
mkdir -p "$out/logs"

# --- clean-up: always, bounded ----------------------------------------------------------------
namespaces=()
pids=()
cleanup() {
  local rc=$? ns pid
  trap - EXIT HUP INT PIPE TERM
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for _ in $(seq 20); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && break
    sleep 0.1
  done
  # Anything still running in our namespaces was started by us (e.g. the discovery server's
  # child behind the `fastdds` wrapper): kill it by pid.
  for ns in "${namespaces[@]}"; do
    for pid in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$pid" 2>/dev/null || true; done
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; done
  # Deleting a namespace deletes its interfaces; the bridge and the veth ends go with "sw".
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null || true; rm -rf "/etc/netns/$ns"; done
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 141' PIPE
trap 'exit 143' TERM

bed_fail() { echo "bed.sh: FAIL: $*" >&2; exit 3; }

# --- network ----------------------------------------------------------------------------------
# Address plan of the bed; the configuration files in docker/ name the hosts, not addresses.
roles=(coordinator plant terrain controller logger)
declare -A addr=([discovery]=172.28.0.2 [coordinator]=172.28.0.10 [plant]=172.28.0.11
                 [terrain]=172.28.0.12 [controller]=172.28.0.13 [logger]=172.28.0.14)
hosts=("${roles[@]}")
[ "$net" = discovery ] && hosts=(discovery "${roles[@]}")

sw="$prefix-sw"
ip netns add "$sw" 2>"$out/logs/netns.err" || skip "cannot create a network namespace ($(cat "$out/logs/netns.err"))"
namespaces+=("$sw")
ip -n "$sw" link set lo up
ip -n "$sw" link add br0 type bridge
# No IGMP snooping on the bridge: multicast floods to every port as on a plain switch.
ip -n "$sw" link set br0 type bridge mcast_snooping 0
ip -n "$sw" link set br0 up

loss_rules() {
  local ns="$1"
  {
    echo "table inet rovercosim_bed {"
    echo "  chain out {"
    echo "    type filter hook output priority 0; policy accept;"
    # No multicast at all in the discovery variant: proves discovery does not depend on it.
    [ "$net" = discovery ] && echo "    ip daddr 224.0.0.0/4 counter drop"
    [ "$loss" -gt 0 ] && [ "$loss_hook" = output ] && echo "    meta l4proto udp numgen random mod 100 < $loss counter drop"
    echo "  }"
    # Input hook: a silent loss (the sender's sendmsg succeeds, as on a real wire); on the
    # output hook the kernel answers a dropped datagram with EPERM to the sender.
    if [ "$loss" -gt 0 ] && [ "$loss_hook" = input ]; then
      echo "  chain in {"
      echo "    type filter hook input priority 0; policy accept;"
      echo "    meta l4proto udp numgen random mod 100 < $loss counter drop"
      echo "  }"
    fi
    echo "}"
  } | ip netns exec "$ns" nft -f -
}

i=0
declare -A port_of
for host in "${hosts[@]}"; do
  ns="$prefix-$host"
  port_of[$host]="p$i"
  ip netns add "$ns"
  namespaces+=("$ns")
  mkdir -p "/etc/netns/$ns"
  { echo "127.0.0.1 localhost"; for h in "${hosts[@]}"; do echo "${addr[$h]} $h"; done; } >"/etc/netns/$ns/hosts"
  ip -n "$sw" link add "p$i" type veth peer name eth0 netns "$ns"
  ip -n "$sw" link set "p$i" master br0 up
  ip -n "$ns" link set lo up
  ip -n "$ns" addr add "${addr[$host]}/24" dev eth0
  ip -n "$ns" link set eth0 up
  # SPDP multicast leaves through eth0 (there is no default route on a test-bed "host").
  [ "$net" = multicast ] && ip -n "$ns" route add 224.0.0.0/4 dev eth0
  [ "$need_nft" = 1 ] && loss_rules "$ns"
  i=$((i + 1))
done

# Links come up asynchronously; bounded wait until every eth0 is up and every bridge port
# forwards (STP is off, so a port forwards as soon as it has carrier).
for _ in $(seq 50); do
  ready=1
  for host in "${hosts[@]}"; do
    ip -n "$prefix-$host" -o link show eth0 | grep -q "state UP" || ready=0
  done
  [ "$(bridge -n "$sw" link show | grep -c "state forwarding")" = "${#hosts[@]}" ] || ready=0
  [ "$ready" = 1 ] && break
  sleep 0.1
done
[ "$ready" = 1 ] || bed_fail "links not up after 5 s: $(bridge -n "$sw" link show | tr '\n' ';')"

# --- environment: the compose files' ------------------------------------------------------------
vendor_of() {
  if [ "$dds" != mixed ]; then echo "$dds"; return; fi
  # The launcher's mixed split (docs/distributed.md): terrain and logger on Cyclone DDS.
  case "$1" in terrain|logger) echo cyclonedds ;; *) echo fastdds ;; esac
}
base_env=(PATH="$PATH" HOME="${HOME:-/root}" ROVERCOSIM_DDS_LOOPBACK=0)
if [ "$net" = multicast ]; then
  base_env+=(FASTRTPS_DEFAULT_PROFILES_FILE="$docker_dir/fastdds-udp.xml")
  cyclone_uri="file://$docker_dir/cyclonedds-udp.xml"
else
  base_env+=(FASTRTPS_DEFAULT_PROFILES_FILE="$docker_dir/fastdds-discovery-client.xml")
  cyclone_uri="file://$docker_dir/cyclonedds-peers.xml"
fi
if [ "$vendor_loss" -gt 0 ]; then
  base_env+=(ROVERCOSIM_FASTDDS_TEST_DROP_DATA_PCT="$vendor_loss"
             ROVERCOSIM_FASTDDS_TEST_DROP_HEARTBEAT_PCT="$vendor_loss"
             ROVERCOSIM_FASTDDS_TEST_DROP_ACKNACK_PCT="$vendor_loss")
  # Cyclone: packets per thousand; a comma-separated CYCLONEDDS_URI merges the files in order.
  cat >"$out/logs/cyclonedds-loss.xml" <<XML
<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any"><Internal><Test>
  <XmitLossiness>$((vendor_loss * 10))</XmitLossiness>
</Test></Internal></Domain></CycloneDDS>
XML
  cyclone_uri="${cyclone_uri:+$cyclone_uri,}file://$out/logs/cyclonedds-loss.xml"
fi
[ -n "$cyclone_uri" ] && base_env+=(CYCLONEDDS_URI="$cyclone_uri")
{ printf '%s\n' "${base_env[@]}"; } >"$out/logs/environment"

command_of() {
  local role="$1" v
  v="$(vendor_of "$role")"
  local cmd=("$exe" node --role "$role" --domain "$domain" --dds "$v")
  case "$role" in
    coordinator) cmd+=(--scenario "$scenario" --out "$out/coordinator") ;;
    logger) cmd+=(--out "$out/run") ;;
  esac
  printf '%s\n' "${cmd[@]}"
}

# --- processes ----------------------------------------------------------------------------------
if [ "$net" = discovery ]; then
  # The discovery service of compose.discovery.yaml has only the image's environment
  # (docker/Dockerfile: UDPv4-only default profile).
  ip netns exec "$prefix-discovery" env -i PATH="$PATH" HOME="${HOME:-/root}" ROVERCOSIM_DDS_LOOPBACK=0 \
    FASTRTPS_DEFAULT_PROFILES_FILE="$docker_dir/fastdds-udp.xml" \
    fastdds discovery -i 0 -l 0.0.0.0 -p 11811 >"$out/logs/discovery.log" 2>&1 &
  pids+=($!)
  # Bounded: the server listens on its port before the clients start.
  for _ in $(seq 50); do
    ip netns exec "$prefix-discovery" ss -Hlun "sport = :11811" 2>/dev/null | grep -q . && break
    sleep 0.1
  done
  ip netns exec "$prefix-discovery" ss -Hlun "sport = :11811" | grep -q . || bed_fail "discovery server not listening (logs/discovery.log)"
fi

t0=$(date +%s.%N)
declare -A pid_of
for role in "${roles[@]}"; do
  mapfile -t cmd < <(command_of "$role")
  printf '%q ' "${cmd[@]}" >"$out/logs/$role.cmd"
  ip netns exec "$prefix-$role" env -i "${base_env[@]}" "${cmd[@]}" >"$out/logs/$role.log" 2>&1 &
  pid_of[$role]=$!
  pids+=($!)
done

# The partition, in the background: wait for the logger's first row (bounded by the run's own
# timeout), wait AFTER_S, drop everything through ROLE's bridge port for FOR_S, heal.
if [ -n "$part_role" ]; then
  (
    rows="$out/run/timeseries.csv"
    for _ in $(seq $((timeout_s * 20))); do [ -s "$rows" ] && [ "$(wc -l <"$rows")" -gt 1 ] && break; sleep 0.05; done
    sleep "$part_after"
    port="${port_of[$part_role]}"
    printf 'table bridge rovercosim_partition {\n  chain cut {\n    type filter hook forward priority 0; policy accept;\n    iifname "%s" counter drop\n    oifname "%s" counter drop\n  }\n}\n' "$port" "$port" |
      ip netns exec "$sw" nft -f -
    echo "start $(date +%s.%N)" >>"$out/partition"
    sleep "$part_for"
    ip netns exec "$sw" nft delete table bridge rovercosim_partition
    echo "end $(date +%s.%N)" >>"$out/partition"
  ) >"$out/logs/partition.log" 2>&1 &
  pids+=($!)
fi

if [ -n "$hold_s" ]; then
  # In the background: bash runs a signal trap only between foreground commands.
  sleep "$hold_s" &
  pids+=($!)
  wait $!
  bed_fail "--hold-s: stopped after $hold_s s (test of the clean-up)"
fi

# Bounded wait for the coordinator; its exit code is the run's.
coord="${pid_of[coordinator]}"
deadline=$(( $(date +%s) + timeout_s ))
while kill -0 "$coord" 2>/dev/null; do
  [ "$(date +%s)" -lt "$deadline" ] || { tail -5 "$out/logs/coordinator.log" >&2; bed_fail "coordinator still running after $timeout_s s"; }
  sleep 0.05
done
set +e
wait "$coord"
code=$?
set -e
t1=$(date +%s.%N)
echo "$t1" >"$out/t_end"
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", b - a }' >"$out/wall_s"

# The others leave on STOP (or give up 5 s after the coordinator went silent); bounded, then
# the clean-up kills what is left.
for role in "${roles[@]}"; do
  [ "$role" = coordinator ] && continue
  for _ in $(seq 160); do kill -0 "${pid_of[$role]}" 2>/dev/null || break; sleep 0.05; done
  if kill -0 "${pid_of[$role]}" 2>/dev/null; then
    echo "bed.sh: $role still running 8 s after the coordinator exited" >&2
    [ "$code" -ne 0 ] || code=3
  else
    set +e; wait "${pid_of[$role]}"; rc=$?; set -e
    if [ "$rc" -ne 0 ] && [ "$code" -eq 0 ]; then
      echo "bed.sh: $role exited $rc (logs/$role.log)" >&2
      code=3
    fi
  fi
done

if [ "$need_nft" = 1 ]; then
  for host in "${hosts[@]}"; do
    n=$(ip netns exec "$prefix-$host" nft list table inet rovercosim_bed 2>/dev/null |
        awk '/numgen/ { for (i = 1; i < NF; i++) if ($i == "packets") s += $(i + 1) } END { print s + 0 }')
    m=$(ip netns exec "$prefix-$host" nft list table inet rovercosim_bed 2>/dev/null |
        awk '/224.0.0.0/ { for (i = 1; i < NF; i++) if ($i == "packets") s += $(i + 1) } END { print s + 0 }')
    echo "$host loss_dropped=$n multicast_dropped=$m" >>"$out/drops"
  done
fi
echo "bed.sh: $dds $net loss=$loss% vendor_loss=$vendor_loss%: coordinator exit $code after $(cat "$out/wall_s") s ($(tail -1 "$out/logs/coordinator.log"))"
exit "$code"
