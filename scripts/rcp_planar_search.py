#!/usr/bin/env python3
"""Planar quasi-static RCP model and a layout search over the study's targets (calibration aid).

Not part of the build or the tests: a fast (milliseconds per layout) stand-in for the full
simulation, used to ask which layouts *can* reproduce the study before spending minutes of
`rovercosim reproduce` on them (docs/calibration.md, "Mass mounting"). Needs python3-numpy and
python3-scipy (Debian packages; not installed by scripts/setup.sh).

Model, per side, x forward (uphill), z up, slope theta (after shared/notes/rcp-statics.md):
  - body + rear bogie + rear wheels: one rigid body in pitch, on the side-bogie pivots
    (x_p, h_p) and the rear wheels (x_r); the movable masses sit on it, or (--mount bogies)
    the front attachment sits on the side bogies;
  - side bogie: pivot, front wheel x_f, middle wheel x_m, its own weight; bogie torque T' nose
    down on the bogie;
  - traction F_i(N_i): the study's eq. 16 curves (soil A, 60 % slip, per pass), used as is in
    the drawbar-pull (winch) runs and scaled to balance W sin(theta) on slopes.
The full model carries more load from front to middle wheels under traction than this one
(contact resultant ahead of the wheel bottom, sinkage); --traction-height-offset adds to h_p in
the traction terms only, 0.17 m reproducing the full model's default layout (Table 3 case 2
T = 0: 145 N here vs 163 N; section 6 Front / Rear: 235 / 128 N vs 234 / 124 N).

Usage: scripts/rcp_planar_search.py [--mount body|bogies] [--traction-height-offset M] [--seed N]
"""
import argparse

import numpy as np
from scipy.optimize import differential_evolution

G = 9.81
W = 1424.7  # study w_t (N)
MOVABLE_KG = 11.25
EQ16 = {"f": (-0.000159, 0.252, 0.219), "m": (-0.000163, 0.291, 0.563), "r": (-0.000164, 0.298, 0.666)}
TABLE3 = {(1, 9, 0): 150, (1, 9, 20): 98, (1, 9, 50): 22.4, (2, 12, 0): 153, (2, 12, 20): 100,
          (2, 12, 50): 25.0, (3, 15, 0): 158, (3, 15, 20): 105, (3, 15, 50): 24.4}


def traction(kind, n):
    a, b, c = EQ16[kind]
    return a * n * n + b * n + c if n > 0.0 else 0.0


def loads(L, body_masses, bogie_masses=(), theta_deg=0.0, torque=0.0, winch=False):
    """Per-side wheel loads (front, middle, rear) in N. Masses: (kg, layout x, layout height)."""
    th = np.radians(theta_deg)
    c, s = np.cos(th), np.sin(th)
    ws0, xs0, hs0 = L["bogie_kg"] * G, L["x_s"], L["h_s"]
    wb = sum(m for m, _, _ in bogie_masses) * G / 2.0  # split over both side bogies
    ws = ws0 + wb
    xs = (ws0 * xs0 + sum(m * G / 2.0 * x for m, x, _ in bogie_masses)) / ws
    hs = (ws0 * hs0 + sum(m * G / 2.0 * h for m, _, h in bogie_masses)) / ws
    # Body CoM without movable masses, from the whole-rover CoM of the Middle config.
    mid_all = L["middle_body"] + L["middle_bogie"]
    wb0 = W - 2.0 * ws0 - sum(m for m, _, _ in mid_all) * G
    xb0 = (W * L["x_c"] - 2.0 * ws0 * xs0 - sum(m * G * x for m, x, _ in mid_all)) / wb0
    hb0 = (W * L["h_c"] - 2.0 * ws0 * hs0 - sum(m * G * h for m, _, h in mid_all)) / wb0
    wbody = wb0 + sum(m for m, _, _ in body_masses) * G
    xb = (wb0 * xb0 + sum(m * G * x for m, x, _ in body_masses)) / wbody
    hb = (wb0 * hb0 + sum(m * G * h for m, _, h in body_masses)) / wbody
    xf, xm, xp, xr = L["x_f"], L["x_m"], L["x_p"], L["x_r"]
    hp, ht, hr = L["h_p"], L["h_p"] + L["offset"], L["h_rope"]
    n = np.array([200.0, 300.0, 200.0])
    for _ in range(200):
        ff, fm, fr = traction("f", n[0]), traction("m", n[1]), traction("r", n[2])
        scale = 1.0 if winch else W * s / 2.0 / max(ff + fm + fr, 1e-9)
        ff, fm, fr = scale * ff, scale * fm, scale * fr
        rope = 2.0 * (ff + fm + fr) if winch else 0.0
        # Unknowns: N_f, N_m, N_r, P_z, P_x (force of the body on one side bogie).
        a = np.array([[xf - xp, xm - xp, 0, 0, 0],      # side bogie, moment about its pivot
                      [1, 1, 0, 1, 0],                  # side bogie, vertical
                      [0, 0, 0, 0, 1],                  # side bogie, along x
                      [0, 0, 0, -(xp - xr), hp],        # body, moment about the rear contact
                      [1, 1, 1, 0, 0]], dtype=float)    # whole rover, vertical
        b = np.array([-ht * (ff + fm) + (xs - xp) * ws * c - (hs - hp) * ws * s + torque,
                      ws * c,
                      -(ff + fm - ws * s),
                      (xb - xr) * wbody / 2.0 * c - hb * wbody / 2.0 * s - hr * rope / 2.0 - torque,
                      W * c / 2.0])
        new = np.linalg.solve(a, b)[:3]
        if np.max(np.abs(new - n)) < 1e-6:
            return new
        n = 0.5 * n + 0.5 * new
    return n


