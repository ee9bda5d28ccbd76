#!/usr/bin/env python3
"""The lengths of the project's C++ functions and library files, and the limits they keep.

    /usr/bin/python3 Module/function-lengths.py [N] [FOLDERS...]
    /usr/bin/python3 Module/function-lengths.py --check [--max-function L] [--max-file L] [FOLDERS...]

The first form prints the N longest functions (default 10).  A function's length runs from
its signature's first line to its closing brace (lambdas count inside the function that
holds them), for every definition at namespace or class scope in the .cxx files of the
folders (Sorting and Rendering unless folders are given).

--check prints every function longer than --max-function (default 150 lines) and every .h
or .cxx file longer than --max-file (default 900 lines) in the folders, and exits with 1
if there is one: the project's limits, kept by the NNSVolume.SourceLimits test.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIGNATURE = re.compile(r"^[A-Za-z_][\w:<>,\s\*&~]*\b([~\w:]+)\s*\(")


def functions(path):
    """(name, length, first line) of each function defined in the file."""
    lines = open(path, encoding="utf-8").read().splitlines()
    stack = []  # one entry per open brace: True for a namespace's or extern "C"'s
    namespace_next = False
    start = name = None
    for number, line in enumerate(lines):
        code = re.sub(r"//.*|\"(\\.|[^\"])*\"|'(\\.|[^'])*'", "", line)
        depth = stack.count(False)
        if re.match(r"^\s*(namespace\b|extern \"C\")", code):
            namespace_next = True
        elif depth == 0 and start is None:
            match = SIGNATURE.match(code)
            if match and not code.rstrip().endswith(";"):
                start, name = number, match.group(1)
        for char in code:
            if char == "{":
                stack.append(namespace_next)
                namespace_next = False
            elif char == "}" and stack:
                stack.pop()
                if start is not None and stack.count(False) == 0:
                    yield name, number - start + 1, start + 1
                    start = None
        if start is not None and stack.count(False) == 0 and code.rstrip().endswith(";"):
            start = None


def sources(folders, endings):
    """Paths (relative to the root if under it) of the files in the folders with those endings."""
    for folder in folders:
        top = folder if os.path.isabs(folder) else os.path.join(ROOT, folder)
        for name in sorted(os.listdir(top)):
            if name.endswith(endings):
                path = os.path.join(top, name)
                yield os.path.relpath(path, ROOT) if path.startswith(ROOT) else path


def longest(folders):
    """(length, where, name) of every function, longest first."""
    found = []
    for path in sources(folders, (".cxx",)):
        full = path if os.path.isabs(path) else os.path.join(ROOT, path)
        found += [(length, f"{path}:{line}", function)
                  for function, length, line in functions(full)]
    return sorted(found, reverse=True)


def check(folders, max_function, max_file):
    """Every function and file past the limits, as lines."""
    problems = [f"{where}: {name} has {length} lines (at most {max_function})"
                for length, where, name in longest(folders) if length > max_function]
    for path in sources(folders, (".cxx", ".h")):
        full = path if os.path.isabs(path) else os.path.join(ROOT, path)
        with open(full, encoding="utf-8") as handle:
            count = sum(1 for _ in handle)
        if count > max_file:
            problems.append(f"{path}: {count} lines (at most {max_file})")
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("arguments", nargs="*", metavar="[N] FOLDER")
    parser.add_argument("--check", action="store_true")
    parser.add_argument("--max-function", type=int, default=150)
    parser.add_argument("--max-file", type=int, default=900)
    args = parser.parse_args()
    count = int(args.arguments[0]) if args.arguments and args.arguments[0].isdigit() else 10
    folders = [a for a in args.arguments if not a.isdigit()] or ["Sorting", "Rendering"]
    if args.check:
        problems = check(folders, args.max_function, args.max_file)
        for line in problems:
            print(line)
        print(f"{len(problems)} past the limits" if problems else
              f"every function within {args.max_function} lines, every file within "
              f"{args.max_file}")
        return 1 if problems else 0
    for length, where, function in longest(folders)[:count]:
        print(f"{length:5d}  {function:45s} {where}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
