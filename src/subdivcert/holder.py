"""Hölder bounds: a thin re-export of :mod:`subdivcert.regularity` for existing callers (the CLI, ``papers.dfh2005``).

The logic, the theorems and their citations live in :mod:`subdivcert.regularity.holder`,
:mod:`subdivcert.regularity.spectral` and :mod:`subdivcert.regularity.polytope`.
"""
from .regularity import (DENOM, HolderResult, LowerBound, UpperBound, arb_interval, holder_bounds, injective,  # noqa: F401
                         lower_bound, transition_matrices, upper_bound)

__all__ = ["DENOM", "HolderResult", "LowerBound", "UpperBound", "arb_interval", "holder_bounds", "injective", "lower_bound",
           "transition_matrices", "upper_bound"]
