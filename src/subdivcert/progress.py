"""Progress bars (tqdm) on stderr, for the CLI and the notebooks.

Display only: a bar never touches an output file or stdout, so a run with and
without bars writes the same bytes.  :func:`bar` returns a tqdm bar (rates and
an ETA; ``tqdm.auto`` picks the notebook widget in Jupyter) or, when disabled,
a null bar with the same methods.

``enabled``: ``True`` always shows the bar, ``False`` never, ``None`` shows it
when stderr is a terminal (tqdm's own rule), so logs and tests stay clean.
"""
from __future__ import annotations

import sys


class NullBar:
    """A bar that shows nothing (``--quiet``, or tqdm not installed)."""

    total = None
    n = 0

    def update(self, n=1):
        self.n += n

    def set_postfix_str(self, s="", refresh=True):
        pass

    def set_description_str(self, s="", refresh=True):
        pass

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def bar(total=None, desc: str = "", unit: str = "it", enabled=None, notebook: bool = False, **kw):
    """A progress bar on stderr (see the module docstring for ``enabled``).

    ``notebook=True`` uses ``tqdm.auto`` (a widget in Jupyter).  Extra keyword
    arguments go to tqdm (e.g. ``bar_format``).
    """
    if enabled is False:
        return NullBar()
    try:
        if notebook:
            from tqdm.auto import tqdm
        else:
            from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a pinned dependency
        return NullBar()
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, disable=(None if enabled is None else False),
                dynamic_ncols=True, leave=kw.pop("leave", True), **kw)


class FractionBar:
    """A bar over ``[0, 1]`` driven by a fraction done (``update_to(f)``): shown
    as a percentage with an ETA, e.g. the share of a parameter window decided."""

    def __init__(self, desc: str = "", enabled=None, notebook: bool = False):
        self._bar = bar(total=1000, desc=desc, unit="‰", enabled=enabled, notebook=notebook,
                        bar_format="{desc}: {percentage:5.1f}%|{bar}| [{elapsed}<{remaining}{postfix}]")
        self._done = 0

    def update_to(self, fraction: float, postfix: str = "") -> None:
        k = min(1000, max(self._done, int(fraction * 1000)))
        if k > self._done:
            self._bar.update(k - self._done)
            self._done = k
        if postfix:
            self._bar.set_postfix_str(postfix, refresh=False)

    def close(self) -> None:
        self._bar.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
