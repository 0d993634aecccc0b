"""``check_certificate`` and ``check_file`` (standard library only)."""
from __future__ import annotations

import json
import os

from .kinds import KINDS
from .result import CertificateFormatError, CheckResult, Reject

FORMAT = "subdivcert-cert/1"


def check_certificate(obj) -> CheckResult:
    """Re-prove one certificate (a dict parsed from its JSON) from the mask alone.

    Returns a :class:`CheckResult`; ``ok`` is True only when every sub-claim
    was re-proved exactly.  Raises :class:`CertificateFormatError` (one line)
    when ``obj`` is not a well-formed certificate.
    """
    if not isinstance(obj, dict):
        raise CertificateFormatError(f"a certificate is a JSON object, got {type(obj).__name__}")
    fmt = obj.get("format")
    if fmt != FORMAT:
        raise CertificateFormatError(f"unknown format {fmt!r} (expected {FORMAT!r})")
    kind = obj.get("kind")
    if kind not in KINDS:
        raise CertificateFormatError(f"unknown kind {kind!r} (expected one of {', '.join(KINDS)})")
    claimed = obj.get("claim") if isinstance(obj.get("claim"), str) else ""
    res = CheckResult(ok=False, claim=claimed, kind=kind)
    try:
        KINDS[kind](obj, res)
    except Reject as e:
        res.ok = False
        res.reasons.append(str(e))
        res.claim = f"(claimed, not re-proved) {claimed}" if claimed else f"(a {kind} certificate, not re-proved)"
        return res
    except CertificateFormatError:
        raise
    except (KeyError, TypeError, AttributeError, IndexError) as e:
        raise CertificateFormatError(f"malformed {kind} certificate: {type(e).__name__}: {e}") from None
    except (ArithmeticError, RecursionError, MemoryError) as e:
        res.ok = False
        res.reasons.append(f"could not be re-proved ({type(e).__name__}: {e})")
        return res
    res.ok = True
    return res


def load_file(path) -> dict:
    """Read one certificate file; raises :class:`CertificateFormatError` (one line)."""
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as e:
        raise CertificateFormatError(f"cannot read {os.fspath(path)}: {e.strerror or e}") from None
    if not data.strip():
        raise CertificateFormatError(f"{os.fspath(path)}: empty file")
    try:
        obj = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise CertificateFormatError(f"{os.fspath(path)}: not UTF-8 text") from None
    except json.JSONDecodeError as e:
        raise CertificateFormatError(f"{os.fspath(path)}: corrupt JSON ({e.msg} at line {e.lineno})") from None
    except RecursionError:
        raise CertificateFormatError(f"{os.fspath(path)}: JSON nested too deeply") from None
    if not isinstance(obj, dict):
        raise CertificateFormatError(f"{os.fspath(path)}: not a JSON object")
    return obj


def check_file(path) -> CheckResult:
    """:func:`check_certificate` on a file; unreadable/corrupt/empty input raises
    :class:`CertificateFormatError` with a one-line message."""
    obj = load_file(path)
    try:
        return check_certificate(obj)
    except CertificateFormatError as e:
        raise CertificateFormatError(f"{os.fspath(path)}: {e}") from None
