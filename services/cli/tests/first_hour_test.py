#!/usr/bin/env python3
"""A new user's first hour (issue: no silent zeros, runs that explain themselves).

Checks, each against the real executable:
  windows   steady windows must measure something (inside the run, not across an input change),
            exit 2 naming steady_state otherwise; torque-step reports one window per torque level
  sweep     a sweep of the torque-step torque gives different rows; a bad value leaves no folders
  set       run --set KEY=VALUE (repeatable, validated like sweep --param)
  out       --out unwritable -> exit 2 naming --out
  result    result.json holds the coordinator's verdict only, no results filled with zeros
  waiting   a node on a domain without a coordinator says, every few seconds, that it waits
  ctrl-c    Ctrl-C is an interruption by the user (step reached, time taken), monolithic and
            distributed; the domain lock file is removed, stale ones are recovered
Usage: first_hour_test.py ROVERCOSIM SCENARIOS_DIR DOMAIN_A DOMAIN_B
"""
import fcntl
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from cli_checks import verdict

EXE, SCEN = sys.argv[1], sys.argv[2]
DOMAIN_A, DOMAIN_B = int(sys.argv[3]), int(sys.argv[4])
WORK = tempfile.mkdtemp(prefix="rovercosim-first-hour-")
failures = []


def fail(what):
    failures.append(what)
    print("FAIL: " + what, flush=True)


def run(*args, timeout=300):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)


def write(name, scenario):
    path = os.path.join(WORK, name + ".json")
    with open(path, "w") as f:
        json.dump(scenario, f, indent=1)
    return path


def load(name):
    with open(os.path.join(SCEN, name + ".json")) as f:
        return json.load(f)


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def expect_usage(what, p, *needles):
    if p.returncode != 2:
        fail(f"{what}: exit {p.returncode}, expected 2; stderr: {p.stderr.strip()[-400:]}")
    for n in needles:
        if n not in p.stderr:
            fail(f"{what}: stderr does not name {n!r}: {p.stderr.strip()[-400:]}")


def short_torque_step(duration=3.0, **steady):
    """torque-step, steps at 1 s and 2 s, settled by 0.5 s."""
    sc = load("torque-step")
    sc["duration_s"] = duration
    sc["settle_s"] = 0.5
    sc["controller"]["schedule"] = [{"time_s": 0, "torque_Nm": 0}, {"time_s": 1.0, "torque_Nm": 20},
                                    {"time_s": 2.0, "torque_Nm": 50}]
    sc["steady_state"] = steady
    return sc


def check_windows():
    out = os.path.join(WORK, "win")
    bad = {
        "past the end": ({"start_s": 2.5, "end_s": 3.5}, "steady_state.end_s"),
        "before the last input change": ({"start_s": 1.5, "end_s": 3.0}, "steady_state.start_s"),
        "window across a change": ({"start_s": 2.2, "end_s": 3.0,
                                    "windows": [{"name": "T0", "start_s": 0.6, "end_s": 1.4}]},
                                   "steady_state.windows[0]"),
        "shorter than a step": ({"start_s": 2.5, "end_s": 2.5004}, "steady_state"),
        "empty": ({"start_s": 2.8, "end_s": 2.8}, "steady_state"),
    }
    for what, (steady, key) in bad.items():
        p = run("run", write("bad-window", short_torque_step(**steady)), "--mode", "monolithic", "--out", out)
        expect_usage("window " + what, p, key)
    # Said otherwise on purpose: a transient window is accepted.
    p = run("run", write("transient", short_torque_step(start_s=0.6, end_s=3.0, inputs_may_change=True)),
            "--mode", "monolithic", "--out", out)
    if p.returncode != 0:
        fail("inputs_may_change = true: exit %d: %s" % (p.returncode, p.stderr[-300:]))
    # No window given: the default starts after the last input change.
    p = run("run", write("default-window", short_torque_step()), "--mode", "monolithic", "--out", out)
    if p.returncode != 0 or summary(out)["steady_state"]["start_s"] < 2.0:
        fail("default window with a schedule: exit %d, window %s" % (p.returncode, summary(out).get("steady_state")))
    # The shipped torque-step: one window per torque level, each with its own numbers.
    p = run("run", os.path.join(SCEN, "torque-step.json"), "--mode", "monolithic", "--no-csv", "--out", out)
    s = summary(out)
    names = [w["name"] for w in s.get("windows", [])]
    etas = [s["nfd_N"]] + [w.get("nfd_N") for w in s.get("windows", [])]
    if p.returncode != 0 or names != ["T0", "T20"] or len(set(etas)) != 3 or None in etas:
        fail(f"torque-step windows: exit {p.returncode}, windows {names}, eta {etas}")
    for w in ["T0", "T20"]:
        if ("window " + w) not in p.stderr:
            fail(f"run does not print window {w}: {p.stderr[-300:]}")
    t = run("telemetry", "summary", os.path.join(out, "telemetry.mcap"))
    if t.returncode != 0 or "window T0" not in t.stdout or "window T20" not in t.stdout:
        fail("telemetry summary does not list the recorded windows: " + t.stdout[-300:])
    printed = re.findall(r"eta (-?[0-9.]+) N", p.stderr)
    if len(printed) != 3 or any(len(v.split(".")[-1]) != 1 for v in printed):
        fail("run does not print eta to 0.1 N per window: " + p.stderr[-300:])


