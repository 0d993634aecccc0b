"""``subdivcert check``: re-prove certificate files with the independent
checker (``subdivcert.checker``, standard library only).  Options this parser
does not know are passed to the checker unchanged."""
from __future__ import annotations

import os
import sys

from .common import EXIT_FAIL, EXIT_USAGE, UsageError, add_command

EPILOG = ("examples:\n  subdivcert check generated/certificates/core/dfh_C2.json\n"
          "  subdivcert check --all generated\n  subdivcert check --sample 20 --all generated\n"
          "Exit 0: every certificate re-proved; 1: some failed; 2: unreadable input.")


def add_parser(sub) -> None:
    a = add_command(sub, "check", "re-prove certificate files with the independent checker", EPILOG)
    a.add_argument("paths", nargs="*", metavar="PATH")
    a.add_argument("--all", metavar="DIR", help="every certificate under DIR")
    a.add_argument("--sample", type=int, metavar="N", help="a deterministic sample of N certificates")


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
    rc = checker_main(argv)
    return int(rc or 0)
