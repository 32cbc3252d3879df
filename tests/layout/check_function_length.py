#!/usr/bin/env python3
"""No function of the source tree is longer than a screen.

  check_function_length.py --max 80 FOLDER...

Lists every function (free function, member function, constructor; lambdas count with the
function they are in) defined in the C++ files below the folders (tests/ folders included) whose body spans more than
--max lines, and exits 1 if there is one. A data table may be longer: mark it with a comment
`// layout: data table` on the line before its definition.

The scanner strips comments and literals, then follows the braces: a `{` opens a function body
when it is not inside another function and the text before it ends like a signature (`)`,
`) const`, `) override`, `noexcept`, a constructor's initialiser list, a trailing return type).
"""
import argparse
import os
import re
import sys

from verdict import verdict

SIGNATURE_END = re.compile(
    r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s&*]+)?$"
    r"|\)\s*:\s*[\w:]+\s*[({].*[)}]\s*$",
    re.S)
OPENS_SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^;()]*$", re.S)
MARK = "layout: data table"


def strip(text):
    """Comments, string and character literals replaced by blanks (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(first line, last line, header text) of every function body in the file."""
    code = strip(text)
    code = re.sub(r"^\s*#[^\n]*", "", code, flags=re.M)  # preprocessor lines
    stack = []  # kinds of open braces: "scope", "function", "block"
    start = 0  # where the text before the next brace starts
    found = []
    for i, c in enumerate(code):
        if c in ";":
            start = i + 1
        elif c == "{":
            before = code[start:i].strip()
            inside_function = "function" in stack
            if inside_function:
                kind = "block"
            elif OPENS_SCOPE.search(before) and not before.endswith(")"):
                kind = "scope"
            elif SIGNATURE_END.search(before):
                kind = "function"
                found.append([code.count("\n", 0, i) + 1, None, before])
            else:
                kind = "block"
            stack.append(kind)
            start = i + 1
        elif c == "}":
            kind = stack.pop() if stack else "block"
            if kind == "function":
                for f in reversed(found):
                    if f[1] is None:
                        f[1] = code.count("\n", 0, i) + 1
                        break
            start = i + 1
    return [(a, b, h) for a, b, h in found if b is not None]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folders", nargs="+")
    parser.add_argument("--max", type=int, default=80, help="longest function body allowed, in lines")
    args = parser.parse_args()
    missing = [f for f in args.folders if not os.path.isdir(f)]
    if missing:
        print(f"function length: no such folder: {', '.join(missing)}")
        return 2
    long = []
    for folder in args.folders:
        for dirpath, dirnames, filenames in os.walk(folder):
            dirnames[:] = sorted(d for d in dirnames if d != "build")
            for f in sorted(filenames):
                if not f.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(dirpath, f)
                with open(path, encoding="utf-8", errors="replace") as fh:
                    text = fh.read()
                lines = text.split("\n")
                for first, last, header in functions(text):
                    length = last - first + 1
                    # The signature may span lines above the brace: look for the mark above it.
                    above = "\n".join(lines[max(0, first - 1 - header.count("\n") - 2):first - 1])
                    if length > args.max and MARK not in above:
                        name = re.sub(r"\s+", " ", header.split("(")[0]).split(" ")[-1] or "?"
                        long.append(f"{path}:{first}: {name}: {length} lines")
    return verdict(long, f"function length: {{n}} functions over {args.max} lines",
                   f"function length: none over {args.max} lines")


if __name__ == "__main__":
    sys.exit(main())