def check_sweep():
    # The main window starts 1.5 s after the last change: the T20 level's transient has died out
    # there to the printed precision (0.5 s after it, slip still differed by 0.1 %).
    scen = write("sweep", short_torque_step(duration=4.0, start_s=3.5, end_s=4.0,
                                            windows=[{"name": "T20", "start_s": 1.5, "end_s": 2.0}]))
    out = os.path.join(WORK, "sweep")
    p = run("sweep", scen, "--param", "controller.schedule.1.torque_Nm", "--values", "10,30", "--out", out)
    if p.returncode != 0:
        fail("sweep: exit %d: %s" % (p.returncode, p.stderr[-300:]))
        return
    with open(os.path.join(out, "sweep.csv")) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    header = rows[0]
    col = header.index("T20.nfd_N") if "T20.nfd_N" in header else None
    if col is None or rows[1][col] == rows[2][col]:
        fail(f"sweep of the T20 torque: rows do not differ in the T20 window: {header} {rows[1:]}")
    if "every value gives the same main-window results" not in p.stderr:
        fail("sweep does not say that the main window did not change: " + p.stderr[-300:])
    bad = os.path.join(WORK, "sweep-bad")
    p = run("sweep", scen, "--param", "steady_state.end_s", "--values", "3,4", "--out", bad)
    expect_usage("sweep with a bad value", p, "--param", "steady_state.end_s")
    if os.path.exists(bad) and os.listdir(bad):
        fail("sweep with a bad value left folders: %s" % os.listdir(bad))


def check_set():
    out = os.path.join(WORK, "set")
    scen = os.path.join(SCEN, "slope-climb-case2.json")
    p = run("run", scen, "--mode", "monolithic", "--no-csv", "--out", out, "--set", "duration_s=1.2",
            "--set", "settle_s=0.3", "--set", 'steady_state={"start_s": 0.6, "end_s": 1.2}', "--set", "dt_s=0.002")
    s = summary(out) if p.returncode == 0 else {}
    if p.returncode != 0 or s.get("steps") != 600 or abs(s.get("dt_s", 0) - 0.002) > 1e-12:
        fail("run --set: exit %d, steps %s, dt %s: %s" % (p.returncode, s.get("steps"), s.get("dt_s"), p.stderr[-300:]))
    expect_usage("--set unknown key", run("run", scen, "--mode", "monolithic", "--out", out, "--set", "rover.bogus=1"),
                 "--set", "rover.bogus")
    expect_usage("--set out of range", run("run", scen, "--mode", "monolithic", "--out", out, "--set", "dt_s=1"),
                 "--set", "dt_s")
    expect_usage("--set without =", run("run", scen, "--mode", "monolithic", "--out", out, "--set", "dt_s"), "--set")


def check_out():
    scen = os.path.join(SCEN, "slope-climb-case2.json")
    expect_usage("--out unwritable", run("run", scen, "--mode", "monolithic", "--out", "/proc/nope"), "--out")
    expect_usage("--out unwritable, distributed", run("run", scen, "--out", "/proc/nope"), "--out")


def short_slope(duration):
    sc = load("slope-climb-case2")
    sc.update({"duration_s": duration, "settle_s": 0.3, "steady_state": {"start_s": 0.5, "end_s": duration}})
    return write("slope-%g" % duration, sc)


def check_result():
    out = os.path.join(WORK, "result")
    p = run("run", short_slope(1.0), "--domain", str(DOMAIN_A), "--out", out, timeout=180)
    if p.returncode != 0:
        fail("distributed run: exit %d: %s" % (p.returncode, p.stderr[-500:]))
        return
    with open(os.path.join(out, "result.json")) as f:
        r = json.load(f)
    results = {"nfd_N", "mean_slip", "drawbar_pull_N", "wheel_normal_forces_N", "steady_state", "bogie_torque_Nm"}
    if results & set(r):
        fail("result.json holds results: %s" % sorted(results & set(r)))
    if r.get("status") != "completed" or r.get("steps") != 1000 or not r.get("wall_time_s", 0) > 0:
        fail("result.json verdict: %s" % r)
    if summary(out).get("nfd_N", 0) == 0:
        fail("summary.json lacks the results")


def wait_for(predicate, limit_s):
    end = time.monotonic() + limit_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.1)
    return False


