"""DFH 2005 claims (subdivcert.papers.dfh2005), each against its published value.

Sources: Dyn, Floater, Hormann (2005), the section/equation named in each
test.  Tolerances: exact claims are compared exactly; 6-decimal table values
within half a unit in the 6th decimal (5e-7: a correctly rounded value is that
close); R_H (2 decimals) within 0.005; fitted orders (estimates) within 0.05.
Where the paper differs from our proved value the test asserts OUR value and
the ledger row is `differs`.
"""
from fractions import Fraction

import pytest
import sympy

from subdivcert import norms
from subdivcert.families import chaikin, dfh_four_point, dfh_tension, dfh_2n_point
from subdivcert.papers import dfh2005 as P
from subdivcert.laurent import Laurent

Z, W = P.Z, P.W


def test_eq2_from_lagrange():
    """§2 eq. (2): p_3(1/4), p_3(3/4)."""
    ev, od = P.derive_eq2()
    assert ev == P.PUB_EQ1_EVEN and od == P.PUB_EQ1_ODD
    rev, rod = P.rules_of(dfh_four_point().symbol.to_sympy(Z))
    assert (rev, rod) == (ev, od)


def test_printed_symbol_is_the_mirror():
    """§3: the printed a(z) has support [-3, 4]; eq. (1) under (Sf)_i = sum a_{i-2j} f_j gives [-4, 3] (differs row)."""
    s = dfh_four_point()
    assert s.support == (-4, 3)
    ours = s.symbol.to_sympy(Z)
    assert sympy.expand(P.PUB_SYMBOL - ours) != 0
    assert sympy.expand(P.PUB_SYMBOL - ours.subs(Z, 1 / Z)) == 0
    pub = P._laurent_from_sympy(P.PUB_SYMBOL)
    assert pub.support == (-3, 4)
    # norms are mirror invariant: the printed symbol's b has the same N_1, N_2
    for ell in (1, 2, 3):
        assert norms.norm_exact(pub.divide_one_plus_z(3) * 4, ell) == norms.norm_exact(s.difference(2), ell)


def test_factorisation_and_norms():
    """§3: a = (1+z)^3 b/4, N_1 = 9/8, N_2 = 117/128 (exact)."""
    assert sympy.expand((1 + Z) ** 3 * P.PUB_B / 4 - P.PUB_SYMBOL) == 0
    b = dfh_four_point().difference(2)
    assert P._laurent_from_sympy(P.PUB_B) == b.shift(1)
    assert norms.norm_exact(b, 1) == P.PUB_N1 == Fraction(9, 8)
    assert norms.norm_exact(b, 2) == P.PUB_N2 == Fraction(117, 128)


def test_b2_expansion_sign_misprint():
    """§3 b^[2]: 12 of 13 printed coefficients agree; the z^-3 coefficient is +596, printed -596 (differs).
    Independent evidence: the coefficients sum to 1024 b(1)^2 = 1024 only with +596."""
    b2 = sympy.expand(P.PUB_B * P.PUB_B.subs(Z, Z ** 2))
    d = P._coeff_dict(b2)
    ours = [int(d.get(e, 0) * 1024) for e in range(3, -10, -1)]
    diffs = [(e, o, p) for e, o, p in zip(range(3, -10, -1), ours, P.PUB_B2) if o != p]
    assert diffs == [(-3, 596, -596)]
    assert sum(ours) == 1024 and sum(P.PUB_B2) != 1024


def test_lemma2_symbolic():
    assert P.lemma2_symbolic(dfh_four_point())


def test_tension_family_and_bw():
    fam = dfh_tension()
    assert fam.at(0).symbol == chaikin().symbol and fam.at(Fraction(1, 128)).symbol == dfh_four_point().symbol
    b0, b1 = fam.difference(2)
    bw = sympy.expand(b0.to_sympy(Z) + W * b1.to_sympy(Z))
    assert sympy.expand(bw * Z - P.PUB_BW) == 0  # printed b_w = z * ours (shift)


def _bw():
    b0, b1 = dfh_tension().difference(2)
    return sympy.expand(b0.to_sympy(Z) + W * b1.to_sympy(Z))


def test_N1w_at_least_one_and_formula():
    """§4: N_1(b_w) = max{|40w| + |1-24w|, |64w|} >= 1 for all w."""
    pieces, bps, cp = P.piecewise_norm(_bw(), 1)
    assert min(P.norm_at(cp, p) for p in bps) == 1
    assert P.max_function_equal([sum(sympy.Abs(c) for c in cs) for cs in cp.values()], P.PUB_N1W_TERMS, bps)


