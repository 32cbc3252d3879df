#!/usr/bin/env python3
"""The layers of rovercosim point down only: a library includes and links libraries of lower
layers, never one of its own layer or above, and no folder reaches into another's sources.

  check_layers.py SOURCE_ROOT                   check (exit 1 and name every violation)
  check_layers.py SOURCE_ROOT --markdown        print the layer table of docs/architecture.md
  check_layers.py SOURCE_ROOT --check-doc FILE  check that FILE holds that table verbatim

What is checked, for every folder of the table (the libraries, and tests/, bench/, examples/
on top):
  - each #include of a project header in a source file (rovercosim/..., a generated *.pb.h, a
    relative include) is resolved to the file it names, and that file's folder to its library:
    allowed when that library is lower and not in the includer's "never" list (tests/ folders
    inside a library may use any library), and never a file outside another library's include/
    (its src/, its tests/: private to it);
  - each target_link_libraries / rovercosim_library of a library target, with CMake variables
    (set, list(APPEND)) expanded, is resolved to the library that defines the linked target;
  - each target_include_directories / include_directories folder, variables expanded, is
    resolved to the library that owns it: an include folder is a dependency like a link, and
    one into another library's sources (anything but its include/) is private.
Test executables (a target named *test*) may link any library; they may not reach into another
library's sources either.
"""
import argparse
import os
import re
import sys

from verdict import verdict

# (library, folder, layer, what it must never use although lower, what it is for)
LAYERS = [
    ("idl", "idl", 0, [], "schema files: protobuf (.proto); the topics' IDL and protobuf printed from messages/, code generated at build time"),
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
    ("tests", "tests", 6, [], "cross-component tests (every library's public headers; none's sources)"),
    ("bench", "bench", 6, [], "benchmarks: they print numbers"),
    ("examples", "examples", 6, ["messages", "terrain", "plant", "controller", "logger", "transport", "runtime",
                                 "live", "distributed", "study", "cli"],
     "external components on the public DDS topics: the generated types only"),
    # What services/ holds outside its sub-libraries is the runtime layer (docs/product.md: "the co-simulation runtime").
    ("runtime", "services", 3, [], None),
]
# The numerical cores see the rover layout and the per-wheel interface of messages/, not its
# topic structs.
CORE_MESSAGES_HEADERS = {"messages/include/rovercosim/messages/rover.hpp",
                         "messages/include/rovercosim/messages/wheel.hpp"}
CORES = {"terrain", "plant", "controller"}
SOURCE_EXT = (".hpp", ".h", ".cpp", ".cc", ".c")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
LINK_RE = re.compile(r"(target_link_libraries|rovercosim_library)\s*\(([^)]*)\)", re.S)
LIBRARY_RE = re.compile(r"(add_library|add_executable|rovercosim_library|rovercosim_proto_library|rovercosim_idl_library)"
                        r"\s*\(\s*([A-Za-z0-9_]+)")
# What the project's own library functions call the target they define (cmake/RovercosimLibrary.cmake,
# idl/proto.cmake, idl/dds.cmake).
TARGET_PREFIX = {"rovercosim_library": "rovercosim_", "rovercosim_proto_library": "rovercosim_",
                 "rovercosim_idl_library": "rovercosim_idl_"}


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


def walk_folder(root, folder, skip=("build", ".git", "node_modules", "corpus")):
    for dirpath, dirnames, filenames in os.walk(os.path.join(root, folder)):
        dirnames[:] = sorted(d for d in dirnames if d not in skip)
        for f in sorted(filenames):
            yield os.path.join(dirpath, f)


def source_files(root):
    for name, folder, *_ in LAYERS:
        for path in walk_folder(root, folder):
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


def private_to_other(me, other, target, root):
    """True when `target` (a file or folder) lies in another library's folder outside its include/."""
    if other[0] in (me[0], "idl"):
        return False
    rel = os.path.relpath(target, os.path.join(root, other[1])).replace(os.sep, "/")
    return not (rel == "include" or rel.startswith("include/"))


def check_includes(root):
    problems = []
    inc_dirs = include_dirs(root)
    seen = set()
    for path in source_files(root):
        rel = os.path.relpath(path, root).replace(os.sep, "/")
        if not path.endswith(SOURCE_EXT) or path in seen:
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
            elif private_to_other(me, other, target, root):
                problems.append(f"{rel}: #include {header}: a private file of {other[0]} (outside its include/)")
            elif not in_tests(rel) and not allowed(me, other, target, root):
                problems.append(f"{rel}: #include {header} ({other[0]}, layer {other[2]}) from {me[0]} (layer {me[2]})")
    return problems


def cmake_files(root, folder, with_tests=False):
    """The CMake files of the library in `folder` (not of libraries nested in it); its tests/
    folders only `with_tests`."""
    skip = ("build", ".git", "node_modules", "corpus")
    if not with_tests and folder != "tests":
        skip += ("tests",)
    for path in walk_folder(root, folder, skip):
        if (path.endswith("CMakeLists.txt") or path.endswith(".cmake")) and owner(root, path)[1] == folder:
            yield path


SET_RE = re.compile(r"\b(set|list)\s*\(\s*(APPEND\s+)?([A-Za-z0-9_]+)([^)]*)\)", re.S)
VAR_RE = re.compile(r"\$\{([A-Za-z0-9_]+)\}")
INCLUDE_DIRS_RE = re.compile(r"\b(target_include_directories|include_directories)\s*\(([^)]*)\)", re.S)
CMAKE_KEYWORDS = {"PUBLIC", "PRIVATE", "INTERFACE", "SYSTEM", "BEFORE", "AFTER"}


