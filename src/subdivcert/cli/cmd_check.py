"""``subdivcert check``: re-prove certificate files with the independent
checker (``subdivcert.checker``, standard library only).  Options this parser
does not know are passed to the checker unchanged."""
from __future__ import annotations

import inspect
import os
import sys

from .common import EXIT_FAIL, EXIT_USAGE, UsageError, add_command, progress_args, progress_enabled

EPILOG = ("examples:\n  subdivcert check generated/certificates/core/dfh_C2.json\n"
          "  subdivcert check --all generated\n  subdivcert check --sample 20 --all generated\n"
          "Exit 0: every certificate re-proved; 1: some failed; 2: unreadable input.\n"
          "A progress bar (files re-proved, rate, ETA) shows on stderr when it is a terminal\n"
          "(--progress: always; --quiet: never).")


def add_parser(sub) -> None:
    a = add_command(sub, "check", "re-prove certificate files with the independent checker", EPILOG)
    a.add_argument("paths", nargs="*", metavar="PATH")
    a.add_argument("--all", metavar="DIR", help="every certificate under DIR")
    a.add_argument("--sample", type=int, metavar="N", help="a deterministic sample of N certificates")
    progress_args(a)


def run(args, extra) -> int:
    try:
        from ..checker import main as checker_main
    except ImportError as e:
        print(f"subdivcert check: the checker (subdivcert.checker) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    argv = list(args.paths)
    if args.all:
        argv += ["--all", args.all]
    if args.sample is not None:
        if args.sample < 1:
            raise UsageError(f"--sample must be >= 1 (got {args.sample})")
        argv += ["--sample", str(args.sample)]
    argv += extra
    if not argv:
        raise UsageError("give certificate files, --all DIR or --sample N")
    for p in args.paths:
        if not os.path.exists(p):
            print(f"subdivcert check: cannot read {p}: no such file", file=sys.stderr)
            return EXIT_USAGE
    if args.quiet and _checker_knows("--quiet"):
        argv.append("--quiet")
    enabled = progress_enabled(args)
    if (enabled is False or (enabled is None and not sys.stderr.isatty())
            or "progress" not in inspect.signature(checker_main).parameters):
        return int(checker_main(argv) or 0)
    return _with_bar(checker_main, argv)


def _checker_knows(option: str) -> bool:
    from ..checker import cli as checker_cli

    return any(option in a.option_strings for a in checker_cli._parser()._actions)


def _with_bar(checker_main, argv) -> int:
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
        rc = checker_main(argv, progress=progress)
    finally:
        sys.stdout = real
        if state["bar"] is not None:
            state["bar"].update()
            state["bar"].close()
    return int(rc or 0)
