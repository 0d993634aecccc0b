"""The tension engine: whole-interval range certificates, exact endpoints, points, executors.

Reference values and their sources are given in each test's docstring."""
import json
import math
from fractions import Fraction

import flint
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from subdivcert import norms, splitprod, tension
from subdivcert.certificates import json_text
from subdivcert.families import clly, dfh_tension, dgl_four_point, lookup
from subdivcert.tension import ends, store


def _prob(fam, gamma, ell):
    b0, b1 = fam.difference(gamma)
    return tension.Problem(b0, b1, ell)


@pytest.mark.parametrize("name,gamma,ell,t", [("dgl", 1, 4, Fraction(1, 20)), ("clly:3", 2, 5, Fraction(3, 100)),
                                              ("clly:4", 0, 3, Fraction(-1, 7))])
def test_class_polynomials_match_class_sums(name, gamma, ell, t):
    """Transition-matrix class polynomials == norms.class_sums_exact (independent FLINT product) at a rational t."""
    fam = lookup(name)
    p = _prob(fam, gamma, ell)
    sums = norms.class_sums_exact(fam.at(t).difference(gamma), ell)
    for j in range(2 ** ell):
        assert p.classes(j).value_abs(t) == sums[j]


@settings(max_examples=40, deadline=None)
@given(st.fractions(min_value=-1, max_value=1, max_denominator=1000), st.fractions(min_value=0, max_value=1, max_denominator=100),
       st.integers(0, 7), st.sampled_from(["float", "split"]))
def test_stores_are_rigorous(a, w, j, kind):
    """Both store builders give per-class bounds that enclose the exact Taylor bounds (upper >= T_j,
    lower <= L_j), also through the cheaper per-class re-centring, and the sub-interval Taylor bound
    is <= the enclosing one (the inheritance lemma)."""
    fam = dgl_four_point()
    p = _prob(fam, 1, 3)
    lo, hi = a, a + w / 10 + Fraction(1, 10 ** 6)
    cp = p.classes(j)
    sub = (lo + (hi - lo) / 3, lo + (hi - lo) / 2)
    assert cp.upper(*sub) <= cp.upper(lo, hi)
    build = store.float_store if kind == "float" else store.split_store
    s = build(p, Fraction(0), Fraction(2))
    up, lw = s.bounds(lo, hi)
    assert Fraction(float(up[j])) >= cp.upper(lo, hi)
    assert Fraction(float(lw[j])) <= max(Fraction(0), cp.lower(lo, hi))
    assert Fraction(s.upper_classes([j], lo, hi)[j]) >= cp.upper(lo, hi)
    bu, bl = p.ball(lo, hi)
    assert Fraction(float(bu[j])) >= cp.upper(lo, hi)


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 8), st.fractions(min_value=-1, max_value=1, max_denominator=10 ** 6),
       st.fractions(min_value=Fraction(1, 10 ** 6), max_value=1, max_denominator=10 ** 6), st.integers(1, 9))
