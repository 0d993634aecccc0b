"""Strict reading of certificate fields (standard library only).

Rationals must be JSON strings ``"p"`` or ``"p/q"`` (``str(Fraction)``); floats
are never accepted.  Any structural problem raises
:class:`~subdivcert.checker.result.CertificateFormatError` with one line.
"""
from __future__ import annotations

import re
from fractions import Fraction

from .result import CertificateFormatError

_RAT = re.compile(r"^-?[0-9]+(/[0-9]+)?$")
MAX_DIGITS = 20000  # a rational longer than this is refused as corrupt


def rational(x, what: str) -> Fraction:
    if not isinstance(x, str) or len(x) > MAX_DIGITS or not _RAT.match(x):
        raise CertificateFormatError(f"{what}: expected an exact rational string 'p' or 'p/q', got {_short(x)}")
    try:
        return Fraction(x)
    except ZeroDivisionError:
        raise CertificateFormatError(f"{what}: zero denominator in {x!r}") from None


def integer(x, what: str, lo: int | None = None, hi: int | None = None) -> int:
    if isinstance(x, bool) or not isinstance(x, int):
        raise CertificateFormatError(f"{what}: expected an integer, got {_short(x)}")
    if (lo is not None and x < lo) or (hi is not None and x > hi):
        raise CertificateFormatError(f"{what}: {x} is outside [{lo}, {hi}]")
    return x


def field(obj: dict, key: str, what: str = ""):
    if not isinstance(obj, dict):
        raise CertificateFormatError(f"{what or 'record'}: expected an object, got {_short(obj)}")
    if key not in obj:
        raise CertificateFormatError(f"{what + ': ' if what else ''}missing field {key!r}")
    return obj[key]


def rlist(x, what: str, n: int | None = None) -> list[Fraction]:
    if not isinstance(x, list):
        raise CertificateFormatError(f"{what}: expected a list, got {_short(x)}")
    if n is not None and len(x) != n:
        raise CertificateFormatError(f"{what}: expected {n} entries, got {len(x)}")
    return [rational(v, f"{what}[{i}]") for i, v in enumerate(x)]


def laurent(rec, what: str) -> tuple[int, list[Fraction]]:
    """``{"mask": [...], "offset": k}`` -> ``(offset, coefficients)`` (may be all zero)."""
    mask = rlist(field(rec, "mask", what), what + ".mask")
    if not mask:
        raise CertificateFormatError(f"{what}.mask is empty")
    off = integer(field(rec, "offset", what), what + ".offset", -10 ** 6, 10 ** 6)
    return off, mask


def name(rec, what: str) -> str:
    v = field(rec, "name", what)
    if not isinstance(v, str):
        raise CertificateFormatError(f"{what}.name: expected a string")
    return v


def _short(x) -> str:
    s = repr(x)
    return s if len(s) <= 60 else s[:57] + "..."
