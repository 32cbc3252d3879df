#!/usr/bin/env bash
# Regenerates docs/validation.md and docs/validation-plots/ with `rovercosim reproduce` (full
# set). The report is generated, never edited by hand: run this after a change that moves
# results, from a clean commit (the report names the commit it was made from).
# Usage: scripts/update_validation.sh [ROVERCOSIM]   (default: build/services/rovercosim)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exe="${1:-$root/build/services/rovercosim}"
[ -x "$exe" ] || { echo "update_validation: no executable $exe (build first: scripts/setup.sh)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
set +e
(cd "$root" && "$exe" reproduce --suite scenarios/study --out "$work" --jobs "${JOBS:-2}")
code=$?
set -e
[ -s "$work/validation.md" ] || { echo "update_validation: reproduce wrote no report (exit $code)" >&2; exit 1; }
rm -f "$root"/docs/validation-plots/*.png
cp "$work"/plots/*.png "$root/docs/validation-plots/"
# The report links its plots as plots/NAME.png; in docs/ they live in validation-plots/.
sed 's|](plots/|](validation-plots/|g' "$work/validation.md" >"$root/docs/validation.md"
echo "update_validation: docs/validation.md and docs/validation-plots/ written (reproduce exit $code)"
exit "$code"
