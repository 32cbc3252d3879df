#!/usr/bin/env python3
"""Progress on the terminal (issue 15): `run` (monolithic and distributed), `sweep` and
`reproduce` redraw one status line in place when stderr is a terminal (a pseudo-terminal here)
and print none of it into a pipe.

  run    steps, simulated time, real-time factor, ETA, eta and slip rounded for people
         (eta 160.7 N, mean slip 74.6 %), redrawn with carriage returns; the final report follows
  pipe   the same run with stderr into a pipe: no carriage return, no status line, the report
  pool   sweep and reproduce --quick: "N / M done" redrawn between the permanent job lines
Usage: progress_test.py ROVERCOSIM SCENARIOS_DIR DOMAIN
"""
import os
import pty
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time

from cli_checks import verdict

EXE, SCEN, DOMAIN = sys.argv[1], sys.argv[2], int(sys.argv[3])
WORK = tempfile.mkdtemp(prefix="rovercosim-progress-")
failures = []
# slope-climb-case2 cut to 2 s (real time in the run checks: long enough for several redraws).
SHORT = ["--set", "duration_s=2", "--set", "settle_s=0.5", "--set", "steady_state.start_s=1",
         "--set", "steady_state.end_s=2"]


def fail(what):
    failures.append(what)
    print("FAIL: " + what, flush=True)


def under_pty(args, timeout=240):
    """Runs EXE args with stdin, stdout and stderr on a pseudo-terminal; (exit code, output)."""
    master, slave = pty.openpty()
    env = dict(os.environ, TERM="xterm")
    p = subprocess.Popen([EXE, *args], stdin=slave, stdout=slave, stderr=slave, env=env, close_fds=True)
    os.close(slave)
    out = b""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ready, _, _ = select.select([master], [], [], 0.5)
        if not ready:
            if p.poll() is not None:
                break
            continue
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        out += chunk
    try:
        code = p.wait(timeout=max(1.0, deadline - time.monotonic()))
    except subprocess.TimeoutExpired:
        p.kill()
        code = p.wait()
        fail(f"{args[0]} under a pty: still running after {timeout} s")
    os.close(master)
    return code, out.decode("utf-8", "replace")


def frames(text):
    """The states the status line went through: the pieces between carriage returns."""
    return [f.replace("\x1b[K", "").strip() for f in re.split(r"[\r\n]", text) if f.strip()]


RUN_LINE = re.compile(r"run (\S+): (\d+\.\d) / (\d+\.\d) s \((\d+) %\), step (\d+) / (\d+)"
                      r"(, (\d+(\.\d)?)x real time)?(, ETA ([^,]+))?(, eta (\d+\.\d) N, mean slip (-?\d+\.\d) %)?$")


def check_run_progress(name, args):
    code, out = under_pty(args)
    if code != 0:
        fail(f"{name}: exit {code}\n{out[-2000:]}")
        return
    lines = [m for m in (RUN_LINE.match(f) for f in frames(out)) if m]
    if len(lines) < 3:
        fail(f"{name}: {len(lines)} status lines under a pty, expected several:\n{out[-2000:]}")
        return
    if out.count("\r") < 3:
        fail(f"{name}: the status line is not redrawn in place (carriage returns: {out.count(chr(13))})")
    steps = [int(m.group(5)) for m in lines]
    if steps != sorted(steps) or steps[-1] != int(lines[-1].group(6)):
        fail(f"{name}: steps should rise to the total: {steps}")
    if not any(m.group(11) for m in lines):
        fail(f"{name}: no ETA in any status line")
    if not any(m.group(7) for m in lines):
        fail(f"{name}: no real-time factor in any status line")
    last = lines[-1]
    if not last.group(13) or float(last.group(13)) <= 0.0:
        fail(f"{name}: the last status line has no eta: {last.group(0)}")
    if not re.search(r"steady state [\d.]+-[\d.]+ s: eta \d+\.\d N, mean slip -?\d+\.\d %", out):
        fail(f"{name}: the final report is missing:\n{out[-1500:]}")
    print(f"ok: {name}: {len(lines)} status lines, last: {last.group(0)}", flush=True)


def check_pipe():
    out = os.path.join(WORK, "pipe")
    p = subprocess.run([EXE, "run", os.path.join(SCEN, "slope-climb-case2.json"), *SHORT, "--mode", "monolithic",
                        "--realtime", "--out", out],
                       capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    if p.returncode != 0:
        fail(f"pipe: exit {p.returncode}: {p.stderr[-1500:]}")
    if "\r" in p.stderr or "real time" in p.stderr or "\x1b[" in p.stderr:
        fail("pipe: status line written into a pipe:\n" + p.stderr[-1500:])
    if "steady state" not in p.stderr:
        fail("pipe: no final report:\n" + p.stderr[-1500:])
    print("ok: pipe: report only", flush=True)


def check_pool(name, args, label):
    code, out = under_pty(args)
    if code != 0:
        fail(f"{name}: exit {code}\n{out[-2000:]}")
        return
    status = [f for f in frames(out) if re.match(re.escape(label) + r": \d+ / \d+ done, ", f)]
    jobs = [f for f in frames(out) if re.match(r"\w+: \[\d+/\d+\] ", f)]
    if len(status) < 2 or not jobs:
        fail(f"{name}: status lines {len(status)}, job lines {len(jobs)}:\n{out[-2000:]}")
        return
    total = int(re.match(re.escape(label) + r": \d+ / (\d+)", status[-1]).group(1))
    if not status[-1].startswith(f"{label}: {total} / {total} done"):
        fail(f"{name}: the last status line is not complete: {status[-1]}")
    if not any("ETA ~" in s for s in status) and total > 1:
        fail(f"{name}: no ETA in any status line")
    print(f"ok: {name}: {len(status)} status lines, {len(jobs)} job lines, last: {status[-1]}", flush=True)


def main():
    try:
        climb = [os.path.join(SCEN, "slope-climb-case2.json")] + SHORT
        check_run_progress("run monolithic", ["run", *climb, "--mode", "monolithic", "--realtime",
                                              "--out", os.path.join(WORK, "mono")])
        check_run_progress("run distributed", ["run", *climb, "--domain", str(DOMAIN), "--dds", "cyclonedds",
                                               "--out", os.path.join(WORK, "dist")])
        check_pipe()
        check_pool("sweep", ["sweep", os.path.join(SCEN, "slope-climb-case2.json"), "--param", "slope_deg",
                             "--values", "4,8,12", "--out", os.path.join(WORK, "sweep")],
                   "sweep slope-climb-case2")
        check_pool("reproduce", ["reproduce", "--quick", "--no-plots", "--suite", os.path.join(SCEN, "study"),
                                 "--out", os.path.join(WORK, "reproduce")], "reproduce")
    finally:
        shutil.rmtree(WORK, ignore_errors=True)
    return verdict(failures, "{n} failure(s)", "all progress checks passed")


if __name__ == "__main__":
    sys.exit(main())
