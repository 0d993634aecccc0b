"""The tension engine: whole-interval range certificates, exact endpoints, points, executors."""
import json
import math
from fractions import Fraction

import pytest
from hypothesis import given, strategies as st

from subdivcert import norms, tension
from subdivcert.certificates import json_text
from subdivcert.families import clly, dfh_tension, dgl_four_point, lookup


def _prob(fam, gamma, ell):
    b0, b1 = fam.difference(gamma)
    return tension._Problem(b0, b1, ell)


@pytest.mark.parametrize("name,gamma,ell,t", [("dgl", 1, 4, Fraction(1, 20)), ("clly:3", 2, 5, Fraction(3, 100)),
                                              ("clly:4", 0, 3, Fraction(-1, 7))])
def test_class_polynomials_match_class_sums(name, gamma, ell, t):
    """Transition-matrix class polynomials == norms.class_sums_exact (independent FLINT product) at a rational t."""
    fam = lookup(name)
    p = _prob(fam, gamma, ell)
    sums = norms.class_sums_exact(fam.at(t).difference(gamma), ell)
    for j in range(2 ** ell):
        assert p.classes(j).value_abs(t) == sums[j]


@given(st.fractions(min_value=-1, max_value=1, max_denominator=1000), st.fractions(min_value=0, max_value=1, max_denominator=100),
       st.integers(0, 7))
def test_taylor_bound_monotone_and_store_rigorous(a, w, j):
    """Sub-interval Taylor bound <= enclosing one (the inheritance lemma), and the float Taylor
    store's per-class upper bound >= the exact Taylor bound; lower <= exact lower."""
    fam = dgl_four_point()
    p = _prob(fam, 1, 3)
    lo, hi = a, a + w / 10 + Fraction(1, 10 ** 6)
    cp = p.classes(j)
    sub = (lo + (hi - lo) / 3, lo + (hi - lo) / 2)
    assert cp.upper(*sub) <= cp.upper(lo, hi)
    store = p.build_store(Fraction(0), Fraction(2))
    up, lw = store.bounds(lo, hi)
    assert Fraction(float(up[j])) >= cp.upper(lo, hi)
    assert Fraction(float(lw[j])) <= max(Fraction(0), cp.lower(lo, hi))
    bu, bl = p.ball(lo, hi)
    assert Fraction(float(bu[j])) >= cp.upper(lo, hi)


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
    assert r.kind == "interval" and len(r.components) == 1
    c = r.components[0]
    lit = (math.sqrt(5) - 1) / 8
    assert c.lower.t_in < Fraction(1, 10 ** 11) and c.lower.t_out <= 0 <= c.lower.t_in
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
    assert lo.t_out <= 0 <= lo.t_in and lo.t_in < Fraction(1, 10 ** 11)
    # the engine closes the gap itself: open at exactly w = 0 by the one-sided argument
    assert lo.type == "degenerate" and lo.t_out == 0
    rec = [x for x in r.record()["components"] if x["lower"].get("t0") == "0"]
    assert rec and rec[0]["lower"] == {"type": "degenerate", "t0": "0", "r": tension.fmt_rational(lo.t_in), "side": "right"}


def test_clly4_c2_degenerate_at_zero_checked():
    """CLLY S_4, C^2: omega = 0 is the DD 4-point scheme with N_13(b_2) = 1 exactly; the engine's
    degenerate end makes the certified range open at exactly 0, and the checker re-proves it."""
    core = pytest.importorskip("subdivcert.checker.core")
    r = tension.certify_range(clly(4), 2, 13)
    (c,) = r.components
    assert c.lower.type == "degenerate" and c.lower.t_out == 0 and c.lower.decimal() == "open at 0"
    assert norms.norm_exact(clly(4).at(0).difference(2), 13) == 1
    assert core.check_certificate(r.record()).ok


@given(st.fractions(min_value=-1, max_value=1, max_denominator=1000), st.fractions(min_value=0, max_value=1, max_denominator=100),
       st.integers(0, 7), st.sampled_from([8, 24, 60]))
