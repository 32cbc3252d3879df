#!/usr/bin/env python3
"""Writes the study scenario suite (one JSON per study run) into this folder.

The JSON files are the source of truth and are committed; this script documents how they were
made and regenerates them after a schema change: python3 scenarios/study/make_suite.py
Study numbers: paper.json in this folder. Wheel order and summary keys: docs/telemetry.md.
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
SOIL_A = {"n": 1, "c_Pa": 220, "phi_deg": 33.1, "k_c": 1400, "K_m": 0.015}


def const_torque(t_nm):
    # Constant bogie torque: a schedule with one step at t = 0 (acts once settle_s is over).
    return {"mode": "schedule", "schedule": [{"time_s": 0.0, "torque_Nm": float(t_nm)}]}


def write(name, description, **body):
    scenario = {"name": name, "description": description}
    scenario.update(body)
    with open(os.path.join(HERE, name + ".json"), "w") as f:
        json.dump(scenario, f, indent=2)
        f.write("\n")


# Table 2 / Table 3: slope climbing on the three Table 2 slopes with T = 0, 20, 50 N m.
for case, slope in ((1, 9), (2, 12), (3, 15)):
    for t in (0, 20, 50):
        write(f"table3-case{case}-T{t}",
              f"Study Table 3 case {case}: climbing {slope} deg on the Table 2 case {case} soil, "
              f"bogie torque {t} N m each side, wheels at 0.4 rad/s; steady eta and slip.",
              duration_s=8.0, slope_deg=slope, soil={"builtin": f"table2-case{case}"},
              controller=const_torque(t) if t else {"mode": "passive"},
              steady_state={"start_s": 4.0, "end_s": 8.0})

# Section 5: torque-step time history on Table 2 case 2.
write("section5-torque-step",
      "Study section 5 (Table 2 case 2, 12 deg): bogie torque stepped 0 -> 20 -> 50 N m at 3 s and 5 s; "
      "eta and slip time histories. Steady window: the T = 0 phase.",
      duration_s=7.0, slope_deg=12, soil={"builtin": "table2-case2"},
      controller={"mode": "schedule", "schedule": [
          {"time_s": 0.0, "torque_Nm": 0.0}, {"time_s": 3.0, "torque_Nm": 20.0},
          {"time_s": 5.0, "torque_Nm": 50.0}]},
      steady_state={"start_s": 2.0, "end_s": 3.0})

# Section 6: drawbar-pull tests at about 60 % slip (winch at 0.027 m/s), soil A.
dp = dict(duration_s=10.0, soil={"builtin": "A"}, winch={"enabled": True, "speed_m_s": 0.027},
          steady_state={"start_s": 5.0, "end_s": 10.0})
write("section6-rear", "Study section 6.1 drawbar-pull test, Rear_Config (both movable masses at the rear attachment), passive.",
      rover={"mass_config": "rear"}, controller={"mode": "passive"}, **dp)
write("section6-front", "Study section 6.1 drawbar-pull test, Front_Config, passive.",
      rover={"mass_config": "front"}, controller={"mode": "passive"}, **dp)
for t in (9, 25, 32):
    write(f"section6-front-{t}Nm", f"Study section 6.1 / Table 5 drawbar-pull test, Front_Config with {t} N m bogie torque.",
          rover={"mass_config": "front"}, controller=const_torque(t), **dp)
# The experiment stepped 0 -> 16 -> 32 N m at 120 s and 160 s of a slow test; in simulation the
# steady state is reached within seconds, so the steps are compressed to 5 s and 9 s.
write("section6-online-16-32",
      "Study section 6.2 online test, Front_Config: bogie torque 0 -> 16 -> 32 N m (experiment at 120 s / 160 s, "
      "compressed here to 5 s / 9 s). Steady window: the 32 N m phase.",
      duration_s=13.0, soil={"builtin": "A"}, winch={"enabled": True, "speed_m_s": 0.027},
      rover={"mass_config": "front"},
      controller={"mode": "schedule", "schedule": [
          {"time_s": 0.0, "torque_Nm": 0.0}, {"time_s": 5.0, "torque_Nm": 16.0},
          {"time_s": 9.0, "torque_Nm": 32.0}]},
      steady_state={"start_s": 11.0, "end_s": 13.0})

# Section 3 / Fig. 9: 22.5 kg payload (the two 11.25 kg masses), soil A, 10 deg.
s3 = dict(duration_s=8.0, slope_deg=10, soil={"builtin": "A"}, steady_state={"start_s": 4.0, "end_s": 8.0})
write("fig9-default", "Study Fig. 9 default configuration: 22.5 kg payload in the middle, passive, soil A, 10 deg "
      "(eta here; max slope by bisection on slope_deg).",
      rover={"mass_config": "sliding", "payload_position_m": 0.0}, controller={"mode": "passive"}, **s3)
write("fig9-com-forward-60Nm", "Study Fig. 9: centre of mass forward (payload at the front end of its rail) and 60 N m on each "
      "side bogie, soil A, 10 deg (eta here; max slope by bisection on slope_deg).",
      rover={"mass_config": "sliding", "payload_position_m": 0.6}, controller=const_torque(60), **s3)
write("payload-sweep-10deg", "Study section 3: 22.5 kg payload slid along the body axis on a 10 deg slope, soil A, passive; "
      "sweep rover.payload_position_m (and slope_deg for max slope vs eta).",
      rover={"mass_config": "sliding", "payload_position_m": 0.0}, controller={"mode": "passive"}, **s3)

# Section 7: Table 6 slopes (k_phi sensitivity) with the 22.5 kg payload.
for i, (kphi, slope) in enumerate(((2000e3, 10.0), (1410e3, 9.3), (820e3, 8.7)), start=1):
    soil = dict(SOIL_A, name=f"table6-slope{i}", k_phi=kphi)
    write(f"table6-slope{i}", f"Study Table 6 slope {i}: {slope} deg on soil A with k_phi = {kphi:.4g}, 22.5 kg payload in the middle, passive.",
          duration_s=8.0, slope_deg=slope, soil={"custom": soil},
          rover={"mass_config": "sliding", "payload_position_m": 0.0}, controller={"mode": "passive"},
          steady_state={"start_s": 4.0, "end_s": 8.0})

# Section 7: payload study, soil B, 7.5 deg, 22.5 vs 45 kg.
for kg in (22.5, 45):
    write(f"payload-{kg:g}kg-soilB-7.5deg", f"Study section 7 payload study: {kg:g} kg payload in the middle, soil B, 7.5 deg, passive.",
          duration_s=8.0, slope_deg=7.5, soil={"builtin": "B"},
          rover={"mass_config": "sliding", "payload_position_m": 0.0, "movable_mass_kg": kg / 2},
          controller={"mode": "passive"}, steady_state={"start_s": 4.0, "end_s": 8.0})

# Multipass: optimal (eq. 13) vs uniform (passive, middle config) distribution in a drawbar-pull test.
for soil, speed, label in (("A", 0.027, "slip60"), ("B", 0.035, "slip50")):
    for mode in ("passive", "optimal"):
        write(f"multipass-{mode}-soil{soil}-{label}",
              f"Multipass optimum vs uniform: soil {soil}, winch at {speed} m/s ({label[4:]} % slip), controller {mode}; "
              "compare total drawbar pull.",
              duration_s=10.0, soil={"builtin": soil}, winch={"enabled": True, "speed_m_s": speed},
              controller={"mode": mode}, steady_state={"start_s": 5.0, "end_s": 10.0})
