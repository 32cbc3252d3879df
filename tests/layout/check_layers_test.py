#!/usr/bin/env python3
"""The layer check fails on each kind of violation it is meant to find.

  check_layers_test.py SOURCE_ROOT

Copies the source folders of the tree into a temporary folder, checks that the copy passes,
then plants one violation at a time (undone before the next) and checks that check_layers.py
exits 1 naming it: an #include upwards, a link through a CMake variable, include folders into
another library's sources or upwards (directly and through a variable), a test and a benchmark
reaching into a library's src/, an example using a project library. Prints one line per case.
"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
FOLDERS = ("idl", "messages", "terrain", "plant", "controller", "logger", "services", "tests", "bench", "examples", "cmake")

# (what, file, text appended to it, what the check must print)
CASES = [
    ("an #include upwards", "terrain/src/soil_params.cpp",
     '\n#include "rovercosim/logger/telemetry.hpp"\n', "terrain/src/soil_params.cpp: #include rovercosim/logger/telemetry.hpp (logger"),
    ("a link through a CMake variable", "terrain/CMakeLists.txt",
     "\nset(_planted rovercosim::telemetry)\ntarget_link_libraries(rovercosim_terrain PRIVATE ${_planted})\n",
     "rovercosim_terrain links rovercosim::telemetry (logger, layer 2) from terrain"),
    ("a link through a variable set with list(APPEND)", "plant/CMakeLists.txt",
     "\nset(_planted Eigen3::Eigen)\nlist(APPEND _planted rovercosim::controller)\n"
     "target_link_libraries(rovercosim_plant PRIVATE ${_planted})\n",
     "rovercosim_plant links rovercosim::controller (controller, layer 1) from plant"),
    ("an include folder into another library's src/", "plant/CMakeLists.txt",
     "\ntarget_include_directories(rovercosim_plant PRIVATE ${PROJECT_SOURCE_DIR}/terrain/src)\n",
     "include folder terrain/src: the sources of terrain"),
    ("an include folder upwards, through a variable", "terrain/CMakeLists.txt",
     "\nset(_planted_inc ${CMAKE_CURRENT_SOURCE_DIR}/../logger/include)\n"
     "target_include_directories(rovercosim_terrain PRIVATE ${_planted_inc})\n",
     "include folder logger/include (logger, layer 2) from terrain"),
    ("a test's include folder into a library's src/", "tests/faults/CMakeLists.txt",
     "\ntarget_include_directories(planted_test PRIVATE ${PROJECT_SOURCE_DIR}/services/distributed/src)\n",
     "tests/faults/CMakeLists.txt: include folder services/distributed/src: the sources of distributed"),
    ("a test including a library's private header", "tests/security/injector.cpp",
     '\n#include "../../services/distributed/src/fault.hpp"\n', "a private file of distributed"),
    ("a benchmark including a library's private header", "bench/terrain_bench.cpp",
     '\n#include "../logger/src/quaternion.hpp"\n', "bench/terrain_bench.cpp: #include ../logger/src/quaternion.hpp: a private file of logger"),
    ("a link to a library defined through a project function", "messages/CMakeLists.txt",
     "\ntarget_link_libraries(rovercosim_messages INTERFACE rovercosim::idl_fastdds)\n",
     "rovercosim_messages links rovercosim::idl_fastdds (idl, layer 0) from messages"),
    ("an example linking a project library", "examples/external_terrain/CMakeLists.txt",
     "\ntarget_link_libraries(rovercosim_external_terrain PRIVATE rovercosim::transport)\n",
     "rovercosim_external_terrain links rovercosim::transport (transport, layer 2) from examples"),
    ("an example including a project header", "examples/external_terrain/main.cpp",
     '\n#include "rovercosim/messages/topics.hpp"\n', "#include rovercosim/messages/topics.hpp (messages, layer 0) from examples"),
]


def check(root):
    r = subprocess.run([sys.executable, os.path.join(HERE, "check_layers.py"), root], capture_output=True, text=True)
    return r.returncode, r.stdout


def main():
    source = sys.argv[1]
    failures = 0
    with tempfile.TemporaryDirectory(prefix="rovercosim-layers-") as tmp:
        def ignore(folder, names):  # build trees, node packages, fuzz corpora: nothing to check
            return [n for n in names if os.path.isdir(os.path.join(folder, n))
                    and (n == "build" or n.startswith("build-") or n in ("node_modules", "corpus", ".git"))]
        for f in FOLDERS:
            shutil.copytree(os.path.join(source, f), os.path.join(tmp, f), ignore=ignore)
        code, out = check(tmp)
        if code != 0:
            print(f"FAIL: the unchanged tree does not pass:\n{out}")
            return 1
        for what, rel, text, expected in CASES:
            path = os.path.join(tmp, rel)
            with open(path, encoding="utf-8") as fh:
                original = fh.read()
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(original + text)
            code, out = check(tmp)
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(original)
            if code == 1 and expected in out:
                print(f"ok: {what} ({rel}) fails the check")
            else:
                failures += 1
                print(f"FAIL: {what} ({rel}): exit {code}, expected a line with '{expected}'; it printed:\n{out}")
    print(f"planted violations: {len(CASES) - failures} of {len(CASES)} caught")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
