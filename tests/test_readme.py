"""Every example shown in README.md runs and prints what the README says, so the
README cannot drift from the program (issue 12: ``[bracket]`` had become
``[degenerate]`` unnoticed).

* A ```` ```console ```` block holds ``$ subdivcert ...`` commands, each followed
  by its exact stdout.  Each is run in-process (``subdivcert.cli.main``) from the
  repository root and compared line by line.
* A ```` ```pycon ```` block is a doctest, run with ``doctest``.
"""
from __future__ import annotations

import doctest
import re
import shlex
from pathlib import Path

import pytest

from subdivcert.cli import main

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
BLOCK = re.compile(r"^```(console|pycon)\n(.*?)^```", re.M | re.S)


def _blocks(kind):
    return [m.group(2) for m in BLOCK.finditer(README) if m.group(1) == kind]


def _console_examples():
    out = []
    for block in _blocks("console"):
        cmd, lines = None, []
        for line in block.splitlines():
            if line.startswith("$ "):
                if cmd is not None:
                    out.append((cmd, lines))
                cmd, lines = line[2:], []
            else:
                assert cmd is not None, f"output before any command in a console block: {line!r}"
                lines.append(line)
        if cmd is not None:
            out.append((cmd, lines))
    return [(c, "\n".join(l).rstrip("\n")) for c, l in out]


EXAMPLES = _console_examples()


def test_the_readme_has_examples():
    assert len(EXAMPLES) >= 5 and _blocks("pycon")


@pytest.mark.parametrize("cmd,expected", EXAMPLES, ids=[c for c, _ in EXAMPLES])
def test_console_example(cmd, expected, capsys, monkeypatch):
    argv = shlex.split(cmd)
    assert argv[0] == "subdivcert", "console blocks hold subdivcert commands only (use ```sh for others)"
    monkeypatch.chdir(ROOT)
    rc = main(argv[1:])
    out = capsys.readouterr().out
    assert rc == 0
    assert out.rstrip("\n") == expected, f"README example `{cmd}` has drifted; its output is now:\n{out}"


@pytest.mark.parametrize("i", range(len(_blocks("pycon"))))
def test_python_example(i, monkeypatch):
    monkeypatch.chdir(ROOT)
    text = _blocks("pycon")[i]
    test = doctest.DocTestParser().get_doctest(text, {}, f"README.md pycon block {i + 1}", "README.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert runner.failures == 0, f"README.md pycon block {i + 1} has drifted (see the doctest report above)"