def test_N2w_set_and_formula():
    """§4: N_2(b_w) < 1 exactly for 0 < w < (sqrt 6 - 1)/80; endpoint root of 1280 w^2 + 32 w - 1."""
    pieces, bps, cp = P.piecewise_norm(_bw(), 2)
    S = P.set_below_one(pieces, bps, cp)
    assert len(S) == 1 and S[0][0] == 0 and sympy.simplify(S[0][1] - P.PUB_N2W_END) == 0
    assert sympy.minimal_polynomial(S[0][1], W) == 1280 * W ** 2 + 32 * W - 1
    assert P.max_function_equal([sum(sympy.Abs(c) for c in cs) for cs in cp.values()], P.PUB_N2W_TERMS, bps)
    # a wrong formula is detected (one coefficient changed)
    wrong = [sympy.Abs(40 * W + 320 * W ** 2) + sympy.Abs(1 - 48 * W - 700 * W ** 2)] + P.PUB_N2W_TERMS[1:]
    assert not P.max_function_equal([sum(sympy.Abs(c) for c in cs) for cs in cp.values()], wrong, bps)


def test_min_ell_at_1_48():
    """§4 "l up to 12": at w = 1/48, N_11 >= 1 > N_12 (exact)."""
    b = dfh_tension().at(Fraction(1, 48)).difference(2)
    assert norms.norm_exact(b, 11) >= 1 > norms.norm_exact(b, 12)


@pytest.fixture(scope="module")
def tight():
    return P.tightness_symbolic()


def test_Mw_and_eigenvectors(tight):
    assert tight["M_ok"] and tight["right_ok"] and tight["agree"] and tight["T_folded_ok"]
    v = tight["left"]
    for got, pub in zip(v[:3], (P.PUB_ALPHA, P.PUB_BETA, P.PUB_GAMMA)):
        assert sympy.simplify(got - pub) == 0


def test_phi_formulas(tight):
    """§4 p. 6: three of the four printed phi_w formulas hold; phi_w(1/2) is misprinted (differs).
    Independent numbers: the paper's own table at w = 1/128 prints 0.071391 = ours (3509/49152)."""
    phi = tight["phi"]
    for k2, i in ((-1, 0), (3, 2), (5, 3)):
        assert sympy.simplify(phi[i] - P.PUB_PHI[k2]) == 0
    assert sympy.simplify(phi[1] - P.PUB_PHI[1]) != 0
    assert sympy.simplify(phi[1] - (-576 * W ** 3 + 448 * W ** 2 + 56 * W - 1) / (8 * (8 * W - 1))) == 0
    assert phi[1].subs(W, sympy.Rational(1, 128)) == sympy.Rational(3509, 49152)
    assert abs(Fraction(3509, 49152) - Fraction("0.071391")) <= P.HALF_ULP6


def test_wstar_and_table(tight):
    """§4: w* ~ 0.013723 is the global minimum of T on [0, 1/48]; the table to 6 decimals."""
    ws = P.wstar_exact(tight["T"])
    assert ws["proved_global_min"]
    lo, hi = ws["best"]["isolating"]
    assert hi - lo < Fraction(1, 10 ** 35)
    assert P._decimal_digits_common(lo, hi, 30) == "0.0137229292087682564419393867148"
    assert abs(lo - Fraction(P.PUB_WSTAR)) <= P.HALF_ULP6
    phi = tight["phi"]
    for j, e in enumerate([phi[0], phi[1], phi[2], phi[3], tight["T"]]):
        a, b = P._ball_fraction(P._enclose(e, lo, hi))
        pub = Fraction(P.PUB_TABLE["w*"][j])
        assert pub - P.HALF_ULP6 <= a and b <= pub + P.HALF_ULP6
        for label, w in (("0", 0), ("1/128", sympy.Rational(1, 128))):
            x = Fraction(str(sympy.Rational(e.subs(W, w))))
            assert abs(x - Fraction(P.PUB_TABLE[label][j])) <= P.HALF_ULP6


