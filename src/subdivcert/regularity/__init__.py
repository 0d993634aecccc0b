"""The regularity engine: transition matrices, the spectral side, the polytope side, Hölder bounds, two-sided ranges.

One module per concept:

* :mod:`.transitions` — ``T_e(b)`` on a window, the reduced system, the injectivity hypothesis;
* :mod:`.spectral` — products ``T_w``, exact eigenvalues (irreducible factor + isolating interval or box),
  the Hölder upper bound;
* :mod:`.lp` and :mod:`.polytope` — the invariant polytope search (floats) and its exact rational certificate;
* :mod:`.holder` — the lower bounds (norms, polytope), exact values, :func:`holder_bounds`;
* :mod:`.rationals` — exact rational helpers.

Public API: :func:`holder_bounds` -> :class:`~.holder.HolderResult`.
"""
from .holder import HolderResult, LowerBound, holder_bounds, lower_bound, polytope_lower
from .polytope import PolytopeCertificate, find_polytope, reduced_system
from .rationals import DENOM, arb_interval
from .spectral import UpperBound, exact_eigenvalues, upper_bound
from .transitions import difference_transitions, injective, transition_matrices

__all__ = ["HolderResult", "LowerBound", "UpperBound", "PolytopeCertificate", "holder_bounds", "lower_bound", "polytope_lower",
           "upper_bound", "find_polytope", "reduced_system", "exact_eigenvalues", "difference_transitions", "injective",
           "transition_matrices", "arb_interval", "DENOM"]
