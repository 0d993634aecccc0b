"""Two-sided C^gamma ranges (subdivcert.regularity.ranges, kind two_sided): proved C^gamma, proved not C^gamma, the gap.

Reference values: issue 10's targets (gap <= 1e-5 for dgl with gamma = 1 and dfh-tension with gamma = 2); the exact end
of the dgl C^1 range is checked against an independent float computation (the eigenvalue 1/4 of T_01 at level 0 crosses
there: numpy eigenvalues at t* -+ 1e-9); the lower end w = 0 is linear interpolation (dgl) / Chaikin (dfh-tension),
neither C^gamma (their exponents are 1 and 2: B-splines).
"""
import copy
import json
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from subdivcert.certificates import json_text
from subdivcert.checker import check_certificate
from subdivcert.cli import main
from subdivcert.families import dfh_tension, dgl_four_point
from subdivcert.regularity import necessary, ranges, spectral


@pytest.fixture(scope="module")
def dgl():
    return ranges.two_sided(dgl_four_point(), 1)


@pytest.fixture(scope="module")
def dgl_cert(dgl):
    return json.loads(json_text(dgl.record()))


def test_dgl_targets(dgl):
    """C^1 up to within 1e-5 of the exact end; not C^1 beyond it and for w < 0 (issue 10 target)."""
    assert dgl.gap_width() is not None and dgl.gap_width() <= Fraction(1, 10 ** 5)
    (lo, hi, olo, ohi), = dgl.c_gamma()
    assert lo == 0 and olo and not ohi and hi > Fraction(19272, 100000)  # beyond the l = 13 end 0.18518
    nots = dgl.not_c_gamma()
    assert len(nots) == 2
    low, up = sorted(nots, key=lambda p: p.lo)
    assert low.hi == 0 and low.open_hi and low.end == {"rational": "0", "decimal": "0"}
    assert up.word == (0, 1) and up.end["defining_poly"] == ["-1", "4", "0", "32"]


def test_dgl_end_is_the_eigenvalue_crossing(dgl):
    """Independent float check: at t* -+ 1e-9 the second eigenvalue of T_01 (level 0, L = 2) is below / above 1/4."""
    up = max(dgl.not_c_gamma(), key=lambda p: p.lo)
    t_star = float(Fraction(up.end["isolating"][0]))
    fm0 = necessary.family_matrices(dgl_four_point(), 0, 2)
    lead = []
    for t in (t_star - 1e-9, t_star + 1e-9):
        T = spectral.float_matrices(fm0.at(Fraction(t)))
        ev = np.linalg.eigvals(T[1] @ T[0])
        lead.append(max(z.real for z in ev if abs(z.imag) < 1e-12 and abs(z - 0.25) > 1e-12))
    assert lead[0] < 0.25 < lead[1]


def test_dfh_tension_target():
    r = ranges.two_sided(dfh_tension(), 2)
    assert r.gap_width() is not None and r.gap_width() <= Fraction(1, 10 ** 5)
    assert check_certificate(json.loads(json_text(r.record()))).ok


def test_checker_accepts(dgl_cert):
    res = check_certificate(dgl_cert)
    assert res.ok, res.reasons
    assert "not C^1" in res.claim and res.hypotheses


def _tamper(c, path, fn):
    c = copy.deepcopy(c)
    obj = c
    for key in path[:-1]:
        obj = obj[key]
    obj[path[-1]] = fn(obj[path[-1]])
    return c


def _side(c, which):
    return next(i for i, s in enumerate(c["sides"]) if s["side"] == which)


def _bump(x, f=Fraction(1000001, 1000000)):
    return str(Fraction(x) * f)


