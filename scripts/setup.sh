#!/usr/bin/env bash
# Installs the Debian 12 packages rovercosim needs (only the missing ones) and builds it;
# with --prefix also installs it there (DIR/bin/rovercosim, data in DIR/share/rovercosim).
# Usage: scripts/setup.sh [--no-build | --prefix DIR]     Environment: BUILD_DIR (default: build), JOBS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

usage() { echo "usage: scripts/setup.sh [--no-build | --prefix DIR]" >&2; exit 2; }
no_build=0 prefix=""
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) no_build=1 ;;
    --prefix) [ $# -ge 2 ] && [ -n "$2" ] || { echo "setup: --prefix needs a folder" >&2; usage; }; prefix="$2"; shift ;;
    --prefix=*) prefix="${1#--prefix=}"; [ -n "$prefix" ] || { echo "setup: --prefix needs a folder" >&2; usage; } ;;
    -h|--help) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup: unknown option $1" >&2; usage ;;
  esac
  shift
done
if ((no_build)) && [ -n "$prefix" ]; then echo "setup: --prefix installs the build: not with --no-build" >&2; usage; fi

# What each package is for is listed in README.md ("Dependencies").
packages=(
  build-essential cmake pkg-config
  libeigen3-dev                      # rigid-body dynamics and linear algebra
  libgtest-dev libgmock-dev          # unit and integration tests
  libbenchmark-dev                   # benchmarks
  libcli11-dev                       # command-line parsing
  nlohmann-json3-dev                 # JSON reading/writing at the edges (CLI, summaries)
  libprotobuf-dev protobuf-compiler  # scenario schema, telemetry messages
  libnlopt-cxx-dev                   # constrained optimisation of the load distribution
  libwebsocketpp-dev libasio-dev     # Foxglove WebSocket live view (run --live)
  libfastrtps-dev fastddsgen fastdds-tools  # Fast DDS 2.9 backend, IDL generator, discovery server
  cyclonedds-dev cyclonedds-tools    # Cyclone DDS 0.10 backend, idlc generator
  gnuplot-nox                        # plots (PNG, SVG)
  nodejs                             # MCAP conformance test with the official @mcap/core reader
  iproute2 nftables procps psmisc    # network-namespace test bed, packet loss, process tools
  clang libclang-rt-14-dev           # libFuzzer targets with sanitizers (tests/fuzz)
  openssl                            # DDS Security test credentials (security/make_pki.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Some images ship npm inside their nodejs package; Debian's own npm is only needed otherwise.
command -v npm >/dev/null || missing+=(npm)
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
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
[ -n "$prefix" ] || exit 0
mkdir -p "$prefix"
prefix="$(cd "$prefix" && pwd)"
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
echo "setup: installed $prefix/bin/rovercosim (scenarios and study suite in $prefix/share/rovercosim)"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) echo "setup: $prefix/bin is not on PATH; add it with: export PATH=\"$prefix/bin:\$PATH\"" ;;
esac
