#!/usr/bin/env python3
"""The soil models in real runs of the `rovercosim` executable (label "terrain").

Usage: models_test.py ROVERCOSIM SCENARIO_DIR WORK CHECK [DOMAIN]. CHECK is one of:
  modes-scm, modes-table   every shipped scenario (shortened) with that model, monolithic and
                           distributed (Fast DDS, Cyclone DDS, mixed in turn): summary.json equal
                           but for timing and mode, timeseries.csv byte for byte
  table-reproduces-wr      a table written by `wheel --table-out` and run back through the table
                           model reproduces the Wong–Reece run of slope-climb-case2 (eta within
                           2 N, slip within 1 point)
  scm-multipass            a straight scm run: the rear wheels run in the front wheels' ruts (less
                           sinkage into the soil they meet) and drawbar pull rises pass by pass
                           (front < rear), as in the Wong–Reece run; the sizes are printed
  scm-save-load            a run over a saved field differs from one over fresh soil, and two runs
                           from the same saved field are equal (and save equal fields)
  bad-input                bad terrain input exits 2 naming the key, or the file, line and column
Each check prints what it measured and exits non-zero on failure.
"""
import json
import os
import shutil
import subprocess
import sys

EXE, SCEN, WORK, CHECK = sys.argv[1:5]
DOMAIN = int(sys.argv[5]) if len(sys.argv) > 5 else 0
# Keys of summary.json that differ between two runs of the same trajectory.
RUN_KEYS = {"wall_time_s", "steps_per_s", "run_id", "mode", "dds", "rejoins", "shared_silence_max_s", "ready_s"}


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def load(name):
    with open(os.path.join(SCEN, name + ".json")) as f:
        return json.load(f)


def write(name, scenario):
    path = os.path.join(WORK, name + ".json")
    with open(path, "w") as f:
        json.dump(scenario, f, indent=1)
    return path


def run(path, out, *extra, expect=0):
    if os.path.exists(out):
        shutil.rmtree(out)
    p = subprocess.run([EXE, "run", path, "--out", out, *extra], capture_output=True, text=True, timeout=300)
    if expect is not None and p.returncode != expect:
        fail(f"{' '.join(['run', path, *extra])}: exit {p.returncode}, expected {expect}:\n{p.stderr[-3000:]}")
    return p


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def wheel_table(path, soil, slips="-1:1:0.05", loads="25:700:25", passes="3"):
    p = subprocess.run([EXE, "wheel", "--soil", soil, "--slip", slips, "--load", loads, "--passes", passes,
                        "--table-out", path], capture_output=True, text=True)
    if p.returncode != 0:
        fail("wheel --table-out: " + p.stderr)


def shortened(name, model, table=None):
    sc = load(name)
    sc["duration_s"] = min(sc.get("duration_s", 10.0), 2.5)
    sc["settle_s"] = min(sc.get("settle_s", 1.0), 1.0)
    sc["steady_state"] = {"start_s": 1.5, "end_s": sc["duration_s"]}
    sc["terrain"] = {"model": model}
    if table:
        sc["terrain"]["table"] = {"file": table}
    # The schedules and the optimal controller of the shipped scenarios stay as they are.
    return sc


def check_modes(model):
    tables = {}
    names = sorted(f[:-5] for f in os.listdir(SCEN) if f.endswith(".json"))
    vendors = ["fastdds", "cyclonedds", "mixed"]
    for i, name in enumerate(names):
        table = None
        if model == "table":
            soil = load(name).get("soil", {}).get("builtin", "A")
            if soil not in tables:
                tables[soil] = os.path.join(WORK, f"table-{soil}.csv")
                wheel_table(tables[soil], soil, slips="-1:1:0.1", loads="25:700:50")
            table = tables[soil]
        path = write(f"{name}-{model}", shortened(name, model, table))
        mono, dist = os.path.join(WORK, name + "-mono"), os.path.join(WORK, name + "-dist")
        dds = vendors[i % len(vendors)]
        run(path, mono, "--mode", "monolithic")
        run(path, dist, "--mode", "distributed", "--dds", dds, "--domain", str(DOMAIN))
        a, b = summary(mono), summary(dist)
        keys = sorted(k for k in set(a) | set(b) if k not in RUN_KEYS and a.get(k) != b.get(k))
        if keys:
            fail(f"{name} ({model}, {dds}): summary.json differs in {keys}")
        with open(os.path.join(mono, "timeseries.csv"), "rb") as f1, open(os.path.join(dist, "timeseries.csv"), "rb") as f2:
            if f1.read() != f2.read():
                fail(f"{name} ({model}, {dds}): timeseries.csv differs")
        if a["terrain"]["model"] != model:
            fail(f"{name}: summary.json says terrain model {a['terrain']['model']}")
        print(f"{name}: {model}, monolithic = distributed ({dds}); eta {a['nfd_N']:.1f} N, slip {100 * a['mean_slip']:.1f} %")