def test_checker_rejects_tampering(dgl_cert):
    c = dgl_cert
    up = _side(c, "upper")
    lo = _side(c, "lower")
    cases = [
        (["sides", up, "neighbourhoods", 0, "delta"], lambda x: _bump(x, 3)),  # too wide: rho + delta M >= 1 or a hole
        (["sides", up, "neighbourhoods", 0, "bound"], lambda x: _bump(x, Fraction(1, 2))),
        (["sides", up, "neighbourhoods", 0, "t0"], lambda x: _bump(x)),  # the polytope is about another scheme
        (["sides", up, "neighbourhoods", 0, "derivative_witnesses", 0, "c", 0, 1], lambda x: _bump(x, 100)),
        (["sides", up, "neighbourhoods", 0, "polytope", "rho"], lambda x: _bump(x, Fraction(1, 2))),  # below the spectral radius
        (["sides", up, "necessary", "P", 1], lambda x: str(Fraction(x) + Fraction(1, 1000))),
        (["sides", up, "necessary", "D", 0], lambda x: str(Fraction(x) + Fraction(1, 1000))),
        (["sides", up, "necessary", "q", 0], lambda x: str(Fraction(x) + Fraction(1, 1000))),
        (["sides", up, "necessary", "interval", 0], lambda x: _bump(x, Fraction(999999, 1000000))),  # into the gap
        (["sides", lo, "necessary", "interval", 1], lambda x: "1/1000"),  # across the root at 0
        (["sides", up, "necessary", "multiplicity"], lambda r: r + 1),
        (["sides", up, "necessary", "injective_level"], lambda m: m + 1),
        (["c_gamma", 0, "interval", 1], lambda x: _bump(x)),
        (["gaps", 1, 0], lambda x: _bump(x)),
        (["range", "components", 0, "cover", 0, 2], lambda x: "1"),
    ]
    for path, fn in cases:
        t = _tamper(c, path, fn)
        try:
            res = check_certificate(t)
            ok = res.ok
        except Exception:  # a format error is a rejection too
            ok = False
        assert not ok, path
    # a dropped neighbourhood leaves a hole in the chain (or changes the derived c_gamma)
    t = copy.deepcopy(c)
    del t["sides"][up]["neighbourhoods"][3]
    assert not check_certificate(t).ok


@given(st.lists(st.fractions(min_value=-5, max_value=5, max_denominator=50), min_size=1, max_size=8))
@settings(max_examples=30, deadline=None, derandomize=True)
def test_interpolate_law(coeffs):
    """interpolate(points, p(points)) == p for deg p < #points (the identity the certificates rely on)."""
    from subdivcert.checker import tpoly
    pts = necessary.eval_points(len(coeffs))
    vals = [tpoly.evaluate(coeffs, t) for t in pts]
    assert tpoly.trim(necessary.interpolate(pts, vals)) == tpoly.trim(coeffs)


def _run(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def test_cli_sides_both_bad_input(capsys):
    rc, out, err = _run(capsys, ["range", "dgl", "--gamma", "0", "--sides", "both"])
    assert rc == 2 and len(err.strip().splitlines()) == 1
    rc, out, err = _run(capsys, ["range", "dgl", "--gamma", "1", "--certificate", "/tmp/x.json"])
    assert rc == 2 and len(err.strip().splitlines()) == 1


def test_cli_sides_both(capsys, tmp_path):
    f = tmp_path / "dgl.json"
    rc, out, err = _run(capsys, ["range", "dgl", "--gamma", "1", "--sides", "both", "--certificate", str(f)])
    assert rc == 0 and "proved not C^1" in out and "undecided" in out
    rc, out, err = _run(capsys, ["check", str(f)])
    assert rc == 0


def test_clly_s2_true_end_is_one_half():
    """CLLY S_2, C^1: the l = 13 range stops at 0.4781; the two-sided range ends exactly at omega = 1/2 (a rational root
    of the eigenvalue polynomial), with the certificate re-proved (our proof; Table 4 prints .47779109, an l = 13 value)."""
    from subdivcert.regularity.tables import _clly_task
    L, g, res = _clly_task((2, 1))
    up = max(res.not_c_gamma(), key=lambda p: p.lo)
    assert up.end["rational"] == "1/2" and up.lo == Fraction(1, 2) and up.open_lo
    # the chain stops within ranges.STOP of the (float) crossing: the documented guarantee, not a tuned number
    assert res.c_gamma()[0][1] > Fraction(1, 2) - ranges.STOP - Fraction(1, 10 ** 9)
    assert check_certificate(json.loads(json_text(res.record()))).ok


def test_h_matrix_too_few_points_is_none_not_a_crash():
    """CLLY S_7 with gamma = 4 crashed (IndexError) at dyadic level 1: 2 L_WINDOW + 1 = 5 points carry no differences of
    order g0 + 1 = 5.  Such a level is skipped (None), and the injectivity search goes on to a finer one."""
    from subdivcert.families import clly

    fam = clly(7)
    t = Fraction(1, 400)
    for g0 in range(0, 6):
        H = necessary.h_matrix(fam, g0, t, 1)
        assert H is None or H.nrows() == 2 * necessary.L_WINDOW + 1 - (g0 + 1)
    assert necessary.h_matrix(fam, 4, t, 1) is None
    found = necessary.injectivity_rows(fam, 4, t, 1)
    assert found is not None and found[0] >= 2
