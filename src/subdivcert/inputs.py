"""Exact input: rationals, masks, windows and scheme names, read exactly and
checked before any work starts (shared by the CLI and the Python API).

Bad input raises :class:`InputError` (a ``ValueError``) with a one-line
message; the CLI prints it and exits with code 2.
"""
from __future__ import annotations

import re
from fractions import Fraction


class InputError(ValueError):
    """Bad user input (a malformed rational, an empty mask, a misused parameter): one line."""


MAX_EXPONENT = 4000  # "1e999999999" would build a billion-digit integer
# input limits, checked before any work (issue 14 finding 8)
MAX_MASK = 4096       # coefficients of a raw mask
MAX_NAME_SIZE = 256   # the size parameter of bspline:D, dd:2N, dfh2n:N, clly:L
MAX_ELL = 40          # b^[l] has >= 2^l coefficients: 2^40 ~ 1.1e12 is far beyond any memory limit
INT_STR_DIGITS = 200_000  # explicit cap on int <-> str conversions of exact results (Python's default: 4300)
_RATIONAL_RE = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?(\s*/\s*[-+]?\d+)?\s*$")


def parse_rational(text: str, what: str = "rational") -> Fraction:
    """``"p/q"``, an integer or a finite decimal, read exactly.  Raises InputError."""
    m = _RATIONAL_RE.match(str(text)) if text is not None else None
    if m is None:
        raise InputError(f"malformed {what} {text!r}: expected an exact rational like -5/128 or 0.25")
    if m.group(3) and abs(int(m.group(3)[1:])) > MAX_EXPONENT:
        raise InputError(f"malformed {what} {text!r}: decimal exponent beyond +-{MAX_EXPONENT}")
    try:
        return Fraction(str(text).replace(" ", ""))
    except ZeroDivisionError:
        raise InputError(f"malformed {what} {text!r}: zero denominator") from None
    except ValueError as e:
        raise InputError(f"malformed {what} {text!r}: {e}") from None


def parse_mask(text: str) -> list[Fraction]:
    """A comma-separated list of exact rationals (``"-1/16,0,9/16,1,9/16,0,-1/16"``)."""
    if str(text).count(",") >= MAX_MASK:
        raise InputError(f"the mask has more than {MAX_MASK} coefficients (the limit of this command)")
    items = [s.strip() for s in str(text).split(",")]
    if all(s == "" for s in items):
        raise InputError("empty mask: give the coefficients as \"c0,c1,...\"")
    return [parse_rational(s, "mask coefficient") for s in items]


def parse_window(text: str) -> tuple[Fraction, Fraction]:
    parts = str(text).split(",")
    if len(parts) != 2:
        raise InputError(f"malformed window {text!r}: expected a,b with rationals a < b")
    a, b = (parse_rational(p, "window end") for p in parts)
    if not a < b:
        raise InputError(f"empty window [{a}, {b}]: need a < b")
    return a, b


def _looks_like_mask(spec: str) -> bool:
    return "," in spec or bool(_RATIONAL_RE.match(spec))


def as_rational(x, what: str = "rational") -> Fraction:
    """An exact rational from a ``"p/q"`` / decimal string (:func:`parse_rational`),
    an int, a Fraction, a flint ``fmpq``/``fmpz`` or a SymPy Rational.  A float is
    refused: it is not exact (``0.1`` is not 1/10); pass ``"0.1"`` or ``Fraction(1, 10)``.
    """
    if isinstance(x, str):
        return parse_rational(x, what)
    if isinstance(x, float):
        raise InputError(f"{what} {x!r} is a float, which is not exact: pass a string like '{x!r}' or a Fraction")
    from .laurent import to_fraction

    try:
        return to_fraction(x)
    except (TypeError, ValueError) as e:
        raise InputError(f"{what} {x!r}: {e}") from None


def as_mask(mask, what: str = "mask") -> list[Fraction]:
    """A mask as exact rationals: a comma-separated string or a sequence of exact numbers."""
    if isinstance(mask, str):
        return parse_mask(mask)
    items = list(mask)
    if not items:
        raise InputError(f"empty {what}: give the coefficients c0, c1, ...")
    return [as_rational(c, f"{what} coefficient") for c in items]


