"""Command-line interface (placeholder: being completed by the CLI work)."""
from __future__ import annotations

import argparse
import sys


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="subdivcert")
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("reproduce")
    r.add_argument("--out", default="generated")
    r.add_argument("--only", action="append")
    r.add_argument("--jobs", type=int, default=1)
    args = p.parse_args(argv)
    if args.cmd == "reproduce":
        from concurrent.futures import ProcessPoolExecutor

        from .reproduce import run

        if args.jobs > 1:
            with ProcessPoolExecutor(args.jobs) as ex:
                run(args.out, args.only, ex)
        else:
            run(args.out, args.only, None)
    return 0
