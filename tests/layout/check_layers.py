#!/usr/bin/env python3
"""The layers of rovercosim point down only: a library includes and links libraries of lower
layers, never one of its own layer or above.

  check_layers.py SOURCE_ROOT                   check (exit 1 and name every violation)
  check_layers.py SOURCE_ROOT --markdown        print the layer table of docs/architecture.md
  check_layers.py SOURCE_ROOT --check-doc FILE  check that FILE holds that table verbatim

What is checked, for every source file of a library (its tests/ folders excepted: a test may use
anything): each #include of a project header (rovercosim/..., a generated *.pb.h, a relative
include) is resolved to the file it names, and that file's folder to its library; and each
target_link_libraries of a library target in the library's CMake files is resolved to the
library that defines the linked target. A dependency is allowed when the other library is in a
lower layer and not in the library's own "never" list.
"""
import argparse
import os
import re
import sys

# (library, folder, layer, what it must never use although lower, what it is for)
LAYERS = [
    ("idl", "idl", 0, [], "schema files: DDS topics (.idl), protobuf (.proto); code generated at build time"),
    ("messages", "messages", 0, ["idl"], "topic structs and their field lists, topic names and QoS classes, sample checks, rover layout (header-only)"),
    ("terrain", "terrain", 1, ["idl"], "wheel-soil model, soil sets, multipass soil state (STL + Eigen)"),
    ("plant", "plant", 1, ["idl"], "RCP multibody dynamics, actuators, sensors, winch (STL + Eigen)"),
    ("controller", "controller", 1, ["idl"], "load-distribution controllers, NLopt load optimiser"),
    ("logger", "logger", 2, ["terrain", "plant", "controller"], "MCAP writer/reader, telemetry recorder, per-step columns (CSV), summaries, gnuplot plots"),
    ("transport", "services/transport", 2, ["terrain", "plant", "controller"], "Transport interface, QoS, backends memory/, fastdds/, cyclonedds/"),
    ("runtime", "services/runtime", 3, [], "StepNode and the four nodes, scenario loading, monolithic runner, recorders, run report, process spawning"),
    ("live", "services/live", 3, ["terrain", "plant", "controller", "transport"], "Foxglove WebSocket live view (foxglove.websocket.v1 on websocketpp)"),
    ("distributed", "services/distributed", 4, [], "node process, coordinator, launcher, heartbeats, faults, live view start"),
    ("study", "services/study", 4, [], "reproduce (sections from a run table, paper.json) and sweep"),
    ("cli", "services/cli", 5, [], "the rovercosim executable, one file per sub-command"),
    # What services/ holds outside its sub-libraries is the runtime layer (docs/product.md: "the co-simulation runtime").
    ("runtime", "services", 3, [], None),
]
# The numerical cores see the rover layout of messages/, not its topic structs.
CORE_MESSAGES_HEADERS = {"messages/include/rovercosim/messages/rover.hpp"}
CORES = {"terrain", "plant", "controller"}
SOURCE_EXT = (".hpp", ".h", ".cpp", ".cc", ".c")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
LINK_RE = re.compile(r"(target_link_libraries|rovercosim_library)\s*\(([^)]*)\)", re.S)
LIBRARY_RE = re.compile(r"(add_library|add_executable|rovercosim_library|rovercosim_proto_library)\s*\(\s*([A-Za-z0-9_]+)")


def owner(root, path):
    """The library whose folder holds `path` (longest folder prefix), or None."""
    rel = os.path.relpath(path, root).replace(os.sep, "/")
    best = None
    for name, folder, layer, never, _ in LAYERS:
        if rel == folder or rel.startswith(folder + "/"):
            if best is None or len(folder) > len(best[1]):
                best = (name, folder, layer, never)
    return best


def in_tests(rel):
    return "/tests/" in "/" + rel or rel.startswith("tests/")


def include_dirs(root):
    dirs = []
    for _, folder, *_ in LAYERS:
        d = os.path.join(root, folder, "include")
        if os.path.isdir(d):
            dirs.append(d)
    return dirs


def resolve(root, including_file, header, inc_dirs):
    """The project file an #include names, or a pseudo-path for generated code, or None."""
    if header.endswith(".pb.h") or header.startswith("rovercosim/idl/"):
        return os.path.join(root, "idl", header)
    local = os.path.normpath(os.path.join(os.path.dirname(including_file), header))
    if os.path.isfile(local):
        return local
    for d in inc_dirs:
        candidate = os.path.join(d, header)
        if os.path.isfile(candidate):
            return candidate
    if header.startswith("rovercosim/"):
        return "unresolved"
    return None  # a system or third-party header


