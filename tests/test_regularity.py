"""The regularity engine (subdivcert.regularity): transition matrices, the reduced system, words, levels, bad input.

Reference values: DFH eq. (1) alpha = 2 - log2(9/16) (our proof; DFH print "at least 2.67"); DD 4-point 2, not attained
(Daubechies-Lagarias 1992 §4); B-spline of degree d: exactly d (piecewise polynomial C^(d-1), Lipschitz (d-1)-th
derivative); the D4 stand-in: -log2(2131/3120) (charpoly x(3120x - 2131)(2x - 1), issue 10).
"""
import itertools
from fractions import Fraction

import flint
import pytest
from hypothesis import given, settings, strategies as st

from subdivcert.cli import main
from subdivcert.families import bspline, deslauriers_dubuc, dfh_2n_point, dfh_four_point
from subdivcert.laurent import to_fmpq
from subdivcert.regularity import polytope, rationals, search, spectral, transitions
from subdivcert.regularity.holder import holder_bounds


@pytest.mark.parametrize("scheme,gamma,L", [(dfh_four_point(), 2, 1), (dfh_four_point(), 1, 2), (deslauriers_dubuc(3), 2, 2)])
def test_transitions_are_the_data_transitions(scheme, gamma, L):
    """T_e D = 2^gamma D A_e on the data window (the difference scheme acts on differences; exact)."""
    tr = transitions.transition_matrices(scheme, gamma, L)
    W = tr.window
    n = len(W)
    D = rationals.mat(rationals.diff_rows(n, gamma + 1))
    a = scheme.symbol
    for e in range(L + 1):
        A = rationals.mat([[a.coeff(W[p] + e - 2 * W[q]) for q in range(n)] for p in range(n)])
        assert tr.B[e] * D == D * A * (2 ** gamma)


@pytest.mark.parametrize("scheme", [dfh_four_point(), dfh_2n_point(3), deslauriers_dubuc(4)])
def test_reduced_system_block_identity(scheme):
    """Delta^m T_e(b_gamma) = 2^-m T_e(b_(k-1)) Delta^m for every level gamma (the block-triangular reduction)."""
    k = scheme.factor_order()
    Tk = transitions.difference_transitions(scheme.difference(k - 1), 1)
    for gamma in range(0, k - 1):
        m = k - 1 - gamma
        Tg = transitions.difference_transitions(scheme.difference(gamma), 1)
        d = Tg[0].nrows()
        Dm = rationals.mat(rationals.diff_rows(d, m))
        for e in (0, 1):
            assert Dm * Tg[e] == Tk[e] * Dm * flint.fmpq(1, 2 ** m)


def test_simple_words_are_lyndon():
    ws = spectral.simple_words(6)
    assert len(ws) == len(set(ws)) == 2 + 1 + 2 + 3 + 6 + 9  # necklace counts for n = 1..6
    for w in ws:
        assert all(w < w[i:] + w[:i] for i in range(1, len(w)))  # strictly least rotation: primitive


@given(st.fractions(min_value=Fraction(1, 3), max_value=Fraction(40)), st.integers(1, 12))
@settings(max_examples=40, deadline=None, derandomize=True)
def test_lower_from_rho_law(rho, k):
    """value <= min(k, k-1-log2 rho) within 1e-8, and the level gamma has JSR_gamma < 1."""
    import math
    try:
        value, gamma, capped = polytope.lower_from_rho(k, rho)
    except ValueError:
        assert k - 1 - math.log2(rho) <= 0
        return
    real = min(k, k - 1 - math.log2(rho))
    assert value <= real + 1e-12 and real - value < 1e-8
    m = k - 1 - gamma
    assert (rho / 2 ** m) < 1


def test_exact_eigenvalues_isolate():
    P = transitions.difference_transitions(dfh_2n_point(3).difference(6), 1)[0]
    ev = spectral.exact_eigenvalues(P)
    lead = ev[0]
    assert len(lead.poly) == 3 and lead.is_real and lead.interval[0] < lead.interval[1]  # quadratic factor
    lo, hi = lead.interval
    p = flint.fmpz_poly(list(lead.poly))
    assert (p(to_fmpq(lo)) > 0) != (p(to_fmpq(hi)) > 0)  # a sign change: the root is inside
    assert float(lo) == pytest.approx(5.361983, rel=1e-6)  # float estimate of the radius (search output)


