#!/usr/bin/env python3
"""`rovercosim wheel --passes 3` against the study's own pass curves (issue 20).

Over 150-450 N: soil A at 60 % slip, every pass within 10 % of eq. 16; soil B at 50 % slip,
the multipass gains F_D(pass k)/F_D(pass 1) within 5 % of eq. 14's and pass 1 within 10 %.
With --fixed-moduli (c and K updated only) the gains are smaller at every load: the switch
reaches the model. Usage: wheel_passes_test.py ROVERCOSIM PAPER_JSON
"""
import json
import subprocess
import sys

EXE, PAPER = sys.argv[1], sys.argv[2]
paper = json.load(open(PAPER))
NAMES = ("front_pass1", "middle_pass2", "rear_pass3")
failures = []


def poly(c, x):
    return sum(a * x ** (len(c) - 1 - i) for i, a in enumerate(c))


LOADS = list(range(150, 451, 50))  # --load 150:450:50


def passes(soil, slip, *extra):
    """(load, F_D) per pass, one row per load of LOADS; exits naming what is missing otherwise."""
    out = subprocess.run([EXE, "wheel", "--soil", soil, "--slip", str(slip), "--load", "150:450:50",
                          "--passes", "3", "--json", *extra], check=True, capture_output=True, text=True).stdout
    rows = json.loads(out)["rows"]
    by = {1: [], 2: [], 3: []}
    for r in rows:
        by.setdefault(r["pass"], []).append((r["load_N"], r["drawbar_pull_N"]))
    for p in (1, 2, 3):
        loads = [round(load) for load, _ in by[p]]
        if loads != LOADS:
            print(f"FAIL: wheel --soil {soil} --slip {slip} {' '.join(extra)}: pass {p} has rows at loads {loads}, "
                  f"expected {LOADS}")
            sys.exit(1)
    if sorted(by) != [1, 2, 3]:
        print(f"FAIL: wheel --soil {soil}: passes {sorted(by)}, expected 1, 2, 3")
        sys.exit(1)
    return by


def check(what, ours, study, tol):
    dev = ours / study - 1.0
    line = f"{what}: ours {ours:.3f}, study {study:.3f} ({100 * dev:+.1f} %, limit ±{100 * tol:.0f} %)"
    print(line)
    if abs(dev) > tol:
        failures.append(line)


eq16 = paper["eq16_soilA_slip60_polynomials"]
a = passes("A", 0.6)
for p in (1, 2, 3):
    for load, fd in a[p]:
        check(f"soil A 60 %, pass {p}, {load:.0f} N, F_D (N)", fd, poly(eq16[NAMES[p - 1]], load), 0.10)

eq14 = paper["eq14_soilB_slip50_polynomials"]
b = passes("B", 0.5)
fixed = passes("B", 0.5, "--fixed-moduli")
for i, (load, fd1) in enumerate(b[1]):
    study1 = poly(eq14[NAMES[0]], load)
    check(f"soil B 50 %, pass 1, {load:.0f} N, F_D (N)", fd1, study1, 0.10)
    for p in (2, 3):
        gain = b[p][i][1] / fd1
        check(f"soil B 50 %, gain pass {p}/1, {load:.0f} N", gain, poly(eq14[NAMES[p - 1]], load) / study1, 0.05)
        fixed_gain = fixed[p][i][1] / fixed[1][i][1]
        if not fixed_gain < gain:
            failures.append(f"--fixed-moduli: gain pass {p}/1 at {load:.0f} N is {fixed_gain:.3f}, not below {gain:.3f}")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("PASS: wheel --passes 3 against eqs. 14 and 16")
