"""``subdivcert check``: re-prove certificate files with the independent
checker (``subdivcert.checker``, standard library only).  Options this parser
does not know are passed to the checker unchanged."""
from __future__ import annotations

import os
import sys

from .common import EXIT_FAIL, EXIT_USAGE, UsageError, add_command

EPILOG = ("examples:\n  subdivcert check generated/certificates/core/dfh_C2.json --verbose\n"
          "  subdivcert check generated            # = --all generated: manifest, every file, claims.csv\n"
          "  subdivcert check --sample 20 --all generated --quiet\n"
          "  subdivcert check --claims generated/claims.csv   # ledger rows vs certificates, no re-proof\n"
          "Exit 0: every certificate re-proved and every file accounted for; 1: something failed (named);\n"
          "2: bad arguments or an unreadable certificate file given as PATH.\n"
          "A progress bar (files re-proved, rate, ETA) shows on stderr when it is a terminal\n"
          "(--progress: always; --quiet: never).")


def add_parser(sub) -> None:
    from ..checker.cli import add_arguments

    a = add_command(sub, "check", "re-prove certificate files with the independent checker", EPILOG)
    add_arguments(a)  # the checker's own options (paths, --all, --claims, --sample, --jobs, --quiet, --json, ...)
    a.add_argument("--progress", action="store_true", help="a progress bar on stderr even when it is not a terminal")


def run(args, extra) -> int:
    try:
        from ..checker.cli import run as checker_run
    except ImportError as e:
        print(f"subdivcert check: the checker (subdivcert.checker) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    if extra:
        raise UsageError(f"unrecognized arguments: {' '.join(extra)}")
    if args.sample is not None and args.sample < 1:
        raise UsageError(f"--sample must be >= 1 (got {args.sample})")
    if not (args.paths or args.all or args.claims or args.sample is not None):
        raise UsageError("give certificate files, a directory, --all DIR, --claims CSV or --sample N")
    for p in args.paths:
        if not os.path.exists(p):
            print(f"subdivcert check: cannot read {p}: no such file", file=sys.stderr)
            return EXIT_USAGE
    enabled = False if args.quiet or args.json else (True if args.progress else None)
    if enabled is False or (enabled is None and not sys.stderr.isatty()):
        return int(checker_run(args, "subdivcert check") or 0)
    return _with_bar(lambda progress: checker_run(args, "subdivcert check", progress))


def _with_bar(checker_call) -> int:
    """Run the checker with a tqdm bar on stderr (files re-proved, rate, ETA); its
    stdout lines are written above the bar."""
    from tqdm import tqdm

    from ..progress import bar

    state = {"bar": None}

    def progress(i, n, path):
        if state["bar"] is None:
            state["bar"] = bar(total=n, desc="check", unit="file", enabled=True)
        elif i:
            state["bar"].update()

    class _Above:
        """stdout whose writes go above the bar (tqdm.external_write_mode)."""

        def __init__(self, out):
            self.out = out

        def write(self, text):
            with tqdm.external_write_mode(file=sys.stderr):
                return self.out.write(text)

        def flush(self):
            self.out.flush()

    real = sys.stdout
    sys.stdout = _Above(real)
    try:
        rc = checker_call(progress)
    finally:
        sys.stdout = real
        if state["bar"] is not None:
            state["bar"].update()
            state["bar"].close()
    return int(rc or 0)
