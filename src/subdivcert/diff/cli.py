"""The ``subdivcert diff`` command line (also ``python -m subdivcert.diff``).

Exit codes: 0 nothing semantic changed (with ``--strict``: nothing at all), 1 a
semantic change (verdict, value, added, removed), 2 bad input in one line on
stderr (a missing tree, a corrupt file, two schema versions, a bad option).
"""
from __future__ import annotations

import argparse
import sys

from . import DiffInputError, diff_paths

EXIT_SAME, EXIT_CHANGED, EXIT_USAGE = 0, 1, 2

EPILOG = """examples:
  subdivcert diff generated /tmp/regen              # after `subdivcert reproduce --out /tmp/regen`
  subdivcert diff old/S4_C3.json new/S4_C3.json     # two certificate files
  subdivcert diff --markdown generated /tmp/regen > comment.md
classes: verdict, value, added, removed (semantic: exit 1); proof only, bytes only (exit 0).
exit: 0 no semantic change, 1 semantic change, 2 bad input (one line)."""


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2 (argparse would print the usage too)
        raise _UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


def build_parser(prog: str = "subdivcert diff") -> argparse.ArgumentParser:
    p = _Parser(prog=prog, formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EPILOG,
                description="compare two generated/ trees (or two certificate files) semantically: "
                            "which claim changed, how, and by how much (exact)")
    p.add_argument("old", metavar="OLD", help="the committed tree (or certificate file)")
    p.add_argument("new", metavar="NEW", help="the regenerated tree (or certificate file)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--json", action="store_true", help="machine-readable output (schema subdivcert-diff/1)")
    g.add_argument("--markdown", action="store_true", help="a summary for a pull-request comment")
    p.add_argument("--strict", action="store_true", help="exit 1 also when only bytes or proofs changed")
    return p


def main(argv=None, prog: str = "subdivcert diff") -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser(prog).parse_args(argv)
        report = diff_paths(args.old, args.new)
    except SystemExit as e:  # --help
        return e.code if isinstance(e.code, int) else 0
    except (_UsageError, DiffInputError) as e:
        msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        print(msg if msg.startswith(prog) else f"{prog}: {msg}", file=sys.stderr)
        return EXIT_USAGE
    sys.stdout.write(report.json() if args.json else report.markdown() if args.markdown else report.text())
    if report.semantic or (args.strict and report.changes):
        return EXIT_CHANGED
    return EXIT_SAME