def check_table_reproduces_wr():
    table = os.path.join(WORK, "case2.csv")
    wheel_table(table, "table2-case2")
    wr = load("slope-climb-case2")
    tab = dict(wr, name="slope-climb-case2-table", terrain={"model": "table", "table": {"file": table}})
    a_out, b_out = os.path.join(WORK, "wr"), os.path.join(WORK, "table")
    run(write("wr", wr), a_out, "--mode", "monolithic")
    run(write("table", tab), b_out, "--mode", "monolithic")
    a, b = summary(a_out), summary(b_out)
    d_eta, d_slip = b["nfd_N"] - a["nfd_N"], 100 * (b["mean_slip"] - a["mean_slip"])
    print(f"slope-climb-case2: wong-reece eta {a['nfd_N']:.2f} N slip {100 * a['mean_slip']:.2f} %; "
          f"table eta {b['nfd_N']:.2f} N slip {100 * b['mean_slip']:.2f} % (difference {d_eta:+.2f} N, {d_slip:+.2f} pt)")
    if abs(d_eta) > 2.0 or abs(d_slip) > 1.0:
        fail("the table model does not reproduce the Wong-Reece run within 2 N of eta and 1 point of slip")


def straight(model):
    return {"name": f"straight-{model}", "duration_s": 16, "slope_deg": 0, "soil": {"builtin": "A"},
            "terrain": {"model": model}, "steady_state": {"start_s": 12, "end_s": 16}}


def check_scm_multipass():
    res = {}
    for model in ("scm", "wong-reece"):
        out = os.path.join(WORK, model)
        run(write(model, straight(model)), out, "--mode", "monolithic")
        res[model] = summary(out)
    for model, s in res.items():
        z, fd = s["wheel_sinkage_m"], s["wheel_drawbar_pull_N"]
        print(f"{model}: sinkage FL/ML/RL {1000 * z[0]:.1f} / {1000 * z[2]:.1f} / {1000 * z[4]:.1f} mm, drawbar pull "
              f"{fd[0]:.1f} / {fd[2]:.1f} / {fd[4]:.1f} N, passes seen {s['wheel_max_passes']}")
    z, fd = res["scm"]["wheel_sinkage_m"], res["scm"]["wheel_drawbar_pull_N"]
    if not z[4] < z[0] or not z[5] < z[1]:
        fail("scm: the rear wheels sink as much as the front wheels: no rut")
    if not fd[4] > fd[0]:
        fail("scm: drawbar pull does not rise from the front (first pass) to the rear wheels")
    # The wheels carry different loads, so the per-wheel pulls of a rover mix load and pass; the
    # pass effect at equal load is compared with the Wong–Reece model in terrain/tests
    # (ScmModel.ASecondWheelInTheRutSinksLessAndPullsMoreAsInWongReece).


def check_scm_save_load():
    state = os.path.join(WORK, "field.scm")
    first = dict(straight("scm"), duration_s=6, steady_state={"start_s": 4, "end_s": 6})
    first["terrain"]["scm"] = {"save_state": state}
    run(write("first", first), os.path.join(WORK, "first"), "--mode", "monolithic")
    if not os.path.getsize(state):
        fail("no soil state saved")
    again = dict(straight("scm"), duration_s=6, steady_state={"start_s": 4, "end_s": 6})
    fresh = run(write("fresh", again), os.path.join(WORK, "fresh"), "--mode", "monolithic")
    loaded = json.loads(json.dumps(again))
    loaded["terrain"]["scm"] = {"load_state": state, "save_state": os.path.join(WORK, "after-1.scm")}
    run(write("loaded", loaded), os.path.join(WORK, "loaded-1"), "--mode", "monolithic")
    loaded["terrain"]["scm"]["save_state"] = os.path.join(WORK, "after-2.scm")
    run(write("loaded", loaded), os.path.join(WORK, "loaded-2"), "--mode", "distributed", "--domain", str(DOMAIN))
    a, b, f = (summary(os.path.join(WORK, d)) for d in ("loaded-1", "loaded-2", "fresh"))
    print(f"over fresh soil: sinkage FL {1000 * f['wheel_sinkage_m'][0]:.2f} mm, eta {f['nfd_N']:.2f} N; over the saved "
          f"field: {1000 * a['wheel_sinkage_m'][0]:.2f} mm, {a['nfd_N']:.2f} N")
    if a["wheel_sinkage_m"] == f["wheel_sinkage_m"]:
        fail("a run over the saved field equals one over fresh soil")
    keys = sorted(k for k in set(a) | set(b) if k not in RUN_KEYS | {"terrain"} and a.get(k) != b.get(k))
    if keys:
        fail(f"two runs from the same saved field differ in {keys}")
    # The terrain block says which field was loaded and where it went (only that differs).
    for s, saved in ((a, "after-1.scm"), (b, "after-2.scm")):
        scm = s["terrain"]["scm"]
        if scm["load_state"] != state or scm["save_state"] != os.path.join(WORK, saved):
            fail(f"summary.json terrain.scm {scm} does not name the loaded and the saved field")
    with open(os.path.join(WORK, "after-1.scm"), "rb") as x, open(os.path.join(WORK, "after-2.scm"), "rb") as y:
        if x.read() != y.read():
            fail("two runs from the same saved field saved different fields")