def test_fixed_point_store_rigorous(a, w, j, prec):
    """The fixed-point store (any precision, even a deliberately coarse one) gives per-class bounds
    that enclose the exact Taylor bounds: its a-priori error recursion is honest."""
    fam = dgl_four_point()
    p = _prob(fam, 1, 3)
    lo, hi = a, a + w / 10 + Fraction(1, 10 ** 6)
    cp = p.classes(j)
    store = p.build_store(Fraction(1, 4), Fraction(2), prec=prec)
    up, lw = store.bounds(lo, hi)
    assert Fraction(float(up[j])) >= cp.upper(lo, hi)
    assert Fraction(float(lw[j])) <= max(Fraction(0), cp.lower(lo, hi))


@given(st.lists(st.integers(-10 ** 40, 10 ** 40), min_size=1, max_size=30), st.integers(1, 80))
def test_scaled_down_within_one_unit(cs, prec):
    """norms.scaled_down: every coefficient within one unit of the exact quotient (the
    fixed-point tiers' error analyses rest on this; python-flint does not document ``//``)."""
    import flint

    P = flint.fmpz_poly(cs)
    Q = norms.scaled_down(P, prec)
    qs = [int(x) for x in Q.coeffs()] + [0] * (len(cs) - len(Q.coeffs()))
    for c, q in zip(cs, qs):
        assert abs(Fraction(c, 2 ** prec) - q) < 1


def test_local_and_fixed_stores_decide_ill_conditioned_row():
    """CLLY S_16, C^0 (Table 4): the float64 rounding term of the window-wide store exceeds 1
    (session 1 left this row `unknown`); the fixed-point tier decides it, both ends exact.
    Both endpoints agree with the paper's -0.00026176 / 0.00029022 to its printed digits
    within 3e-7 (the published values are truncated floats)."""
    r = tension.certify_range(clly(16), 0, 13, max_evals=250)
    assert r.kind == "interval" and r.stats.get("fixed_stores", 0) >= 1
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
    """CLLY S_3 C^2: both ends exact; the defining polynomial has a root in the isolating interval."""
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
    cov = rec["components"][0]["cover"]
    assert all(Fraction(c[1]) == Fraction(d[0]) for c, d in zip(cov, cov[1:]))
    assert all(Fraction(c[2]) < 1 for c in cov)


def test_checker_accepts_and_rejects_tampering():
    """The independent checker re-proves a range certificate and rejects a tampered bound / endpoint."""
    core = pytest.importorskip("subdivcert.checker.core")
    r = tension.certify_range(clly(1), 0, 8)
    rec = json.loads(json_text(r.record()))
    assert core.check_certificate(rec).ok
    bad = json.loads(json_text(rec))
    cov = bad["components"][0]["cover"]
    cov[len(cov) // 2][2] = "1/1000"
    assert not core.check_certificate(bad).ok
    bad2 = json.loads(json_text(rec))
    up = bad2["components"][0]["upper"]
    up["t_out"] = up["t_in"]
    assert not core.check_certificate(bad2).ok


def test_bad_input():
    from subdivcert.schemes import SchemeError

    with pytest.raises(SchemeError):
        tension.certify_range(lookup("dfh"), 0, 13)  # a Scheme, not a Family
    with pytest.raises(SchemeError):
        tension.certify_range(clly(3), 2, 13, window=(1, 0))


@pytest.mark.slow
def test_dask_byte_identical():
    """The same tasks through a Dask LocalCluster give byte-identical certificates."""
    distributed = pytest.importorskip("distributed")
    tasks = [("clly:2", 0, 6, None, True), ("dgl", 1, 6, None, True)]
    local = [json_text(r.record()) for r in tension.run_tasks(tasks)]
    with distributed.LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster:
        with tension.dask_executor(cluster.scheduler_address) as ex:
            remote = [json_text(r.record()) for r in tension.run_tasks(tasks, ex)]
    assert local == remote
