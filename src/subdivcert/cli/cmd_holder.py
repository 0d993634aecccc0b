"""``subdivcert holder``: certified lower/upper bounds of the Hölder exponent."""
from __future__ import annotations

import sys

from .common import EXIT_FAIL, EXIT_OK, add_command, out, param_str, progress_args, progress_enabled, scheme_arg, scheme_args

EPILOG = ("examples:\n  subdivcert holder dfh\n  subdivcert holder dfh2n:3 --json\n"
          "A progress bar (stages, exact LPs of the invariant-polytope search) shows on stderr when it is a terminal.")


def add_parser(sub) -> None:
    a = add_command(sub, "holder", "certified lower/upper bounds of the Hölder exponent (exact where they meet)", EPILOG)
    scheme_args(a)
    progress_args(a)


def run(args) -> int:
    s = scheme_arg(args)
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

        res = holder(s, progress=tick)
    if args.json:
        out(res.to_json(param=param_str(args)))
    else:
        print(res.text())
    return EXIT_OK