def check_bad_input():
    good = os.path.join(WORK, "good.csv")
    wheel_table(good, "A", slips="0.2,0.5", loads="100:300:100", passes="1")
    with open(good) as f:
        lines = f.read().splitlines()
    header = next(i for i, l in enumerate(lines) if not l.startswith("#"))

    def table_case(tag, edit):
        rows = list(lines)
        edit(rows)
        path = os.path.join(WORK, tag + ".csv")
        with open(path, "w") as f:
            f.write("\n".join(rows) + "\n")
        sc = dict(load("flat-settle"), terrain={"model": "table", "table": {"file": path}})
        return write(tag, sc), path

    cases = []
    cases.append(("unknown model", write("unknown", dict(load("flat-settle"), terrain={"model": "granular"})),
                  ["scenario.terrain.model", "granular"]))
    cases.append(("grid spacing", write("spacing", dict(load("flat-settle"), terrain={"model": "scm", "scm": {"grid_spacing_m": 0.5}})),
                  ["scenario.terrain.scm.grid_spacing_m", "0.5"]))
    path, csv = table_case("missing", lambda r: r.__setitem__(header, r[header].replace(",driving_torque_Nm", "")))
    cases.append(("missing column", path, [f"{csv}:{header + 1}:1", "driving_torque_Nm"]))

    def nan(r):
        cells = r[header + 2].split(",")
        cells[3] = "nan"
        r[header + 2] = ",".join(cells)
    path, csv = table_case("nan", nan)
    col = len(",".join(lines[header + 2].split(",")[:3])) + 2
    cases.append(("NaN", path, [f"{csv}:{header + 3}:{col}", "sinkage_m"]))

    def mono(r):  # the second load of the first curve sinks less than the first
        a, b = r[header + 1].split(","), r[header + 2].split(",")
        a[3], b[3] = b[3], a[3]
        r[header + 1], r[header + 2] = ",".join(a), ",".join(b)
    path, csv = table_case("monotone", mono)
    cases.append(("non-monotone sinkage", path, [csv, "non-monotone sinkage in load"]))
    path, csv = table_case("few", lambda r: r.__delitem__(slice(header + 2, len(r))))
    cases.append(("too few rows", path, [csv, "too few rows"]))
    missing_file = write("nofile", dict(load("flat-settle"), terrain={"model": "table", "table": {"file": "no-such.csv"}}))
    cases.append(("missing table file", missing_file, ["scenario.terrain.table.file", "no-such.csv"]))
    cases.append(("missing soil state", write("nostate", dict(load("flat-settle"), terrain={
        "model": "scm", "scm": {"load_state": "no-such.scm"}})), ["scenario.terrain.scm.load_state", "no-such.scm"]))
    cases.append(("no folder for the soil state", write("nofolder", dict(load("flat-settle"), terrain={
        "model": "scm", "scm": {"save_state": "no-such-dir/field.scm"}})), ["scenario.terrain.scm.save_state", "no-such-dir"]))
    for what, path, needles in cases:
        p = subprocess.run([EXE, "run", path, "--mode", "monolithic", "--out", os.path.join(WORK, "bad")],
                           capture_output=True, text=True)
        if p.returncode != 2:
            fail(f"{what}: exit {p.returncode}, expected 2: {p.stderr}")
        for n in needles:
            if n not in p.stderr:
                fail(f"{what}: the message lacks '{n}': {p.stderr}")
        print(f"{what}: exit 2: {p.stderr.strip()}")


def main():
    if os.path.exists(WORK):
        shutil.rmtree(WORK)
    os.makedirs(WORK)
    checks = {"modes-scm": lambda: check_modes("scm"), "modes-table": lambda: check_modes("table"),
              "table-reproduces-wr": check_table_reproduces_wr, "scm-multipass": check_scm_multipass,
              "scm-save-load": check_scm_save_load, "bad-input": check_bad_input}
    if CHECK not in checks:
        fail(f"unknown check {CHECK}, allowed: {', '.join(checks)}")
    checks[CHECK]()
    print("ok")


if __name__ == "__main__":
    main()
