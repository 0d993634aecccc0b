"""``subdivcert range``: the parameter set of a family where C^gamma is
certified (the tension engine), each component with a whole-interval cover."""
from __future__ import annotations

import inspect
import sys
from fractions import Fraction

from ..certificates import family_record, fmt_decimal, fmt_rational
from .common import (EXIT_FAIL, EXIT_OK, EXIT_USAGE, UsageError, add_command, check_ell, out, parse_mask,
                     parse_window, refuse_if_too_large, resolve)
from .executors import executor

SCHEMA_RANGE = "subdivcert-range/1"
EPILOG = ("examples:\n  subdivcert range dgl --gamma 1 --ell 6 --window 0,1/4\n"
          "  subdivcert range clly:4 --gamma 3 --json\n"
          "  subdivcert range --a0 \"1/4,3/4,3/4,1/4\" --a1 \"1,-1,-1,1\" --offset -2 --gamma 1\n"
          "Prints the set of parameters in the window where N_ell(b_gamma) < 1, each component with\n"
          "a whole-interval cover and certified (or exact) endpoints.  Exit 2 if the window holds\n"
          "no admissible point.")


def add_parser(sub) -> None:
    a = add_command(sub, "range", "the parameter set of a family where C^gamma is certified (tension engine)", EPILOG)
    a.add_argument("family", nargs="?", metavar="FAMILY", help="registry family: clly:L, dfh-tension, dgl")
    a.add_argument("--a0", metavar="MASK", help="user family: a_t = a0 + t*a1, first coefficient at z^OFFSET")
    a.add_argument("--a1", metavar="MASK")
    a.add_argument("--offset", type=int, default=0, metavar="K")
    a.add_argument("--gamma", type=int, required=True, metavar="G")
    a.add_argument("--ell", type=int, default=None, metavar="L", help="ell of the norm (default 13)")
    a.add_argument("--window", metavar="a,b", help="search window (default: the engine's, proved to contain the whole set)")
    a.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="local worker processes, used when the engine accepts an executor (one range runs serially otherwise; a note says so)")
    a.add_argument("--dask", metavar="ADDRESS", help="an existing Dask scheduler, same condition as --jobs")
    a.add_argument("--json", action="store_true", help="machine-readable output (schema subdivcert-range/1)")
    a.add_argument("--progress", action="store_true", help="show the engine's progress on stderr")


def _family_arg(args):
    from ..laurent import Laurent
    from ..schemes import Family

    if args.family and (args.a0 or args.a1):
        raise UsageError("give either FAMILY or --a0/--a1, not both")
    if args.family:
        fam = resolve(args.family, None, 0, need_scheme=False)
        if not isinstance(fam, Family):
            raise UsageError(f"{args.family} is a single scheme, not a family (see `subdivcert list`)")
        return fam
    if not (args.a0 and args.a1):
        raise UsageError("give a registry FAMILY (e.g. clly:4) or both --a0 and --a1 masks")
    a0 = Laurent.from_coeffs(parse_mask(args.a0), args.offset)
    a1 = Laurent.from_coeffs(parse_mask(args.a1), args.offset)
    if a1.is_zero():
        raise UsageError("--a1 is identically zero: that is a single scheme, use `analyze`")
    return Family("user", a0, a1, "t", "user family a0 + t a1")


def _rat_or_none(x):
    if x is None:
        return None
    if isinstance(x, (int, Fraction)):
        return fmt_rational(x)
    try:
        from ..laurent import to_fraction

        return fmt_rational(to_fraction(x))
    except (TypeError, ValueError):
        return str(x)


def _end_summary(end) -> dict:
    ex = getattr(end, "exact", None)
    d = {"type": getattr(end, "type", None), "t_in": _rat_or_none(getattr(end, "t_in", None)),
         "t_out": _rat_or_none(getattr(end, "t_out", None)), "exact": None}
    if ex is not None:
        d["exact"] = {"defining_poly": [str(c) for c in getattr(ex, "defining_poly", [])],
                      "isolating": [_rat_or_none(x) for x in getattr(ex, "isolating", [])],
                      "decimal": str(getattr(ex, "decimal", ""))}
    return d


def _end_text(end) -> str:
    ex = getattr(end, "exact", None)
    if ex is not None:
        return f"{ex.decimal}... (exact: root of {list(ex.defining_poly)} in {[str(x) for x in ex.isolating]})"
    t_in, t_out = getattr(end, "t_in", None), getattr(end, "t_out", None)
    if t_in is not None and t_out is not None and t_in != t_out:
        return f"between {fmt_decimal(t_in, 14)} (in) and {fmt_decimal(t_out, 14)} (out) [{end.type}]"
    if t_in is not None:
        return f"{fmt_rational(t_in)} [{end.type}]"
    return f"[{getattr(end, 'type', '?')}]"


