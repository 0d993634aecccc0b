"""The ``subdivcert`` command line (also ``python -m subdivcert``).

Commands: ``list``, ``analyze``, ``norm``, ``range``, ``holder``,
``reproduce``, ``check``.  Every command has ``--help`` with an example.

Exit codes (documented in README.md):

* 0  success;
* 1  an unexpected internal error (one line; ``SUBDIVCERT_DEBUG=1`` shows the
  traceback), or for ``check``: a certificate that is not re-proved;
* 2  bad input (malformed rational, empty mask, unknown name, non-convergent
  mask, gamma beyond the factor order, ell < 1, ell too large for memory,
  a window with no admissible point, unreadable certificate file);
* 130 / 143  interrupted by SIGINT (Ctrl-C) / SIGTERM.

Nothing here computes mathematics of its own: every number comes from the
core modules (``norms``, ``smoothness``, ``reproduction``, ``tension``,
``holder``); this module parses, validates, dispatches and formats.  The
``--json`` outputs are stable (their schemas are in README.md and pinned by
``tests/test_json_schemas.py``); each carries a ``"schema"`` tag.
"""
from __future__ import annotations

import argparse
import inspect
import json
import os
import re
import signal
import sys
import time
from fractions import Fraction

from .certificates import family_record, fmt_decimal, fmt_rational, json_text, scheme_record

SCHEMA_LIST = "subdivcert-list/1"
SCHEMA_ANALYZE = "subdivcert-analyze/1"
SCHEMA_NORM = "subdivcert-norm/1"
SCHEMA_RANGE = "subdivcert-range/1"
SCHEMA_HOLDER = "subdivcert-holder/1"

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2
REL_WIDTH = Fraction(1, 10 ** 9)  # `norm`: a float64 enclosure wider than this (relative) is tightened
EXIT_SIGINT, EXIT_SIGTERM = 130, 143


class UsageError(Exception):
    """Bad command-line input: reported in one line, exit code 2."""


class Terminated(BaseException):
    """Raised in the main process by the SIGTERM handler (exit code 143)."""


