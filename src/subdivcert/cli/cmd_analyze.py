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
    # an ell too large for memory is refused by the norms (estimate first, NormTooLarge)
    res = certify_smoothness(s, None, args.ell_max)
    if args.json:
        out(res.to_json(param=param_str(args)))
    else:
        print(res.text())
    return EXIT_OK
