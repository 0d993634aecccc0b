"""Parameter ranges of one-parameter families: whole-interval proofs and exact endpoints.

For a :class:`~subdivcert.schemes.Family` ``a_t = a0 + t a1`` and an order gamma the set
``R = {t in window : (1+z)^(gamma+1) | a_t and N_l(b_gamma(t)) < 1}`` is computed as a list
of connected components (there may be several; none is assumed), with a certificate that
the standard-library checker re-proves (``docs/certificates.md``, kinds range/point/empty,
contract v1.1).  ``b_gamma(t) = b0 + t b1``, so every coefficient ``c_n(t)`` of
``b_gamma(t)^[l]`` is a polynomial in t of degree <= l.  Theorem used: Dyn 1992 Thm 3.4 /
Dyn-Levin 2002 Cor. 4.11 (``N_l(b_gamma) < 1`` implies C^gamma).

Modules, one concept each:

* :mod:`.problem` — the exact data and the exact class polynomials;
* :mod:`.store` — Taylor stores (float values with proved error bounds) and rigorous
  all-class bounds on intervals;
* :mod:`.ends` — exact roots on intervals, brackets, exact algebraic ends, degenerate ends,
  the signed bound of one class;
* :mod:`.engine` — the search and the proofs (what is proved: its docstring);
* :mod:`.window` — the default window (Cauchy bound);
* :mod:`.results` — result types and certificate records;
* :mod:`.executors` — running many tasks (process pools, Dask).
"""
from fractions import Fraction

from ..laurent import to_fraction
from .engine import HOTMAX, MAX_EVALS, PIECES, certify_points, certify_range, stitch
from .executors import DaskExecutor, dask_executor, run_tasks
from .problem import ClassPolys, Problem, class_polynomials
from .results import HYPOTHESES, Component, End, ExactEndpoint, PointResult, RangeProgress, RangeResult
from .window import default_window


def family_bound(b0, b1, lo, hi, ell: int):
    """Rigorous ``(upper, lower, per_class)`` of ``N_l(b0 + t b1)`` over ``t in [lo, hi]``.

    ``upper >= N_l(t)`` for every t in the interval; ``lower <= N_l(t)`` for
    every t (a lower bound >= 1 proves the interval outside).  ``per_class``
    is ``{"upper": array, "lower": array}`` (floats that are rigorous bounds).
    """
    lo, hi = to_fraction(lo), to_fraction(hi)
    if not lo <= hi:
        raise ValueError("need lo <= hi")
    prob = Problem(b0, b1, ell)
    up, lw = prob.ball(lo, hi)
    return Fraction(float(up.max())), max(Fraction(0), Fraction(float(lw.max()))), {"upper": up, "lower": lw}


__all__ = ["certify_range", "certify_points", "default_window", "family_bound", "run_tasks", "DaskExecutor", "dask_executor",
           "RangeResult", "RangeProgress", "Component", "End", "ExactEndpoint", "PointResult", "HYPOTHESES", "Problem", "ClassPolys",
           "class_polynomials", "HOTMAX", "MAX_EVALS", "PIECES", "stitch"]
