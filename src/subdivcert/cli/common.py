"""What every ``subdivcert`` command shares: exit codes, the usage error, the
one-line argparse parser, exact parsing of rationals / masks / windows,
``resolve()`` (a registry name or a raw mask to a Scheme or Family), the
limits checked before work starts, and the output helpers.

Nothing here computes mathematics: the numbers come from the core modules.
"""
from __future__ import annotations

import argparse
import re
import sys

from ..certificates import fmt_rational, json_text
from ..inputs import InputError, check_ell, parse_mask, parse_rational, parse_window, resolve  # noqa: F401 (re-exported)
from ..inputs import check_norm_size as refuse_if_too_large  # noqa: F401

EXIT_OK, EXIT_FAIL, EXIT_USAGE = 0, 1, 2
EXIT_SIGINT, EXIT_SIGTERM = 130, 143


UsageError = InputError  # bad command-line input: reported in one line, exit code 2


class Terminated(BaseException):
    """Raised in the main process by the SIGTERM handler (exit code 143)."""


# ------------------------------------------------------------------ parsing
class Parser(argparse.ArgumentParser):
    """argparse with a one-line error message (exit 2) instead of usage + error."""

    def error(self, message):  # noqa: D401 - argparse API
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


FORMATTER = argparse.RawDescriptionHelpFormatter
NEGATIVE_VALUE_RE = re.compile(r"^-\.?\d")


def add_command(sub, name: str, help_: str, epilog: str):
    """One subcommand parser with the shared formatter, its help as description."""
    return sub.add_parser(name, help=help_, description=help_, epilog=epilog, formatter_class=FORMATTER)


def scheme_args(q) -> None:
    """The arguments of a command on one scheme: SCHEME, --param, --offset, --json."""
    q.add_argument("scheme", metavar="SCHEME", help="registry name or raw mask \"c0,c1,...\"")
    q.add_argument("--param", metavar="T", help="the parameter of a family (exact rational)")
    q.add_argument("--offset", type=int, default=0, metavar="K", help="exponent of the first raw-mask coefficient (default 0)")
    q.add_argument("--json", action="store_true", help="machine-readable output (see README)")


def scheme_arg(args):
    """The scheme of ``args`` (SCHEME, --param, --offset), checked to converge."""
    s = resolve(args.scheme, args.param, args.offset)
    s.check_convergence_conditions()
    return s


def progress_args(q) -> None:
    """``--progress`` / ``--quiet``: progress bars (tqdm, stderr) are shown by default
    when stderr is a terminal."""
    q.add_argument("--progress", action="store_true", help="progress bars on stderr even when it is not a terminal")
    q.add_argument("--quiet", action="store_true", help="nothing on stderr but errors (no progress)")


def progress_enabled(args):
    """True / False / None (= when stderr is a terminal) for :func:`subdivcert.progress.bar`."""
    if getattr(args, "quiet", False):
        return False
    return True if getattr(args, "progress", False) else None


def note(args, msg: str) -> None:
    """A one-line note on stderr (suppressed by ``--quiet``)."""
    if not getattr(args, "quiet", False):
        print(msg, file=sys.stderr, flush=True)


# ------------------------------------------------------------------ output
def out(obj) -> None:
    """Write ``obj`` as the canonical JSON text on stdout."""
    sys.stdout.write(json_text(obj))


def param_str(args):
    return None if getattr(args, "param", None) is None else fmt_rational(parse_rational(args.param))
