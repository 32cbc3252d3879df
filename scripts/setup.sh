#!/usr/bin/env bash
# Installs the Debian 12 packages rovercosim needs (only the missing ones) and builds it;
# with --prefix also installs it there (DIR/bin/rovercosim, data in DIR/share/rovercosim).
# Usage: scripts/setup.sh [--no-build | --prefix DIR] [--no-tests | --with-containers]
#   --no-tests         build only what runs (no tests, benchmarks, fuzzers) and skip the
#                      packages only they need (docker/Dockerfile does this)
#   --with-containers  also podman and what the container tests need (scripts/test.sh passes it)
# Environment: BUILD_DIR (default: build), JOBS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

usage() { echo "usage: scripts/setup.sh [--no-build | --prefix DIR] [--no-tests | --with-containers]" >&2; exit 2; }
no_build=0 prefix="" containers=0 tests=1
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) no_build=1 ;;
    --with-containers) containers=1 ;;
    --no-tests) tests=0 ;;
    --prefix) [ $# -ge 2 ] && [ -n "$2" ] || { echo "setup: --prefix needs a folder" >&2; usage; }; prefix="$2"; shift ;;
    --prefix=*) prefix="${1#--prefix=}"; [ -n "$prefix" ] || { echo "setup: --prefix needs a folder" >&2; usage; } ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup: unknown option $1" >&2; usage ;;
  esac
  shift
done
if ((no_build)) && [ -n "$prefix" ]; then echo "setup: --prefix installs the build: not with --no-build" >&2; usage; fi
if ((containers)) && ! ((tests)); then echo "setup: --with-containers is for the tests: not with --no-tests" >&2; usage; fi

# What each package is for is listed in README.md ("Dependencies").
packages=(
  build-essential cmake pkg-config
  ccache                             # compiler cache: fast rebuilds; the image build can reuse the host's
  libeigen3-dev                      # rigid-body dynamics and linear algebra
  libcli11-dev                       # command-line parsing
  nlohmann-json3-dev                 # JSON reading/writing at the edges (CLI, summaries)
  libfmt-dev                         # fast shortest round-trip doubles in the CSV time series
  libprotobuf-dev protobuf-compiler  # scenario schema, telemetry messages
  libnlopt-cxx-dev                   # constrained optimisation of the load distribution
  libwebsocketpp-dev libasio-dev     # Foxglove WebSocket live view (run --live)
  libfastrtps-dev fastddsgen fastdds-tools  # Fast DDS 2.9 backend, IDL generator, discovery server
  cyclonedds-dev cyclonedds-tools    # Cyclone DDS 0.10 backend, idlc generator
  gnuplot-nox                        # plots (PNG, SVG)
  iproute2 procps psmisc             # network-namespace test bed, process tools
  openssl                            # DDS Security test credentials (security/make_pki.sh)
)
# What only the tests, benchmarks and fuzzers need.
((tests)) && packages+=(
  libgtest-dev libgmock-dev          # unit and integration tests
  libbenchmark-dev                   # benchmarks
  nodejs                             # MCAP conformance test with the official @mcap/core reader
  nftables                           # packet loss in the namespace test bed
  gdb                                # every thread's stack of a test that hangs
  clang libclang-rt-14-dev           # libFuzzer targets with sanitizers (tests/fuzz)
)
# The container tests (tests/containers): the image and the compose files run with podman,
# rootful, so only for root (the tests skip otherwise).
if ((containers)) && [ "$(id -u)" -ne 0 ]; then
  echo "setup: not root: the container tests will skip, podman is not installed for them"
  containers=0
fi
((containers)) && packages+=(
  podman podman-compose runc catatonit    # engine, compose, the runtime that works here, `init: true`
  golang-github-containernetworking-plugin-dnsname dnsmasq-base iptables  # service names on the compose network
  debootstrap                        # the debian:12 base image, made locally (no registry)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Some images ship npm inside their nodejs package; Debian's own npm is only needed otherwise.
((tests)) && ! command -v npm >/dev/null && missing+=(npm)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

((no_build)) && exit 0
jobs="${JOBS:-$(nproc)}"
onoff=ON
((tests)) || onoff=OFF
# ccache with paths relative to the project root, so a build of the same sources elsewhere (the
# image's, in /opt/rovercosim) hits the same cache entries; CCACHE_DISABLE=1 turns it off.
export CCACHE_BASEDIR="$root"
# ccache hashes the locale (compiler messages are translated): one locale for every build.
export LANG=C.UTF-8
unset LC_ALL LC_CTYPE LC_MESSAGES
use_ccache=0
command -v ccache >/dev/null && [ "${CCACHE_DISABLE:-0}" != 1 ] && use_ccache=1
((use_ccache)) && ccache -z >/dev/null
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DROVERCOSIM_BUILD_TESTS=$onoff -DROVERCOSIM_BUILD_BENCH=$onoff >/dev/null
cmake --build "$build_dir" -j "$jobs"
if ((use_ccache)); then
  hits="$(ccache -s | grep -m1 'Hits:' | tr -s ' ' || true)"
  [ -z "$hits" ] || echo "setup: compiler cache${hits} compiles"
fi
[ -n "$prefix" ] || exit 0
mkdir -p "$prefix"
prefix="$(cd "$prefix" && pwd)"
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
echo "setup: installed $prefix/bin/rovercosim (scenarios and study suite in $prefix/share/rovercosim)"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "setup: $prefix/bin is not on PATH; add it with: export PATH=\"$prefix/bin:\$PATH\"" ;;
esac
