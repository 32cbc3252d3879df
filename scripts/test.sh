#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (CTest).
# Extra arguments go to ctest, e.g. scripts/test.sh -L reproduction
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh" --with-containers
cd "$build_dir"
ctest --output-on-failure --timeout 600 -j "${JOBS:-$(nproc)}" "$@"
