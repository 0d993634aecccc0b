"""``subdivcert holder``: certified lower/upper bounds of the Hölder exponent."""
from __future__ import annotations

import re
import sys
from pathlib import Path

from ..certificates import atomic_write_text, json_text
from .common import (EXIT_FAIL, EXIT_OK, UsageError, add_command, out, param_str, progress_args, progress_enabled, scheme_arg,
                     scheme_args)

EPILOG = ("examples:\n  subdivcert holder dfh\n  subdivcert holder dfh2n:3 --json\n"
          "  subdivcert holder dd:6 --certificates /tmp/certs && subdivcert check /tmp/certs/dd_6_holder.json\n"
          "A progress bar (stages of the search) shows on stderr when it is a terminal.")


def add_parser(sub) -> None:
    a = add_command(sub, "holder", "certified lower/upper bounds of the Hölder exponent (exact where they meet)", EPILOG)
    scheme_args(a)
    a.add_argument("--certificates", metavar="DIR", help="write the polytope/spectral/holder certificates (JSON) into DIR")
    a.add_argument("--max-vertices", type=int, metavar="N", help="budget of the invariant polytope search (default 1500)")
    progress_args(a)


def run(args) -> int:
    s = scheme_arg(args)
    mv = getattr(args, "max_vertices", None)
    if mv is not None and mv < 1:
        raise UsageError(f"--max-vertices must be >= 1 (got {mv})")
    try:
        from ..api import holder
    except ImportError as e:
        print(f"subdivcert holder: the Hölder module (subdivcert.holder) is not available in this build: {e}", file=sys.stderr)
        return EXIT_FAIL
    from ..progress import bar

    with bar(desc=f"holder {s.name}", unit="step", enabled=progress_enabled(args)) as b:
        def tick(stage):
            b.set_description_str(f"holder {s.name}: {stage}", refresh=False)
            b.update()

        res = holder(s, progress=tick, max_vertices=mv)
    if getattr(args, "certificates", None):
        from ..regularity.holder import certificates

        stem = re.sub(r"[^A-Za-z0-9_.-]+", "_", s.name)
        for kind, rec in certificates(res.engine).items():
            atomic_write_text(Path(args.certificates) / f"{stem}_{kind}.json", json_text(rec))
    if args.json:
        out(res.to_json(param=param_str(args)))
    else:
        print(res.text())
    return EXIT_OK
