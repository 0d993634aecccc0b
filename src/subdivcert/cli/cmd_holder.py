"""``subdivcert holder``: certified lower/upper bounds of the Hölder exponent."""
from __future__ import annotations

import sys
from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational, scheme_record
from .common import EXIT_FAIL, EXIT_OK, add_command, out, param_str, scheme_arg, scheme_args

SCHEMA_HOLDER = "subdivcert-holder/1"
EPILOG = "examples:\n  subdivcert holder dfh\n  subdivcert holder dfh2n:3 --json"


def add_parser(sub) -> None:
    a = add_command(sub, "holder", "certified lower/upper bounds of the Hölder exponent (exact where they meet)", EPILOG)
    scheme_args(a)


def _plain(x):
    """JSON-able view of a holder result field (Fractions as "p/q")."""
    import dataclasses

    if x is None or isinstance(x, (bool, int, str)):
        return x
    if isinstance(x, float):
        return x
    if isinstance(x, Fraction):
        return fmt_rational(x)
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if hasattr(x, "record"):
        return _plain(x.record())
    if dataclasses.is_dataclass(x):
        return {f.name: _plain(getattr(x, f.name)) for f in dataclasses.fields(x)}
    return str(x)


def run(args) -> int:
    s = scheme_arg(args)
    try:
        from ..holder import holder_bounds
    except ImportError as e:
        print(f"subdivcert holder: the Hölder module (subdivcert.holder) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    res = holder_bounds(s)
    rec = _plain(res)
    get = (lambda k: rec.get(k)) if isinstance(rec, dict) else (lambda k: None)
    doc = {"schema": SCHEMA_HOLDER, "scheme": scheme_record(s), "param": param_str(args),
           "lower": get("lower"), "upper": get("upper"), "exact": get("exact"), "details": rec}
    if args.json:
        out(doc)
        return EXIT_OK
    print(f"Hölder regularity of {s.name}:")
    dec = lambda x: "unknown" if x is None else f"{x} = {fmt_decimal(Fraction(x), 8)}"
    print(f"  lower bound  {dec(doc['lower'])}  (certified, from norms)")
    print(f"  upper bound  {dec(doc['upper'])}  (certified, from spectral radii)")
    print(f"  exact        {doc['exact'] if doc['exact'] is not None else 'not determined (bounds do not meet)'}")
    return EXIT_OK
