"""``subdivcert analyze``: support, factor order, reproduction degree and the
certified smoothness of one scheme."""
from __future__ import annotations

from fractions import Fraction

from ..certificates import fmt_decimal, fmt_rational, scheme_record
from .common import EXIT_OK, add_command, check_ell, out, param_str, scheme_arg, scheme_args, show_exact

SCHEMA_ANALYZE = "subdivcert-analyze/1"
EPILOG = ("examples:\n  subdivcert analyze dfh\n  subdivcert analyze clly:4 --param 1/32 --json\n"
          "  subdivcert analyze \"-1/16,0,9/16,1,9/16,0,-1/16\" --offset -3\n"
          "SCHEME is a registry name (subdivcert list) or a raw mask c0,c1,... of exact rationals\n"
          "(the first coefficient belongs to z^OFFSET).")


def add_parser(sub) -> None:
    a = add_command(sub, "analyze", "support, factor order, reproduction degree and certified smoothness of a scheme", EPILOG)
    scheme_args(a)
    a.add_argument("--ell-max", type=int, default=16, metavar="N", help="largest ell tried per gamma (default 16)")


def run(args) -> int:
    from .. import smoothness
    from ..reproduction import analyze_properties

    check_ell(args.ell_max, "--ell-max")
    s = scheme_arg(args)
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
    rec = {
        "schema": SCHEMA_ANALYZE,
        "scheme": scheme_record(s),
        "param": param_str(args),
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
        out(rec)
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
            print(f"gamma = {r['gamma']}        N_{r['ell']}(b_{r['gamma']}) = {show_exact(Fraction(r['norm']))} < 1  (exact)")
        else:
            print(f"gamma = {r['gamma']}        not certified for ell <= {args.ell_max} (the test is sufficient only: unknown, not 'no')")
    if best is None:
        print("certified        no smoothness certified" + (" (no (1+z) factor)" if k == 0 else f" for ell <= {args.ell_max}"))
    else:
        print(f"certified        C^{best.gamma}  by N_{best.ell}(b_{best.gamma}) = {show_exact(best.norm)} < 1 (Dyn 1992 Thm 3.4)")
    return EXIT_OK
