"""``subdivcert norm``: N_ell(b_gamma) as a certified enclosure or an exact rational."""
from __future__ import annotations

from .common import EXIT_OK, add_command, check_ell, out, param_str, scheme_arg, scheme_args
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
    from ..api import norm

    check_ell(args.ell)
    s = scheme_arg(args)
    res = norm(s, args.gamma, args.ell, exact=args.exact)
    if args.json:
        out(res.to_json(param=param_str(args)))
    else:
        print(res.text())
    return EXIT_OK
