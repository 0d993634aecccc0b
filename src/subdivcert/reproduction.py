"""Sum rules, polynomial generation and reproduction, supports, symmetry.

* Sum rules of order k  <=>  ``(1+z)^k | a(z)``  <=>  generation of degree k-1
  (Dyn–Levin 2002, §2.3).
* Reproduction (Conti–Hormann 2011, *Polynomial reproduction for univariate
  subdivision schemes of any arity*): with ``tau = a'(1)/2`` and the
  parametrization ``t_i^k = (i + tau) / 2^k``, the scheme reproduces degree d
  iff one step maps the samples ``p(i + tau)`` to ``p((i + tau)/2)`` for every
  ``p`` of degree <= d.  We check that identity *directly and exactly* for
  ``p = x^j`` (both sides are polynomials in ``i`` of degree j on each parity
  class, so j+1 values of i per parity decide it): a proof, not a sample.
  ``tau = 0`` is primal (DD), ``tau = -1/2`` is DFH's ``g(i - 1/2)``.
* The basic limit function of a binary scheme whose mask is supported on
  ``[lo, hi]`` is supported on ``[lo, hi]`` (Dyn–Levin 2002, §2.2).
"""
from __future__ import annotations

from fractions import Fraction

from .schemes import Scheme


def parametrization_shift(scheme: Scheme) -> Fraction:
    """``tau = a'(1)/2 = (1/2) sum_n n a_n``."""
    return sum((n * c for n, c in scheme.symbol.as_dict().items()), Fraction(0)) / 2


def step_identity_holds(scheme: Scheme, j: int, tau: Fraction) -> bool:
    """Exact check of ``sum_n a_{i-2n} (n+tau)^j == ((i+tau)/2)^j`` for all integers i."""
    a = scheme.symbol.as_dict()
    for parity in (0, 1):
        for q in range(j + 1):
            i = parity + 2 * q
            lhs = Fraction(0)
            for m, c in a.items():
                if (i - m) % 2 == 0:
                    n = (i - m) // 2
                    lhs += c * (n + tau) ** j
            if lhs != ((i + tau) / 2) ** j:
                return False
    return True


def generation_degree(scheme: Scheme) -> int:
    """Degree of polynomial generation = (1+z) factor order - 1 (-1 if none)."""
    return scheme.factor_order() - 1


def reproduction_degree(scheme: Scheme) -> int:
    """Largest d with reproduction of Pi_d w.r.t. ``t_i = i + tau`` (-1 if not even constants)."""
    tau = parametrization_shift(scheme)
    d = -1
    for j in range(0, generation_degree(scheme) + 1):
        if not step_identity_holds(scheme, j, tau):
            break
        d = j
    return d


def symmetry_center(scheme: Scheme):
    """``c/2`` if ``a_n = a_{c-n}`` for all n (symmetric about c/2), else None."""
    lo, hi = scheme.support
    c = lo + hi
    a = scheme.symbol.as_dict()
    if all(a.get(c - n, 0) == v for n, v in a.items()):
        return Fraction(c, 2)
    return None


def analyze_properties(scheme: Scheme) -> dict:
    lo, hi = scheme.support
    sc = symmetry_center(scheme)
    return {
        "support": (lo, hi),
        "phi_support": (lo, hi),
        "factor_order": scheme.factor_order(),
        "generation_degree": generation_degree(scheme),
        "reproduction_degree": reproduction_degree(scheme),
        "parametrization_shift": str(parametrization_shift(scheme)),
        "symmetric": "" if sc is None else str(sc),
    }
