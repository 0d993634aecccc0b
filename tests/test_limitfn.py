"""Basic limit functions: exact dyadic values, the float estimate, derivatives, curves."""
from fractions import Fraction as Q

import numpy as np
import pytest
from hypothesis import given, strategies as st

from subdivcert import families as F
from subdivcert import limitfn as L
from subdivcert.schemes import SchemeError

# Tolerance of the float cascade against the exact values (rounding only; the
# cascade is a short sum of products of numbers of size <= 2, so 1e-12 is loose).
FAST_TOL = 1e-12


def test_cubic_bspline_integers_and_half_integers():
    """Closed form of the centred cubic B-spline (de Boor, *A Practical Guide to
    Splines*, ch. IX): phi(0) = 2/3, phi(+-1) = 1/6, phi(+-1/2) = 23/48,
    phi(+-3/2) = 1/48, phi(+-2) = 0."""
    g = L.values_exact(F.bspline(3), 1)
    expect = {0: Q(2, 3), 1: Q(1, 6), Q(1, 2): Q(23, 48), Q(3, 2): Q(1, 48), 2: Q(0)}
    for x, v in expect.items():
        assert g.at(x) == v and g.at(-x) == v


def test_cubic_bspline_derivatives():
    """phi'(+-1) = -+1/2, phi''(0) = -2, phi''(+-1) = 1 (derivatives of the cubic B-spline,
    whose second derivative is the hat function 1, -2, 1 on the knots)."""
    d1 = L.derivative_exact(F.bspline(3), 1, 0)
    d2 = L.derivative_exact(F.bspline(3), 2, 0)
    assert (d1.at(-1), d1.at(0), d1.at(1)) == (Q(1, 2), 0, Q(-1, 2))
    assert (d2.at(-1), d2.at(0), d2.at(1)) == (1, -2, 1)


def test_quadratic_bspline_chaikin():
    """Chaikin = quadratic B-spline on [-2, 1]: phi(-1) = phi(0) = 1/2, phi(-1/2) = 3/4
    (DFH §4 table, w = 0: phi_0(-1/2) = 0.75, phi_0(1/2) = 0.125)."""
    g = L.values_exact(F.chaikin(), 1)
    assert g.at(-1) == g.at(0) == Q(1, 2)
    assert g.at(Q(-1, 2)) == Q(3, 4) and g.at(Q(1, 2)) == Q(1, 8)


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_dd_interpolatory(n):
    """DD 2n-point is interpolatory: phi(k) = delta_k (Deslauriers–Dubuc 1989)."""
    iv = L.integer_values(F.deslauriers_dubuc(n))
    assert all(v == (1 if k == 0 else 0) for k, v in iv.items())


def test_dd4_half_integers():
    """DD 4-point: phi(+-1/2) = 9/16, phi(+-3/2) = -1/16 (the mask itself, DGL w = 1/16)."""
    g = L.values_exact(F.deslauriers_dubuc(2), 1)
    assert g.at(Q(1, 2)) == g.at(Q(-1, 2)) == Q(9, 16)
    assert g.at(Q(3, 2)) == g.at(Q(-3, 2)) == Q(-1, 16)


def _dfh_sec4(w):
    """DFH 2005 §4 (p. 6 of the text): phi_w(i - 1/2) as rational functions of w."""
    return {
        Q(-1, 2): (2432 * w ** 3 - 80 * w ** 2 - 44 * w - 3) / (4 * (8 * w - 1)),
        Q(1, 2): (448 * w ** 3 - 576 * w ** 2 + 56 * w - 1) / (8 * (8 * w - 1)),
        Q(3, 2): (-864 * w ** 3 - 92 * w ** 2 + 5 * w) / (2 * (8 * w - 1)),
        Q(5, 2): 200 * w ** 3 / (8 * w - 1),
    }


def test_dfh_eq1_half_integers_vs_sec4_table():
    """DFH eq. (1) is the w = 1/128 member of eq. (6); the DFH §4 table (row w = 1/128)
    prints phi(i - 1/2) = 0.892660, 0.071391, -0.017619, -0.000102 (6 decimals)."""
    g = L.values_exact(F.dfh_four_point(), 1)
    table = {Q(-1, 2): 0.892660, Q(1, 2): 0.071391, Q(3, 2): -0.017619, Q(5, 2): -0.000102}
    for x in table:
        assert abs(float(g.at(x)) - table[x]) < 5e-7
    # exact values (ours): phi(-1/2) = 10969/12288, phi(1/2) = 3509/49152, ...
    assert g.at(Q(-1, 2)) == Q(10969, 12288) and g.at(Q(1, 2)) == Q(3509, 49152)
    # phi is symmetric about -1/2 (support [-4, 3])
    for i in range(1, 4):
        assert g.at(Q(-1, 2) + i) == g.at(Q(-1, 2) - i)


TENSION_W = (Q(1, 128), Q(1, 100), Q(1, 48), Q(-1, 200))


@pytest.mark.parametrize("x", [Q(-1, 2), Q(3, 2), Q(5, 2)])
def test_dfh_sec4_formulas_exact(x):
    """The DFH §4 rational functions for phi_w(-1/2), phi_w(3/2), phi_w(5/2) equal our exact
    values for the eq. (6) family at several rational w (including w = 1/128)."""
    fam = F.dfh_tension()
    for w in TENSION_W:
        assert L.values_exact(fam.at(w), 1).at(x) == _dfh_sec4(w)[x], w


