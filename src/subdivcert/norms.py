"""The norms ``N_l(b) = max_{0 <= j < 2^l} sum_n |b^[l]_{j + 2^l n}|``.

``b^[l](z) = b(z) b(z^2) ... b(z^(2^(l-1)))`` (DFH §3, CLLY eq. (10)).  The
residue class of a coefficient is its *exponent* modulo ``2^l``; the class
index ``j`` reported everywhere is that residue (so it does not depend on how
the mask is stored).  ``N_l`` is invariant under shifting ``b`` by ``z^k``
(classes are permuted) and under ``z -> 1/z``.

Two paths:

* :func:`norm_exact` / :func:`class_sums_exact` — exact rationals, through an
  integer FLINT product (``fmpz_poly``).  Proved: the value is exact.
* :func:`norm_enclosure` — float64 (numpy) with an a-priori rounding-error
  bound, returning rationals ``lo <= N_l(b) <= hi``.  Proved: the enclosure,
  under IEEE-754 binary64 round-to-nearest, no overflow (checked), and an
  absolute underflow slack that is added.  The error argument:

  Let ``u = 2^-53``.  Each float coefficient of b has relative error <= u.
  Each output coefficient of a convolution with ``m`` taps is a sum of at most
  ``m`` products; in any summation order its error is at most
  ``gamma_m * sum |x_i||y_i|`` with ``gamma_m = m u / (1 - m u)`` (Higham,
  *Accuracy and Stability*, §3.1).  By induction over the l factors, the
  computed ``c`` satisfies ``|c^ - c| <= theta_l P`` coefficientwise, where
  ``P = |b|^[l]`` and ``1 + theta_l = ((1+u)(1+gamma_m))^l``.  P itself is
  computed in float (non-negative terms) with ``P <= P^/(1 - theta_l)``.
  Class sums of ``k`` terms get a further factor ``1/(1 - gamma_k)``.
  Everything after the float pass is done in exact Fractions.

``l`` is capped by a memory estimate (:func:`estimate_bytes`); beyond the cap
the functions raise :class:`NormTooLarge` with the estimate.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from .laurent import Laurent

U = Fraction(1, 2 ** 53)
UNDERFLOW_SLACK = Fraction(1, 2 ** 1000)
DEFAULT_MEMORY_LIMIT = 4 * 2 ** 30  # bytes


class NormTooLarge(MemoryError):
    """Raised before a computation whose estimated memory exceeds the limit."""


def _gamma(m: int) -> Fraction:
    return m * U / (1 - m * U)


def iterated_length(b: Laurent, ell: int) -> int:
    """Number of coefficients of ``b^[l]``: ``(len(b) - 1)(2^l - 1) + 1``."""
    lo, hi = b.support
    return (hi - lo) * (2 ** ell - 1) + 1


def iterated_offset(b: Laurent, ell: int) -> int:
    """Lowest exponent of ``b^[l]``: ``offset(b) (2^l - 1)``."""
    return b.offset * (2 ** ell - 1)


def estimate_bytes(b: Laurent, ell: int, exact: bool = False) -> int:
    """Memory estimate of computing ``N_l(b)``: float path 8 B/coefficient times
    a working factor 4; exact path the bit size of the integer coefficients."""
    n = iterated_length(b, ell)
    if not exact:
        return 32 * n
    D, ints = b.integer_form()
    bits = ell * (max(abs(x) for x in ints).bit_length() + len(ints).bit_length() + D.bit_length()) + 64
    return 3 * n * (bits // 8 + 16)


def _check_memory(b: Laurent, ell: int, exact: bool, limit: int) -> None:
    if ell < 1:
        raise ValueError("ell must be >= 1")
    est = estimate_bytes(b, ell, exact)
    if est > limit:
        raise NormTooLarge(
            f"N_{ell} needs about {est / 2**30:.1f} GiB ({iterated_length(b, ell)} coefficients); limit is {limit / 2**30:.1f} GiB"
        )


# ------------------------------------------------------------------ exact
def iterated_integer_coeffs(b: Laurent, ell: int) -> tuple[int, list[int], int]:
    """``(D^l, C, e)``: ``b^[l] = D^-l z^e sum_i C[i] z^i`` with integer C, exactly."""
    D, ints = b.integer_form()
    base = flint.fmpz_poly(ints)
    c = flint.fmpz_poly([1])
    for _ in range(ell):  # b^[l](z) = b(z) b^[l-1](z^2)
        c = base * c.inflate(2)
    return D ** ell, [int(x) for x in c.coeffs()], iterated_offset(b, ell)


def _class_sums_int(C: list[int], e: int, ell: int) -> list[int]:
    M = 2 ** ell
    out = [0] * M
    # coefficient C[i] has exponent e + i, class (e + i) mod M
    for r in range(M):
        j = (e + r) % M
        out[j] = sum(abs(x) for x in C[r::M])
    return out


def class_sums_exact(b: Laurent, ell: int, memory_limit: int = DEFAULT_MEMORY_LIMIT) -> list[Fraction]:
    """Exact ``sum_n |b^[l]_{j + 2^l n}|`` for every class ``j`` (index = exponent mod 2^l)."""
    _check_memory(b, ell, True, memory_limit)
    Dl, C, e = iterated_integer_coeffs(b, ell)
    return [Fraction(s, Dl) for s in _class_sums_int(C, e, ell)]


def norm_exact(b: Laurent, ell: int, memory_limit: int = DEFAULT_MEMORY_LIMIT) -> Fraction:
    """``N_l(b)`` exactly.  Anchor: DFH eq. (1), ``N_1(b_2) = 9/8``, ``N_2(b_2) = 117/128``.

    Two exact methods (the choice is a speed choice only): the full FLINT integer product of
    ``b^[l]`` for small problems, and for large ones (l >= 9) :func:`norm_exact_by_classes`."""
    if ell >= 9 and len(b.coeffs()) >= 8:
        return norm_exact_by_classes(b, ell)
    _check_memory(b, ell, True, memory_limit)
    Dl, C, e = iterated_integer_coeffs(b, ell)
    return Fraction(max(_class_sums_int(C, e, ell)), Dl)


def norm_exact_by_classes(b: Laurent, ell: int) -> Fraction:
    """``N_l(b)`` exactly from a certified enclosure of every class sum and the exact sums of
    the few classes that can be the maximum.

    Proof: the split product (:mod:`subdivcert.splitprod`) gives ``lo_j <= S_j <= hi_j`` for
    every class; a class with ``hi_j < max_i lo_i`` is below the maximum, so
    ``N_l = max_{j in C} S_j`` with ``C = {j : hi_j >= max_i lo_i}``, and each ``S_j`` is computed
    exactly (integer transition-matrix recursion of one class, :mod:`subdivcert.tension.problem`).
    """
    from . import splitprod
    from .tension.problem import Problem

    prob = Problem(b, Laurent.zero(), ell)
    D, E = splitprod.taylor_split(prob.B0, prob.B1, prob.D, ell, Fraction(0))
    lo, hi = splitprod.class_sums_bounds(D, E, prob.e, ell)
    floor_ = float(lo.max())
    cands = [int(j) for j in np.nonzero(hi >= floor_)[0]]
    if len(cands) > 64:  # a flat maximum: the full product is cheaper than many classes
        Dl, C, e = iterated_integer_coeffs(b, ell)
        return Fraction(max(_class_sums_int(C, e, ell)), Dl)
    return max(prob.classes(j).value_abs(Fraction(0)) for j in cands)


def argmax_class_exact(b: Laurent, ell: int) -> tuple[int, Fraction]:
    sums = class_sums_exact(b, ell)
    j = max(range(len(sums)), key=lambda k: (sums[k], -k))
    return j, sums[j]


# ------------------------------------------------------------------- fast
def _float_coeffs(b: Laurent) -> np.ndarray:
    arr = np.array([float(c) for c in b.coeffs()], dtype=np.float64)
    return arr


def iterated_float(bf: np.ndarray, ell: int) -> np.ndarray:
    """Float coefficients of ``b^[l]`` (lowest exponent first) by
    ``c_l(z) = b(z) c_{l-1}(z^2)``.  An estimate on its own; see :func:`norm_enclosure`."""
    c = np.ones(1)
    m = len(bf)
    ev, od = bf[0::2], bf[1::2]
    for _ in range(ell):
        # conv(upsample_2(c), b) interleaves conv(c, b_even) and conv(c, b_odd): same sums, half the work
        out = np.zeros(2 * len(c) + m - 2)
        out[0::2] = np.convolve(c, ev)
        if m > 1:
            out[1::2] = np.convolve(c, od)
        c = out
    return c


def class_sums_float(c: np.ndarray, e: int, ell: int) -> np.ndarray:
    """Float class sums of ``|c|``, indexed by exponent class ``(e + i) mod 2^l``."""
    M = 2 ** ell
    n = len(c)
    pad = (-n) % M
    a = np.abs(c)
    if pad:
        a = np.concatenate([a, np.zeros(pad)])
    s = a.reshape(-1, M).sum(axis=0)
    # position r holds exponents e + r (mod M): class j = (e + r) mod M
    return np.roll(s, e % M)


@dataclass(frozen=True)
class Enclosure:
    """A certified enclosure ``lo <= value <= hi`` (exact rationals)."""

    lo: Fraction
    hi: Fraction
    argmax: int  # the class whose float sum is largest

    def less_than_one(self) -> Optional[bool]:
        """True if proved < 1, False if proved >= 1, None if undecided ('unknown')."""
        if self.hi < 1:
            return True
        if self.lo >= 1:
            return False
        return None

    def midpoint_float(self) -> float:
        return float((self.lo + self.hi) / 2)


def norm_enclosure(b: Laurent, ell: int, memory_limit: int = DEFAULT_MEMORY_LIMIT) -> Enclosure:
    """Certified ``[lo, hi]`` containing ``N_l(b)``, from a float64 pass (see module docstring)."""
    _check_memory(b, ell, False, memory_limit)
    bf = _float_coeffs(b)
    m = len(bf)
    c = iterated_float(bf, ell)
    P = iterated_float(np.abs(bf), ell)
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(P))):
        raise OverflowError("float overflow in the fast path; use the exact path")
    e = iterated_offset(b, ell)
    S = class_sums_float(c, e, ell)
    T = class_sums_float(P, e, ell)
    K = -(-len(c) // 2 ** ell)  # terms per class
    theta = ((1 + U) * (1 + _gamma(m))) ** ell - 1
    gk = _gamma(K + 1)
    cP = theta / (1 - theta)
    jmax = int(np.argmax(S))
    # upper: max_j (S_j + cP T_j) / (1 - gk); bound the max by max S + cP max T
    Smax = Fraction(float(S.max()))
    Tmax = Fraction(float(T.max()))
    slack = UNDERFLOW_SLACK * len(c)
    hi = (Smax + cP * Tmax / (1 - gk)) / (1 - gk) + slack
    lo = Fraction(float(S[jmax])) / (1 + gk) - cP * Fraction(float(T[jmax])) / (1 - gk) ** 2 - slack
    return Enclosure(_round_dyadic(max(lo, Fraction(0)), up=False), _round_dyadic(hi, up=True), jmax)


def norm_enclosure_split(b: Laurent, ell: int, memory_limit: int = DEFAULT_MEMORY_LIMIT) -> Enclosure:
    """Certified ``[lo, hi]`` containing ``N_l(b)`` from the split product (:mod:`subdivcert.splitprod`):
    exact FLINT partial products and one float64 matrix product with a proved bound.  The tight
    fast tier where the float64 recursion is too wide (CLLY S_20, gamma = 9: width ~1e-13
    instead of 8e-3)."""
    from . import splitprod

    _check_memory(b, ell, False, memory_limit)
    D, ints = b.integer_form()
    zero = [0] * len(ints)
    Dm, E = splitprod.taylor_split(ints, zero, D, ell, Fraction(0))
    lo, hi = splitprod.class_sums_bounds(Dm, E, iterated_offset(b, ell), ell)
    j = int(np.argmax(hi))
    slack = UNDERFLOW_SLACK * len(Dm)
    return Enclosure(_round_dyadic(max(Fraction(float(lo.max())) - slack, Fraction(0)), up=False),
                     _round_dyadic(Fraction(float(hi.max())) + slack, up=True), j)


def _round_dyadic(x: Fraction, up: bool, bits: int = 64) -> Fraction:
    """Round ``x >= 0`` outward to a dyadic rational with about ``bits`` significant bits
    (keeps certified bounds small; rounding up/down preserves the enclosure)."""
    if x == 0:
        return x
    e = bits - (x.numerator.bit_length() - x.denominator.bit_length())
    scaled = x * (Fraction(2) ** e)
    n = -((-scaled.numerator) // scaled.denominator) if up else scaled.numerator // scaled.denominator
    return Fraction(n) / (Fraction(2) ** e)


def scaled_down(P, prec: int):
    """``Q`` with ``|P_i - 2^prec Q_i| < 2^prec`` for every coefficient (``P`` an fmpz_poly).

    python-flint's ``fmpz_poly // int`` does not document its per-coefficient rounding
    (observed: ``[-7, 5, -1] // 4 == [-2, 1, 0]``), so the bound used by the fixed-point
    error analyses (an error below one unit of ``2^-prec`` per step) is *checked*
    here from the exact remainder's height, not assumed.
    """
    one = 1 << prec
    Q = P // one
    if (P - Q * one).height_bits() > prec:  # some |remainder| >= 2^prec
        raise ArithmeticError("fmpz_poly scalar division off by more than one unit")
    return Q


def norm_enclosure_fixed(b: Laurent, ell: int, prec: int = 128, memory_limit: int = DEFAULT_MEMORY_LIMIT) -> Enclosure:
    """Certified ``[lo, hi]`` containing ``N_l(b)`` from fixed-point integers (``prec`` bits).

    The middle tier between :func:`norm_enclosure` (float64; its bound is
    ``theta * |b|^[l]``, useless when cancellation is large, e.g. CLLY S_20
    with gamma = 9) and :func:`norm_exact`.  Proved error bound: with
    ``delta = 2^-prec``, ``B = floor(2^prec b)``, and each step
    ``X_k = B * X_{k-1}(z^2) / 2^prec`` rounded to integers with an error below one
    unit (checked, :func:`scaled_down`; exact integer FLINT products),
    the represented ``c^_k = X_k / 2^prec`` satisfies
    ``|c^_k - c_k|_inf <= E_k`` with
    ``E_k = m delta H_{k-1} + beta E_{k-1} + delta``, ``E_0 = 0``, where ``m`` is
    the number of taps, ``beta = sum |b_i|`` and ``H_{k-1} >= |c^_{k-1}|_inf``
    (from the integer height).  A class sum of ``K`` terms is then off by at
    most ``K E_l``.  All bound arithmetic is in exact Fractions.
    """
    _check_memory(b, ell, False, memory_limit)
    cs = b.coeffs()
    m = len(cs)
    B = [(c.numerator << prec) // c.denominator for c in cs]
    base = flint.fmpz_poly(B)
    delta = Fraction(1, 2 ** prec)
    beta = sum(abs(c) for c in cs)
    X = flint.fmpz_poly([1 << prec])
    E = Fraction(0)
    for _ in range(ell):
        H = Fraction(2 ** X.height_bits(), 2 ** prec)
        E = m * delta * H + beta * E + delta
        X = scaled_down(base * X.inflate(2), prec)
    C = [int(x) for x in X.coeffs()]
    e = iterated_offset(b, ell)
    # X may have lost leading zeros only at the top (length is fixed by the product); pad
    sums = _class_sums_int(C, e, ell)
    K = -(-iterated_length(b, ell) // 2 ** ell)
    j = max(range(len(sums)), key=lambda k: sums[k])
    S = Fraction(sums[j], 2 ** prec)
    return Enclosure(_round_dyadic(max(S - K * E, Fraction(0)), up=False), _round_dyadic(S + K * E, up=True), j)


def norm_float(b: Laurent, ell: int) -> float:
    """An *estimate* of ``N_l(b)`` (float, no bound).  For plots and search guidance only."""
    bf = _float_coeffs(b)
    c = iterated_float(bf, ell)
    return float(class_sums_float(c, iterated_offset(b, ell), ell).max())


def norm_certified_less_than_one(b: Laurent, ell: int) -> tuple[bool, Fraction, str]:
    """Decide ``N_l(b) < 1``: fast enclosure first, exact when undecided.

    Returns ``(decision, value_or_bound, how)`` where ``how`` is ``"exact"``
    (value is N_l exactly) or ``"enclosure"`` (value is the proved upper bound
    when deciding True, the proved lower bound when deciding False).
    """
    for tier in (norm_enclosure, norm_enclosure_split):
        enc = tier(b, ell)
        dec = enc.less_than_one()
        if dec is True:
            return True, enc.hi, "enclosure"
        if dec is False:
            return False, enc.lo, "enclosure"
    v = norm_exact(b, ell)
    return v < 1, v, "exact"