def test_bsplines_and_standin():
    for d in (1, 2, 5):
        r = holder_bounds(bspline(d), ell_max=4)
        assert r.exact == str(d)
    from subdivcert.schemes import Scheme
    s = Scheme.from_mask([Fraction(x) for x in "2131/3120,3691/3120,989/3120,-571/3120".split(",")], 0)
    r = holder_bounds(s)
    assert r.exact == "0 - log2(2131/3120)" and r.lower.polytope.mode == "exact" and r.lower.polytope.rho == Fraction(2131, 1560)


def test_budget_reports_unknown_with_bracket():
    """A polytope search that does not close within its budget says why and keeps the best proved bracket."""
    r = holder_bounds(dfh_2n_point(5), max_vertices=10)
    assert r.polytope_status == "unknown" and r.polytope_reason == "budget"
    assert r.lower.method in ("norm", "rioul") and r.lower.value < r.upper.value and r.exact is None


def test_not_dominant_candidate():
    """rho below the spectral radius: the orbit grows, the search stops with "candidate not dominant" or "budget"."""
    rs = polytope.reduced_system(dfh_four_point())
    import numpy as np
    Tf = spectral.float_matrices(rs.T)
    ev, vec = np.linalg.eig(Tf[0])
    v = vec[:, int(np.argmax(abs(ev)))].real
    S = search.Search(Tf, 2.0, 400)
    S.add_start(v / abs(v).max(), 0)
    assert S.run() in ("candidate not dominant", "budget")


def _run(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def test_cli_holder_bad_input(capsys):
    rc, out, err = _run(capsys, ["holder", "1,1,1"])  # a(1) = 3: not convergent
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "not a convergent scheme" in err
    rc, out, err = _run(capsys, ["holder", "dd:4", "--max-vertices", "0"])
    assert rc == 2 and len(err.strip().splitlines()) == 1
    rc, out, err = _run(capsys, ["norm", "dd:4", "--gamma", "9", "--ell", "2"])  # gamma beyond the factor order
    assert rc == 2 and len(err.strip().splitlines()) == 1


def test_cli_holder_writes_checkable_certificates(capsys, tmp_path):
    rc, out, err = _run(capsys, ["holder", "dd:4", "--certificates", str(tmp_path)])
    assert rc == 0 and "not attained" in out
    rc, out, err = _run(capsys, ["check", str(tmp_path / "dd_4_holder.json")])
    assert rc == 0 and "alpha = 2 exactly" in out


def test_rioul_estimate_uses_every_factor():
    """Rioul's sup-norm estimate (regularity.rioul): for DFH eq. (1), N_1(b_4) = 9/4 already gives 2 - log2(9/16)
    (issue 10: the float experiment reached the exact exponent); sharper than the plain norm bound, never above the
    certified upper bound (DFH n = 3, DD 8)."""
    import math
    from subdivcert.regularity.rioul import rioul_lower
    r = rioul_lower(dfh_four_point(), 4)
    assert abs(float(r.value) - (2 - math.log2(9 / 16))) < 1e-8 and r.method == "rioul"
    for s in (dfh_2n_point(3), deslauriers_dubuc(4)):
        ri = rioul_lower(s, 14)
        hb = holder_bounds(s, polytope=False)
        assert hb.norm_lower is not None and ri.value > hb.norm_lower.value
        assert hb.upper is not None and ri.value <= hb.upper.value
        assert hb.lower.value >= ri.value  # both bounds kept, the larger reported


@given(st.fractions(min_value=Fraction(1, 100), max_value=Fraction(10 ** 6)), st.integers(1, 16), st.integers(1, 12))
@settings(max_examples=40, deadline=None, derandomize=True)
def test_rioul_lower_from_norm_law(N, ell, k):
    """value <= min(k, k-1-log2(N)/ell) within 1e-8, and the level gamma has (N/2^(m ell))^(1/ell) < 1."""
    import math
    from subdivcert.regularity.rioul import lower_from_norm
    got = lower_from_norm(k, N, ell)
    real = min(k, k - 1 - math.log2(N) / ell)
    if got is None:
        assert real <= 1e-9  # no level gamma >= 0: the estimate says nothing
        return
    value, gamma, capped = got
    assert value <= real + 1e-12 and real - value < 1e-8
    assert N < Fraction(2) ** ((k - 1 - gamma) * ell)
