#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default study.
# Extra arguments are passed to `rovercosim run`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
exec "$build_dir/services/rovercosim" wheel --soil A --slip 0.1,0.3,0.5 --load 100:600:50 "$@"
