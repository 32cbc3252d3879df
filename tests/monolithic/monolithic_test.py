#!/usr/bin/env python3
"""Issue-3 monolithic checks against the real `rovercosim` executable.

Usage: monolithic_test.py ROVERCOSIM SCENARIO_DIR CHECK. Each CHECK exits non-zero on failure.
"""
import json
import os
import subprocess
import sys
import tempfile

EXE, SCEN, CHECK = sys.argv[1], sys.argv[2], sys.argv[3]
WEIGHT_N = 1424.7


def run(scenario: dict, tmp: str, tag: str):
    path = os.path.join(tmp, tag + ".json")
    with open(path, "w") as f:
        json.dump(scenario, f)
    out = os.path.join(tmp, tag)
    p = subprocess.run([EXE, "run", path, "--mode", "monolithic", "--out", out],
                       capture_output=True, text=True)
    return p, out


def load(name: str) -> dict:
    with open(os.path.join(SCEN, name + ".json")) as f:
        return json.load(f)


def summary(out: str) -> dict:
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def fail(msg: str):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        if CHECK == "symmetry":
            p, out = run(load("slope-climb-case2"), tmp, "sym")
            if p.returncode != 0:
                fail(p.stderr)
            n = summary(out)["wheel_normal_forces_N"]
            print("normal forces FL FR ML MR RL RR:", n)
            for a, b, name in ((0, 1, "front"), (2, 3, "middle"), (4, 5, "rear")):
                if abs(n[a] - n[b]) >= 1.0:
                    fail(f"{name} left/right differ by {abs(n[a] - n[b])} N")
        elif CHECK == "dt-convergence":
            sc = load("slope-climb-case2")
            p1, o1 = run(sc, tmp, "dt1")
            sc["dt_s"] = 0.0005
            p2, o2 = run(sc, tmp, "dt2")
            if p1.returncode or p2.returncode:
                fail(p1.stderr + p2.stderr)
            s1, s2 = summary(o1)["mean_slip"], summary(o2)["mean_slip"]
            print(f"steady slip dt=1ms {s1:.4f}, dt=0.5ms {s2:.4f}")
            if abs(s1 - s2) >= 0.01:
                fail(f"slip changes by {abs(s1 - s2) * 100:.2f} pp when dt halves")
        elif CHECK == "bit-identical":
            sc = load("slope-climb-case2")
            sc["duration_s"] = 3.0
            sc["steady_state"] = {"start_s": 2.0, "end_s": 3.0}
            p1, o1 = run(sc, tmp, "a")
            p2, o2 = run(sc, tmp, "b")
            if p1.returncode or p2.returncode:
                fail(p1.stderr + p2.stderr)
            with open(os.path.join(o1, "timeseries.csv"), "rb") as f1, open(os.path.join(o2, "timeseries.csv"), "rb") as f2:
                a, b = f1.read(), f2.read()
            if len(a) < 1000 or a != b:
                fail(f"timeseries differ or empty ({len(a)} vs {len(b)} bytes)")
        elif CHECK == "statics-sum":
            p, out = run(load("flat-settle"), tmp, "flat")
            if p.returncode != 0:
                fail(p.stderr)
            n = summary(out)["wheel_normal_forces_N"]
            total = sum(n)
            print("normal forces:", n, "sum", total)
            if abs(total - WEIGHT_N) > 0.005 * WEIGHT_N:
                fail(f"sum of normal forces {total} N is not within 0.5 % of {WEIGHT_N} N")
        elif CHECK == "bad-scenarios":
            base = load("flat-settle")
            cases = [
                ("unknown key", dict(base, bogus_key=1), "bogus_key"),
                ("dt <= 0", dict(base, dt_s=0.0), "dt_s"),
                ("negative mass", dict(base, rover={"movable_mass_kg": -1.0}), "movable_mass_kg"),
                ("slope >= 90", dict(base, slope_deg=90.0), "slope_deg"),
                ("unknown soil", dict(base, soil={"builtin": "Z"}), "soil"),
            ]
            for i, (label, sc, key) in enumerate(cases):
                p, _ = run(sc, tmp, f"bad{i}")
                if p.returncode != 2:
                    fail(f"{label}: exit {p.returncode}, expected 2")
                if key not in p.stderr + p.stdout:
                    fail(f"{label}: message does not name '{key}': {p.stderr}")
                print(f"{label}: exit 2, names {key}")
        else:
            fail("unknown check " + CHECK)
    print("ok")


main()