@pytest.mark.parametrize("n", [1, 2, 3])
def test_2n_point_properties(n):
    r = P._sec5_task(n)
    assert r["mask_ok"] and r["rd"] == 2 * n - 1 and r["support"] == (-2 * n, 2 * n - 1)
    assert abs(r["study"].fitted_order - 2 * n) < 0.05
    hb = r["holder"]
    pub = Fraction(P.PUB_RH[n])
    if n == 1:  # Chaikin = quadratic B-spline: exactly 2 (the printed 1 is a weak lower bound: `improved`)
        assert hb.exact == "2" and hb.lower.value == hb.upper.value == 2
    elif n == 2:  # exact: 2 - log2(9/16) = 2.83007 > 2.67 (`improved`); norms alone with l <= 16: 2.6357 < 2.67
        assert hb.exact == "2 - log2(9/16)" and r["lb16"].value < pub < hb.lower.value
    else:  # n = 3: §5's table uses norms and spectral radii (the polytope side is the regularity producer's, which
        # brackets alpha = 3.5772329... within 3e-7: tests/test_regularity*.py); norms alone (l <= 16) give 3.4944 < 3.51
        assert hb.lower.method in ("norm", "rioul") and r["lb16"].value < pub < hb.upper.value
        assert hb.upper.value < hb.lower.gamma + 1  # the class is exactly C^gamma


def test_checker_reproves_small_certificates():
    core = pytest.importorskip("subdivcert.checker.core")
    s = dfh_four_point()
    b = s.difference(2)
    for cert in (P._norm_cert(s, 2, 1, norms.norm_exact(b, 1), "N1"), P._smooth_cert(s, 2, 2, norms.norm_exact(b, 2), "C2")):
        assert core.check_certificate(cert).ok
    bad = P._smooth_cert(s, 2, 2, Fraction(116, 128), "wrong")
    assert not core.check_certificate(bad).ok
    s48 = dfh_tension().at(Fraction(1, 48))
    assert core.check_certificate(P._smooth_cert(s48, 2, 12, norms.norm_exact(s48.difference(2), 12), "1/48")).ok


@pytest.mark.slow
def test_checker_reproves_C2_cover_l12():
    """The (0, 1/48] claim: the l = 12 range certificate covers [~2e-13, 0.02086...] (checker, ~1 min)."""
    core = pytest.importorskip("subdivcert.checker.core")
    tension = pytest.importorskip("subdivcert.tension")
    r = tension.certify_range(dfh_tension(), 2, 12, (Fraction(0), Fraction(1, 32)))
    c = r.components[0]
    assert c.lower.t_in < Fraction(18, 1000) and c.upper.t_in > Fraction(1, 48)
    assert r.record()["components"][0]["lower"]["type"] == "degenerate"
    assert core.check_certificate(r.record()).ok


@pytest.mark.slow
def test_produce(tmp_path):
    from subdivcert.reproduce import Context
    ctx = Context(tmp_path)
    claims = P.produce(ctx)
    ids = {c.claim_id: c for c in claims}
    assert ids["b2-expansion"].status == "differs" and ids["phi-formula-phi(1/2)"].status == "differs"
    assert ids["symbol"].status == "differs" and ids["N2"].status == "reproduced"
    for rel in ctx.written:
        if rel.endswith(".csv") and rel.startswith("dfh2005_"):
            assert rel[:-4] + ".tex" in ctx.written


def test_checker_reproves_l2_range_with_degenerate_end():
    """(0, (sqrt 6 - 1)/80) at l = 2: the tension cover plus the contract's degenerate end at w = 0."""
    core = pytest.importorskip("subdivcert.checker.core")
    tension = pytest.importorskip("subdivcert.tension")
    r = tension.certify_range(dfh_tension(), 2, 2, (Fraction(0), Fraction(1, 32)))
    rec = r.record()  # the engine produces the degenerate end itself
    assert rec["components"][0]["lower"]["type"] == "degenerate"
    assert core.check_certificate(rec).ok


def test_eq1_lower_bound_reaches_published_with_l21():
    """§3 "at least 2.67": needs l = 21 (certified float enclosure); l <= 16 gives 2.6357."""
    from subdivcert.holder import lower_bound
    lb = lower_bound(dfh_four_point(), ell_max=P.EQ1_ELL_EXT, gammas=[2])
    assert lb.value >= Fraction(267, 100) and lb.ell == 21


def test_tight_scheme_only_linear_precision():
    """§4: "its accuracy is only O(h^2)": quadratic/cubic reproduction only at w = 1/128 (exact, symbolic in w)."""
    rep = P.reproduction_in_w()
    assert rep["tau"] == sympy.Rational(-1, 2)
    assert rep[1] == "all w" and rep[2] == [sympy.Rational(1, 128)] and rep[3] == [sympy.Rational(1, 128)] and rep[4] == []


def test_comparison_claims(tmp_path):
    """§1/§4/§6: DD 4-point C^1 (not C^2), order 4, support [-3, 3]; Chaikin C^1; support sizes 4n-1 vs 4n-2."""
    from subdivcert.reproduce import Context
    out = []
    P._comparisons(Context(tmp_path), out.append)
    assert [c.status for c in out] == ["reproduced"] * 3
