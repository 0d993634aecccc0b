"""``subdivcert holder``: certified lower/upper bounds of the Hölder exponent."""
from __future__ import annotations

import re
import sys
from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational, json_text, scheme_record
from .common import EXIT_FAIL, EXIT_OK, UsageError, add_command, out, param_str, scheme_arg, scheme_args

SCHEMA_HOLDER = "subdivcert-holder/1"
EPILOG = ("examples:\n  subdivcert holder dfh\n  subdivcert holder dfh2n:3 --json\n"
          "  subdivcert holder dd:6 --certificates /tmp/certs && subdivcert check /tmp/certs/dd_6_holder.json")


def add_parser(sub) -> None:
    a = add_command(sub, "holder", "certified lower/upper bounds of the Hölder exponent (exact where they meet)", EPILOG)
    scheme_args(a)
    a.add_argument("--certificates", metavar="DIR", help="write the polytope/spectral/holder certificates (JSON) into DIR")
    a.add_argument("--max-vertices", type=int, metavar="N", help="budget of the invariant polytope search (default 1500)")


def _holder_run(s, args):
    from ..regularity.holder import certificates, holder_bounds as _hb

    mv = getattr(args, "max_vertices", None)
    if mv is not None and mv < 1:
        raise UsageError(f"--max-vertices must be >= 1 (got {mv})")
    res = _hb(s, max_vertices=mv)
    cdir = getattr(args, "certificates", None)
    if cdir:
        from pathlib import Path

        from ..certificates import atomic_write_text

        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", s.name)
        for kind, rec in certificates(res).items():
            atomic_write_text(Path(cdir) / f"{stem}_{kind}.json", json_text(rec))
    return res


def _holder_text(res, doc) -> None:
    lo, up = res.lower, res.upper
    dec = lambda x, r: "unknown" if x is None else f"{x} = {fmt_decimal(Fraction(x), 10, r)}"  # noqa: E731
    how = "" if lo is None else (f"invariant polytope ({lo.polytope.mode}, rho = {lo.polytope.rho}, {len(lo.polytope.vertices)} vertices)"
                                if lo.method == "polytope" else f"norm N_{lo.ell}(b_{lo.gamma})")
    print(f"  lower bound  {dec(doc['lower'], 'down')}  (certified, {how})")
    print(f"  upper bound  {dec(doc['upper'], 'up')}  (certified, "
          + (f"eigenvalue of T_{''.join(map(str, up.word))} at gamma = {up.gamma})" if up else f"{res.upper_reason})"))
    print(f"  exact        {doc['exact'] if doc['exact'] is not None else 'not determined (bounds do not meet)'}")
    if res.polytope_status != "closed":
        print(f"  polytope     {res.polytope_status}: {res.polytope_reason}")
    for st in res.statements:
        print(f"  {st}")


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
        from .. import regularity  # noqa: F401  (the Hölder engine is available)
    except ImportError as e:
        print(f"subdivcert holder: the Hölder module (subdivcert.holder) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    res = _holder_run(s, args)
    rec = _plain(res)
    get = (lambda k: rec.get(k)) if isinstance(rec, dict) else (lambda k: None)
    doc = {"schema": SCHEMA_HOLDER, "scheme": scheme_record(s), "param": param_str(args),
           "lower": get("lower"), "upper": get("upper"), "exact": get("exact"), "details": rec}
    if args.json:
        out(doc)
        return EXIT_OK
    print(f"Hölder regularity of {s.name}:")
    _holder_text(res, doc)
    return EXIT_OK
