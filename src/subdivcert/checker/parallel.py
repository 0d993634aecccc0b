"""Checking many certificate files in parallel (standard library only).

:func:`results` yields ``(path, get)`` in the order of the given paths, where ``get()``
returns the file's :class:`~.result.CheckResult` or raises exactly what
:func:`~.core.check_file` raised.  With ``jobs > 1`` the files are checked by a
``multiprocessing`` pool, the most expensive first (:func:`expected_cost`, from the
mask length, l and the number of entries), so that the workers finish together.
Parallelism changes neither a verdict nor the output (results are reported in the
given order).

**No orphans.**  Each worker runs a daemon thread that polls its parent process id;
when the parent is gone (killed by any signal, SIGKILL included) the worker exits at
once (``os._exit``).  The parent terminates the pool on any exit from the loop
(normal end, exception, SIGINT or SIGTERM raised into it).
"""
from __future__ import annotations

import json
import multiprocessing as mp
import os
import pickle
import signal
import threading
import time
from pathlib import Path

from .core import check_file
from .result import CertificateFormatError

POLL_SECONDS = 0.2  # how often a worker checks that its parent is alive


def default_jobs() -> int:
    """All cores (the processes this one may run on)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def expected_cost(path) -> int:
    """A rough, deterministic cost estimate of checking one file (for ordering only)."""
    try:
        size = os.path.getsize(path)
        if size > 64 * 2 ** 20:
            return 0
        obj = json.loads(Path(path).read_text("utf-8"))
        rec = obj.get("family") or obj.get("scheme") or {}
        taps = len((rec.get("a0") or rec).get("mask") or [])
        ell = int(obj.get("ell", 1))
        ell = max(1, min(ell, 30))
        if obj.get("kind") not in ("range", "empty"):
            return taps * (1 << ell)
        entries = sum(len(c.get("cover", [])) for c in obj.get("components", []) if isinstance(c, dict))
        entries += len(obj.get("outside", []) or [])
        return taps * taps * (1 << ell) * (ell + 1) * (4 + entries)
    except Exception:  # unreadable: cheap (the worker reports it)
        return 0


# ------------------------------------------------------------------- worker side
def _watch_parent(ppid: int) -> None:  # pragma: no cover - runs in the workers
    while True:
        if os.getppid() != ppid:
            os._exit(3)
        time.sleep(POLL_SECONDS)


def _worker_init(ppid: int) -> None:  # pragma: no cover - runs in the workers
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and terminates the pool
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if os.getppid() != ppid:
        os._exit(3)
    threading.Thread(target=_watch_parent, args=(ppid,), daemon=True, name="parent-watch").start()


def _check_one(path: str):  # pragma: no cover - runs in the workers
    try:
        return "ok", check_file(path)
    except CertificateFormatError as e:
        return "exc", CertificateFormatError(str(e))
    except Exception as e:
        try:
            pickle.dumps(e)
            return "exc", e
        except Exception:
            return "exc", RuntimeError(f"{type(e).__name__}: {e}")


# ------------------------------------------------------------------- parent side
def _getter(kind, value):
    def get():
        if kind == "ok":
            return value
        raise value
    return get


def results(paths, jobs: int | None = None):
    """Yield ``(path, get)`` for every path, in the given order (see the module docstring)."""
    paths = list(paths)
    jobs = default_jobs() if jobs is None else jobs
    if jobs <= 1 or len(paths) <= 1:
        for p in paths:
            yield p, (lambda p=p: check_file(p))
        return
    order = sorted(range(len(paths)), key=lambda i: (-expected_cost(paths[i]), i))
    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else mp.get_context()
    pool = ctx.Pool(min(jobs, len(paths)), initializer=_worker_init, initargs=(os.getpid(),))
    try:
        pending = {i: pool.apply_async(_check_one, (os.fspath(paths[i]),)) for i in order}
        pool.close()
        for i, p in enumerate(paths):
            kind, value = pending.pop(i).get()
            yield p, _getter(kind, value)
        pool.join()
    finally:
        pool.terminate()
