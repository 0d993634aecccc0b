"""Running many range tasks: in process, through a ``concurrent.futures`` executor, or Dask."""
from __future__ import annotations

from typing import Sequence

from .results import RangeResult


def _range_task(args):
    """Top-level (picklable) task: ``(family_name, gamma, ell, window, exact_ends) -> RangeResult``."""
    from ..families import lookup
    from .engine import certify_range

    name, gamma, ell, window, exact_ends = args
    return certify_range(lookup(name), gamma, ell, window, exact_ends=exact_ends)


def run_tasks(tasks: Sequence[tuple], executor=None) -> list[RangeResult]:
    """Run ``(family_name, gamma, ell, window, exact_ends)`` tasks through a
    ``concurrent.futures.Executor`` (or in process when ``None``), in order."""
    tasks = list(tasks)
    if executor is None:
        return [_range_task(t) for t in tasks]
    return list(executor.map(_range_task, tasks))


class DaskExecutor:
    """A ``concurrent.futures.Executor``-compatible wrapper around a ``distributed.Client``."""

    def __init__(self, client, own: bool = False):
        self.client = client
        self._own = own

    def submit(self, fn, *args, **kwargs):
        return self.client.submit(fn, *args, pure=False, **kwargs)

    def map(self, fn, *iterables, timeout=None, chunksize=1):
        items = list(zip(*iterables))
        futs = [self.client.submit(fn, *it, pure=False) for it in items]
        return [f.result(timeout=timeout) for f in futs]

    def shutdown(self, wait: bool = True, **kw):
        if self._own:
            self.client.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.shutdown()
        return False


def dask_executor(address) -> DaskExecutor:
    """Connect to a Dask distributed scheduler at ``address`` (a string, or a cluster object).

    Dask is optional: imported lazily; a clear error if it is missing.
    """
    try:
        from distributed import Client
    except ImportError as exc:  # pragma: no cover
        raise RuntimeError("--dask needs the optional packages dask and distributed") from exc
    return DaskExecutor(Client(address), own=True)
