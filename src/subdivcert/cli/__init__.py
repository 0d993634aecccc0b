"""The ``subdivcert`` command line (also ``python -m subdivcert``).

Commands: ``list``, ``analyze``, ``norm``, ``range``, ``holder``,
``reproduce``, ``check``, ``diff`` (parsed and run by :mod:`subdivcert.diff`).  Every command
has ``--help`` with an example.
Each lives in its own module ``cli/cmd_<name>.py`` exposing ``add_parser(sub)``
and ``run(args)``; ``cli/common.py`` holds the shared parsing, errors and
output helpers, ``cli/executors.py`` the ``--jobs`` / ``--dask`` pools.  This
module assembles the parser, handles signals and maps errors to exit codes.

Exit codes (documented in README.md):

* 0  success;
* 1  an unexpected internal error (one line; ``SUBDIVCERT_DEBUG=1`` shows the
  traceback), or for ``check``: a certificate that is not re-proved;
* 2  bad input (malformed rational, empty mask, unknown name, non-convergent
  mask, gamma beyond the factor order, ell < 1, ell too large for memory,
  a window with no admissible point, unreadable certificate file);
* 130 / 143  interrupted by SIGINT (Ctrl-C) / SIGTERM.

Nothing here computes mathematics of its own: every number comes from the
core modules (``norms``, ``smoothness``, ``reproduction``, ``tension``,
``holder``); the CLI parses, validates, dispatches and formats.  The
``--json`` outputs are stable (their schemas are in docs/json.md and pinned by
``tests/test_json_schemas.py``); each carries a ``"schema"`` tag.  The commands
print the results of the Python API (:mod:`subdivcert.api`), imported when a
command runs so that ``--help`` and ``--version`` start fast.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys

from . import cmd_analyze, cmd_check, cmd_diff, cmd_holder, cmd_list, cmd_norm, cmd_range, cmd_reproduce
from .common import (EXIT_FAIL, EXIT_OK, EXIT_SIGINT, EXIT_SIGTERM, EXIT_USAGE, FORMATTER, NEGATIVE_VALUE_RE,
                     Parser, Terminated, UsageError, parse_mask, parse_rational, parse_window, resolve)

__all__ = ["main", "build_parser", "COMMANDS", "UsageError", "Terminated", "parse_rational", "parse_mask",
           "parse_window", "resolve", "EXIT_OK", "EXIT_FAIL", "EXIT_USAGE", "EXIT_SIGINT", "EXIT_SIGTERM"]

# in the order of `subdivcert --help`
_MODULES = {"list": cmd_list, "analyze": cmd_analyze, "norm": cmd_norm, "range": cmd_range,
            "holder": cmd_holder, "reproduce": cmd_reproduce, "check": cmd_check, "diff": cmd_diff}

# command -> run(args); `check` and `diff` are dispatched apart (they take options they pass on)
COMMANDS = {name: mod.run for name, mod in _MODULES.items() if name not in ("check", "diff")}


def build_parser() -> argparse.ArgumentParser:
    p = Parser(prog="subdivcert", formatter_class=FORMATTER,
               description="Exact, re-checkable certificates for univariate subdivision schemes.",
               epilog="example:\n  subdivcert analyze dfh\nrun `subdivcert COMMAND --help` for each command.")
    from .. import __version__

    p.add_argument("--version", action="version", version=f"subdivcert {__version__}")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND", parser_class=Parser)
    for mod in _MODULES.values():
        mod.add_parser(sub)
    return p


_MAIN_PID = None


def _on_sigterm(signum, frame):
    if os.getpid() != _MAIN_PID:  # a forked worker that has not reset the handler yet: exit quietly
        os._exit(EXIT_SIGTERM)
    raise Terminated()


def _one_line(e: BaseException) -> str:
    msg = str(e).strip().splitlines()
    return msg[0] if msg else type(e).__name__


def main(argv=None) -> int:
    """Run the CLI; returns the exit code (never raises, never prints a traceback
    unless ``SUBDIVCERT_DEBUG=1``)."""
    from ..norms import NormTooLarge
    from ..laurent import NotDivisible
    from ..schemes import SchemeError

    argv = list(sys.argv[1:] if argv is None else argv)
    from ..inputs import INT_STR_DIGITS

    if hasattr(sys, "set_int_max_str_digits") and 0 < sys.get_int_max_str_digits() < INT_STR_DIGITS:
        sys.set_int_max_str_digits(INT_STR_DIGITS)  # exact results may legitimately be long; explicit cap
    raw_argv = list(argv)
    # a negative number or a mask like "-1/16,0,9/16,..." is a value, not an option:
    # a leading space keeps argparse from reading it as one (parsers strip it again)
    argv = [" " + a if NEGATIVE_VALUE_RE.match(a) else a for a in argv]
    debug = os.environ.get("SUBDIVCERT_DEBUG") == "1"
    global _MAIN_PID
    _MAIN_PID = os.getpid()
    prev = None
    try:
        prev = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not in the main thread
        prev = None
    cmd = "subdivcert"
    try:
        if raw_argv[:1] == ["diff"]:  # subdivcert.diff parses its own arguments
            cmd = "subdivcert diff"
            return cmd_diff.run_raw(raw_argv[1:])
        parser = build_parser()
        args, extra = parser.parse_args(argv), []
        cmd = f"subdivcert {args.cmd}"
        if args.cmd == "check":
            return cmd_check.run(args, extra)
        return COMMANDS[args.cmd](args)
    except SystemExit as e:  # --help / --version
        return e.code if isinstance(e.code, int) else (0 if e.code is None else EXIT_USAGE)
    except UsageError as e:
        print(_one_line(e) if _one_line(e).startswith("subdivcert") else f"{cmd}: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except NormTooLarge as e:
        print(f"{cmd}: refused: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except UnicodeEncodeError as e:  # an environment problem, not bad input
        print(f"{cmd}: environment error: the output encoding ({e.encoding}) cannot represent the result; "
              "set PYTHONIOENCODING=utf-8", file=sys.stderr)
        return EXIT_FAIL
    except (SchemeError, NotDivisible, ValueError, ZeroDivisionError, OverflowError) as e:
        if debug:
            raise
        print(f"{cmd}: error: {_one_line(e)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"{cmd}: interrupted (SIGINT)" + ("; files already written are complete, rerun to finish"
                                                if cmd == "subdivcert reproduce" else "; nothing was written"), file=sys.stderr)
        return EXIT_SIGINT
    except Terminated:
        print(f"{cmd}: terminated (SIGTERM)" + ("; files already written are complete, rerun to finish"
                                                 if cmd == "subdivcert reproduce" else "; nothing was written"), file=sys.stderr)
        return EXIT_SIGTERM
    except BrokenPipeError:
        return EXIT_FAIL
    except OSError as e:  # an environment problem (permissions, disk): one line, exit 1
        if debug:
            raise
        print(f"{cmd}: environment error: {e.strerror or type(e).__name__}"
              + (f": {e.filename}" if getattr(e, "filename", None) else ""), file=sys.stderr)
        return EXIT_FAIL
    except Exception as e:  # an internal error: one line, exit 1
        if debug:
            raise
        print(f"{cmd}: internal error: {type(e).__name__}: {_one_line(e)} (set SUBDIVCERT_DEBUG=1 for the traceback)", file=sys.stderr)
        return EXIT_FAIL
    finally:
        if prev is not None:
            try:
                signal.signal(signal.SIGTERM, prev)
            except ValueError:  # pragma: no cover
                pass
