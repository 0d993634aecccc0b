"""Hölder bounds (subdivcert.holder).

Reference values:
* quadratic B-spline (= Chaikin): Hölder exponent exactly 2 (piecewise
  quadratic C^1 spline with Lipschitz, non-C^1 derivative); cubic B-spline: 3.
* DD 4-point: exactly 2 (Daubechies–Lagarias 1992, *Two-scale difference
  equations II*, §4; phi' is log-Lipschitz, not Lipschitz): the upper bound
  must be exactly 2 and the lower bound at most 2.
* DFH eq. (1): paper §3 says "at least 2.67" — a lower-bound claim that our
  certified interval must not contradict (upper >= 2.67).
"""
import math
from fractions import Fraction

import pytest
from hypothesis import given, strategies as st

from subdivcert import holder
from subdivcert.families import bspline, deslauriers_dubuc, dfh_four_point, chaikin
from subdivcert.holder import holder_bounds, transition_matrices, injective
from subdivcert.schemes import SchemeError


@pytest.mark.parametrize("scheme,value", [(bspline(2), 2), (chaikin(), 2), (bspline(3), 3)])
def test_bsplines_exact(scheme, value):
    r = holder_bounds(scheme, ell_max=6)
    assert r.lower.value == value and r.upper.value == value
    assert r.exact == str(value)
    rec = r.record()
    assert rec["lower"] == str(value) and rec["upper"] == str(value)


def test_dd4_exactly_two_from_above():
    r = holder_bounds(deslauriers_dubuc(2), ell_max=10)
    assert r.upper.value == 2 and r.upper.boundary
    assert 1.5 < r.lower.value <= 2


def test_dfh_bounds_bracket_and_consistent():
    r = holder_bounds(dfh_four_point(), ell_max=16)
    lo, hi = r.lower.value, r.upper.value
    assert lo < hi
    assert r.lower.gamma == 2 and r.upper.gamma == 2
    # our certified numbers (regression; the proof is in the code): 2.6357 <= alpha <= 2.8301
    assert Fraction(26357, 10000) <= lo and hi <= Fraction(28302, 10000)
    assert hi >= Fraction(267, 100)  # the published lower bound is not contradicted


def test_transition_matrices_match_norm():
    """rows of B_w are rows of S_b^|w|: ||B_w||_inf <= N_|w|(b_gamma) (exact)."""
    from subdivcert.norms import norm_exact
    import itertools
    s = dfh_four_point()
    tr = transition_matrices(s, 2)
    b = s.difference(2)
    for m in (1, 2, 3):
        N = norm_exact(b, m)
        for w in itertools.product(range(3), repeat=m):
            P = holder._word_product(tr, w)
            rs = max(sum(abs(holder.to_fraction(P[i, j])) for j in range(P.ncols())) for i in range(P.nrows()))
            assert rs <= N


def test_injective_dfh():
    assert injective(transition_matrices(dfh_four_point(), 2)) is not None


@given(st.fractions(min_value=Fraction(1, 1000), max_value=Fraction(999, 1000)), st.integers(1, 20))
def test_rational_below_log(N, ell):
    q = holder._rational_below_log_ratio(N, ell)
    x = -math.log2(N) / ell
    assert q <= x + 1e-12 and x - q < Fraction(1, holder.DENOM) + 1e-12


@given(st.fractions(min_value=Fraction(1, 1000), max_value=Fraction(999, 1000)), st.integers(1, 20))
def test_rational_above_log(lam, m):
    q = holder._rational_above_log_ratio(lam, m)
    x = -math.log2(lam) / m
    assert q >= x - 1e-12 and q - x < Fraction(1, holder.DENOM) + 1e-9


def test_bad_input():
    from subdivcert.families import dfh_tension
    with pytest.raises(SchemeError):
        holder_bounds(dfh_tension())


@pytest.mark.parametrize("d", [1, 4, 5])
def test_bspline_degree_d_exactly_d(d):
    """Degree-d B-spline: C^(d-1) with Lipschitz (d-1)-th derivative, piecewise polynomial: exponent exactly d."""
    r = holder_bounds(bspline(d), ell_max=4)
    assert r.exact == str(d) and r.lower.value == r.upper.value == d


def test_dd6_upper_closed_form():
    """DD 6-point: literature value ~2.830 (Rioul 1992; Daubechies-Lagarias 1992).  We assert our certified
    bracket and the exact eigenvalue behind the upper bound: 9/16, i.e. alpha <= 2 - log2(9/16) = 2.83007..."""
    r = holder_bounds(deslauriers_dubuc(3), ell_max=10)
    assert r.upper.lam_exact == Fraction(9, 16) and r.upper.closed_form == "2 - log2(9/16)"
    assert r.lower.value < Fraction(28300, 10000) < r.upper.value <= Fraction(28301, 10000)
