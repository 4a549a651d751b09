"""Runs the commands that README.md and docs/*.md show, so that no statement there drifts.

A fenced block whose info string is `console` holds `$ COMMAND` lines, each followed by the output
it prints: the command must exit 0 (or the status of a trailing `# exit N` comment) and print
exactly those lines, where `[...]` inside a line stands for any text and a line `...` for any
number of lines. A `sh` block holds `$ COMMAND` lines that must exit 0 (or their `# exit N`), their
output unchecked. A `sh measure` block holds measurements (benchmarks, whole studies), which take
minutes: each is checked for the command line only, the way its program offers (a Google Benchmark
program lists its benchmarks, `suspopt bench` lists its cases); `scripts/measure` runs them.

Each document's commands run in order in one shell, in a scratch directory of their own (a `cd` or
an `export` holds for the commands after it), which holds the repository's examples/, docs/,
problems/, benchmarks/, scripts/ and build/ (links) and where `suspopt` is build/apps/suspopt, so
that a command written as from the repository's root runs the same.
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("SUSPOPT_BUILD_DIR", ROOT / "build"))
DOCUMENTS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
FENCE = re.compile(r"^```(\S*)(?: (\S+))?\s*$")
EXIT = re.compile(r"\s+#\s*exit\s+(\d+)\s*$")
TIME_LIMIT_S = 900  # a whole document


class Command:
    def __init__(self, document, line, text, kind, expected):
        self.document, self.line, self.kind, self.expected = document, line, kind, expected
        match = EXIT.search(text)
        self.status = int(match.group(1)) if match else 0
        self.text = EXIT.sub("", text) if match else text

    def where(self):
        return f"{self.document.relative_to(ROOT)}:{self.line}: {self.text}"


def commands_of(document):
    """The commands of `document`'s console, sh and sh measure blocks, in order."""
    commands, kind, current = [], None, None
    for number, line in enumerate(document.read_text().splitlines(), start=1):
        fence = FENCE.match(line)
        if fence and kind is None:
            language, tag = fence.group(1), fence.group(2)
            if language == "console":
                kind = "console"
            elif language == "sh":
                kind = "measure" if tag == "measure" else "sh"
            else:
                kind = "other"
            continue
        if fence or (line.startswith("```") and kind is not None):
            kind, current = None, None
            continue
        if kind in ("console", "sh", "measure"):
            if line.startswith("$ "):
                current = Command(document, number, line[2:], kind, [])
                commands.append(current)
            elif kind == "console" and current is not None:
                current.expected.append(line)
    return commands


def matches(expected, actual):
    """Whether the lines `actual` fit the pattern lines `expected` ([...] and ...)."""
    def line_pattern(text):
        parts = [re.escape(p) for p in text.rstrip().split("[...]")]
        return re.compile("^" + ".*".join(parts) + "$")

    def fit(e, a):
        if e == len(expected):
            return a == len(actual)
        if expected[e].strip() == "...":
            return any(fit(e + 1, k) for k in range(a, len(actual) + 1))
        return a < len(actual) and line_pattern(expected[e]).match(actual[a].rstrip()) is not None \
            and fit(e + 1, a + 1)

    return fit(0, 0)


def dry_run(text):
    """A measurement's command line, checked without its minutes of work: a Google Benchmark
    program lists its benchmarks, a study lists its cases; any other command (one that reads what
    a study wrote) is checked for a program that exists."""
    if re.search(r"_benchmark\b", text):
        return text + " --benchmark_list_tests=true"
    if re.search(r"suspopt bench\b", text) and " compare " not in text:
        return text + " --list"
    words = [w for w in shlex.split(text) if w != "time"]
    return "command -v " + shlex.quote(words[0]) + " > /dev/null"


class DocsCommandsTest(unittest.TestCase):
    def run_document(self, document):
        """Runs `document`'s commands in one shell, in order (a `cd` or an `export` holds for
        the commands after it), and checks each one's status and output."""
        commands = commands_of(document)
        if not commands:
            return 0
        scratch = pathlib.Path(tempfile.mkdtemp(prefix="suspopt-docs-"))
        try:
            for name in ("examples", "docs", "problems", "benchmarks", "scripts", "tests"):
                (scratch / name).symlink_to(ROOT / name)
            (scratch / "build").symlink_to(BUILD)
            env = dict(os.environ)
            # Debian's python3 (where the Python module's packages are) before any other.
            env["PATH"] = f"{BUILD / 'apps'}:{BUILD / 'benchmarks'}:/usr/bin:{env['PATH']}"
            env["LC_ALL"] = "C.UTF-8"
            script = ""
            for k, command in enumerate(commands):
                text = dry_run(command.text) if command.kind == "measure" else command.text
                script += (f"printf '@@BEGIN {k}\\n'\n{{ {text}\n}} 2> '{scratch}/.stderr-{k}'\n"
                           f"printf '\\n@@END {k} %s\\n' $?\n")
            result = subprocess.run(["bash", "-c", script], cwd=scratch, env=env,
                                    capture_output=True, text=True, timeout=TIME_LIMIT_S)
            outputs = {}
            for match in re.finditer(r"@@BEGIN (\d+)\n(.*?)\n@@END \1 (\d+)\n", result.stdout,
                                     re.S):
                outputs[int(match.group(1))] = (match.group(2), int(match.group(3)))
            for k, command in enumerate(commands):
                with self.subTest(command=command.where()):
                    self.assertIn(k, outputs, f"{command.where()}: did not run\n{result.stderr}")
                    stdout, status = outputs[k]
                    stderr = (scratch / f".stderr-{k}").read_text()
                    self.assertEqual(status, command.status,
                                     f"{command.where()}\n{stdout}\n{stderr}")
                    if command.kind == "console":
                        actual = stdout.rstrip("\n").splitlines()
                        self.assertTrue(matches(command.expected, actual),
                                        f"{command.where()}: printed\n" + stdout +
                                        "\nexpected\n" + "\n".join(command.expected))
            return len(commands)
        finally:
            shutil.rmtree(scratch, ignore_errors=True)

    def test_every_document_runs(self):
        total = 0
        for document in DOCUMENTS:
            total += self.run_document(document)
        self.assertGreaterEqual(total, 25)

    def test_the_pattern_matcher(self):
        self.assertTrue(matches(["a [...] c"], ["a b c"]))
        self.assertFalse(matches(["a [...] c"], ["a b d"]))
        self.assertTrue(matches(["x", "...", "z"], ["x", "1", "2", "z"]))
        self.assertTrue(matches(["x", "...", "z"], ["x", "z"]))
        self.assertFalse(matches(["x", "y"], ["x", "y", "z"]))


if __name__ == "__main__":
    sys.exit(unittest.main())
