"""``subdivcert norm``: N_ell(b_gamma) as a certified enclosure or an exact rational."""
from __future__ import annotations

from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational, scheme_record
from .common import (EXIT_OK, add_command, check_ell, out, param_str, refuse_if_too_large, scheme_arg,
                     scheme_args, show_exact)

SCHEMA_NORM = "subdivcert-norm/1"
REL_WIDTH = Fraction(1, 10 ** 9)  # a float64 enclosure wider than this (relative) is tightened
EPILOG = ("examples:\n  subdivcert norm dfh --gamma 2 --ell 2 --exact      # 117/128 (DFH §3)\n"
          "  subdivcert norm clly:20 --param 3/10000000 --gamma 9 --ell 13\n"
          "Default: a certified enclosure [lo, hi] from a float pass with a proved error bound;\n"
          "--exact: the exact rational.")


def add_parser(sub) -> None:
    a = add_command(sub, "norm", "N_ell(b_gamma): certified enclosure (default) or exact rational (--exact)", EPILOG)
    scheme_args(a)
    a.add_argument("--gamma", type=int, required=True, metavar="G")
    a.add_argument("--ell", type=int, required=True, metavar="L")
    a.add_argument("--exact", action="store_true", help="exact rational instead of the certified enclosure")


def run(args) -> int:
    from .. import norms

    check_ell(args.ell)
    s = scheme_arg(args)
    b = s.difference(args.gamma)
    refuse_if_too_large(b, args.ell, args.exact)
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
    rec = {
        "schema": SCHEMA_NORM,
        "scheme": scheme_record(s),
        "param": param_str(args),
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
        out(rec)
        return EXIT_OK
    name = f"N_{args.ell}(b_{args.gamma}) of {s.name}"
    if value is not None:
        print(f"{name} = {show_exact(value)}  (exact; maximal class j = {j} mod 2^{args.ell})")
    else:
        print(f"{name} in [{rec['lo_decimal']}, {rec['hi_decimal']}]  (certified enclosure, {tier} tier; use --exact for the rational)")
    verdict = {True: "< 1: C^%d certified" % args.gamma, False: ">= 1: not certified at this ell", None: "undecided by the enclosure (unknown); rerun with --exact"}[ltone]
    print(f"N {verdict}")
    return EXIT_OK