def test_dfh_sec4_phi_half_is_misprinted():
    """FINDING: the printed phi_w(1/2) = (448w^3 - 576w^2 + 56w - 1)/(8(8w-1)) is wrong
    (at w = 1/128 it gives 19577/245760 = 0.0797, not the table's 0.071391).  Our exact
    values fit (-576w^3 + 448w^2 + 56w - 1)/(8(8w-1)): the w^3 and w^2 coefficients are
    swapped in the print."""
    fam = F.dfh_tension()
    assert _dfh_sec4(Q(1, 128))[Q(1, 2)] == Q(19577, 245760)
    for w in TENSION_W:
        ours = L.values_exact(fam.at(w), 1).at(Q(1, 2))
        assert ours == (-576 * w ** 3 + 448 * w ** 2 + 56 * w - 1) / (8 * (8 * w - 1))
        assert ours != _dfh_sec4(w)[Q(1, 2)]


def test_partition_of_unity_and_symmetry():
    g = L.values_exact(F.clly(4).at(Q(3, 100)), 3)
    s = 2 ** 3
    for r in range(s):
        assert sum(g.values[r::s]) == 1
    assert list(g.values) == list(reversed(g.values))


@pytest.mark.parametrize("name", ["chaikin", "bspline:3", "dd:4", "dfh", "dfh2n:3", "clly:3"])
def test_exact_vs_fast(name):
    s = F.lookup(name)
    if not hasattr(s, "mask"):  # a family: take a member
        s = s.at(Q(3, 100))
    e = L.values_exact(s, 6)
    f = L.values_float(s, 6)
    assert e.first == f.first and len(e.values) == len(f.values)
    assert np.max(np.abs(e.floats() - f.floats())) < FAST_TOL


@given(st.integers(min_value=-40, max_value=80), st.integers(min_value=0, max_value=5))
def test_exact_vs_fast_clly4(num, level):
    """Property: for S_4 at omega = num/1000 the float cascade matches the exact values."""
    s = F.clly(4).at(Q(num, 1000))
    e = L.values_exact(s, level)
    f = L.values_float(s, level)
    assert np.max(np.abs(e.floats() - f.floats())) < FAST_TOL


def test_refinement_equation_exact():
    """phi(x) = sum_n a_n phi(2x - n) at every level-3 point (from the level-4 grid)."""
    s = F.dfh_four_point()
    g4 = L.values_exact(s, 4)
    g3 = L.values_exact(s, 3)
    for x in g3.x:
        assert g3.at(x) == sum(c * g4.at(2 * x - n) for n, c in s.symbol.as_dict().items())


def test_derivative_vs_finite_differences():
    """phi' of DFH eq. (1) against central differences of the exact values (O(h^2))."""
    s = F.dfh_four_point()
    h = 2 ** -8
    g = L.values_exact(s, 8).floats()
    d = L.derivative_exact(s, 1, 7).floats()
    fd = (g[3::2] - g[1:-2:2]) / (2 * h)  # centred at the level-7 points 1 .. end-1
    assert np.max(np.abs(fd - d[1:-1])) < 1e-3


def test_derivative_needs_certificate():
    """DD 4-point is C^1 but not C^2 (Dyn 1992): phi'' is refused unless check=False."""
    with pytest.raises(L.LimitError):
        L.derivative_exact(F.deslauriers_dubuc(2), 2, 3, ell_max=6)


def test_circle_curvature_of_regular_polygon_bspline():
    """Closed curve of the cubic B-spline on a regular polygon: exact n-fold symmetry;
    the curvature is positive (counter-clockwise) and its mean is near 1/R."""
    n = 12
    P = [(np.cos(2 * np.pi * i / n), np.sin(2 * np.pi * i / n)) for i in range(n)]
    x, k = L.curvature(F.bspline(3), P, level=5)
    assert len(x) == n * 32 and np.all(k > 0)
    assert abs(k.mean() - 1.0) < 0.05


def test_open_polygon_domain():
    """Open polygon, DFH four-point (support [-4, 3]): x in [2, n - 4], no phantom points;
    cubic data p(i - 1/2) are reproduced (DFH Lemma 2)."""
    n = 10
    p = lambda t: t ** 3 - 2 * t
    P = [[p(i - 0.5)] for i in range(n)]
    x, c = L.limit_curve(F.dfh_four_point(), P, level=3, closed=False)
    assert x[0] == 2 and x[-1] == n - 4
    assert np.max(np.abs(c[:, 0] - p(x))) < 1e-10
    with pytest.raises(L.LimitError):
        L.limit_curve(F.dfh_four_point(), P[:5], level=3, closed=False)


def test_open_subdivide_matches_limit_support():
    """The open subdivision keeps only determined points; linear data stay linear (DD 4-point)."""
    P = np.array([[i, 2.0 * i] for i in range(8)])
    Q2 = L.subdivide(F.deslauriers_dubuc(2), P, 2, closed=False)
    assert np.allclose(Q2[:, 1], 2 * Q2[:, 0])


def test_not_simple_eigenvalue_raises():
    """The Haar mask (1+z) is not a convergent scheme in C^0: integer values undetermined."""
    from subdivcert.laurent import Laurent
    from subdivcert.schemes import Scheme

    s = Scheme("haar", Laurent.from_coeffs([1, 1], 0))
    with pytest.raises(L.LimitError):
        L.integer_values(s)


def test_bad_input():
    with pytest.raises(SchemeError):
        L.values_exact(F.clly(4), 2)  # a family, not a scheme
    with pytest.raises(SchemeError):
        L.derived_scheme(F.chaikin(), 3)
    with pytest.raises(ValueError):
        L.values_exact(F.chaikin(), -1)
