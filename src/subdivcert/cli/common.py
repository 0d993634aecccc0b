"""What every ``subdivcert`` command shares: exit codes, the usage error, the
one-line argparse parser, exact parsing of rationals / masks / windows,
``resolve()`` (a registry name or a raw mask to a Scheme or Family), the
limits checked before work starts, and the output helpers.

Nothing here computes mathematics: the numbers come from the core modules.
"""
from __future__ import annotations

import argparse
import re
import sys
from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational, json_text

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2
EXIT_SIGINT, EXIT_SIGTERM = 130, 143


class UsageError(Exception):
    """Bad command-line input: reported in one line, exit code 2."""


class Terminated(BaseException):
    """Raised in the main process by the SIGTERM handler (exit code 143)."""


# ------------------------------------------------------------------ parsing
class Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (exit 2) instead of usage + error."""

    def error(self, message):  # noqa: D401 - argparse API
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


FORMATTER = argparse.RawDescriptionHelpFormatter
MAX_EXPONENT = 4000  # "1e999999999" would build a billion-digit integer
NEGATIVE_VALUE_RE = re.compile(r"^-\.?\d")
_RATIONAL_RE = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?(\s*/\s*[-+]?\d+)?\s*$")


def add_command(sub, name: str, help_: str, epilog: str):
    """One subcommand parser with the shared formatter, its help as description."""
    return sub.add_parser(name, help=help_, description=help_, epilog=epilog, formatter_class=FORMATTER)


def scheme_args(q) -> None:
    """The arguments of a command on one scheme: SCHEME, --param, --offset, --json."""
    q.add_argument("scheme", metavar="SCHEME", help="registry name or raw mask \"c0,c1,...\"")
    q.add_argument("--param", metavar="T", help="the parameter of a family (exact rational)")
    q.add_argument("--offset", type=int, default=0, metavar="K", help="exponent of the first raw-mask coefficient (default 0)")
    q.add_argument("--json", action="store_true", help="machine-readable output (see README)")


def parse_rational(text: str, what: str = "rational") -> Fraction:
    """``"p/q"``, an integer or a finite decimal, read exactly.  Raises UsageError."""
    m = _RATIONAL_RE.match(str(text)) if text is not None else None
    if m is None:
        raise UsageError(f"malformed {what} {text!r}: expected an exact rational like -5/128 or 0.25")
    if m.group(3) and abs(int(m.group(3)[1:])) > MAX_EXPONENT:
        raise UsageError(f"malformed {what} {text!r}: decimal exponent beyond +-{MAX_EXPONENT}")
    try:
        return Fraction(str(text).replace(" ", ""))
    except ZeroDivisionError:
        raise UsageError(f"malformed {what} {text!r}: zero denominator") from None
    except ValueError as e:
        raise UsageError(f"malformed {what} {text!r}: {e}") from None


def parse_mask(text: str) -> list[Fraction]:
    """A comma-separated list of exact rationals (``"-1/16,0,9/16,1,9/16,0,-1/16"``)."""
    items = [s.strip() for s in str(text).split(",")]
    if all(s == "" for s in items):
        raise UsageError("empty mask: give the coefficients as \"c0,c1,...\"")
    return [parse_rational(s, "mask coefficient") for s in items]


def parse_window(text: str) -> tuple[Fraction, Fraction]:
    parts = str(text).split(",")
    if len(parts) != 2:
        raise UsageError(f"malformed window {text!r}: expected a,b with rationals a < b")
    a, b = (parse_rational(p, "window end") for p in parts)
    if not a < b:
        raise UsageError(f"empty window [{a}, {b}]: need a < b")
    return a, b


def _looks_like_mask(spec: str) -> bool:
    return "," in spec or bool(_RATIONAL_RE.match(spec))


def resolve(spec: str, param=None, offset: int = 0, need_scheme: bool = True):
    """A registry name or a raw mask -> Scheme (or Family when ``need_scheme`` is False
    and no ``param`` is given).  Raises UsageError / SchemeError on bad input."""
    from ..families import lookup
    from ..schemes import Family, Scheme

    if _looks_like_mask(spec):
        if param is not None:
            raise UsageError("--param applies to a registry family, not to a raw mask")
        return Scheme.from_mask(parse_mask(spec), offset, name="user")
    obj = lookup(spec)
    if isinstance(obj, Family):
        if param is None:
            if need_scheme:
                raise UsageError(f"{spec} is a family in {obj.param}: give --param {obj.param.upper()} (e.g. --param 1/32)")
            return obj
        return obj.at(parse_rational(param, f"--param ({obj.param})"))
    if param is not None:
        raise UsageError(f"{spec} is a single scheme; --param applies only to families")
    return obj


def scheme_arg(args):
    """The scheme of ``args`` (SCHEME, --param, --offset), checked to converge."""
    s = resolve(args.scheme, args.param, args.offset)
    s.check_convergence_conditions()
    return s


def check_ell(ell: int, what: str = "--ell") -> None:
    if ell < 1:
        raise UsageError(f"{what} must be >= 1 (got {ell})")


def refuse_if_too_large(b, ell: int, exact: bool) -> None:
    """Estimate first and refuse with the estimate (``norms.NormTooLarge``)."""
    from .. import norms

    est = norms.estimate_bytes(b, ell, exact)
    if est > norms.DEFAULT_MEMORY_LIMIT:
        raise norms.NormTooLarge(f"N_{ell} ({'exact' if exact else 'certified'} path) needs about {est / 2 ** 30:.1f} GiB "
                                 f"({norms.iterated_length(b, ell)} coefficients); the limit is "
                                 f"{norms.DEFAULT_MEMORY_LIMIT / 2 ** 30:.1f} GiB: lower --ell")


# ------------------------------------------------------------------ output
def show_exact(q: Fraction) -> str:
    """``p/q = decimal`` for the terminal; a long rational is abbreviated (``--json`` has it in full)."""
    r = fmt_rational(q)
    if len(r) <= 40:
        return f"{r} = {fmt_decimal(q, 15)}" if q.denominator != 1 else r
    return f"{fmt_decimal(q, 15, 'down' if q > 0 else 'up')}... (truncated; an exact rational with a {len(str(q.denominator))}-digit denominator; --json prints it)"


def out(obj) -> None:
    """Write ``obj`` as the canonical JSON text on stdout."""
    sys.stdout.write(json_text(obj))


def param_str(args):
    return None if getattr(args, "param", None) is None else fmt_rational(parse_rational(args.param))