def eta(n):
    return float(np.std([n[0], n[0], n[1], n[1], n[2], n[2]]))  # population form (eq. 5)


def results(L, mount):
    front, rear = (MOVABLE_KG, L["x_a"], L["h_a"]), (MOVABLE_KG, L["x_r"], L["h_rp"])
    on = (lambda *ms: ((), ms)) if mount == "bogies" else (lambda *ms: (ms, ()))
    fb, fg = on(front, front)
    mb, mg = on(front)
    r = {}
    for (case, th, t), _ in TABLE3.items():
        r[f"table3 case {case} T={t}"] = eta(loads(L, mb + (rear,), mg, th, t))
    r["s6 Rear"] = eta(loads(L, (rear, rear), (), 0, 0, True))
    for t in (0, 9, 25):
        r[f"s6 Front+{t}"] = eta(loads(L, fb, fg, 0, t, True))
    r["fig9 default"] = eta(loads(L, ((2 * MOVABLE_KG, 0.005, 0.35),), (), 10, 0))
    r["fig9 forward+60"] = eta(loads(L, ((2 * MOVABLE_KG, 0.6, 0.35),), (), 10, 60))
    return r


def violations(r, within=1.0, order_margin=5.0):
    """Tolerance violations, each scaled by its tolerance; `within` < 1 aims inside that share
    of each tolerance, `order_margin` (N) is the section 6 order's required gap."""
    v = [max(0.0, abs(r[f"table3 case {c} T={t}"] - st) - within * max(0.2 * st, 10)) / max(0.2 * st, 10)
         for (c, _, t), st in TABLE3.items()]
    for hi, lo in (("s6 Rear", "s6 Front+0"), ("s6 Front+0", "s6 Front+9"), ("s6 Front+9", "s6 Front+25")):
        v.append(max(0.0, (r[lo] - r[hi] + order_margin) / 10.0))
    v.append(max(0.0, abs(r["fig9 default"] - 158.1) - within * 0.2 * 158.1) / (0.2 * 158.1))
    v.append(max(0.0, abs(r["fig9 forward+60"] - 24.2) - within * 0.2 * 24.2) / (0.2 * 24.2))
    return v


def layout(p, mount, offset, bogie_com_frac=0.5):
    xf, wheelbase, pivot_frac, hp, length, xc, hc, xa = p
    xm = xf - wheelbase
    L = dict(x_f=xf, x_m=xm, x_p=xm + pivot_frac * wheelbase, h_p=hp, x_r=xf - length, x_c=xc, h_c=hc,
             x_a=xa, h_a=0.40 if mount == "body" else 0.30, h_rp=0.30, h_rope=0.30, offset=offset,
             bogie_kg=5.0 + 2 * 2.55, x_s=xm + bogie_com_frac * wheelbase, h_s=0.2)
    front, rear = (MOVABLE_KG, xa, L["h_a"]), (MOVABLE_KG, L["x_r"], L["h_rp"])
    L["middle_body"] = [front, rear] if mount == "body" else [rear]
    L["middle_bogie"] = [] if mount == "body" else [front]
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mount", choices=("body", "bogies"), default="body", help="where the front attachment sits")
    ap.add_argument("--traction-height-offset", type=float, default=0.17, help="added to h_p in traction terms (m)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--bogie-com-frac", type=float, default=0.5,
                    help="side bogie (with wheels) CoM, as a fraction of the way from middle to front wheel")
    o = ap.parse_args()
    # x_f, side wheelbase, pivot fraction from middle to front wheel, h_p, x_f - x_r, x_c, h_c, x_a
    bounds = [(0.25, 0.6), (0.3, 0.6), (0.1, 0.9), (0.05, 0.4), (0.9, 1.1), (-0.25, 0.25), (0.2, 0.55), (0.0, 0.7)]
    cost = lambda p: float(np.sum(np.square(violations(results(layout(p, o.mount, o.traction_height_offset, o.bogie_com_frac), o.mount)))))
    best = differential_evolution(cost, bounds, seed=o.seed, maxiter=60, popsize=12, polish=False)
    L = layout(best.x, o.mount, o.traction_height_offset, o.bogie_com_frac)
    print(f"mount {o.mount}, offset {o.traction_height_offset} m, seed {o.seed}: cost {best.fun:.3g} "
          f"({'all targets met' if best.fun == 0 else 'some target missed'})")
    print("layout:", {k: round(v, 3) for k, v in L.items() if isinstance(v, float)})
    for k, v in results(L, o.mount).items():
        print(f"  {k:22s} {v:6.1f} N")


if __name__ == "__main__":
    main()
