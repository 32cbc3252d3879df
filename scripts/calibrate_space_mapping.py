#!/usr/bin/env python3
"""Calibrate the RCP layout against the full model by output space mapping (calibration aid).

Not part of the build or the tests. The planar model of scripts/rcp_planar_search.py is fast
but off by up to ~15 N from the full simulation; `rovercosim reproduce` is right but takes
~20 s per layout. Space mapping uses both: at the current layout, run the full suite once and
take, per target, the correction delta = full - planar; then minimise the planar model plus
those corrections inside a trust region around the current layout; repeat from the result.
Each iteration costs one full reproduction and about a minute of planar search.

Candidates are tried without rebuilding: every scenario of scenarios/study is copied with the
candidate under rover.geometry (docs/calibration.md, "Overrides for studies"), and
`rovercosim reproduce --suite COPY` writes its validation.md, which this script reads.

Needs python3-numpy and python3-scipy (Debian; not installed by scripts/setup.sh).

Usage: scripts/calibrate_space_mapping.py --exe build/services/rovercosim
           [--start XF,WB,FRAC,HP,LEN,XC,HC,XA] [--iterations 5] [--trust 0.5] [--work DIR]
  XF front wheel x, WB side wheelbase, FRAC pivot position from middle to front wheel (0..1),
  HP pivot height, LEN front-to-rear wheelbase, XC / HC Middle-config CoM x / height, XA front
  attachment x (on the side bogies). The default start is the planar search's bogie-mount result.
"""
import argparse
import importlib.util
import json
import os
import re
import shutil
import subprocess
import tempfile

import numpy as np
from scipy.optimize import differential_evolution

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
_spec = importlib.util.spec_from_file_location("planar", os.path.join(HERE, "rcp_planar_search.py"))
planar = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(planar)

MOUNT, OFFSET = "bogies", 0.17
MARGIN = 0.8  # aim inside 80 % of each tolerance, so that the full model's scatter stays inside
STEP = np.array([0.04, 0.04, 0.08, 0.03, 0.05, 0.04, 0.03, 0.05])  # trust region at --trust 1
LO = np.array([0.25, 0.2, 0.05, 0.05, 0.8, -0.25, 0.2, 0.0])
HI = np.array([0.7, 0.6, 0.9, 0.4, 1.15, 0.35, 0.55, 0.7])


def geometry(p):
    """rover.geometry keys of a layout vector (side bogie CoM midway between its wheels)."""
    xf, wb, frac, hp, length, xc, hc, xa = p
    xm = xf - wb
    return {"front_wheel_x_m": round(xf, 4), "middle_wheel_x_m": round(xm, 4),
            "side_pivot_x_m": round(xm + frac * wb, 4), "side_pivot_height_m": round(hp, 4),
            "rear_wheel_x_m": round(xf - length, 4), "com_x_m": round(xc, 4), "com_height_m": round(hc, 4),
            "front_attachment_x_m": round(xa, 4), "front_attachment_height_m": 0.30,
            "front_attachment_mount": "side-bogies", "side_bogie_com_x_m": round(xm + 0.5 * wb, 4)}


def first_number(text):
    return float(re.findall(r"[-+]?\d+(?:\.\d+)?", text)[0])


def full_model(exe, work, p, tag):
    """Runs the study suite with layout p; returns (targets, results passed, misses)."""
    suite = os.path.join(work, f"suite-{tag}")
    out = os.path.join(work, f"out-{tag}")
    shutil.rmtree(suite, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "scenarios", "study"), suite)
    for name in os.listdir(suite):
        path = os.path.join(suite, name)
        if not name.endswith(".json") or name == "paper.json":
            continue
        with open(path) as f:
            scenario = json.load(f)
        scenario.setdefault("rover", {}).setdefault("geometry", {}).update(geometry(p))
        with open(path, "w") as f:
            json.dump(scenario, f, indent=1)
    subprocess.run([exe, "reproduce", "--suite", suite, "--out", out, "--no-plots"], cwd=ROOT,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(os.path.join(out, "validation.md")) as f:
        md = f.read()
    r, misses = {}, {}
    for line in md.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 6:
            continue
        name, _, ours, _, _, status = cells
        m = re.match(r"Table 3: case (\d), T = (\d+) N m: eta", name)
        if m:
            r[f"table3 case {m.group(1)} T={m.group(2)}"] = first_number(ours)
        if name.startswith("Section 6: eta Rear_Config"):
            rear, front = ours.split(" vs ")
            r["s6 Rear"], r["s6 Front+0"] = first_number(rear), first_number(front)
        m = re.match(r"Section 6: eta Front_Config > eta front-(9|25)Nm", name)
        if m:
            r[f"s6 Front+{m.group(1)}"] = first_number(ours.split(" vs ")[1])
        if name == "Fig. 9: fig9-default: eta (N)":
            r["fig9 default"] = first_number(ours)
        if name == "Fig. 9: fig9-com-forward-60Nm: eta (N)":
            r["fig9 forward+60"] = first_number(ours)
        if "MISS" in status:
            misses[name] = ours
    passed = int(re.search(r"\*\*(\d+) of", md).group(1))
    return r, passed, misses


def planar_model(p):
    return planar.results(planar.layout(p, MOUNT, OFFSET), MOUNT)


def cost(r):
    """Squared tolerance violations, aiming inside MARGIN of each, section 6 order with a 6 N gap."""
    return float(np.sum(np.square(planar.violations(r, within=MARGIN, order_margin=6.0))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", required=True, help="the rovercosim executable")
    ap.add_argument("--start", default="0.594,0.307,0.176,0.057,1.096,0.141,0.204,0.503")
    ap.add_argument("--iterations", type=int, default=5)
    ap.add_argument("--trust", type=float, default=1.0, help="scale of the trust region (1: STEP)")
    ap.add_argument("--work", default=None, help="folder for suite copies and reports (default: a temp dir)")
    o = ap.parse_args()
    work = o.work or tempfile.mkdtemp(prefix="rovercosim-calib-")
    p = np.array([float(x) for x in o.start.split(",")])
    for it in range(o.iterations):
        full, passed, misses = full_model(os.path.abspath(o.exe), work, p, str(it))
        delta = {k: full[k] - v for k, v in planar_model(p).items()}
        print(f"iteration {it}: {passed} results pass, cost {cost(full):.3f}, geometry {json.dumps(geometry(p))}")
        print("  full model:", {k: round(v, 1) for k, v in full.items()})
        print("  misses:", misses or "none", flush=True)
        bounds = [(max(lo, x - s), min(hi, x + s)) for x, s, lo, hi in zip(p, o.trust * STEP, LO, HI)]
        mapped = lambda x: cost({k: v + delta[k] for k, v in planar_model(x).items()})
        res = differential_evolution(mapped, bounds, seed=it + 1, maxiter=40, popsize=10, polish=False, x0=p)
        print(f"  mapped planar optimum: cost {res.fun:.4f}", flush=True)
        p = res.x
    print(f"reports in {work}")


if __name__ == "__main__":
    main()
