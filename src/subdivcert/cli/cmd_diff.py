"""``subdivcert diff OLD NEW``: its argument parser and logic live in :mod:`subdivcert.diff`
(exit 0 no semantic change, 1 semantic change, 2 bad input)."""
from __future__ import annotations


def add_parser(sub):
    # listed for `subdivcert --help`; main() hands `diff ...` to subdivcert.diff before parsing
    return sub.add_parser("diff", help="compare two generated/ trees semantically (subdivcert diff --help)", add_help=False)


def run_raw(argv) -> int:
    from ..diff import main as diff_main

    return diff_main(argv, prog="subdivcert diff")