def cmake_text(path):
    with open(path, encoding="utf-8") as f:
        return re.sub(r"#[^\n]*", "", f.read())


def cmake_variables(root):
    """Every variable the project's CMake files set: {name: [words]} per file, and over all files."""
    per_file, everywhere = {}, {}
    for _, folder, *_ in LAYERS:
        for path in cmake_files(root, folder, with_tests=True):
            scope = per_file.setdefault(path, {})
            for how, append, name, body in SET_RE.findall(cmake_text(path)):
                if how == "list" and not append:
                    continue  # list(TRANSFORM ...), list(SORT ...): no new values here
                words = body.split()
                for d in (scope, everywhere):
                    d[name] = (d.get(name, []) if append else []) + words
    return per_file, everywhere


def expand(words, path, root, variables, depth=0):
    """`words` with ${VAR} replaced: CMake's folder variables, else what the project sets (in
    this file first, then anywhere). A word that is one variable becomes its values; a variable
    inside a word is replaced when it has one value. An unknown variable is left as it is."""
    per_file, everywhere = variables
    folders = {"CMAKE_CURRENT_SOURCE_DIR": [os.path.dirname(path)], "CMAKE_CURRENT_LIST_DIR": [os.path.dirname(path)],
               "PROJECT_SOURCE_DIR": [root], "CMAKE_SOURCE_DIR": [root]}

    def values(name):
        for d in (folders, per_file.get(path, {}), everywhere):
            if name in d:
                return d[name]
        return None

    out = []
    for w in words:
        m = VAR_RE.fullmatch(w)
        if m and values(m.group(1)) is not None and depth < 5:
            out += expand(values(m.group(1)), path, root, variables, depth + 1)
        elif not m and VAR_RE.search(w):
            def one(v):
                vals = values(v.group(1))
                return vals[0] if vals is not None and len(vals) == 1 else v.group(0)
            out.append(VAR_RE.sub(one, w))
        else:
            out.append(w)
    return out


def check_links(root):
    variables = cmake_variables(root)
    # Which library defines each target.
    defined = {}
    for name, folder, *_ in LAYERS:
        for path in cmake_files(root, folder):
            for how, target in LIBRARY_RE.findall(cmake_text(path)):
                if target.endswith("_"):
                    continue  # a name made of variables, inside a function: its call sites define the real ones
                defined[TARGET_PREFIX.get(how, "") + target] = owner(root, path)
    problems = []
    for name, folder, *_ in LAYERS:
        for path in cmake_files(root, folder):
            me = owner(root, path)
            rel = os.path.relpath(path, root)
            for how, body in LINK_RE.findall(cmake_text(path)):
                words = body.split()
                if not words or "test" in words[0]:
                    continue  # test executables may link anything
                if how == "rovercosim_library":
                    words[0] = "rovercosim_" + words[0]
                for w in expand(words[1:], path, root, variables):
                    target = w.replace("rovercosim::", "rovercosim_")
                    other = defined.get(target)
                    core_layout = me[0] in CORES and other is not None and other[0] == "messages"
                    if other is not None and other[0] != me[0] and not core_layout and not allowed(me, other, "", root):
                        problems.append(f"{rel}: {words[0]} links {w} ({other[0]}, layer {other[2]}) from {me[0]} (layer {me[2]})")
    return problems


def check_include_dirs(root):
    variables = cmake_variables(root)
    problems = []
    for name, folder, *_ in LAYERS:
        for path in cmake_files(root, folder, with_tests=True):
            me = owner(root, path)
            rel = os.path.relpath(path, root).replace(os.sep, "/")
            for how, body in INCLUDE_DIRS_RE.findall(cmake_text(path)):
                words = body.split()
                if how == "target_include_directories":
                    words = words[1:]
                for w in expand(words, path, root, variables):
                    if w in CMAKE_KEYWORDS or "$" in w:
                        continue  # a keyword, a generator expression, a variable of the build
                    d = os.path.normpath(w if os.path.isabs(w) else os.path.join(os.path.dirname(path), w))
                    if os.path.relpath(d, root).startswith(".."):
                        continue  # outside the source tree (the build tree, the system)
                    other = owner(root, d)
                    shown = os.path.relpath(d, root).replace(os.sep, "/")
                    if other is None:
                        continue
                    if private_to_other(me, other, d, root):
                        problems.append(f"{rel}: include folder {shown}: the sources of {other[0]} (outside its include/)")
                    elif not in_tests(rel) and not allowed(me, other, d, root):
                        problems.append(f"{rel}: include folder {shown} ({other[0]}, layer {other[2]}) from {me[0]} (layer {me[2]})")
    return problems


def markdown():
    rows = ["| layer | library | folder | may use | what it is for |", "| --- | --- | --- | --- | --- |"]
    for name, folder, layer, never, what in LAYERS:
        if what is None:
            continue
        lower = [n for n, _, l, _, w in LAYERS if l < layer and n not in never and w is not None]
        uses = ", ".join(dict.fromkeys(lower)) or "nothing"
        if name in CORES:
            uses = "messages (rover.hpp, wheel.hpp)"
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
    problems = check_includes(args.root) + check_links(args.root) + check_include_dirs(args.root)
    return verdict(problems, "layers: {n} dependencies that do not point down", "layers: every dependency points down")


if __name__ == "__main__":
    sys.exit(main())
