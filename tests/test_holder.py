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
from subdivcert.laurent import to_fraction
from subdivcert.regularity import polytope, rationals, spectral
from subdivcert.regularity.transitions import word_product
from subdivcert.schemes import SchemeError


@pytest.mark.parametrize("scheme,value", [(bspline(2), 2), (chaikin(), 2), (bspline(3), 3)])
def test_bsplines_exact(scheme, value):
    r = holder_bounds(scheme, ell_max=6)
    assert r.lower.value == value and r.upper.value == value
    assert r.exact == str(value)
    rec = r.record()
    assert rec["lower"] == str(value) and rec["upper"] == str(value)


def test_dd4_exactly_two_from_above():
    """DD 4-point: 2, not attained (Daubechies-Lagarias 1992 §4): upper 2 from the Jordan block at 1/2, lower 2 as a
    supremum from the exact polytope at rho = 2 of the reduced system."""
    r = holder_bounds(deslauriers_dubuc(2), ell_max=10)
    assert r.upper.value == 2 and r.upper.boundary and r.upper.jordan
    assert r.lower.value == 2 and r.lower.capped and r.lower.method == "polytope"
    assert r.exact == "2" and any("not attained" in st for st in r.statements)


def test_dfh_bounds_bracket_and_consistent():
    r = holder_bounds(dfh_four_point(), ell_max=16)
    lo, hi = r.lower.value, r.upper.value
    assert lo < hi
    assert r.lower.gamma == 2 and r.upper.gamma == 2
    # ours: exactly 2 - log2(9/16) = 6 - 2 log2 3 = 2.830075 (upper: eigenvalue 9/16 of T_0; lower: invariant polytope
    # of the reduced system T_e(b_4) at rho = 9/4 = 2^2 * 9/16, so JSR{T_e(b_2)} <= 9/16)
    assert r.exact == "2 - log2(9/16)" and r.lower.method == "polytope" and r.lower.polytope.rho == Fraction(9, 4)
    assert r.lower.norm_bound == Fraction(9, 16)
    assert lo < 2 + math.log2(16 / 9) < hi and hi - lo < Fraction(1, 10 ** 8)
    assert hi >= Fraction(267, 100)  # the published lower bound is not contradicted
    # norms alone (l <= 16) give 2.6357
    assert holder.lower_bound(dfh_four_point(), 16).value == Fraction(26357, 10000)


def test_invariant_polytope_is_invariant():
    """Re-verify the DFH polytope by hand: every T_e v / rho is an absolutely convex combination of vertices."""
    res = polytope.find_polytope(dfh_four_point())
    c = res.certificate
    assert res.status == "closed" and c.mode == "exact" and c.rho == Fraction(9, 4)
    T = [rationals.mat_rows(M) for M in polytope.reduced_system(dfh_four_point()).T]
    V = [list(v) for v in c.vertices]
    import flint
    VB = flint.fmpq_mat(c.dim, c.dim, [flint.fmpq(V[j][p].numerator, V[j][p].denominator) for p in range(c.dim) for j in c.basis])
    inv = rationals.mat_rows(VB.inv())
    K = max(sum(abs(inv[p][q]) for p in range(c.dim)) for q in range(c.dim))  # ||V_B^-1||_1
    assert len(c.witnesses) == 2 * len(V)
    for i, e, cs in c.witnesses:
        y = [sum(T[e][p][q] * V[i][q] for q in range(c.dim)) / c.rho for p in range(c.dim)]
        r = [y[p] - sum(x * V[j][p] for j, x in cs) for p in range(c.dim)]
        assert sum(abs(x) for _, x in cs) + K * sum(abs(t) for t in r) <= 1
    assert polytope.verify(c)
    # no polytope exists below the spectral radius: rho = 2 < 9/4 (a vertex image grows: "candidate not dominant" or budget)
    bad = polytope.PolytopeCertificate(c.scheme, c.k, Fraction(2), "exact", c.vertices, c.basis, c.witnesses, c.candidates)
    assert not polytope.verify(bad)


def test_transition_matrices_match_norm():
    """rows of T_w are rows of S_b^|w|: ||T_w||_inf <= N_|w|(b_gamma) (exact)."""
    from subdivcert.norms import norm_exact
    import itertools
    s = dfh_four_point()
    tr = transition_matrices(s, 2)
    b = s.difference(2)
    for m in (1, 2, 3):
        N = norm_exact(b, m)
        for w in itertools.product(range(3), repeat=m):
            P = word_product(tr.B, w)
            rs = max(sum(abs(to_fraction(P[i, j])) for j in range(P.ncols())) for i in range(P.nrows()))
            assert rs <= N


def test_injective_dfh():
    assert injective(transition_matrices(dfh_four_point(), 2)) is not None


@given(st.fractions(min_value=Fraction(1, 1000), max_value=Fraction(999, 1000)), st.integers(1, 20))
def test_rational_below_log(N, ell):
    q = rationals.rational_below_log_ratio(N, ell)
    x = -math.log2(N) / ell
    assert q <= x + 1e-12 and x - q < Fraction(1, holder.DENOM) + 1e-12


@given(st.fractions(min_value=Fraction(1, 1000), max_value=Fraction(999, 1000)), st.integers(1, 20))
def test_rational_above_log(lam, m):
    q = rationals.rational_above_log_ratio(lam, m)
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


def test_dd6_exact():
    """DD 6-point: literature value ~2.830 (Rioul 1992; Daubechies-Lagarias 1992).  Ours: exactly
    2 - log2(9/16) = 2.83007... (eigenvalue 9/16 above, exact invariant polytope at rho = 9/2 below)."""
    r = holder_bounds(deslauriers_dubuc(3), ell_max=10)
    assert r.upper.lam_exact == Fraction(9, 16) and r.upper.closed_form == "2 - log2(9/16)"
    assert r.lower.value < 2 + math.log2(16 / 9) < r.upper.value
    assert r.exact == "2 - log2(9/16)"


D4_STANDIN = "2131/3120,3691/3120,989/3120,-571/3120"  # a rational stand-in for Daubechies' D4 mask (issue 10)


def test_rational_non_dyadic_eigenvalue_is_exact():
    """Issue 10: the transition matrix of the D4 stand-in has the characteristic polynomial
    x (3120 x - 2131) (2 x - 1) (exact, FLINT).  The eigenvalue 2131/3120 is rational but not dyadic;
    it must be recognised exactly (python-flint's fmpq -> arb conversion made it a ~5e-16 ball that
    never fits inside the root's narrower ball, so the exact value was lost)."""
    from subdivcert.schemes import Scheme
    s = Scheme.from_mask([Fraction(x) for x in D4_STANDIN.split(",")], 0, name="d4-standin")
    r = holder_bounds(s, ell_max=8)
    assert [int(c) for c in r.upper.charpoly] == [0, 2131, -7382, 6240]  # = x (3120x - 2131)(2x - 1)
    assert r.upper.lam_exact == Fraction(2131, 3120)
    assert r.exact == "0 - log2(2131/3120)" and r.lower.value <= r.upper.value
    # alpha = -log2(2131/3120) = 0.55006...: both certified ends bracket it
    assert r.lower.value <= -math.log2(2131 / 3120) <= r.upper.value


def test_rational_root_in_non_dyadic():
    import flint
    cp = flint.fmpz_poly([0, 2131, -7382, 6240])
    roots = [r for r, _ in cp.complex_roots()]
    found = sorted(spectral.rational_root_in(cp, r) for r in roots)
    assert found == [0, Fraction(1, 2), Fraction(2131, 3120)]
