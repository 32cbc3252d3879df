#!/usr/bin/env python3
"""The README names what the repository holds.

  check_readme.py SOURCE_ROOT

Checks that the README's table of shipped scenarios (under "## Scenarios") lists exactly the
files scenarios/*.json, and that its layout table (under "## Layout") names every top-level
folder of the repository. Exits 1 and names every difference.
"""
import argparse
import pathlib
import re
import subprocess
import sys

from verdict import verdict


def section(text, title):
    """The text of the README section `## title`, up to the next `## `."""
    m = re.search(rf"^## {re.escape(title)}\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    return m.group(1) if m else None


def top_folders(root):
    """The top-level folders of the repository: the tracked ones where git knows the tree (so a
    run's out/ or a build folder does not count), else every folder not hidden or a build."""
    try:
        files = subprocess.run(["git", "-C", str(root), "ls-files"], capture_output=True, text=True,
                               check=True).stdout.split()
        tracked = {f.split("/")[0] for f in files if "/" in f}
        if tracked:
            return {t for t in tracked if not t.startswith(".")}
    except (OSError, subprocess.CalledProcessError):
        pass
    return {p.name for p in root.iterdir()
            if p.is_dir() and not p.name.startswith(".") and not p.name.startswith("build") and p.name != "out"}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    text = (root / "README.md").read_text(encoding="utf-8")
    problems = []

    scenarios = section(text, "Scenarios")
    if scenarios is None:
        problems.append('README.md: no "## Scenarios" section')
    else:
        listed = set(re.findall(r"^\| `([^`/]+\.json)` \|", scenarios, re.M))
        shipped = {p.name for p in (root / "scenarios").glob("*.json")}
        problems += [f"README.md, Scenarios: {n} is not in scenarios/" for n in sorted(listed - shipped)]
        problems += [f"README.md, Scenarios: scenarios/{n} is not listed" for n in sorted(shipped - listed)]

    layout = section(text, "Layout")
    if layout is None:
        problems.append('README.md: no "## Layout" section')
    else:
        named = set(re.findall(r"`([A-Za-z0-9_.-]+)/", layout))
        folders = top_folders(root)
        problems += [f"README.md, Layout: the folder {n}/ is not named" for n in sorted(folders - named)]

    return verdict(problems, "readme: {n} differences", "readme: scenario list and layout table up to date")


if __name__ == "__main__":
    sys.exit(main())
