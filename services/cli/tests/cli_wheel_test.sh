#!/usr/bin/env bash
# `rovercosim wheel`: good input gives the documented JSON; every bad input exits 2, names the
# offending option or field on stderr and prints no partial table on stdout.
set -u
exe="$1"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail=0
check_bad() {  # expected-substring args...
  local want="$1"; shift
  "$exe" wheel "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL ($*): exit $rc, expected 2"; fail=1; fi
  if ! grep -qF -- "$want" "$tmp/err"; then echo "FAIL ($*): stderr lacks '$want':"; cat "$tmp/err"; fail=1; fi
  if [ -s "$tmp/out" ]; then echo "FAIL ($*): partial output on stdout"; fail=1; fi
}
check_bad "--radius" --radius -0.1
check_bad "--width" --width -0.15
check_bad "--slip" --slip 1.5
check_bad "--slip" --slip abc
check_bad "--load" --load 0:100:10
check_bad "--load" --load -5
check_bad "--load" --load 100:50:10
check_bad "--load" --load 100:600
check_bad "--load" --load 100:600:0
check_bad "--soil: soil: unknown soil 'C'" --soil C
echo '{"n": 1, "c_Pa": 220, "phi_deg": 33' >"$tmp/malformed.json"
check_bad "malformed JSON" --soil "$tmp/malformed.json"
echo '{"n": 1, "c_Pa": 220, "phi_deg": 33, "k_c": 1400, "k_phi": 2e6}' >"$tmp/incomplete.json"
check_bad "soil.K_m: required key is missing" --soil "$tmp/incomplete.json"
echo '{"n": 1, "c_Pa": 220, "phi_deg": 33, "k_c": 1400, "k_phi": 2e6, "K_m": -1}' >"$tmp/range.json"
check_bad "soil.K_m: -1 is outside the allowed range" --soil "$tmp/range.json"
check_bad "--bogus" --bogus
check_bad "--passes" --passes 0

# Good input: JSON with the documented keys, a soil file equal to the built-in soil.
echo '{"n": 1, "c_Pa": 220, "phi_deg": 33.1, "k_c": 1400, "k_phi": 2000e3, "K_m": 0.015}' >"$tmp/a.json"
"$exe" wheel --soil A --slip 0.5 --load 100:400:100 --passes 3 --fit 2 --json >"$tmp/builtin.json" || { echo "FAIL: good run"; fail=1; }
"$exe" wheel --soil "$tmp/a.json" --slip 0.5 --load 100:400:100 --passes 3 --fit 2 --json >"$tmp/file.json" || { echo "FAIL: file run"; fail=1; }
python3 - "$tmp/builtin.json" "$tmp/file.json" <<'PY' || fail=1
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
assert len(a["rows"]) == 3 * 4, len(a["rows"])
keys = {"pass", "slip", "load_N", "sinkage_m", "entry_angle_rad", "drawbar_pull_N", "resisting_torque_Nm"}
assert all(set(r) == keys for r in a["rows"]), a["rows"][0]
assert [r["pass"] for r in a["rows"]] == [1]*4 + [2]*4 + [3]*4
assert len(a["fits"]) == 3 and all(len(f["coefficients"]) == 3 for f in a["fits"])
# The fit reproduces the rows it was fitted to (quadratic, 4 points: small residual).
for f in a["fits"]:
    c = f["coefficients"]
    for r in a["rows"]:
        if r["pass"] == f["pass"]:
            w = r["load_N"]; assert abs(c[0]*w*w + c[1]*w + c[2] - r["drawbar_pull_N"]) < 1.0
assert a["rows"] == b["rows"], "soil file differs from built-in soil A"
print("json ok")
PY
"$exe" wheel --help | grep -q -- "--load" || { echo "FAIL: --help"; fail=1; }
"$exe" wheel --soil B --slip 0.2,0.5 --load 200 >"$tmp/table" || { echo "FAIL: table run"; fail=1; }
[ "$(grep -c '^ *[0-9]' "$tmp/table")" = 2 ] || { echo "FAIL: table rows"; cat "$tmp/table"; fail=1; }
[ $fail = 0 ] && echo "cli wheel: all checks passed"
exit $fail
