# Helpers of the container tests (sourced by containers_test.sh).
#
# Podman runs here with a store and a network configuration of its own (below $store), so the
# tests neither see nor change the machine's own images, containers and networks, and the
# settings these machines need are in one place:
#   runtime runc            crun refuses: "cgroups in hybrid mode not supported"
#   cgroup_manager cgroupfs no systemd to ask for a cgroup
#   default_ulimits = []    setting RLIMIT_NOFILE / RLIMIT_NPROC is not permitted here
#   events_logger file      no journald
# The base image (docker.io/library/debian:12, made with debootstrap: no registry is reachable)
# stays in $store between runs on one machine; everything else a test makes is removed.

# fail, json_get, short_slope: the namespace tests' helpers.
source "$(dirname "${BASH_SOURCE[0]}")/../netns/lib.sh"
skip() { echo "SKIP: $*"; exit 77; }

store="${ROVERCOSIM_CONTAINERS_STORE:-/var/tmp/rovercosim-containers}"
base_image=docker.io/library/debian:12
image="${ROVERCOSIM_TEST_IMAGE:-localhost/rovercosim-test:latest}"

# Exit 77 unless podman can run containers here: root, the tools, network namespaces.
require_podman() {
  [ "$(id -u)" = 0 ] || skip "podman runs rootful here and needs root (uid $(id -u))"
  local tool
  for tool in podman podman-compose runc debootstrap nsenter ip; do
    command -v "$tool" >/dev/null || skip "$tool not installed (scripts/setup.sh installs it)"
  done
  local probe="rcpodprobe-$$"
  ip netns add "$probe" 2>/dev/null || skip "'ip netns add' not permitted here"
  ip netns del "$probe"
  podman_env
  podman info >"$store/info.log" 2>&1 || skip "podman refused to start: $(tail -1 "$store/info.log")"
}

# Writes the configuration files under $store and points podman at them.
podman_env() {
  mkdir -p "$store/cni"
  cat >"$store/containers.conf" <<EOF
[containers]
default_ulimits = []
[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
tmp_dir = "/run/rovercosim-containers/libpod"
[network]
network_backend = "cni"
network_config_dir = "$store/cni"
EOF
  cat >"$store/storage.conf" <<EOF
[storage]
driver = "overlay"
graphroot = "$store/storage"
runroot = "/run/rovercosim-containers/storage"
EOF
  export CONTAINERS_CONF="$store/containers.conf" CONTAINERS_STORAGE_CONF="$store/storage.conf"
}

# The Debian mirror the host's apt uses (deb.debian.org if none is found).
debian_mirror() {
  local url
  url="$(grep -hs -E '^(URIs:|deb )' /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list /etc/apt/sources.list |
         grep -v security | grep -o -E 'https?://[^ ]+' | head -1)"
  echo "${url:-http://deb.debian.org/debian}"
}

# Makes docker.io/library/debian:12 from a debootstrap minbase tree, or reuses the one made by
# an earlier run. Exit 77 when the mirror cannot be reached (nothing here could build then).
base_image_ready() {
  exec 9>"$store/base.lock"
  flock 9
  if podman image exists "$base_image"; then
    echo "base image $base_image: reused ($(podman image inspect -f '{{.Created}}' "$base_image" | cut -c1-19))"
    return
  fi
  local tree="$store/rootfs" mirror t0=$SECONDS
  mirror="$(debian_mirror)"
  rm -rf "$tree"
  debootstrap --variant=minbase bookworm "$tree" "$mirror" >"$store/debootstrap.log" 2>&1 ||
    { tail -5 "$store/debootstrap.log"; rm -rf "$tree"; skip "debootstrap from $mirror failed (no mirror?)"; }
  tar -C "$tree" -c . | podman import - "$base_image" >/dev/null
  rm -rf "$tree"
  echo "base image $base_image: made with debootstrap from $mirror in $((SECONDS - t0)) s"
}
