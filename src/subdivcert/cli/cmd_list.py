"""``subdivcert list``: every named scheme and family with its parameter."""
from __future__ import annotations

from .common import EXIT_OK, add_command, out

SCHEMA_LIST = "subdivcert-list/1"
EPILOG = "example:\n  subdivcert list\n  subdivcert list --json"


def add_parser(sub) -> None:
    a = add_command(sub, "list", "list every named scheme and family with its parameter", EPILOG)
    a.add_argument("--json", action="store_true", help="machine-readable output (schema subdivcert-list/1)")


def run(args) -> int:
    from ..families import registry
    from ..schemes import Family

    rows = []
    for name, obj in registry().items():
        fam = isinstance(obj, Family)
        rows.append({"name": name, "kind": "family" if fam else "scheme",
                     "param": obj.param if fam else None, "description": obj.description})
    if args.json:
        out({"schema": SCHEMA_LIST, "entries": rows,
             "parametric": ["bspline:D", "dd:2N", "dfh2n:N", "clly:L"]})
        return EXIT_OK
    w = max(len(r["name"]) for r in rows)
    for r in rows:
        p = f"family in {r['param']}" if r["param"] else "scheme"
        print(f"{r['name']:<{w}}  {p:<16}  {r['description']}")
    print("(bspline:D, dd:2N, dfh2n:N and clly:L accept any positive size)")
    return EXIT_OK
