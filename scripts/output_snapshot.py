#!/usr/bin/env python3
"""Records what a build of rovercosim outputs for the shipped scenarios, and compares two records.

A change that should not move results (a refactoring, a speed-up) is checked with it: record
with the build before the change, record with the build after it, compare. summary.json must be
equal but for the fields that measure time or name the run; timeseries.csv byte for byte.

  scripts/output_snapshot.py record --exe OLD/rovercosim --out /tmp/before
  scripts/output_snapshot.py record --exe build/services/rovercosim --out /tmp/after
  scripts/output_snapshot.py compare /tmp/before /tmp/after

record runs every scenario of scenarios/ and scenarios/study/ (the study suite) in each mode
(--modes, default monolithic and distributed) and keeps summary.json and timeseries.csv of
each run under OUT/MODE/NAME/. compare exits 0 when every file pair matches, 1 otherwise, and
names every difference (the first differing line of a CSV, the differing keys of a summary).
"""
import argparse
import concurrent.futures
import filecmp
import json
import pathlib
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Keys of summary.json that measure wall-clock time or name one run: they differ between any
# two runs of the same build.
TIMING_KEYS = {"wall_time_s", "steps_per_s", "run_id", "shared_silence_max_s", "ready_s", "rejoins"}
KEPT_FILES = ("summary.json", "timeseries.csv")


def scenarios():
    files = sorted((ROOT / "scenarios").glob("*.json")) + sorted((ROOT / "scenarios" / "study").glob("*.json"))
    return [f for f in files if f.name != "paper.json"]


def record_one(exe, scenario, mode, dds, out_dir):
    run_dir = out_dir / mode / scenario.stem
    if run_dir.exists():
        shutil.rmtree(run_dir)
    cmd = [str(exe), "run", str(scenario), "--mode", mode, "--out", str(run_dir)]
    if mode == "distributed":
        cmd += ["--dds", dds]
    start = time.monotonic()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=900)
    for child in run_dir.iterdir() if run_dir.exists() else []:
        if child.name not in KEPT_FILES:  # recordings and plots: large, and not compared
            shutil.rmtree(child) if child.is_dir() else child.unlink()
    (run_dir / "exit_code.txt").write_text(f"{proc.returncode}\n")
    return scenario.stem, mode, proc.returncode, time.monotonic() - start, proc.stdout[-2000:]


def record(args):
    exe = pathlib.Path(args.exe).resolve()
    if not exe.is_file():
        sys.exit(f"--exe {args.exe}: no such file")
    modes = [m for m in args.modes.split(",") if m]
    for m in modes:
        if m not in ("monolithic", "distributed"):
            sys.exit(f"--modes: '{m}' is not monolithic or distributed")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = [(s, m) for m in modes for s in scenarios()]
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(record_one, exe, s, m, args.dds, out) for s, m in jobs]
        for i, fut in enumerate(concurrent.futures.as_completed(futures), 1):
            name, mode, code, seconds, log = fut.result()
            print(f"[{i}/{len(jobs)}] {mode} {name}: exit {code} ({seconds:.0f} s)", flush=True)
            if code != 0:
                failed += 1
                print(log, file=sys.stderr)
    print(f"recorded {len(jobs)} runs into {out} ({failed} did not complete)")
    return 0


def load_summary(path):
    j = json.loads(path.read_text())
    return {k: v for k, v in j.items() if k not in TIMING_KEYS}


def first_difference(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        for n, (la, lb) in enumerate(zip(fa, fb), 1):
            if la != lb:
                return f"line {n} differs"
        return "one file is longer"


def compare(args):
    a_root, b_root = pathlib.Path(args.a), pathlib.Path(args.b)
    runs = sorted(p.relative_to(a_root) for p in a_root.glob("*/*") if p.is_dir())
    if not runs:
        sys.exit(f"{a_root}: no recorded runs")
    problems = []
    files = 0
    for run in runs:
        for name in KEPT_FILES + ("exit_code.txt",):
            fa, fb = a_root / run / name, b_root / run / name
            if not fa.exists() and not fb.exists():
                continue
            files += 1
            if not fa.exists() or not fb.exists():
                problems.append(f"{run}/{name}: only in {'B' if fb.exists() else 'A'}")
            elif name == "summary.json":
                sa, sb = load_summary(fa), load_summary(fb)
                keys = sorted(k for k in set(sa) | set(sb) if sa.get(k) != sb.get(k))
                if keys:
                    problems.append(f"{run}/summary.json: keys differ: {', '.join(keys)}")
            elif not filecmp.cmp(fa, fb, shallow=False):
                problems.append(f"{run}/{name}: {first_difference(fa, fb)}")
    extra = sorted(p.relative_to(b_root) for p in b_root.glob("*/*") if p.is_dir() and p.relative_to(b_root) not in runs)
    problems += [f"{run}: only in B" for run in extra]
    for p in problems:
        print(p)
    print(f"compared {files} files of {len(runs)} runs: " + ("identical" if not problems else f"{len(problems)} differences")
          + f" (summary.json without {', '.join(sorted(TIMING_KEYS))})")
    return 1 if problems else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("record", help="run the shipped scenarios with one build")
    r.add_argument("--exe", required=True, help="the rovercosim executable")
    r.add_argument("--out", required=True, help="folder for the record")
    r.add_argument("--modes", default="monolithic,distributed", help="comma-separated: monolithic, distributed")
    r.add_argument("--dds", default="fastdds", help="vendor of the distributed runs (fastdds, cyclonedds, mixed)")
    r.add_argument("--jobs", type=int, default=2, help="runs at a time")
    c = sub.add_parser("compare", help="compare two records")
    c.add_argument("a")
    c.add_argument("b")
    args = parser.parse_args()
    return record(args) if args.command == "record" else compare(args)


if __name__ == "__main__":
    sys.exit(main())
