"""``check_certificate`` and ``check_file`` (standard library only)."""
from __future__ import annotations

import json
import os
import stat
import sys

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
    raise_int_digits_cap()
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


MAX_FILE_BYTES = 64 * 2 ** 20  # a certificate larger than this is refused before it is read
INT_STR_DIGITS = 100_000       # explicit cap on int <-> str conversions (Python's default is 4300)


def raise_int_digits_cap() -> None:
    """Exact rationals of up to :data:`parse.MAX_DIGITS` characters are legitimate input, and exact
    norms may print longer: raise Python's int/str digit limit to an explicit cap (never lower it)."""
    get = getattr(sys, "get_int_max_str_digits", None)
    if get is not None and 0 < get() < INT_STR_DIGITS:
        sys.set_int_max_str_digits(INT_STR_DIGITS)


def load_file(path) -> dict:
    """Read one certificate file; raises :class:`CertificateFormatError` (one line).

    Refused before reading: anything but a regular file (a FIFO would block, ``/dev/zero`` never
    ends) and files larger than :data:`MAX_FILE_BYTES`."""
    try:
        st = os.stat(path)
        if not stat.S_ISREG(st.st_mode):
            raise CertificateFormatError(f"{os.fspath(path)}: not a regular file (a directory, FIFO or device is refused)")
        if st.st_size > MAX_FILE_BYTES:
            raise CertificateFormatError(f"{os.fspath(path)}: {st.st_size} bytes, larger than the limit {MAX_FILE_BYTES}")
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
        if len(data) > MAX_FILE_BYTES:
            raise CertificateFormatError(f"{os.fspath(path)}: larger than the limit {MAX_FILE_BYTES} bytes")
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
