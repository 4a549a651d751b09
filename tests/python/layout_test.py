"""Checks the habits of docs/contributing.md that a program can check in the sources.

- A command (apps/*_command.cc) is at most 150 lines: it parses, calls a use case and prints.
- A function of the library, the tool or the harness is at most 80 lines, but for the data tables
  listed in DATA_TABLES (the Python bindings, python/, are tables of definitions too).
- An installed header includes no header of an internal/ folder, which is not installed.
- Every C++ file is as clang-format writes it (.clang-format: Google style, 100 columns).
"""
import pathlib
import re
import shutil
import subprocess
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCES = ["core", "problems", "solvers", "usecases", "apps", "benchmarks"]
MAX_COMMAND_LINES = 150
MAX_FUNCTION_LINES = 80
# Registrations, one entry after the other: what they hold is data.
DATA_TABLES = {"RegisterBuiltinSuites"}

COMMENT = re.compile(r"//[^\n]*")
STRING = re.compile(r'"(?:\\.|[^"\\\n])*"')
CHARACTER = re.compile(r"'(?:\\.|[^'\\\n])'")
NOT_A_FUNCTION = re.compile(r"\s*(?:template\s*<[^>]*>\s*)?(class|struct|enum|union|namespace)\b")


def code_of(text):
    """`text` with comments, strings and characters blanked, its lines kept."""
    return CHARACTER.sub("''", STRING.sub('""', COMMENT.sub("", text)))


def long_functions(path):
    """(name, first line, lines) of each function in `path` longer than MAX_FUNCTION_LINES: a
    brace block enclosed by namespaces only, whose signature starts at column 0."""
    text = path.read_text()
    lines = code_of(text).split("\n")
    found, stack = [], []
    for number, line in enumerate(lines):
        for character in line:
            if character == "{":
                opener = "namespace" if re.match(r"\s*(namespace|extern)\b", line) else "block"
                stack.append((opener, number))
            elif character == "}" and stack:
                opener, start = stack.pop()
                if opener != "block" or any(kind != "namespace" for kind, _ in stack):
                    continue
                first = start
                while first > 0 and lines[first][:1] in (" ", ")"):
                    first -= 1
                head = lines[first]
                if NOT_A_FUNCTION.match(head) or "(" not in "".join(lines[first:start + 1]):
                    continue
                length = number - first + 1
                name = re.search(r"([\w:~]+)\s*\(", " ".join(lines[first:start + 1]))
                name = name.group(1).split("::")[-1] if name else head.strip()
                if length > MAX_FUNCTION_LINES and name not in DATA_TABLES:
                    found.append((name, first + 1, length))
    return found


def sources(suffixes=(".cc", ".h")):
    for folder in SOURCES:
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix in suffixes and "generated" not in path.parts:
                yield path


class LayoutTest(unittest.TestCase):
    def test_commands_are_at_most_150_lines(self):
        commands = sorted((ROOT / "apps").glob("*_command.cc"))
        self.assertGreater(len(commands), 5)
        for path in commands:
            with self.subTest(command=path.name):
                count = len(path.read_text().splitlines())
                self.assertLessEqual(count, MAX_COMMAND_LINES, f"{path.name}: {count} lines")

    def test_functions_are_at_most_80_lines(self):
        long = [f"{path.relative_to(ROOT)}:{line}: {name}, {length} lines"
                for path in sources() for name, line, length in long_functions(path)]
        self.assertEqual(long, [], "\n".join(long))

    def test_the_finder_sees_a_long_function(self):
        # The check above passes only if it can fail: a function of 81 lines is found, one of 80,
        # a class of 81 and a namespace are not.
        body = "\n".join("  x += 1;  // {" for _ in range(79))
        with tempfile.TemporaryDirectory() as folder:
            scratch = pathlib.Path(folder) / "probe.cc"
            scratch.write_text("namespace a {\nint Long(int x,\n         int y) {\n" + body +
                               "\n}\nint Short(int x) {\n" + "\n".join(["  ++x;"] * 78) +
                               "\n}\nstruct S {\n" + "\n".join(["  int v;"] * 80) + "\n};\n}\n")
            self.assertEqual(long_functions(scratch), [("Long", 2, 82)])

    def test_installed_headers_include_no_internal_header(self):
        internal = re.compile(r'#include\s+"([^"]*/internal/[^"]*)"')
        for path in sources((".h",)):
            if "internal" in path.parts:
                continue
            with self.subTest(header=str(path.relative_to(ROOT))):
                self.assertEqual(internal.findall(path.read_text()), [])

    def test_every_file_is_formatted(self):
        clang_format = shutil.which("clang-format")
        self.assertIsNotNone(clang_format, "no clang-format (scripts/setup installs it)")
        files = [str(path) for folder in SOURCES + ["tests", "python", "examples"]
                 for path in sorted((ROOT / folder).rglob("*"))
                 if path.suffix in (".cc", ".h") and "generated" not in path.parts]
        self.assertGreater(len(files), 300)
        run = subprocess.run([clang_format, "--dry-run", "--Werror", *files], cwd=ROOT,
                             capture_output=True, text=True)
        unformatted = sorted({line.split(":")[0] for line in run.stderr.splitlines()
                              if ": error:" in line})
        self.assertEqual(run.returncode, 0, "not formatted: " + ", ".join(unformatted))


if __name__ == "__main__":
    unittest.main()
