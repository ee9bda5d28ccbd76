#!/usr/bin/env python3
"""The longest functions of the project's C++ sources (issue 13's review list).

    /usr/bin/python3 Module/function-lengths.py [N] [FOLDERS...]

Counts the lines of every function definition at namespace or class scope, from its
signature's first line to its closing brace (lambdas are counted inside the function that
holds them), in the .cxx files of Sorting and Rendering unless folders are given.
"""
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


def main():
    count = int(sys.argv[1]) if len(sys.argv) > 1 and sys.argv[1].isdigit() else 10
    folders = [a for a in sys.argv[1:] if not a.isdigit()] or ["Sorting", "Rendering"]
    found = []
    for folder in folders:
        for name in sorted(os.listdir(os.path.join(ROOT, folder))):
            if name.endswith(".cxx"):
                path = os.path.join(folder, name)
                found += [(length, f"{path}:{line}", function)
                          for function, length, line in functions(os.path.join(ROOT, path))]
    for length, where, function in sorted(found, reverse=True)[:count]:
        print(f"{length:5d}  {function:45s} {where}")


if __name__ == "__main__":
    main()