def resolve(spec: str, param=None, offset: int = 0, need_scheme: bool = True, flag: str = "--param"):
    """A registry name or a raw mask -> Scheme (or Family when ``need_scheme`` is False
    and no ``param`` is given).  Raises InputError / SchemeError on bad input.

    ``flag`` names the parameter in messages (``--param`` for the CLI, ``param=`` for the API).
    """
    from .families import lookup
    from .schemes import Family, Scheme

    if _looks_like_mask(spec):
        if param is not None:
            raise InputError(f"{flag} applies to a registry family, not to a raw mask")
        return Scheme.from_mask(parse_mask(spec), offset, name="user")
    size = re.fullmatch(r"([a-z0-9-]+):(\d+)", spec)
    if size and (len(size.group(2)) > 6 or int(size.group(2)) > MAX_NAME_SIZE):
        raise InputError(f"{spec}: the size {size.group(2)[:12]} is beyond the limit {MAX_NAME_SIZE} of this command")
    obj = lookup(spec)
    if isinstance(obj, Family):
        if param is None:
            if need_scheme:
                example = f"{flag} {obj.param.upper()} (e.g. {flag} 1/32)" if flag.startswith("--") else f"{flag} (e.g. {flag}\"1/32\")"
                raise InputError(f"{spec} is a family in {obj.param}: give {example}")
            return obj
        return obj.at(as_rational(param, f"{flag.strip('-=')} ({obj.param})") if not isinstance(param, str)
                      else parse_rational(param, f"{flag} ({obj.param})"))
    if param is not None:
        raise InputError(f"{spec} is a single scheme; {flag} applies only to families")
    return obj


def check_norm_size(b, ell: int, exact: bool) -> None:
    """Refuse (``norms.NormTooLarge``, with the estimate) an ``N_ell`` that would not
    fit the memory limit: checked before work starts."""
    from . import norms

    est = norms.estimate_bytes(b, ell, exact)
    if est > norms.DEFAULT_MEMORY_LIMIT:
        raise norms.NormTooLarge(f"N_{ell} ({'exact' if exact else 'certified'} path) needs about {est / 2 ** 30:.1f} GiB "
                                 f"({norms.iterated_length(b, ell)} coefficients); the limit is "
                                 f"{norms.DEFAULT_MEMORY_LIMIT / 2 ** 30:.1f} GiB: lower --ell")


def check_ell(ell, what: str = "--ell") -> None:
    if isinstance(ell, bool) or not isinstance(ell, int):
        raise InputError(f"{what} must be an integer (got {ell!r})")
    if ell < 1:
        raise InputError(f"{what} must be >= 1 (got {ell})")
    if ell > MAX_ELL:
        from .norms import NormTooLarge

        raise NormTooLarge(f"{what} {ell}: b^[l] has at least 2^l - 1 coefficients (2^{MAX_ELL} ~ 1.1e12 is beyond any "
                           f"memory limit); use {what} <= {MAX_ELL}")


def check_range_size(b0, b1, ell: int) -> None:
    """The range engine's memory before it starts: the Taylor stores hold every coefficient of
    ``(b0 + t b1)^[l]`` (the union of both supports) as l + 1 Taylor coefficients."""
    from . import norms
    from .laurent import Laurent

    sup = [x.support for x in (b0, b1) if not x.is_zero()]
    lo, hi = min(a for a, _ in sup), max(b for _, b in sup)
    est = norms.estimate_bytes(Laurent.from_coeffs([1] * (hi - lo + 1), lo), ell, False) * (ell + 2)
    if est > norms.DEFAULT_MEMORY_LIMIT:
        raise norms.NormTooLarge(f"range at l = {ell} needs about {est / 2 ** 30:.1f} GiB (b_gamma(t)^[l] as polynomials in t, "
                                 f"{hi - lo + 1} taps); the limit is {norms.DEFAULT_MEMORY_LIMIT / 2 ** 30:.1f} GiB: lower --ell")