def check_waiting():
    log = os.path.join(WORK, "lonely-node.log")
    with open(log, "w") as err:
        node = subprocess.Popen([EXE, "node", "--role", "plant", "--domain", str(DOMAIN_B)], stderr=err,
                                stdin=subprocess.DEVNULL)
    try:
        said = wait_for(lambda: "still no run configuration" in open(log).read(), 15)
    finally:
        node.send_signal(signal.SIGINT)
        code = node.wait(timeout=20)
    text = open(log).read()
    if not said or f"DDS domain {DOMAIN_B}" not in text or "plant: started" not in text:
        fail("a node without a coordinator does not say it waits: " + text[-400:])
    if code != 1 or "interrupted by the user (SIGINT, Ctrl-C)" not in text:
        fail(f"a waiting node on Ctrl-C: exit {code}: " + text[-300:])
    # A coordinator without nodes says whom it waits for, then gives up naming them.
    p = run("node", "--role", "coordinator", "--domain", str(DOMAIN_B), "--ready-timeout", "6",
            "--scenario", os.path.join(SCEN, "slope-climb-case2.json"), "--out", os.path.join(WORK, "lonely"), timeout=60)
    if p.returncode != 1 or "waiting 5 s for plant (never heard on this domain)" not in p.stderr \
            or "not ready after" not in p.stderr:
        fail(f"a coordinator without nodes: exit {p.returncode}: " + p.stderr[-400:])


def free_auto_id():
    for i in range(40, 0, -1):
        if not os.path.exists(f"/tmp/rovercosim-domain-{i}.lock"):
            return i
    return None


def held(path):
    try:
        fd = os.open(path, os.O_RDWR)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return False
    except OSError:
        return True
    finally:
        os.close(fd)


def interrupt(args, out, started):
    """Starts a run, waits until `started()`, sends SIGINT (Ctrl-C) to it; (exit code, stderr)."""
    log = out + ".log"
    with open(log, "w") as err:
        p = subprocess.Popen([EXE, *args, "--out", out], stderr=err, stdin=subprocess.DEVNULL)
    if not wait_for(started, 60):
        p.kill()
        p.wait()
        fail("run did not start: " + open(log).read()[-400:])
        return None, ""
    p.send_signal(signal.SIGINT)
    return p.wait(timeout=60), open(log).read()


def check_interruption(code, text, out, what):
    s = summary(out) if os.path.exists(os.path.join(out, "summary.json")) else {}
    reason = s.get("reason", "")
    if code != 130 or s.get("status") != "interrupted" or "failed_node" in s:
        fail(f"{what} Ctrl-C: exit {code}, status {s.get('status')}, failed_node {s.get('failed_node')}")
    if not ("interrupted" in reason and "at step" in reason and " s after the start" in reason):
        fail(f"{what} Ctrl-C: reason {reason!r}")
    if not s.get("steps", 0) > 0 or "interrupted: " not in text:
        fail(f"{what} Ctrl-C: steps {s.get('steps')}, stderr: {text[-300:]}")
    if "nfd_N" in s and s["steady_state"]["samples"] == 0:
        fail(f"{what} Ctrl-C: results for a window never reached")


def check_ctrl_c():
    long_run = short_slope(120.0)
    mono = os.path.join(WORK, "ctrlc-mono")
    os.makedirs(mono)
    code, text = interrupt(["run", long_run, "--mode", "monolithic"], mono,
                           lambda: os.path.exists(os.path.join(mono, "timeseries.csv")) and
                           os.path.getsize(os.path.join(mono, "timeseries.csv")) > 1000000)
    check_interruption(code, text, mono, "monolithic")

    stale_id = free_auto_id()
    stale = f"/tmp/rovercosim-domain-{stale_id}.lock" if stale_id else None
    if stale:
        open(stale, "w").close()  # as a killed run leaves it: a file nobody holds
    lock = f"/tmp/rovercosim-domain-{DOMAIN_A}.lock"
    dist = os.path.join(WORK, "ctrlc-dist")
    os.makedirs(dist)
    code, text = interrupt(["run", long_run, "--domain", str(DOMAIN_A)], dist,
                           lambda: os.path.exists(os.path.join(dist, "timeseries.csv")) and
                           os.path.getsize(os.path.join(dist, "timeseries.csv")) > 1000000)
    check_interruption(code, text, dist, "distributed")
    if "controller failed" in text or "no reason given" in text:
        fail("distributed Ctrl-C blamed a node: " + text[-400:])
    if os.path.exists(lock):
        fail("the run's lock file stayed: " + lock)
    if stale and os.path.exists(stale) and not held(stale):
        fail("a stale lock file was not recovered: " + stale)


def main():
    checks = [check_windows, check_sweep, check_set, check_out, check_result, check_waiting, check_ctrl_c]
    try:
        for check in checks:
            print("check:", check.__name__, flush=True)
            check()
    finally:
        shutil.rmtree(WORK, ignore_errors=True)
    return verdict(failures, "{n} check(s) failed", "first hour: all checks passed")


if __name__ == "__main__":
    sys.exit(main())
