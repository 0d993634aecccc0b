"""Hölder bounds: a thin re-export of :mod:`subdivcert.regularity` for existing callers (the CLI, ``papers.dfh2005``).

The logic, the theorems and their citations live in :mod:`subdivcert.regularity.holder`,
:mod:`subdivcert.regularity.spectral` and :mod:`subdivcert.regularity.polytope`.
"""
from .regularity import (DENOM, HolderResult, LowerBound, UpperBound, arb_interval, holder_bounds, injective,  # noqa: F401
                         lower_bound, transition_matrices, upper_bound)

__all__ = ["DENOM", "HolderResult", "LowerBound", "UpperBound", "arb_interval", "holder_bounds", "injective", "lower_bound",
           "transition_matrices", "upper_bound"]


# ------------------------------------------------------------------ the API name
import sys as _sys  # noqa: E402


class _CallableModule(type(_sys.modules[__name__])):
    """``subdivcert.holder`` is both this module and the API function
    :func:`subdivcert.api.holder` (``sc.holder("dfh")``): the package attribute
    ``subdivcert.holder`` is always this module once it is imported, so the
    module itself is made callable instead of shadowing one with the other."""

    def __call__(self, scheme, progress=False, **kw):
        from .api import holder

        return holder(scheme, progress=progress, **kw)


_sys.modules[__name__].__class__ = _CallableModule
