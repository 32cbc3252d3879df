#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the default co-simulation
# (scenarios/torque-step.json: study section 5) into out/<scenario>/.
# Usage: scripts/run.sh [SCENARIO.json] [extra `rovercosim run` options]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
scenario="$root/scenarios/torque-step.json"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then scenario="$1"; shift; fi
name="$(basename "$scenario" .json)"
exec "$build_dir/services/rovercosim" run "$scenario" --out "$root/out/$name" "$@"
