"""Module/function-lengths.py --check: it passes a function of 150 lines and a file of 900,
and fails a function of 151 lines and a file of 901."""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Module",
                      "function-lengths.py")


def function(name, lines):
    """A C++ function definition of exactly `lines` lines."""
    body = [f"  x += {i};" for i in range(lines - 4)]
    return [f"int {name}(int x)", "{"] + body + ["  return x;", "}"]


def check(files, *options):
    """The checker's exit code and output on a folder holding `files` (name: lines)."""
    with tempfile.TemporaryDirectory() as folder:
        for name, lines in files.items():
            with open(os.path.join(folder, name), "w", encoding="utf-8") as handle:
                handle.write("\n".join(lines) + "\n")
        run = subprocess.run([sys.executable, SCRIPT, "--check", *options, folder],
                             capture_output=True, text=True)
        return run.returncode, run.stdout


class SourceLimits(unittest.TestCase):
    def test_a_function_of_150_lines_passes(self):
        code, out = check({"a.cxx": function("Short", 150) + [""] + function("Other", 20)})
        self.assertEqual(code, 0, out)

    def test_a_function_of_151_lines_fails(self):
        code, out = check({"a.cxx": function("Short", 20) + [""] + function("Long", 151)})
        self.assertEqual(code, 1, out)
        self.assertIn("Long has 151 lines", out)
        self.assertNotIn("Short", out)

    def test_a_method_and_a_function_in_a_namespace_count(self):
        lines = ["namespace nnsvolume", "{"] + function("Thing::Method", 151) + ["}"]
        code, out = check({"b.cxx": lines})
        self.assertEqual(code, 1, out)
        self.assertIn("b.cxx:3: Method has 151 lines", out)

    def test_files_of_900_lines_pass_and_of_901_fail(self):
        self.assertEqual(check({"c.h": ["// x"] * 900, "c.cxx": ["// x"] * 900})[0], 0)
        code, out = check({"c.h": ["// x"] * 901})
        self.assertEqual(code, 1, out)
        self.assertIn("901 lines (at most 900)", out)

    def test_other_files_are_not_counted(self):
        self.assertEqual(check({"notes.md": ["x"] * 5000})[0], 0)

    def test_the_limits_are_options(self):
        self.assertEqual(check({"a.cxx": function("F", 40)}, "--max-function", "39")[0], 1)
        self.assertEqual(check({"a.cxx": function("F", 40)}, "--max-function", "40")[0], 0)


if __name__ == "__main__":
    unittest.main()