def run(args) -> int:
    fam = _family_arg(args)
    fam.check_convergence_conditions()  # before any work: a_t(1) = 2 for every t
    if args.gamma < 0:
        raise UsageError("--gamma must be >= 0")
    window = parse_window(args.window) if args.window else None
    ell = 13 if args.ell is None else args.ell
    check_ell(ell)
    pts = fam.divisibility_points(args.gamma)
    if pts is not None:
        if not pts:
            raise UsageError(f"no {fam.param} makes (1+z)^{args.gamma + 1} divide a_{fam.param} of {fam.name}: C^{args.gamma} is impossible")
        if window is not None and not any(window[0] <= t <= window[1] for t in pts):
            raise UsageError(f"window [{window[0]}, {window[1]}] contains no admissible point: (1+z)^{args.gamma + 1} divides a_{fam.param} only at {fam.param} = {', '.join(map(str, pts))}")
    b0 = fam.a0 if pts is not None else fam.difference(args.gamma)[0]
    refuse_if_too_large(b0, ell, False)
    try:
        from .. import tension
    except ImportError as e:
        print(f"subdivcert range: the tension engine (subdivcert.tension) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    if window is None and hasattr(tension, "default_window") and pts is None:
        window = tension.default_window(fam, args.gamma, ell)
    kwargs = {"progress": (lambda m: print(m, file=sys.stderr, flush=True)) if args.progress else None}
    ex, close, abort = executor(args.jobs, args.dask)
    try:
        if ex is not None:
            if "executor" in inspect.signature(tension.certify_range).parameters:
                kwargs["executor"] = ex
            else:
                print("subdivcert range: note: this tension engine runs serially (no executor parameter)", file=sys.stderr)
        res = tension.certify_range(fam, args.gamma, ell, window, **kwargs)
    except BaseException:
        abort()
        raise
    close()
    comps = list(getattr(res, "components", []) or [])
    points = [{"t": _rat_or_none(getattr(p, "t", p)), "norm": _rat_or_none(getattr(p, "norm", None)),
               "ell": getattr(p, "ell", ell), "inside": getattr(p, "inside", None)}
              for p in (getattr(res, "points", []) or [])]
    rec = {
        "schema": SCHEMA_RANGE,
        "family": family_record(fam),
        "gamma": args.gamma,
        "ell": ell,
        "window": None if window is None else [fmt_rational(window[0]), fmt_rational(window[1])],
        "kind": res.kind,
        "components": [{"lower": _end_summary(c.lower), "upper": _end_summary(c.upper),
                        "cover_size": len(getattr(c, "cover", []) or [])} for c in comps],
        "points": points,
        "certificate": res.record() if hasattr(res, "record") else None,
    }
    if args.json:
        out(rec)
    else:
        if res.kind == "point":
            print(f"{fam.name}: C^{args.gamma} needs (1+z)^{args.gamma + 1} | a_{fam.param}, which holds only at isolated {fam.param}: point")
        else:
            print(f"{fam.name}: C^{args.gamma} by N_{ell}(b_{args.gamma}({fam.param})) < 1, window [{', '.join(rec['window'] or [])}]: {res.kind}")
        if len(comps) > 1:
            print(f"  {len(comps)} connected components")
        for i, c in enumerate(comps):
            print(f"  component {i + 1}: lower {_end_text(c.lower)}")
            print(f"               upper {_end_text(c.upper)}")
            print(f"               whole-interval cover: {len(getattr(c, 'cover', []) or [])} sub-intervals, each with N <= bound < 1")
        for p in points:
            rel = "<" if p["inside"] else ">="
            print(f"  point {fam.param} = {p['t']} (the only {fam.param} with (1+z)^{args.gamma + 1} | a): "
                  f"N_{p['ell']}(b_{args.gamma}) = {p['norm']} {rel} 1")
    undecided = getattr(res, "undecided", None)
    if undecided:
        print(f"subdivcert range: note: {len(undecided)} sub-interval(s) left undecided (not claimed either way)", file=sys.stderr)
    if res.kind == "point" and points and not all(p["inside"] for p in points):
        print(f"subdivcert range: no admissible point: N_{ell}(b_{args.gamma}) >= 1 at the only divisibility point(s)", file=sys.stderr)
        return EXIT_USAGE
    if res.kind == "empty":
        print(f"subdivcert range: no admissible point: N_{ell}(b_{args.gamma}) >= 1 (or no divisibility) on the whole window (proof in the record)", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK
