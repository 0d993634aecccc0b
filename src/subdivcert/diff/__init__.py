"""``subdivcert diff OLD NEW``: a semantic comparison of two ``generated/`` trees (or two files).

Each change is classed (:mod:`.change`): ``verdict``, ``value``, ``added``,
``removed`` (the semantic ones), ``proof`` (a cover, bracket or hint changed, the
claim did not) or ``bytes`` (formatting and renderings).  Exact values are compared
exactly; an endpoint given as an algebraic number is compared as a number, so a
new defining polynomial with the same root is a representation change
(:mod:`.algebraic`).  The diff proves nothing itself: ``subdivcert check``
re-proves the certificates; the diff says what the claims are and how they moved.

Library use::

    from subdivcert.diff import diff_paths
    report = diff_paths("generated", "/tmp/regen")
    report.semantic, report.changes, report.text()

Modules: ``algebraic`` (exact numbers), ``certs`` (certificates), ``tables`` (CSV,
ledger), ``tree`` (walking trees), ``render`` (text, JSON, Markdown), ``cli``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from . import render
from .change import CLASSES, SEMANTIC, Change, DiffInputError
from .tree import diff_file, diff_trees, read_bytes

__all__ = ["Change", "CLASSES", "DiffInputError", "Report", "diff_paths", "main"]


@dataclass
class Report:
    old: str
    new: str
    changes: list[Change]
    files: int  # files compared

    @property
    def semantic(self) -> bool:
        return any(c.cls in SEMANTIC for c in self.changes)

    def text(self) -> str:
        return render.text(self)

    def json(self) -> str:
        return render.as_json(self)

    def markdown(self) -> str:
        return render.markdown(self)


def diff_paths(old, new) -> Report:
    """Compare two trees (directories) or two files.  Raises :class:`DiffInputError` (one
    line) for a missing path, a directory against a file, a corrupt file or two schema versions."""
    po, pn = Path(old), Path(new)
    for label, p in (("OLD", po), ("NEW", pn)):
        if not p.exists():
            raise DiffInputError(f"{label} {p}: no such file or directory")
    if po.is_dir() and pn.is_dir():
        changes, n = diff_trees(po, pn)
        return Report(str(old), str(new), changes, n)
    if po.is_dir() or pn.is_dir():
        raise DiffInputError(f"{po} and {pn}: give two trees (directories) or two files, not one of each")
    a, b = read_bytes(po, str(po)), read_bytes(pn, str(pn))
    rel = pn.name if po.name == pn.name else f"{po.name} -> {pn.name}"
    return Report(str(old), str(new), diff_file(rel, a, b) if a != b else [], 1)


def main(argv=None, prog: str = "subdivcert diff") -> int:
    from .cli import main as _main

    return _main(argv, prog)
