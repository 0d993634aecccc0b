"""``subdivcert reproduce``: regenerate the certificates and tables."""
from __future__ import annotations

import sys
import time

from .common import EXIT_OK, UsageError, add_command, progress_args, progress_enabled
from .executors import executor

EPILOG = ("examples:\n  subdivcert reproduce --jobs 2             # what `make reproduce-tables` runs\n"
          "  subdivcert reproduce --only core --out /tmp/gen\n"
          "Interrupting (Ctrl-C / SIGTERM) leaves every file either old or new; rerun to complete.\n"
          "Stage lines go to stderr; each long sweep shows a progress bar (rate, ETA) when stderr is a\n"
          "terminal (--progress: always; --quiet: nothing but errors).")


def add_parser(sub) -> None:
    a = add_command(sub, "reproduce", "regenerate the certificates and tables (make reproduce-tables)", EPILOG)
    a.add_argument("--only", action="append", metavar="NAME", help="core, dfh2005, clly2006, figures (repeatable or comma-separated)")
    a.add_argument("--jobs", type=int, default=1, metavar="N", help="local worker processes (default 1); output is byte-identical")
    a.add_argument("--out", default="generated", metavar="DIR", help="output directory (default generated)")
    a.add_argument("--dask", metavar="ADDRESS", help="run the tasks on an existing Dask scheduler instead")
    progress_args(a)


def run(args) -> int:
    from ..ledger import STATUSES
    from ..reproduce import PRODUCERS, run as run_producers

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
    enabled = progress_enabled(args)
    show_bars = enabled is True or (enabled is None and sys.stderr.isatty())

    def progress(msg):
        if args.quiet:
            return
        line = f"[{time.monotonic() - t0:7.1f}s] {msg}"
        if show_bars:
            from tqdm import tqdm

            tqdm.write(line, file=sys.stderr)
        else:
            print(line, file=sys.stderr, flush=True)

    def bars(total, desc):
        from ..progress import bar

        return bar(total=total, desc=f"    {desc}", unit="task", enabled=True, leave=False)

    ex, close, abort = executor(args.jobs, args.dask)
    try:
        claims = run_producers(args.out, only, ex, progress, bars if show_bars else None)
    except BaseException:
        abort()
        raise
    close()
    counts = {s: sum(1 for c in claims if c.status == s) for s in STATUSES}
    print(f"reproduce: wrote {args.out} in {time.monotonic() - t0:.1f}s; claims: "
          + ", ".join(f"{s} {counts[s]}" for s in STATUSES) + f" (total {len(claims)})")
    return EXIT_OK
