#!/usr/bin/env python3
"""The tests follow one scheme, and `ctest -L unit` runs every unit-test executable.

  check_suite.py SOURCE_ROOT

Checks, over every CMake file of the tree:
  - every GoogleTest executable registered with gtest_discover_tests has LABELS, and one label
    (CMake 3.25's gtest_discover_tests writes a list as separate words: only the first counted);
  - one whose CMake file is in a library's folder (not tests/, bench/, examples/) carries the
    label "unit", unless the line before its gtest_discover_tests says `# layout: not a unit
    test` and why;
and over the test sources (files in a tests/ folder, or named like a test): a test file is
named NAME_test.EXT (C++, shell, Python, JavaScript); NAME_tests.cpp, test_NAME.cpp and the
like are not. Exits 1 and names every problem.
"""
import argparse
import os
import re
import sys

from verdict import verdict

DISCOVER_RE = re.compile(r"gtest_discover_tests\s*\(\s*([A-Za-z0-9_]+)([^)]*)\)", re.S)
LABELS_RE = re.compile(r"\bLABELS\s+(\"[^\"]*\"|[^\s)]+)")
NOT_UNIT = "layout: not a unit test"
TOP_FOLDERS = ("tests", "bench", "examples")  # not libraries
TEST_EXT = (".cpp", ".sh", ".py", ".mjs")


def walk(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and not d.startswith("build")
                             and d != "node_modules" and d != "corpus")
        for f in sorted(filenames):
            yield os.path.join(dirpath, f)


def check_labels(root):
    problems = []
    for path in walk(root):
        if not (path.endswith("CMakeLists.txt") or path.endswith(".cmake")):
            continue
        rel = os.path.relpath(path, root).replace(os.sep, "/")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        in_library = rel.split("/")[0] not in TOP_FOLDERS and "/" in rel
        for m in DISCOVER_RE.finditer(text):
            exe, body = m.group(1), m.group(2)
            line = text.count("\n", 0, m.start()) + 1
            labels = LABELS_RE.search(body)
            if not labels:
                problems.append(f"{rel}:{line}: gtest executable {exe} has no LABELS")
                continue
            names = labels.group(1).strip('"').split(";")
            if len(names) > 1:  # CMake 3.25's GoogleTestAddTests flattens the list: only the first counts
                problems.append(f"{rel}:{line}: {exe} has LABELS {labels.group(1)}: gtest_discover_tests applies "
                                f"only the first of a list, give one")
            before = text[:m.start()].rstrip("\n").split("\n")[-1]
            if in_library and "unit" not in names and NOT_UNIT not in before:
                problems.append(f"{rel}:{line}: {exe} is a library's test without the label unit "
                                f"(or mark it '# {NOT_UNIT}: why' on the line before)")
    return problems


def check_names(root):
    problems = []
    for path in walk(root):
        rel = os.path.relpath(path, root).replace(os.sep, "/")
        name = os.path.basename(path)
        if not name.endswith(TEST_EXT) or rel.startswith("scripts/"):
            continue
        stem = name.rsplit(".", 1)[0]
        parts = stem.split("_")
        named_test = any(p.startswith("test") or p == "selftest" for p in parts)
        if named_test and not re.fullmatch(r"[a-z0-9_]+_test", stem):
            problems.append(f"{rel}: a test file is named NAME_test{os.path.splitext(name)[1]}")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root")
    args = parser.parse_args()
    problems = check_labels(args.root) + check_names(args.root)
    return verdict(problems, "tests: {n} problems", "tests: every gtest executable labelled, one naming scheme")


if __name__ == "__main__":
    sys.exit(main())