# ------------------------------------------------------------------ parsing
class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (exit 2) instead of usage + error."""

    def error(self, message):  # noqa: D401 - argparse API
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


_FORMATTER = argparse.RawDescriptionHelpFormatter
MAX_EXPONENT = 4000  # "1e999999999" would build a billion-digit integer
_NEGATIVE_VALUE_RE = re.compile(r"^-\.?\d")
_RATIONAL_RE = re.compile(r"^\s*[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?(\s*/\s*[-+]?\d+)?\s*$")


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
    from .families import lookup
    from .schemes import Family, Scheme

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


def _scheme_arg(args):
    s = resolve(args.scheme, args.param, args.offset)
    s.check_convergence_conditions()
    return s


def _check_ell(ell: int, what: str = "--ell") -> None:
    if ell < 1:
        raise UsageError(f"{what} must be >= 1 (got {ell})")


def _refuse_if_too_large(b, ell: int, exact: bool) -> None:
    """Estimate first and refuse with the estimate (``norms.NormTooLarge``)."""
    from . import norms

    est = norms.estimate_bytes(b, ell, exact)
    if est > norms.DEFAULT_MEMORY_LIMIT:
        raise norms.NormTooLarge(f"N_{ell} ({'exact' if exact else 'certified'} path) needs about {est / 2 ** 30:.1f} GiB "
                                 f"({norms.iterated_length(b, ell)} coefficients); the limit is "
                                 f"{norms.DEFAULT_MEMORY_LIMIT / 2 ** 30:.1f} GiB: lower --ell")


def _show_exact(q: Fraction) -> str:
    """``p/q = decimal`` for the terminal; a long rational is abbreviated (``--json`` has it in full)."""
    r = fmt_rational(q)
    if len(r) <= 40:
        return f"{r} = {fmt_decimal(q, 15)}" if q.denominator != 1 else r
    return f"{fmt_decimal(q, 15, 'down' if q > 0 else 'up')}... (truncated; an exact rational with a {len(str(q.denominator))}-digit denominator; --json prints it)"


def _out(obj) -> None:
    sys.stdout.write(json_text(obj))


def _param_str(args):
    return None if getattr(args, "param", None) is None else fmt_rational(parse_rational(args.param))


# -------------------------------------------------------------------- list
def cmd_list(args) -> int:
    from .families import registry
    from .schemes import Family

    rows = []
    for name, obj in registry().items():
        fam = isinstance(obj, Family)
        rows.append({"name": name, "kind": "family" if fam else "scheme",
                     "param": obj.param if fam else None, "description": obj.description})
    if args.json:
        _out({"schema": SCHEMA_LIST, "entries": rows,
              "parametric": ["bspline:D", "dd:2N", "dfh2n:N", "clly:L"]})
        return EXIT_OK
    w = max(len(r["name"]) for r in rows)
    for r in rows:
        p = f"family in {r['param']}" if r["param"] else "scheme"
        print(f"{r['name']:<{w}}  {p:<16}  {r['description']}")
    print("(bspline:D, dd:2N, dfh2n:N and clly:L accept any positive size)")
    return EXIT_OK


# ----------------------------------------------------------------- analyze
def cmd_analyze(args) -> int:
    from . import smoothness
    from .reproduction import analyze_properties

    _check_ell(args.ell_max, "--ell-max")
    s = _scheme_arg(args)
    props = analyze_properties(s)
    k = props["factor_order"]
    # an ell too large for memory is refused by the norms (estimate first, NormTooLarge)
    norms_list, best = [], None
    for gamma in range(0, k):
        cert = smoothness.certify(s, gamma, args.ell_max)
        if cert is None:
            norms_list.append({"gamma": gamma, "certified": False, "ell_max": args.ell_max})
            break
        best = cert
        norms_list.append({"gamma": gamma, "certified": True, "ell": cert.ell, "norm": fmt_rational(cert.norm),
                           "norm_decimal": fmt_decimal(cert.norm, 15)})
    smooth = None
    if best is not None:
        smooth = {"gamma": best.gamma, "ell": best.ell, "norm": fmt_rational(best.norm),
                  "norm_decimal": fmt_decimal(best.norm, 15), "method": "exact", "certificate": best.record()}
    out = {
        "schema": SCHEMA_ANALYZE,
        "scheme": scheme_record(s),
        "param": _param_str(args),
        "support": list(props["support"]),
        "phi_support": list(props["phi_support"]),
        "factor_order": k,
        "generation_degree": props["generation_degree"],
        "reproduction_degree": props["reproduction_degree"],
        "parametrization_shift": props["parametrization_shift"],
        "symmetry_center": props["symmetric"] or None,
        "ell_max": args.ell_max,
        "smoothness": smooth,
        "norm": smooth["norm"] if smooth else None,
        "norms": norms_list,
    }
    if args.json:
        _out(out)
        return EXIT_OK
    tau = Fraction(props["parametrization_shift"])
    kind = "primal" if tau.denominator == 1 else ("dual" if tau.denominator == 2 else "general")
    print(f"scheme           {s.name}")
    print(f"mask             [{', '.join(s.mask_strings())}]  (first coefficient at z^{s.offset})")
    print(f"support          [{props['support'][0]}, {props['support'][1]}]   basic limit function on [{props['phi_support'][0]}, {props['phi_support'][1]}]")
    print(f"factor order     (1+z)^{k} | a(z): sum rules of order {k}, generation degree {props['generation_degree']}")
    print(f"reproduction     degree {props['reproduction_degree']} at t_i = i + tau, tau = {tau} ({kind})")
    print(f"symmetric        {'about ' + props['symmetric'] if props['symmetric'] else 'no'}")
    for r in norms_list:
        if r["certified"]:
            print(f"gamma = {r['gamma']}        N_{r['ell']}(b_{r['gamma']}) = {_show_exact(Fraction(r['norm']))} < 1  (exact)")
        else:
            print(f"gamma = {r['gamma']}        not certified for ell <= {args.ell_max} (the test is sufficient only: unknown, not 'no')")
    if best is None:
        print("certified        no smoothness certified" + (" (no (1+z) factor)" if k == 0 else f" for ell <= {args.ell_max}"))
    else:
        print(f"certified        C^{best.gamma}  by N_{best.ell}(b_{best.gamma}) = {_show_exact(best.norm)} < 1 (Dyn 1992 Thm 3.4)")
    return EXIT_OK


# -------------------------------------------------------------------- norm
def cmd_norm(args) -> int:
    from . import norms

    _check_ell(args.ell)
    s = _scheme_arg(args)
    b = s.difference(args.gamma)
    _refuse_if_too_large(b, args.ell, args.exact)
    tier = "exact"
    if args.exact:
        j, v = norms.argmax_class_exact(b, args.ell)
        lo = hi = v
        method, value = "exact", v
        ltone = v < 1
    else:
        enc = norms.norm_enclosure(b, args.ell)
        tier = "float64"
        if enc.hi - enc.lo > REL_WIDTH * max(enc.hi, Fraction(1, 10 ** 300)) and hasattr(norms, "norm_enclosure_fixed"):
            # float64's proved bound is too wide (cancellation): the fixed-point tier, intersected
            f = norms.norm_enclosure_fixed(b, args.ell)
            enc = norms.Enclosure(max(enc.lo, f.lo), min(enc.hi, f.hi), f.argmax)
            tier = "fixed-point"
        lo, hi, j, method, value = enc.lo, enc.hi, enc.argmax, "enclosure", None
        ltone = enc.less_than_one()
    out = {
        "schema": SCHEMA_NORM,
        "scheme": scheme_record(s),
        "param": _param_str(args),
        "gamma": args.gamma,
        "ell": args.ell,
        "method": method,
        "tier": tier,
        "norm": None if value is None else fmt_rational(value),
        # outward-rounded to 17 significant digits: still a proved enclosure, and short
        "enclosure": [fmt_rational(Fraction(fmt_decimal(lo, 17, "down"))), fmt_rational(Fraction(fmt_decimal(hi, 17, "up")))],
        "lo_decimal": fmt_decimal(lo, 15, "down"),
        "hi_decimal": fmt_decimal(hi, 15, "up"),
        "less_than_one": ltone,
        "argmax_class": j,
    }
    if args.json:
        _out(out)
        return EXIT_OK
    name = f"N_{args.ell}(b_{args.gamma}) of {s.name}"
    if value is not None:
        print(f"{name} = {_show_exact(value)}  (exact; maximal class j = {j} mod 2^{args.ell})")
    else:
        print(f"{name} in [{out['lo_decimal']}, {out['hi_decimal']}]  (certified enclosure, {tier} tier; use --exact for the rational)")
    verdict = {True: "< 1: C^%d certified" % args.gamma, False: ">= 1: not certified at this ell", None: "undecided by the enclosure (unknown); rerun with --exact"}[ltone]
    print(f"N {verdict}")
    return EXIT_OK


# ------------------------------------------------------------------- range
def _family_arg(args):
    from .laurent import Laurent
    from .schemes import Family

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


def _executor(jobs: int, dask: str | None):
    """``(executor, close, abort)`` for ``--jobs`` / ``--dask``.

    ``executor`` is None for a serial run.  ``close()`` shuts down normally;
    ``abort()`` (on an interrupt) cancels pending tasks and terminates local
    workers so the process exits promptly.
    """
    if dask:
        try:
            from .tension import dask_executor
        except ImportError as e:
            raise UsageError(f"--dask needs subdivcert.tension and the optional extra subdivcert[dask] ({e})") from None
        try:
            ex = dask_executor(dask)
        except RuntimeError as e:  # dask/distributed not installed
            raise UsageError(str(e)) from None
        except (OSError, TimeoutError) as e:
            raise UsageError(f"cannot connect to the Dask scheduler at {dask}: {e}") from None
        return ex, ex.shutdown, ex.shutdown
    if jobs < 1:
        raise UsageError(f"--jobs must be >= 1 (got {jobs})")
    if jobs == 1:
        return None, lambda: None, lambda: None
    from concurrent.futures import ProcessPoolExecutor

    ex = ProcessPoolExecutor(jobs, initializer=_worker_init)
    return ex, lambda: _shutdown_pool(ex, wait=True), lambda: _shutdown_pool(ex, wait=False)


def _worker_init():  # pragma: no cover - runs in the workers
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and shuts the pool down
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler (inherited by fork)


def _quiet_executor_threads() -> None:
    """After an abort, the pool's manager thread may report futures that the
    interrupted ``map`` already cancelled (CPython 3.11: InvalidStateError).
    That is expected during an abort; keep it off stderr."""
    import threading
    from concurrent.futures import InvalidStateError
    from concurrent.futures.process import BrokenProcessPool

    prev = threading.excepthook

    def hook(a):
        if isinstance(a.exc_value, (InvalidStateError, BrokenProcessPool)):
            return
        prev(a)

    threading.excepthook = hook


def _shutdown_pool(ex, wait: bool) -> None:
    if ex is None or not hasattr(ex, "shutdown"):
        return
    if not wait:
        _quiet_executor_threads()
        term = getattr(ex, "terminate_workers", None)  # Python >= 3.14
        if term is not None:
            term()
        else:
            for p in list((getattr(ex, "_processes", None) or {}).values()):
                try:
                    p.terminate()
                except Exception:  # pragma: no cover
                    pass
    # not cancel_futures=True after a terminate: CPython 3.11's manager thread then
    # tries to set BrokenProcessPool on a cancelled future (InvalidStateError traceback);
    # the terminated pool fails every pending future by itself.
    ex.shutdown(wait=wait, cancel_futures=wait)


def _rat_or_none(x):
    if x is None:
        return None
    if isinstance(x, (int, Fraction)):
        return fmt_rational(x)
    try:
        from .laurent import to_fraction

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


def cmd_range(args) -> int:
    fam = _family_arg(args)
    if args.gamma < 0:
        raise UsageError("--gamma must be >= 0")
    window = parse_window(args.window) if args.window else None
    ell = 13 if args.ell is None else args.ell
    _check_ell(ell)
    pts = fam.divisibility_points(args.gamma)
    if pts is not None:
        if not pts:
            raise UsageError(f"no {fam.param} makes (1+z)^{args.gamma + 1} divide a_{fam.param} of {fam.name}: C^{args.gamma} is impossible")
        if window is not None and not any(window[0] <= t <= window[1] for t in pts):
            raise UsageError(f"window [{window[0]}, {window[1]}] contains no admissible point: (1+z)^{args.gamma + 1} divides a_{fam.param} only at {fam.param} = {', '.join(map(str, pts))}")
    b0 = fam.a0 if pts is not None else fam.difference(args.gamma)[0]
    _refuse_if_too_large(b0, ell, False)
    try:
        from . import tension
    except ImportError as e:
        print(f"subdivcert range: the tension engine (subdivcert.tension) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    if window is None and hasattr(tension, "default_window") and pts is None:
        window = tension.default_window(fam, args.gamma, ell)
    kwargs = {"progress": (lambda m: print(m, file=sys.stderr, flush=True)) if args.progress else None}
    ex, close, abort = _executor(args.jobs, args.dask)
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
    out = {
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
        _out(out)
    else:
        if res.kind == "point":
            print(f"{fam.name}: C^{args.gamma} needs (1+z)^{args.gamma + 1} | a_{fam.param}, which holds only at isolated {fam.param}: point")
        else:
            print(f"{fam.name}: C^{args.gamma} by N_{ell}(b_{args.gamma}({fam.param})) < 1, window [{', '.join(out['window'] or [])}]: {res.kind}")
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


# ------------------------------------------------------------------ holder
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


def cmd_holder(args) -> int:
    s = _scheme_arg(args)
    try:
        from .holder import holder_bounds
    except ImportError as e:
        print(f"subdivcert holder: the Hölder module (subdivcert.holder) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    res = holder_bounds(s)
    rec = _plain(res)
    get = (lambda k: rec.get(k)) if isinstance(rec, dict) else (lambda k: None)
    out = {"schema": SCHEMA_HOLDER, "scheme": scheme_record(s), "param": _param_str(args),
           "lower": get("lower"), "upper": get("upper"), "exact": get("exact"), "details": rec}
    if args.json:
        _out(out)
        return EXIT_OK
    print(f"Hölder regularity of {s.name}:")
    dec = lambda x: "unknown" if x is None else f"{x} = {fmt_decimal(Fraction(x), 8)}"
    print(f"  lower bound  {dec(out['lower'])}  (certified, from norms)")
    print(f"  upper bound  {dec(out['upper'])}  (certified, from spectral radii)")
    print(f"  exact        {out['exact'] if out['exact'] is not None else 'not determined (bounds do not meet)'}")
    return EXIT_OK


# --------------------------------------------------------------- reproduce
def cmd_reproduce(args) -> int:
    from .ledger import STATUSES
    from .reproduce import PRODUCERS, run

    only = None
    if args.only:
        only = [n.strip() for item in args.only for n in item.split(",") if n.strip()]
        bad = [n for n in only if n not in PRODUCERS]
        if bad:
            raise UsageError(f"unknown producer {bad[0]!r} for --only; choose from {', '.join(PRODUCERS)}")
        import importlib

        for n in only:
            mod = PRODUCERS[n].partition(":")[0]
            try:
                importlib.import_module(mod)
            except ImportError as e:
                raise UsageError(f"producer {n!r} is not available in this build ({e})") from None
    t0 = time.monotonic()

    def progress(msg):
        print(f"[{time.monotonic() - t0:7.1f}s] {msg}", file=sys.stderr, flush=True)

    ex, close, abort = _executor(args.jobs, args.dask)
    try:
        claims = run(args.out, only, ex, progress)
    except BaseException:
        abort()
        raise
    close()
    counts = {s: sum(1 for c in claims if c.status == s) for s in STATUSES}
    print(f"reproduce: wrote {args.out} in {time.monotonic() - t0:.1f}s; claims: "
          + ", ".join(f"{s} {counts[s]}" for s in STATUSES) + f" (total {len(claims)})")
    return EXIT_OK


# ------------------------------------------------------------------- check
def cmd_check(args, extra) -> int:
    try:
        from .checker import main as checker_main
    except ImportError as e:
        print(f"subdivcert check: the checker (subdivcert.checker) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    argv = list(args.paths)
    if args.all:
        argv += ["--all", args.all]
    if args.sample is not None:
        if args.sample < 1:
            raise UsageError(f"--sample must be >= 1 (got {args.sample})")
        argv += ["--sample", str(args.sample)]
    argv += extra
    if not argv:
        raise UsageError("give certificate files, --all DIR or --sample N")
    for p in args.paths:
        if not os.path.exists(p):
            print(f"subdivcert check: cannot read {p}: no such file", file=sys.stderr)
            return EXIT_USAGE
    rc = checker_main(argv)
    return int(rc or 0)


# -------------------------------------------------------------------- main
EPILOGS = {
    "list": "example:\n  subdivcert list\n  subdivcert list --json",
    "analyze": ("examples:\n  subdivcert analyze dfh\n  subdivcert analyze clly:4 --param 1/32 --json\n"
                "  subdivcert analyze \"-1/16,0,9/16,1,9/16,0,-1/16\" --offset -3\n"
                "SCHEME is a registry name (subdivcert list) or a raw mask c0,c1,... of exact rationals\n"
                "(the first coefficient belongs to z^OFFSET)."),
    "norm": ("examples:\n  subdivcert norm dfh --gamma 2 --ell 2 --exact      # 117/128 (DFH §3)\n"
             "  subdivcert norm clly:20 --param 3/10000000 --gamma 9 --ell 13\n"
             "Default: a certified enclosure [lo, hi] from a float pass with a proved error bound;\n"
             "--exact: the exact rational."),
    "range": ("examples:\n  subdivcert range dgl --gamma 1 --ell 6 --window 0,1/4\n"
              "  subdivcert range clly:4 --gamma 3 --json\n"
              "  subdivcert range --a0 \"1/4,3/4,3/4,1/4\" --a1 \"1,-1,-1,1\" --offset -2 --gamma 1\n"
              "Prints the set of parameters in the window where N_ell(b_gamma) < 1, each component with\n"
              "a whole-interval cover and certified (or exact) endpoints.  Exit 2 if the window holds\n"
              "no admissible point."),
    "holder": "examples:\n  subdivcert holder dfh\n  subdivcert holder dfh2n:3 --json",
    "reproduce": ("examples:\n  subdivcert reproduce --jobs 2             # what `make reproduce-tables` runs\n"
                  "  subdivcert reproduce --only core --out /tmp/gen\n"
                  "Interrupting (Ctrl-C / SIGTERM) leaves every file either old or new; rerun to complete."),
    "check": ("examples:\n  subdivcert check generated/certificates/core/dfh_C2.json\n"
              "  subdivcert check --all generated\n  subdivcert check --sample 20 --all generated\n"
              "Exit 0: every certificate re-proved; 1: some failed; 2: unreadable input."),
}


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="subdivcert", formatter_class=_FORMATTER,
                description="Exact, re-checkable certificates for univariate subdivision schemes.",
                epilog="example:\n  subdivcert analyze dfh\nrun `subdivcert COMMAND --help` for each command.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"subdivcert {__version__}")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND", parser_class=_Parser)

    def add(name, help_):
        return sub.add_parser(name, help=help_, description=help_, epilog=EPILOGS[name], formatter_class=_FORMATTER)

    a = add("list", "list every named scheme and family with its parameter")
    a.add_argument("--json", action="store_true", help="machine-readable output (schema subdivcert-list/1)")

    def scheme_args(q):
        q.add_argument("scheme", metavar="SCHEME", help="registry name or raw mask \"c0,c1,...\"")
        q.add_argument("--param", metavar="T", help="the parameter of a family (exact rational)")
        q.add_argument("--offset", type=int, default=0, metavar="K", help="exponent of the first raw-mask coefficient (default 0)")
        q.add_argument("--json", action="store_true", help="machine-readable output (see README)")

    a = add("analyze", "support, factor order, reproduction degree and certified smoothness of a scheme")
    scheme_args(a)
    a.add_argument("--ell-max", type=int, default=16, metavar="N", help="largest ell tried per gamma (default 16)")

    a = add("norm", "N_ell(b_gamma): certified enclosure (default) or exact rational (--exact)")
    scheme_args(a)
    a.add_argument("--gamma", type=int, required=True, metavar="G")
    a.add_argument("--ell", type=int, required=True, metavar="L")
    a.add_argument("--exact", action="store_true", help="exact rational instead of the certified enclosure")

    a = add("range", "the parameter set of a family where C^gamma is certified (tension engine)")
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

    a = add("holder", "certified lower/upper bounds of the Hölder exponent (exact where they meet)")
    scheme_args(a)

    a = add("reproduce", "regenerate the certificates and tables (make reproduce-tables)")
    a.add_argument("--only", action="append", metavar="NAME", help="core, dfh2005, clly2006, figures (repeatable or comma-separated)")
    a.add_argument("--jobs", type=int, default=1, metavar="N", help="local worker processes (default 1); output is byte-identical")
    a.add_argument("--out", default="generated", metavar="DIR", help="output directory (default generated)")
    a.add_argument("--dask", metavar="ADDRESS", help="run the tasks on an existing Dask scheduler instead")

    a = add("check", "re-prove certificate files with the independent checker")
    a.add_argument("paths", nargs="*", metavar="PATH")
    a.add_argument("--all", metavar="DIR", help="every certificate under DIR")
    a.add_argument("--sample", type=int, metavar="N", help="a deterministic sample of N certificates")
    return p


COMMANDS = {"list": cmd_list, "analyze": cmd_analyze, "norm": cmd_norm, "range": cmd_range,
            "holder": cmd_holder, "reproduce": cmd_reproduce}


_MAIN_PID = None


def _on_sigterm(signum, frame):
    if os.getpid() != _MAIN_PID:  # a forked worker that has not reset the handler yet: exit quietly
        os._exit(EXIT_SIGTERM)
    raise Terminated()


def _one_line(e: BaseException) -> str:
    msg = str(e).strip().splitlines()
    return msg[0] if msg else type(e).__name__


def main(argv=None) -> int:
    """Run the CLI; returns the exit code (never raises, never prints a traceback
    unless ``SUBDIVCERT_DEBUG=1``)."""
    from .norms import NormTooLarge
    from .laurent import NotDivisible
    from .schemes import SchemeError

    argv = list(sys.argv[1:] if argv is None else argv)
    # a negative number or a mask like "-1/16,0,9/16,..." is a value, not an option:
    # a leading space keeps argparse from reading it as one (parsers strip it again)
    argv = [" " + a if _NEGATIVE_VALUE_RE.match(a) else a for a in argv]
    debug = os.environ.get("SUBDIVCERT_DEBUG") == "1"
    global _MAIN_PID
    _MAIN_PID = os.getpid()
    prev = None
    try:
        prev = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not in the main thread
        prev = None
    cmd = "subdivcert"
    try:
        parser = build_parser()
        if argv[:1] == ["check"]:
            args, extra = parser.parse_known_args(argv)
        else:
            args, extra = parser.parse_args(argv), []
        cmd = f"subdivcert {args.cmd}"
        if args.cmd == "check":
            return cmd_check(args, extra)
        return COMMANDS[args.cmd](args)
    except SystemExit as e:  # --help / --version
        return e.code if isinstance(e.code, int) else (0 if e.code is None else EXIT_USAGE)
    except UsageError as e:
        print(_one_line(e) if _one_line(e).startswith("subdivcert") else f"{cmd}: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except NormTooLarge as e:
        print(f"{cmd}: refused: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except (SchemeError, NotDivisible, ValueError, ZeroDivisionError, OverflowError) as e:
        if debug:
            raise
        print(f"{cmd}: error: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{cmd}: interrupted (SIGINT); files already written are complete, rerun to finish", file=sys.stderr)
        return EXIT_SIGINT
    except Terminated:
        print(f"{cmd}: terminated (SIGTERM); files already written are complete, rerun to finish", file=sys.stderr)
        return EXIT_SIGTERM
    except BrokenPipeError:
        return EXIT_FAIL
    except Exception as e:  # an internal error: one line, exit 1
        if debug:
            raise
        print(f"{cmd}: internal error: {type(e).__name__}: {_one_line(e)} (set SUBDIVCERT_DEBUG=1 for the traceback)", file=sys.stderr)
        return EXIT_FAIL
    finally:
        if prev is not None:
            try:
                signal.signal(signal.SIGTERM, prev)
            except ValueError:  # pragma: no cover
                pass
