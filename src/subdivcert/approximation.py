"""Convergence studies of the approximation order of a subdivision scheme.

The object: for a scheme ``S`` with parametrization shift ``tau`` (Conti–Hormann
2011; ``tau = a'(1)/2``, see :func:`subdivcert.reproduction.parametrization_shift`)
and a smooth ``g``, sample ``f^0_i = g((i + tau) h)`` and compare the limit
``F_h = S^inf f^0`` with ``g``.  The limit is evaluated *without* a
finite-level discretisation error, from the exact basic limit function values
at dyadic points (:func:`subdivcert.limitfn.values_exact`):

    ``F_h(x) = sum_i g((i + tau) h) phi(x/h - i)``,

at the fixed evaluation points ``x = p / 2^q`` of a window (for ``h = 2^-k``
the point ``x/h`` is on the dyadic grid of level ``max(0, q - k)``).  DFH
Theorem 3 is the case ``tau = -1/2``: ``||F_h - g|| <= C h^4 ||g^(4)||``.

What is proved and what is an ESTIMATE:

* the phi values are exact rationals (precondition: the scheme converges;
  certify it with :func:`subdivcert.smoothness.certify`);
* the sums are done in mpmath at ``dps`` decimal digits (default 60), far
  beyond the smallest error measured (the study refuses to report an error
  that is below ``10^(-dps+10)`` relative to ``max|g|``);
* the sup over finitely many points is a lower estimate of the true sup norm,
  and the fitted order is a least-squares slope: **the fitted order is an
  estimate**, not a proof.  The proof of an approximation order is polynomial
  reproduction (exact, :func:`subdivcert.reproduction.reproduction_degree`)
  plus locality (DFH Thm 3); the study shows the rate is attained.

Public API: :func:`convergence_study` -> :class:`ConvergenceStudy`
(``.rows()``, ``.csv_header``, ``.fitted_order``, ``.local_orders``,
``.record()``), and :data:`TEST_FUNCTIONS`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Optional, Sequence

import mpmath

from .limitfn import values_exact
from .reproduction import parametrization_shift
from .schemes import Scheme, SchemeError

#: named smooth test functions (mpmath callables); all entire, derivatives bounded on [0, 1].
TEST_FUNCTIONS: dict[str, Callable] = {
    "sin": lambda x: mpmath.sin(x),
    "exp": lambda x: mpmath.exp(x),
    "runge": lambda x: 1 / (1 + 4 * (x - mpmath.mpf(1) / 2) ** 2),
}


@dataclass(frozen=True)
class ConvergenceStudy:
    """Errors ``E(h) = max_x |F_h(x) - g(x)|`` over fixed points ``x``, ``h = 2^-k``.

    ``errors`` are mpmath values printed with 12 significant digits in
    :meth:`rows`; ``fitted_order`` is the least-squares slope of
    ``-log2 E`` against ``k`` over the last ``fit_last`` levels (ESTIMATE).
    """

    scheme_name: str
    function: str
    tau: Fraction
    ks: tuple
    errors: tuple
    n_points: int
    window: tuple
    expected_order: Optional[int] = None
    fit_last: int = 3
    dps: int = 60

    @property
    def hs(self) -> list[Fraction]:
        return [Fraction(1, 2 ** k) for k in self.ks]

    @property
    def local_orders(self) -> list[Optional[float]]:
        """``log2(E(h)/E(h/2))`` between consecutive levels (None for the first)."""
        out: list[Optional[float]] = [None]
        for e0, e1 in zip(self.errors, self.errors[1:]):
            out.append(float(mpmath.log(e0 / e1, 2)) if e0 > 0 and e1 > 0 else None)
        return out

    @property
    def fitted_order(self) -> Optional[float]:
        """Least-squares slope of ``-log2 E`` vs ``k`` over the last ``fit_last`` levels (ESTIMATE)."""
        pts = [(k, -float(mpmath.log(e, 2))) for k, e in zip(self.ks, self.errors) if e > 0][-self.fit_last:]
        if len(pts) < 2:
            return None
        n = len(pts)
        mk = sum(p[0] for p in pts) / n
        my = sum(p[1] for p in pts) / n
        num = sum((p[0] - mk) * (p[1] - my) for p in pts)
        den = sum((p[0] - mk) ** 2 for p in pts)
        return num / den

    csv_header = ["scheme", "function", "tau", "k", "h", "n_points", "max_error_estimate", "local_order_estimate"]

    def rows(self) -> list[list]:
        lo = self.local_orders
        return [[self.scheme_name, self.function, str(self.tau), k, f"1/{2 ** k}", self.n_points,
                 mpmath.nstr(e, 12, min_fixed=0, max_fixed=0), "" if o is None else f"{o:.4f}"]
                for k, e, o in zip(self.ks, self.errors, lo)]

    def record(self) -> dict:
        return {
            "scheme": self.scheme_name, "function": self.function, "tau": str(self.tau),
            "ks": list(self.ks), "max_error_estimate": [mpmath.nstr(e, 12) for e in self.errors],
            "fitted_order_estimate": None if self.fitted_order is None else round(self.fitted_order, 4),
            "expected_order": self.expected_order, "window": [str(w) for w in self.window],
        }


def _mpf(x: Fraction):
    x = Fraction(x)
    return mpmath.mpf(x.numerator) / x.denominator


def limit_samples(scheme: Scheme, g: Callable, tau: Fraction, k: int, xs: Sequence[Fraction], grids: dict) -> list:
    """``F_h(x) = sum_i g((i + tau) h) phi(x/h - i)`` for ``h = 2^-k`` at exact dyadic ``xs`` (mpmath).

    ``grids`` caches :func:`values_exact` per level.  Precondition: every
    ``x/h`` is on the dyadic grid of some level (raises ValueError otherwise).
    """
    lo, hi = scheme.support
    h = Fraction(1, 2 ** k)
    out = []
    for x in xs:
        y = x / h
        level = 0
        while (y * 2 ** level).denominator != 1:
            level += 1
            if level > 30:
                raise ValueError(f"{x} is not dyadic")
        if level not in grids:
            grids[level] = values_exact(scheme, level)
        grid = grids[level]
        # phi(y - i) != 0 needs lo < y - i < hi
        i_lo = int(mpmath.floor(y - hi))
        i_hi = int(mpmath.ceil(y - lo))
        s = mpmath.mpf(0)
        for i in range(i_lo, i_hi + 1):
            v = grid.at(y - i)
            if v:
                s += mpmath.mpf(v.numerator) / v.denominator * g(_mpf((i + tau) * h))
        out.append(s)
    return out


def convergence_study(
    scheme: Scheme,
    function: str = "sin",
    ks: Sequence[int] = (1, 2, 3, 4, 5),
    tau: Optional[Fraction] = None,
    window: tuple = (Fraction(0), Fraction(1)),
    q: int = 4,
    dps: int = 60,
    expected_order: Optional[int] = None,
    g: Optional[Callable] = None,
    fit_last: int = 3,
) -> ConvergenceStudy:
    """Measure ``max_x |F_h(x) - g(x)|`` at the points ``x = p/2^q`` of ``window`` for ``h = 2^-k``.

    ``tau`` defaults to the scheme's parametrization shift (``-1/2`` for DFH).
    ``function`` names an entry of :data:`TEST_FUNCTIONS` (or pass ``g``, an
    mpmath callable, and any label as ``function``).  Preconditions: the scheme
    converges; ``ks`` strictly increasing non-negative.  Raises SchemeError
    for bad input.  Everything it reports is an ESTIMATE (see module docstring).
    """
    if g is None:
        if function not in TEST_FUNCTIONS:
            raise SchemeError(f"unknown test function {function!r}; choose from {', '.join(TEST_FUNCTIONS)} or pass g")
        g = TEST_FUNCTIONS[function]
    ks = tuple(int(k) for k in ks)
    if not ks or any(k < 0 for k in ks) or any(b <= a for a, b in zip(ks, ks[1:])):
        raise SchemeError("ks must be a non-empty strictly increasing list of non-negative integers")
    tau = parametrization_shift(scheme) if tau is None else Fraction(tau)
    a, b = Fraction(window[0]), Fraction(window[1])
    if not a < b:
        raise SchemeError("window must be (a, b) with a < b")
    step = Fraction(1, 2 ** q)
    xs = []
    p = int(mpmath.ceil(a / step))
    while p * step <= b:
        xs.append(p * step)
        p += 1
    grids: dict = {}
    errs = []
    with mpmath.workdps(dps):
        gmax = max(abs(g(_mpf(x))) for x in xs)
        floor_ = gmax * mpmath.mpf(10) ** (-dps + 10)
        for k in ks:
            F = limit_samples(scheme, g, tau, k, xs, grids)
            e = max(abs(Fx - g(_mpf(x))) for Fx, x in zip(F, xs))
            if e < floor_:
                raise SchemeError(f"error {mpmath.nstr(e, 3)} at k={k} is below the working precision; raise dps")
            errs.append(+e)
    return ConvergenceStudy(scheme.name, function, tau, ks, tuple(errs), len(xs), (a, b), expected_order, fit_last, dps)
