"""One classified difference between two ``generated/`` trees, and the exact number texts.

Classes, from the most to the least serious (``CLASSES``):

* ``verdict``  a claim's status (reproduced, differs, improved, unverifiable) or a
  certificate's kind (interval, point, empty, unknown, ...) changed;
* ``value``    an exact value changed or an endpoint moved (by how much: an exact
  rational, or a proved enclosure of the move);
* ``added`` / ``removed``  a certificate, ledger row, table row or file appeared / went;
* ``proof``    a cover, bracket, witness or hint changed while the claim is identical;
* ``bytes``    nothing semantic: formatting, a rendering (decimal, text, figure) or the
  tool versions of the manifest.

The first four are *semantic*: ``subdivcert diff`` exits 1 when any is present.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from ..certificates import fmt_decimal

CLASSES = ("verdict", "value", "added", "removed", "proof", "bytes")
SEMANTIC = frozenset(CLASSES[:4])
TITLES = {"verdict": "verdict", "value": "value", "added": "added", "removed": "removed",
          "proof": "proof only", "bytes": "bytes only"}


class DiffInputError(Exception):
    """Bad input (missing tree, corrupt file, two schema versions): one line, exit code 2."""


@dataclass(frozen=True, order=True)
class Change:
    """``cls`` (one of :data:`CLASSES`), the file (relative to the tree), where in it
    (a claim id, a table row, ``component 1 lower end``), what changed, the old and new
    values as text (exact), and a detail (by how much, or why it is not semantic)."""

    cls: str
    file: str
    where: str = ""
    what: str = ""
    old: str | None = None
    new: str | None = None
    detail: str = ""
    claims: tuple[str, ...] = field(default=(), compare=False)  # ledger claims proved by this file
    exact: dict | None = field(default=None, compare=False)  # the full exact old/new/move for --json

    def __post_init__(self):
        assert self.cls in CLASSES, self.cls

    @property
    def semantic(self) -> bool:
        return self.cls in SEMANTIC

    def record(self) -> dict:
        d = {"class": self.cls, "file": self.file, "where": self.where, "what": self.what,
             "old": self.old, "new": self.new, "detail": self.detail}
        if self.claims:
            d["claims"] = list(self.claims)
        if self.exact:
            d["exact"] = self.exact
        return d


def sort_key(c: Change):
    return (CLASSES.index(c.cls), c.file, c.where, c.what, c.old or "", c.new or "", c.detail)


def rat(x) -> str:
    """An exact rational as ``p/q``; a long one as a proved 12-digit enclosure (outward rounding)."""
    x = Fraction(x)
    s = str(x)
    if len(s) <= 40:
        return s
    return f"in [{fmt_decimal(x, 12, 'down')}, {fmt_decimal(x, 12, 'up')}] (a {len(s)}-character rational)"


def signed_rational(d) -> str:
    """An exact signed move: ``+1/1024``, or a proved enclosure when the rational is long."""
    d = Fraction(d)
    s = ("+" if d > 0 else "") + str(d)
    if len(s) <= 40:
        return s
    return enclosure(d, d, 4, force=True) + f" (encloses the exact {len(s)}-character rational)"


def enclosure(lo, hi, digits: int = 3, force: bool = False) -> str:
    """The interval ``[lo, hi]`` printed with outward rounding, so the printed interval is proved."""
    lo, hi = Fraction(lo), Fraction(hi)
    if lo == hi and not force:
        return signed_rational(lo)
    plus = "+" if lo > 0 else ""
    return f"{plus}[{fmt_decimal(lo, digits, 'down')}, {fmt_decimal(hi, digits, 'up')}]"
