"""``subdivcert range``: the parameter set of a family where C^gamma is
certified (the tension engine), each component with a whole-interval cover."""
from __future__ import annotations

import sys

from ..certificates import fmt_decimal
from .common import (EXIT_FAIL, EXIT_OK, EXIT_USAGE, UsageError, add_command, check_ell, note, out, parse_mask,
                     parse_window, progress_args, progress_enabled, resolve)
from .executors import executor
EPILOG = ("examples:\n  subdivcert range dgl --gamma 1 --ell 6 --window 0,1/4\n"
          "  subdivcert range clly:4 --gamma 3 --json\n"
          "  subdivcert range --a0 \"1/4,3/4,3/4,1/4\" --a1 \"1,-1,-1,1\" --offset -2 --gamma 1\n"
          "Prints the set of parameters in the window where N_ell(b_gamma) < 1, each component with\n"
          "a whole-interval cover and certified (or exact) endpoints.  Exit 2 if the window holds\n"
          "no admissible point.  A progress bar (share of the window decided, with an ETA) shows on\n"
          "stderr when it is a terminal (--progress: always, --quiet: never).")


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
                   help="local worker processes for the window's pieces (default 1); the output does not depend on it")
    a.add_argument("--dask", metavar="ADDRESS", help="run the pieces on an existing Dask scheduler instead")
    a.add_argument("--json", action="store_true", help="machine-readable output (schema subdivcert-range/2, docs/json.md)")
    a.add_argument("--sides", choices=("one", "both"), default="one",
                   help="both: also prove where the family is NOT C^gamma and report the gap (kind two_sided, gamma >= 1)")
    a.add_argument("--certificate", metavar="FILE", help="with --sides both: write the two_sided certificate (JSON) to FILE")
    progress_args(a)


def _family_arg(args):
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
    a0, a1 = parse_mask(args.a0), parse_mask(args.a1)
    if all(c == 0 for c in a1):
        raise UsageError("--a1 is identically zero: that is a single scheme, use `analyze`")
    return Family.from_masks(a0, a1, args.offset)


def run(args) -> int:
    from ..api import omega_range
    from ..progress import FractionBar

    fam = _family_arg(args)
    fam.check_convergence_conditions()  # before any work: a_t(1) = 2 for every t
    if args.gamma < 0:
        raise UsageError("--gamma must be >= 0")
    window = parse_window(args.window) if args.window else None
    ell = 13 if args.ell is None else args.ell
    check_ell(ell)
    try:
        from .. import tension  # noqa: F401
    except ImportError as e:
        print(f"subdivcert range: the tension engine (subdivcert.tension) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    if args.sides == "both":
        return _run_both(fam, args, window, ell)
    if args.certificate:
        raise UsageError("--certificate needs --sides both")
    ex, close, abort = executor(args.jobs, args.dask)
    try:
        with FractionBar(f"{fam.name} C^{args.gamma}", enabled=progress_enabled(args)) as bar:
            cb = lambda ev: bar.update_to(ev.fraction, f"{ev.leaves} leaves, {ev.evals}/{ev.max_evals} evaluations")  # noqa: E731
            # always the same split (tension.PIECES sub-windows): the output does not depend on --jobs/--dask
            res = omega_range(fam, args.gamma, ell, window, executor=ex, progress=cb)
    except BaseException:
        abort()
        raise
    close()
    if args.json:
        out(res.to_json())
    else:
        print(res.text())
    if res.undecided:
        spans = ", ".join(f"[{fmt_decimal(a, 14)}, {fmt_decimal(b, 14)}]" for a, b in res.undecided)
        note(args, f"subdivcert range: note: {len(res.undecided)} sub-interval(s) left undecided (not claimed either way): "
                   f"{res.param} in {spans}")
    if res.kind == "point" and res.points and not all(p.inside for p in res.points):
        print(f"subdivcert range: no admissible point: N_{ell}(b_{args.gamma}) >= 1 at the only divisibility point(s)", file=sys.stderr)
        return EXIT_USAGE
    if res.kind == "empty":
        print(f"subdivcert range: no admissible point: N_{ell}(b_{args.gamma}) >= 1 (or no divisibility) on the whole window (proof in the record)", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK


def _run_both(fam, args, window, ell) -> int:
    """``--sides both``: :func:`subdivcert.regularity.ranges.two_sided` (the same split of the window as one side)."""
    from .. import tension
    from ..certificates import atomic_write_text, json_text
    from ..regularity import ranges

    if args.gamma < 1:
        raise UsageError("--sides both needs --gamma >= 1 (the necessary side works at level gamma - 1)")
    if fam.divisibility_points(args.gamma) is not None:
        raise UsageError(f"--sides both needs (1+z)^{args.gamma + 1} | a_{fam.param} for every {fam.param}")
    ex, close, abort = executor(args.jobs, args.dask)
    try:
        res = ranges.two_sided(fam, args.gamma, ell, window, pieces=tension.PIECES, executor=ex)
    except BaseException:
        abort()
        raise
    close()
    rec = res.record()
    if args.certificate:
        from pathlib import Path

        atomic_write_text(Path(args.certificate), json_text(rec))
    if args.json:
        out({"schema": "subdivcert-range-two-sided/1", "certificate": rec})
    else:
        print(res.text())
    return EXIT_OK
