"""Executors for ``--jobs`` / ``--dask`` (``range`` and ``reproduce``): a local
process pool whose workers leave Ctrl-C and SIGTERM to the parent, or a Dask
client, each with a normal ``close`` and an ``abort`` for interrupts.
"""
from __future__ import annotations


from .common import UsageError


def executor(jobs: int, dask: str | None):
    """``(executor, close, abort)`` for ``--jobs`` / ``--dask``.

    ``executor`` is None for a serial run.  ``close()`` shuts down normally;
    ``abort()`` (on an interrupt) cancels pending tasks and terminates local
    workers so the process exits promptly.
    """
    if dask:
        try:
            from ..tension import dask_executor
        except ImportError as e:
            raise UsageError(f"--dask needs subdivcert.tension and the optional extra subdivcert[dask] ({e})") from None
        try:
            ex = dask_executor(dask)
        except RuntimeError as e:  # dask/distributed not installed
            raise UsageError(str(e)) from None
        except (OSError, TimeoutError) as e:
            raise UsageError(f"cannot connect to the Dask scheduler at {dask}: {e}") from None
        return ex, ex.shutdown, ex.shutdown
    if jobs < 1:
        raise UsageError(f"--jobs must be >= 1 (got {jobs})")
    if jobs == 1:
        return None, lambda: None, lambda: None
    from concurrent.futures import ProcessPoolExecutor

    from ..workers import pool_initializer

    ex = ProcessPoolExecutor(jobs, initializer=pool_initializer)
    return ex, lambda: _shutdown_pool(ex, wait=True), lambda: _shutdown_pool(ex, wait=False)


def _quiet_executor_threads() -> None:
    """After an abort, the pool's manager thread may report futures that the
    interrupted ``map`` already cancelled (CPython 3.11: InvalidStateError).
    That is expected during an abort; keep it off stderr."""
    import threading
    from concurrent.futures import InvalidStateError
    from concurrent.futures.process import BrokenProcessPool

    prev = threading.excepthook

    def hook(a):
        if isinstance(a.exc_value, (InvalidStateError, BrokenProcessPool)):
            return
        prev(a)

    threading.excepthook = hook


def _shutdown_pool(ex, wait: bool) -> None:
    if ex is None or not hasattr(ex, "shutdown"):
        return
    if not wait:
        _quiet_executor_threads()
        term = getattr(ex, "terminate_workers", None)  # Python >= 3.14
        if term is not None:
            term()
        else:
            for p in list((getattr(ex, "_processes", None) or {}).values()):
                try:
                    p.terminate()
                except Exception:  # pragma: no cover
                    pass
    # not cancel_futures=True after a terminate: CPython 3.11's manager thread then
    # tries to set BrokenProcessPool on a cancelled future (InvalidStateError traceback);
    # the terminated pool fails every pending future by itself.
    ex.shutdown(wait=wait, cancel_futures=wait)
