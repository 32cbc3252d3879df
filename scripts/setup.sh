#!/usr/bin/env bash
# Installs the Debian 12 packages rovercosim needs (only the missing ones) and builds it.
# Usage: scripts/setup.sh [--no-build]     Environment: BUILD_DIR (default: build), JOBS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"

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

[ "${1:-}" = "--no-build" ] && exit 0
jobs="${JOBS:-$(nproc)}"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" >/dev/null
cmake --build "$build_dir" -j "$jobs"
