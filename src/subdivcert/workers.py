"""Worker processes that end when their parent does (no orphans), by any signal, SIGKILL included.

A process pool's workers are reparented (to init or a subreaper) when the parent dies without
shutting the pool down; nothing tells them.  :func:`watch_parent`, run in each worker's
initializer, starts a daemon thread that polls ``os.getppid()`` and exits the worker (status
143, like SIGTERM) within ``interval`` seconds once the parent is gone.  On Linux the kernel is
also asked for SIGKILL on parent death (``prctl(PR_SET_PDEATHSIG)``), which is immediate; the
poll covers the platforms and corner cases where that is not available.
"""
from __future__ import annotations

import os
import signal
import sys
import threading
import time

_PR_SET_PDEATHSIG = 1


def _pdeathsig() -> None:
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except Exception:  # pragma: no cover - best effort; the poll below still works
        pass


def watch_parent(interval: float = 0.5) -> None:
    """In a worker: exit as soon as the parent that started it is gone."""
    ppid = os.getppid()
    _pdeathsig()
    if os.getppid() != ppid:  # the parent died before prctl took effect
        os._exit(143)

    def loop():
        while True:
            time.sleep(interval)
            if os.getppid() != ppid:
                os._exit(143)

    threading.Thread(target=loop, name="watch-parent", daemon=True).start()


def pool_initializer() -> None:  # pragma: no cover - runs in the workers
    """Initializer for the CLI's process pools: leave Ctrl-C and SIGTERM to the parent (which shuts
    the pool down), and end with the parent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler (inherited by fork)
    watch_parent()