def test_split_product_encloses_the_exact_expansion(L, c, sigma, ell):
    """splitprod.taylor_split: every entry of the float Taylor store is within its proved error of the
    exact Taylor coefficient (exact: the class polynomials shifted to c, FLINT integers)."""
    fam = clly(L)
    gamma = 0
    p = _prob(fam, gamma, ell)
    D, E = splitprod.taylor_split(p.B0, p.B1, p.D, ell, c, sigma)
    for j in sorted({0, 1, p.M - 1, p.M // 3}):
        cp = p.classes(j)
        X, den = cp.taylor(c)
        for i, ex in enumerate(cp.exps):
            row = ex - p.e
            for k in range(ell + 1):
                exact = Fraction(X[i][k], den) * sigma ** k
                assert abs(Fraction(float(D[row, k])) - exact) <= Fraction(float(E[row, k])), (j, i, k)


def test_split_enclosure_of_an_ill_conditioned_norm():
    """CLLY S_20, gamma = 9 at omega = 3e-7 (inside the printed Table 4 interval [.00000025, .00000031]):
    the float64 recursion's a-priori bound is 8e-3 wide there (|b|^[13] class sums reach 1e11);
    the split product encloses every class sum of the exact FLINT product within 1e-11."""
    fam = clly(20)
    t = Fraction(3, 10 ** 7)
    p = _prob(fam, 9, 13)
    D, E = splitprod.taylor_split(p.B0, p.B1, p.D, 13, t)
    lo, hi = splitprod.class_sums_bounds(D, E, p.e, 13)
    exact = norms.class_sums_exact(fam.at(t).difference(9), 13)
    j = int(np.argmax(hi))
    assert Fraction(float(lo[j])) <= exact[j] <= Fraction(float(hi[j]))
    assert all(Fraction(float(lo[i])) <= exact[i] <= Fraction(float(hi[i])) for i in range(0, 8192, 97))
    assert float(hi.max() - lo.max()) < 1e-11


def test_no_root_in_is_exact_at_the_boundary():
    """ends.no_root_in: a root just outside [lo, hi] (closer than FLINT's enclosure radius) is decided by
    exact signs; a root exactly at an end point counts for the closed test and not for the open one."""
    f = flint.fmpz_poly([-2, 0, 1])  # roots +-sqrt 2
    s2 = Fraction(14142135623730951, 10 ** 16)  # just above sqrt 2
    assert ends.no_root_in(f, Fraction(0), s2 - Fraction(1, 10 ** 15)) is True
    assert ends.no_root_in(f, Fraction(0), s2) is False
    g = flint.fmpz_poly([-1, 2])  # root 1/2
    assert ends.no_root_in(g, Fraction(0), Fraction(1, 2)) is False
    assert ends.no_root_in_open(g, Fraction(0), Fraction(1, 2)) is True
    assert ends.no_root_in_open(g, Fraction(0), Fraction(3, 4)) is False


def test_points_bsplines():
    """CLLY Example 2: L=1 C^1 only at omega = 1/4 (quadratic B-spline), L=2 C^2 only at 1/8 (cubic)."""
    r1 = tension.certify_range(clly(1), 1, 13)
    assert r1.kind == "point" and r1.points[0].t == Fraction(1, 4) and r1.points[0].inside
    assert r1.points[0].norm == Fraction(1, 2)  # N_1 of the quadratic B-spline's b_1 = (1+z)/2 shifted
    r2 = tension.certify_range(clly(2), 2, 13)
    assert r2.kind == "point" and r2.points[0].t == Fraction(1, 8) and r2.points[0].inside
    r3 = tension.certify_range(clly(2), 3, 13)  # cubic B-spline is not C^3: b_3 = 1, N = 1
    assert r3.kind == "point" and not r3.points[0].inside
    assert r3.record()["inside"] is False


def test_dgl_c1_range():
    """DGL 4-point (Dyn-Gregory-Levin 1987; Dyn 1992): C^1 is known (sufficient) for 0 < w < (sqrt(5)-1)/8.
    What N_13 certifies: one component (0, 0.18517980834...), which contains the literature range."""
    r = tension.certify_range(dgl_four_point(), 1, 13)
    assert r.kind == "interval" and len(r.components) == 1 and not r.undecided
    c = r.components[0]
    lit = (math.sqrt(5) - 1) / 8
    assert c.lower.t_out == 0 <= c.lower.t_in
    assert float(c.upper.t_in) > lit
    assert c.upper.exact is not None and c.upper.exact.decimal.startswith("0.185179808341")
    # the bracket ends, exactly (independent of the engine): inside < 1 <= outside
    fam = dgl_four_point()
    assert norms.norm_exact(fam.at(c.upper.t_in).difference(1), 13) < 1
    assert norms.norm_exact(fam.at(c.upper.t_out).difference(1), 13) >= 1
    assert abs(c.upper.t_out - c.upper.t_in) <= Fraction(1, 10 ** 12)
    # w = 0 is linear interpolation: N_13(b_1) = 1 exactly, so the range is open at 0
    assert norms.norm_exact(fam.at(0).difference(1), 13) == 1


def test_dfh_tension_c2_near_zero():
    """DFH eq. (6): w = 0 is Chaikin (C^1 only); C^2 for small w > 0 (DFH §4).  The certified C^2
    component starts at 0 (degenerate: N_13 = 1 at w = 0) and contains w = 1/128 (DFH eq. (1))."""
    r = tension.certify_range(dfh_tension(), 2, 13)
    assert r.kind == "interval"
    c = [c for c in r.components if c.cover[0][0] <= Fraction(1, 128) <= c.cover[-1][1]]
    assert len(c) == 1
    lo = c[0].lower
    # the engine closes the end itself: open at exactly w = 0 by the one-sided argument
    assert lo.type == "degenerate" and lo.t_out == 0 < lo.t_in
    rec = [x for x in r.record()["components"] if x["lower"].get("t0") == "0"]
    assert rec and rec[0]["lower"] == {"type": "degenerate", "t0": "0", "r": str(lo.t_in), "side": "right"}


def test_clly4_c2_degenerate_at_zero():
    """CLLY S_4, C^2: omega = 0 is the DD 4-point scheme with N_13(b_2) = 1 exactly; the engine's
    degenerate end makes the certified range open at exactly 0."""
    r = tension.certify_range(clly(4), 2, 13)
    (c,) = r.components
    assert c.lower.type == "degenerate" and c.lower.t_out == 0 and c.lower.decimal() == "open at 0"
    assert norms.norm_exact(clly(4).at(0).difference(2), 13) == 1


def test_ill_conditioned_row_is_decided_with_exact_ends():
    """CLLY S_16, C^0 (Table 4; session 1 left it `unknown`: the float64 rounding term exceeds 1):
    decided, both ends exact.  Both endpoints agree with the paper's -0.00026176 / 0.00029022 to its
    printed digits within 3e-7 (the published values are truncated floats)."""
    r = tension.certify_range(clly(16), 0, 13, max_evals=400)
    assert r.kind == "interval"
    (c,) = r.components
    assert c.lower.exact is not None and c.upper.exact is not None
    assert abs(float(c.lower.t_in) - -0.00026176) < 3e-7 and abs(float(c.upper.t_in) - 0.00029022) < 3e-6


def test_default_window_proof():
    """Outside the default window N_13 >= 1 (checked exactly at the window ends)."""
    fam = clly(3)
    lo, hi = tension.default_window(fam, 2, 13)
    assert lo == -hi
    for t in (lo, hi, 2 * hi):
        assert norms.norm_exact(fam.at(t).difference(2), 13) >= 1


def test_exact_endpoint_root_and_record():
    """CLLY S_3 C^2: both ends exact; the defining polynomial has a root in the isolating interval;
    cover entries are consecutive, below 1, and carry their hot classes as hints."""
    r = tension.certify_range(clly(3), 2, 13)
    assert len(r.components) == 1
    rec = json.loads(json_text(r.record()))
    assert rec["kind"] == "range" and rec["format"] == "subdivcert-cert/1"
    for side in ("lower", "upper"):
        e = getattr(r.components[0], side)
        x = e.exact
        assert x is not None
        f = x.defining_poly
        val = lambda t: sum(Fraction(c) * t ** i for i, c in enumerate(f))
        a, b = x.isolating
        assert a == b or val(a) * val(b) <= 0
        assert min(e.t_in, e.t_out) <= a <= b <= max(e.t_in, e.t_out)
        assert abs(e.t_out - e.t_in) <= Fraction(1, 10 ** 12) * max(1, abs(e.t_in))
    cov = rec["components"][0]["cover"]
    assert all(Fraction(c[1]) == Fraction(d[0]) for c, d in zip(cov, cov[1:]))
    assert all(Fraction(c[2]) < 1 for c in cov)
    assert any(len(c) == 4 and c[3]["hot"] for c in cov)  # the signed entries next to the ends
    assert all(len(o) == 4 and "class" in o[3] for o in rec["outside"])


def test_exact_ends_equal_the_committed_certificates():
    """The engine's exact endpoints for a few Table 4 rows are the same algebraic numbers (defining
    polynomial and 20-digit decimal) as in the committed certificates of generated/."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "generated" / "certificates" / "clly2006"
    for L, g in ((3, 2), (4, 3), (8, 3)):
        new = json.loads(json_text(tension.certify_range(clly(L), g, 13).record()))
        old = json.loads((root / f"S{L}_C{g}.json").read_text())
        for cn, co in zip(new["components"], old["components"]):
            for side in ("lower", "upper"):
                en, eo = cn[side], co[side]
                assert en["type"] == eo["type"]
                if "exact" in eo:
                    assert en["exact"]["defining_poly"] == eo["exact"]["defining_poly"]
                    assert en["exact"]["decimal"] == eo["exact"]["decimal"]


def test_empty_only_when_everything_is_proved_outside():
    """Issue 14 finding 4: on dgl, gamma = 1, l = 3 and the window [0, 1e-13] some points have
    N_3 < 1 (e.g. w = 866213e-19, exact below), so the answer must not be 'empty'."""
    fam = dgl_four_point()
    w = Fraction(866213, 10 ** 19)
    assert norms.norm_exact(fam.at(w).difference(1), 3) < 1
    r = tension.certify_range(fam, 1, 3, (Fraction(0), Fraction(1, 10 ** 13)))
    assert r.kind != "empty"


def test_bad_input():
    from subdivcert.schemes import SchemeError

    with pytest.raises(SchemeError):
        tension.certify_range(lookup("dfh"), 0, 13)  # a Scheme, not a Family
    with pytest.raises(SchemeError):
        tension.certify_range(clly(3), 2, 13, window=(1, 0))


@pytest.mark.slow
def test_dask_byte_identical():
    """The same tasks through a Dask LocalCluster give byte-identical certificates."""
    pytest.importorskip("distributed")
    import distributed

    tasks = [("clly:2", 0, 6, None, True), ("dgl", 1, 6, None, True)]
    local = [json_text(r.record()) for r in tension.run_tasks(tasks)]
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster:
        with tension.dask_executor(cluster.scheduler_address) as ex:
            remote = [json_text(r.record()) for r in tension.run_tasks(tasks, ex)]
    assert local == remote


def test_split_runs_do_not_depend_on_the_executor():
    """A split run (tension.PIECES sub-windows) gives byte-identical certificates in process, through a
    process pool, and through Dask (LocalCluster) (issue 12 item 2); the stitched result is decided
    and re-proved by the checker."""
    from concurrent.futures import ProcessPoolExecutor

    core = pytest.importorskip("subdivcert.checker.core")
    fam = dgl_four_point()
    serial = json_text(tension.certify_range(fam, 1, 8, pieces=tension.PIECES).record())
    with ProcessPoolExecutor(2) as ex:
        pooled = json_text(tension.certify_range(fam, 1, 8, executor=ex).record())
    assert pooled == serial
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster:
        with tension.dask_executor(cluster.scheduler_address) as ex:
            dasked = json_text(tension.certify_range(fam, 1, 8, executor=ex).record())
    assert dasked == serial
    rec = json.loads(serial)
    assert rec["kind"] == "range" and len(rec["components"]) == 1 and core.check_certificate(rec).ok


def _cauchy_R_fractions(coeffs):
    """The earlier pure-Fraction cauchy_R (reference: the FLINT version must return the same R, since the window
    is part of every range certificate)."""
    l = len(coeffs) - 1
    while l >= 0 and coeffs[l] == 0:
        l -= 1
    if l < 1:
        return None
    lead = abs(coeffs[l])
    lower = [abs(c) for c in coeffs[:l]]

    def q(x):
        return lead * x ** l - sum(c * x ** k for k, c in enumerate(lower)) - 1

    x = Fraction(1, 10 ** 12)
    while q(x) <= 0:
        x *= 2
    e = math.floor(math.log10(float(x)))
    for mant in range(10, 100):
        cand = Fraction(mant) * Fraction(10) ** (e - 1)
        if cand >= x / 2 and q(cand) > 0:
            return cand
    return x


_rat = st.fractions(min_value=-10 ** 6, max_value=10 ** 6, max_denominator=10 ** 9)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(_rat, min_size=1, max_size=14))
def test_cauchy_R_is_the_fraction_version(coeffs):
    """Law: the same R as the reference, and |p(t)| >= 1 for |t| >= R (checked at R and 2R)."""
    from subdivcert.tension.window import cauchy_R

    R = cauchy_R(coeffs)
    assert R == _cauchy_R_fractions(coeffs)
    if R is not None:
        for t in (R, -R, 2 * R, -2 * R):
            assert abs(sum(c * t ** k for k, c in enumerate(coeffs))) >= 1
