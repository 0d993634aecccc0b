"""Certificate records and deterministic, atomic writers (CSV, LaTeX, JSON, manifest).

Formats are specified in ``docs/certificates.md``.  Every write goes to a
temporary file in the target directory, is fsync'ed, and is renamed over the
target (``os.replace``), so a reader (or an interrupted run) only ever sees the
old or the new file.  Output is deterministic: no timestamps, sorted keys,
``\\n`` line endings.
"""
from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import os
import signal
import tempfile
import threading
from decimal import Decimal, ROUND_CEILING, ROUND_FLOOR, localcontext
from fractions import Fraction
from pathlib import Path
from typing import Iterable, Sequence

FORMAT = "subdivcert-cert/1"


# SIGINT and SIGTERM are held back while one file is written: the CLI turns them into exceptions, which could
# otherwise arrive between mkstemp and the clean-up and leave a temporary file behind.  Python runs signal
# handlers in the main thread only, so swapping the handlers there is enough; a per-thread signal mask is not
# (another thread, e.g. a process pool's manager, would take the signal and the main thread still raise).
_DEFERRED = (signal.SIGINT, signal.SIGTERM)


@contextlib.contextmanager
def _signals_held():
    """Inside: SIGINT and SIGTERM are recorded, not acted on.  On exit the previous handlers are restored and
    each recorded signal is handed to its handler (a default action is re-delivered with ``os.kill``)."""
    if threading.current_thread() is not threading.main_thread():
        yield  # handlers never run in this thread: nothing can interrupt it here
        return
    got: list = []
    saved = {}
    try:
        for s in _DEFERRED:
            saved[s] = signal.signal(s, lambda signum, frame: got.append(signum))
        yield
    finally:
        for s, h in saved.items():
            signal.signal(s, h)
        for s in dict.fromkeys(got):
            h = saved[s]
            if callable(h):
                h(s, None)
            elif h == signal.SIG_DFL:
                os.kill(os.getpid(), s)


def atomic_write_bytes(path: os.PathLike | str, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder, fsync'ed and renamed over it:
    the path holds the old or the new bytes, never part of them, and no temporary file is left behind,
    whatever signal arrives (SIGINT and SIGTERM wait for the end of the write; SIGKILL may leave one
    ``.NAME.*.tmp`` file, which ``reproduce`` removes as stale on its next run)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with _signals_held():
        tmp = None
        try:
            fd, tmp = tempfile.mkstemp(prefix="." + path.name + ".", suffix=".tmp", dir=path.parent)
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
                fh.flush()
                os.fsync(fh.fileno())
            os.chmod(tmp, 0o644)  # mkstemp creates 0600; outputs are ordinary readable files
            os.replace(tmp, path)
        except BaseException:
            if tmp is not None:
                try:
                    os.unlink(tmp)
                except FileNotFoundError:
                    pass
            raise


def atomic_write_text(path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


def fmt_rational(x) -> str:
    """Exact ``p/q`` (or ``p``)."""
    return str(Fraction(x))


def fmt_decimal(x, digits: int = 12, rounding: str = "nearest") -> str:
    """A decimal with ``digits`` significant digits of an exact rational.

    ``rounding`` is ``nearest``, ``down`` (toward -inf) or ``up`` (toward +inf);
    directed rounding is used for certified bounds so the printed decimal is
    itself a valid bound.
    """
    x = Fraction(x)
    if x == 0:
        return "0"
    with localcontext() as ctx:
        ctx.prec = digits
        ctx.rounding = {"nearest": "ROUND_HALF_EVEN", "down": ROUND_FLOOR, "up": ROUND_CEILING}[rounding]
        d = Decimal(x.numerator) / Decimal(x.denominator)
    s = format(d, "e") if (abs(d) < Decimal("1e-6") or abs(d) >= Decimal("1e12")) else format(d, "f")
    return s


def csv_text(header: Sequence[str], rows: Iterable[Sequence]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        w.writerow(["" if v is None else v for v in r])
    return buf.getvalue()


def json_text(obj) -> str:
    return json.dumps(obj, sort_keys=True, indent=1, ensure_ascii=False) + "\n"


def latex_escape(s: str) -> str:
    repl = {"&": r"\&", "%": r"\%", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\^{}"}
    return "".join(repl.get(ch, ch) for ch in str(s))


def sha256_file(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def tool_versions() -> dict:
    import sys

    import flint
    import mpmath
    import numpy
    import sympy

    from . import __version__

    return {
        "python": "%d.%d" % sys.version_info[:2],
        "python-flint": flint.__version__,
        "sympy": sympy.__version__,
        "mpmath": mpmath.__version__,
        "numpy": numpy.__version__,
        "subdivcert": __version__,
    }


MANIFEST_FORMAT = "subdivcert-manifest/2"


def write_manifest(out_dir, non_certificates=(), producers=None) -> Path:
    """``MANIFEST.json`` (format ``subdivcert-manifest/2``, ``docs/certificates.md``): sha256 of every
    file under ``out_dir`` (sorted; the manifest itself excepted), the JSON files that are not
    certificates, the files each producer wrote, and the tool versions.  Written atomically."""
    out_dir = Path(out_dir)
    files = {}
    for p in sorted(out_dir.rglob("*")):
        if p.is_file() and p.name != "MANIFEST.json":
            files[p.relative_to(out_dir).as_posix()] = sha256_file(p)
    path = out_dir / "MANIFEST.json"
    obj = {"format": MANIFEST_FORMAT, "files": files, "non_certificates": sorted(set(non_certificates) & set(files)),
           "tools": tool_versions()}
    if producers is not None:
        obj["producers"] = {k: sorted(v) for k, v in sorted(producers.items())}
    atomic_write_text(path, json_text(obj))
    return path


def read_manifest(out_dir):
    """The manifest dict of ``out_dir`` (formats /1 and /2), None if there is none; ValueError if unreadable."""
    path = Path(out_dir) / "MANIFEST.json"
    if not path.exists():
        return None
    try:
        obj = json.loads(path.read_text("utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise ValueError(f"unreadable MANIFEST.json ({type(e).__name__})") from None
    if not isinstance(obj, dict) or obj.get("format") not in ("subdivcert-manifest/1", MANIFEST_FORMAT) \
            or not isinstance(obj.get("files"), dict):
        raise ValueError("MANIFEST.json is not a subdivcert manifest")
    return obj


def scheme_record(scheme) -> dict:
    return {"name": scheme.name, "mask": [fmt_rational(c) for c in scheme.mask], "offset": scheme.offset}


def laurent_record(L) -> dict:
    return {"mask": [fmt_rational(c) for c in L.coeffs()], "offset": L.offset}


def family_record(fam) -> dict:
    return {"name": fam.name, "param": fam.param, "a0": laurent_record(fam.a0), "a1": laurent_record(fam.a1)}