def source_files(root):
    for name, folder, *_ in LAYERS:
        top = os.path.join(root, folder)
        for dirpath, dirnames, filenames in os.walk(top):
            dirnames[:] = [d for d in dirnames if d not in ("build", ".git")]
            for f in filenames:
                path = os.path.join(dirpath, f)
                if owner(root, path)[0] != name or owner(root, path)[1] != folder:
                    continue  # belongs to a nested library, checked there
                yield path


def allowed(me, other, other_file, root):
    name, _, layer, never = me
    o_name, _, o_layer, _ = other
    if o_name == name:
        return True
    if o_name in never or o_layer >= layer:
        return False
    if name in CORES and o_name == "messages":
        return os.path.relpath(other_file, root).replace(os.sep, "/") in CORE_MESSAGES_HEADERS
    return True


def check_includes(root):
    problems = []
    inc_dirs = include_dirs(root)
    seen = set()
    for path in source_files(root):
        rel = os.path.relpath(path, root).replace(os.sep, "/")
        if in_tests(rel) or not path.endswith(SOURCE_EXT) or path in seen:
            continue
        seen.add(path)
        me = owner(root, path)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        for header in INCLUDE_RE.findall(text):
            target = resolve(root, path, header, inc_dirs)
            if target is None:
                continue
            if target == "unresolved":
                problems.append(f"{rel}: #include {header}: no such project header")
                continue
            other = owner(root, target)
            if other is None:
                problems.append(f"{rel}: #include {header}: header outside every layer")
            elif not allowed(me, other, target, root):
                problems.append(f"{rel}: #include {header} ({other[0]}, layer {other[2]}) from {me[0]} (layer {me[2]})")
    return problems


def cmake_files(root, folder):
    top = os.path.join(root, folder)
    for dirpath, dirnames, filenames in os.walk(top):
        dirnames[:] = [d for d in dirnames if d != "tests"]
        for f in filenames:
            if f == "CMakeLists.txt" or f.endswith(".cmake"):
                yield os.path.join(dirpath, f)


def check_links(root):
    # Which library defines each target.
    defined = {}
    for name, folder, *_ in LAYERS:
        for path in cmake_files(root, folder):
            if owner(root, path)[1] != folder:
                continue
            with open(path) as f:
                for how, target in LIBRARY_RE.findall(f.read()):
                    # rovercosim_library(NAME ...) defines rovercosim_NAME (cmake/RovercosimLibrary.cmake).
                    defined[("rovercosim_" if how.startswith("rovercosim_") else "") + target] = owner(root, path)
    problems = []
    for name, folder, *_ in LAYERS:
        for path in cmake_files(root, folder):
            me = owner(root, path)
            if me[1] != folder:
                continue
            with open(path) as f:
                text = re.sub(r"#[^\n]*", "", f.read())
            rel = os.path.relpath(path, root)
            for how, body in LINK_RE.findall(text):
                words = body.split()
                if not words or "test" in words[0]:
                    continue  # test executables may link anything
                if how == "rovercosim_library":
                    words[0] = "rovercosim_" + words[0]
                for w in words[1:]:
                    target = w.replace("rovercosim::", "rovercosim_")
                    other = defined.get(target)
                    core_layout = me[0] in CORES and other is not None and other[0] == "messages"
                    if other is not None and other[0] != me[0] and not core_layout and not allowed(me, other, "", root):
                        problems.append(f"{rel}: {words[0]} links {w} ({other[0]}, layer {other[2]}) from {me[0]} (layer {me[2]})")
    return problems


def markdown():
    rows = ["| layer | library | folder | may use | what it is for |", "| --- | --- | --- | --- | --- |"]
    for name, folder, layer, never, what in LAYERS:
        if what is None:
            continue
        lower = [n for n, _, l, _, w in LAYERS if l < layer and n not in never and w is not None]
        uses = ", ".join(dict.fromkeys(lower)) or "nothing"
        if name in CORES:
            uses = "messages (rover.hpp only)"
        rows.append(f"| {layer} | {name} | `{folder}/` | {uses} | {what} |")
    return "\n".join(rows) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", help="the project's source folder")
    parser.add_argument("--markdown", action="store_true", help="print the layer table")
    parser.add_argument("--check-doc", metavar="FILE", help="check that FILE contains the layer table")
    args = parser.parse_args()
    if args.markdown:
        sys.stdout.write(markdown())
        return 0
    if args.check_doc:
        with open(args.check_doc) as f:
            if markdown() not in f.read():
                print(f"{args.check_doc}: the layer table differs from tests/layout/check_layers.py; "
                      "paste the output of `check_layers.py . --markdown`")
                return 1
        print(f"{args.check_doc}: layer table up to date")
        return 0
    problems = check_includes(args.root) + check_links(args.root)
    for p in problems:
        print(p)
    print(f"layers: {len(problems)} dependencies that do not point down" if problems else "layers: every dependency points down")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
