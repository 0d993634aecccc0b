"""``subdivcert analyze``: support, factor order, reproduction degree and the
certified smoothness of one scheme."""
from __future__ import annotations

from .common import EXIT_OK, add_command, check_ell, out, param_str, scheme_arg, scheme_args
EPILOG = ("examples:\n  subdivcert analyze dfh\n  subdivcert analyze clly:4 --param 1/32 --json\n"
          "  subdivcert analyze \"-1/16,0,9/16,1,9/16,0,-1/16\" --offset -3\n"
          "SCHEME is a registry name (subdivcert list) or a raw mask c0,c1,... of exact rationals\n"
          "(the first coefficient belongs to z^OFFSET).")


def add_parser(sub) -> None:
    a = add_command(sub, "analyze", "support, factor order, reproduction degree and certified smoothness of a scheme", EPILOG)
    scheme_args(a)
    a.add_argument("--ell-max", type=int, default=16, metavar="N", help="largest ell tried per gamma (default 16)")


def run(args) -> int:
    from ..api import certify_smoothness

    check_ell(args.ell_max, "--ell-max")
    s = scheme_arg(args)
    # an ell too large for memory is refused before work (estimate first, NormTooLarge); refused midway,
    # what was proved before is printed, then the refusal
    from ..norms import NormTooLarge

    try:
        res = certify_smoothness(s, None, args.ell_max, _flag="--ell-max")
    except NormTooLarge as e:
        if not args.json:
            for t in getattr(e, "proved", ()):
                if t.certified:
                    print(f"gamma = {t.gamma}        N_{t.ell}(b_{t.gamma}) = {t.norm} < 1  (exact)")
            best = [t for t in getattr(e, "proved", ()) if t.certified]
            if best:
                print(f"certified        C^{best[-1].gamma}  by N_{best[-1].ell}(b_{best[-1].gamma}) = {best[-1].norm} < 1 (so far)")
        raise
    if args.json:
        out(res.to_json(param=param_str(args)))
    else:
        print(res.text())
    return EXIT_OK
