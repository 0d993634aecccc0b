"""Range contract v1.1 (``docs/certificates.md``): the signed cover test (b), the sign-vector
outside test (b), hints, and the float-free outside check (issue 14, finding 7).

Hand-built certificates for the DFH tension family (DFH 2005 §4, gamma = 2) and the DGL
four-point family (gamma = 1) at small l.  Every number the tests rely on is computed
here independently of the checker: class polynomials and their Taylor data with SymPy
(``test_checker._class_polys``), exact norms at points with the core library
(``subdivcert.norms.norm_exact``).  Each test first confirms independently that the old
contract test (a) fails and the new test (b) holds, so that acceptance really exercises (b).
"""
from __future__ import annotations

import copy
from fractions import Fraction as F

import pytest
import sympy

from subdivcert import families, norms
from subdivcert.certificates import FORMAT, family_record
from subdivcert.checker import CertificateFormatError, check_certificate

from test_checker import W, _class_polys, build_dfh_range


def _rat(x: F):
    return sympy.Rational(x.numerator, x.denominator)


def _class_data(cp, j, lo, hi):
    """Per coefficient of class j: the exact Taylor data ``[|d_0|, |d_k| r^k ...]`` at the midpoint (SymPy)."""
    m, r = (lo + hi) / 2, (hi - lo) / 2
    out = []
    for _, p in cp[j]:
        q = sympy.Poly(p.as_expr().subs(W, _rat(m) + W), W)
        d = [F(0)] * (q.degree() + 1 if q.degree() >= 0 else 1)
        for (k,), c in q.terms():
            d[k] = F(int(c.p), int(c.q)) * r ** k
        out.append(d)
    return out


def _taylor(cp, j, lo, hi):
    return sum((sum(abs(x) for x in d) for d in _class_data(cp, j, lo, hi)), F(0))


def _max_on(expr, lo, hi):
    """The exact maximum of a polynomial in W on [lo, hi] (critical points and ends)."""
    poly = sympy.Poly(expr, W)
    pts = [_rat(lo), _rat(hi)] + [x for x in sympy.real_roots(poly.diff(W)) if _rat(lo) <= x <= _rat(hi)]
    return max(poly.eval(x) for x in pts)


def _signed_holds(cp, j, lo, hi, bound):
    """Cover test (b) for class j, computed with SymPy: max over [lo, hi] of P_j < bound - U_j."""
    data = _class_data(cp, j, lo, hi)
    P, U = sympy.Integer(0), F(0)
    for (_, p), d in zip(cp[j], data):
        if abs(d[0]) > sum(abs(x) for x in d[1:]):
            P += sympy.sign(_rat(d[0])) * p.as_expr()
        else:
            U += sum(abs(x) for x in d)
    return _max_on(P, lo, hi) < _rat(bound - U)


def _window_range(fam, gamma, ell, lo, hi, cover, outside=()):
    """A range certificate whose single component is cut by the window at both ends: its claim
    is exactly the cover's (N_l <= bound < 1 on each entry)."""
    return {"format": FORMAT, "kind": "range", "claim": "", "hypotheses": [], "family": family_record(fam),
            "gamma": gamma, "ell": ell, "window": [str(lo), str(hi)],
            "components": [{"cover": cover,
                            "lower": {"type": "bracket", "t_in": str(lo), "t_out": str(lo), "out_reason": "window"},
                            "upper": {"type": "bracket", "t_in": str(hi), "t_out": str(hi), "out_reason": "window"}}],
            "outside": list(outside)}


# (family, gamma, l, interval, bound, the class that needs (b)); the intervals are inside the
# C^gamma sets (DFH 2005 §4: (0, (sqrt(6)-1)/80) at l = 2; DGL: w in (0, (sqrt(5)-1)/8))
SIGNED = [("dfh-tension", 2, 3, F(1, 1000), F(1, 250), F(999, 1000), 2),
          ("dgl", 1, 3, F(1, 200), F(1, 40), F(999, 1000), 1)]


@pytest.mark.parametrize("name,gamma,ell,lo,hi,bound,jb", SIGNED)
def test_signed_cover_entry_accepted_when_true_rejected_when_false(name, gamma, ell, lo, hi, bound, jb):
    fam = families.lookup(name)
    cp = _class_polys(fam, gamma, ell)
    # independently: class jb fails (a) and passes (b); every other class passes (a) or (b)
    assert _taylor(cp, jb, lo, hi) > bound and _signed_holds(cp, jb, lo, hi, bound)
    for j in cp:
        assert _taylor(cp, j, lo, hi) <= bound or _signed_holds(cp, j, lo, hi, bound)
    rec = _window_range(fam, gamma, ell, lo, hi, [[str(lo), str(hi), str(bound)]])
    r = check_certificate(rec)
    assert r.ok, r.reasons
    assert any("Descartes" in h for h in r.hypotheses)
    hinted = copy.deepcopy(rec)
    hinted["components"][0]["cover"][0].append({"hot": [jb]})
    assert check_certificate(hinted).ok
    # tamper: a bound below N_l at some point of the entry (the claim is then false)
    pts = [lo + (hi - lo) * F(k, 16) for k in range(17)]
    t_max = max(pts, key=lambda t: norms.norm_exact(fam.at(t).difference(gamma), ell))
    n_max = norms.norm_exact(fam.at(t_max).difference(gamma), ell)
    bad = copy.deepcopy(rec)
    bad["components"][0]["cover"][0][2] = str(n_max - F(1, 10 ** 9))
    r = check_certificate(bad)
    assert not r.ok and "signed test" in r.reasons[0]


def test_sign_vector_outside_entry_accepted_when_true_rejected_when_false():
    """DFH tension, l = 2: one outside entry from just outside the upper end of the C^2 range
    to the window end, where no class has a Taylor lower bound >= 1 (test (a) fails) but the
    sign-vector polynomial of class 1 stays above 1 (test (b))."""
    rec = build_dfh_range()
    fam = families.dfh_tension()
    cp = _class_polys(fam, 2, 2)
    lo, hi = F(rec["components"][0]["upper"]["t_out"]), F(1, 32)
    m = (lo + hi) / 2
    for j in cp:  # (a) fails for every class
        low = sum((max(F(0), abs(d[0]) - sum(abs(x) for x in d[1:])) for d in _class_data(cp, j, lo, hi)), F(0))
        assert low < 1
    # (b) for class 1, independently: eps = signs at the midpoint, Q_1 - 1 > 0 on [lo, hi]
    Q = sum((sympy.sign(p.as_expr().subs(W, _rat(m))) * p.as_expr() for _, p in cp[1]), sympy.Integer(0))
    assert -_max_on(-Q, lo, hi) > 1
    rec["outside"] = [[str(lo), str(hi), "1"]]
    r = check_certificate(rec)
    assert r.ok, r.reasons
    for hint in (1, 3, 0):  # the right class, its mirror, and a wrong one: hints never change the verdict
        h = copy.deepcopy(rec)
        h["outside"][0].append({"class": hint})
        assert check_certificate(h).ok
    # tamper: lbound above N_l at the left end of the entry (the claim is then false)
    n_lo = norms.norm_exact(fam.at(lo).difference(2), 2)
    bad = copy.deepcopy(rec)
    bad["outside"][0][2] = str(n_lo + F(1, 10 ** 6))
    r = check_certificate(bad)
    assert not r.ok and "outside[0]" in r.reasons[0]


@pytest.mark.parametrize("hints", [[], "x", {"hot": "2"}, {"hot": [2.0]}, {"hot": [8]}, {"hot": [-1]}])
def test_malformed_cover_hints_are_format_errors(hints):
    name, gamma, ell, lo, hi, bound, jb = SIGNED[0]
    rec = _window_range(families.lookup(name), gamma, ell, lo, hi, [[str(lo), str(hi), str(bound), hints]])
    if hints == []:
        rec["components"][0]["cover"][0][3] = []
    with pytest.raises(CertificateFormatError):
        check_certificate(rec)


@pytest.mark.parametrize("hints", [{"class": "1"}, {"class": 4}, {"class": True}, ["class", 1]])
def test_malformed_outside_hints_are_format_errors(hints):
    rec = build_dfh_range()
    rec["outside"][0].append(hints)
    with pytest.raises(CertificateFormatError):
        check_certificate(rec)


def test_unknown_hint_keys_are_ignored():
    rec = build_dfh_range()
    rec["outside"][0].append({"note": "anything"})
    assert check_certificate(rec).ok


# ------------------------------------------------------------------ issue 14, finding 7
def _huge_empty(lbound: int):
    lo = F(10) ** 160
    return {"format": FORMAT, "kind": "empty", "claim": "", "hypotheses": [], "family": family_record(families.lookup("dgl")),
            "gamma": 1, "ell": 2, "window": [str(lo), str(lo + 1)], "outside": [[str(lo), str(lo + 1), str(lbound)]],
            "reason": "norm"}


def _dgl_min_norm_on_window():
    """min over [10^160, 10^160 + 1] of N_2(b_1(w)) for DGL, exactly: at such w every coefficient has the
    sign of its leading term (no real root there), so each class sum is one polynomial; its minimum on
    the window is at a critical point or an end (SymPy)."""
    fam = families.lookup("dgl")
    cp = _class_polys(fam, 1, 2)
    lo, hi = F(10) ** 160, F(10) ** 160 + 1
    best = None
    for j, items in cp.items():
        for _, p in items:
            assert not [x for x in sympy.real_roots(p) if x >= _rat(lo)]
        S = sum((sympy.sign(p.LC()) * p.as_expr() for _, p in items), sympy.Integer(0))
        v = -_max_on(-S, lo, hi)
        best = v if best is None or v > best else best
    return best


def test_huge_parameters_no_float_overflow():
    """Issue 14, finding 7: the old checker's float lower bound overflowed to +inf here and
    "re-proved" lbound = 10^400 (true minimum about 10^321); 10^322 and 10^330 passed too."""
    true_min = _dgl_min_norm_on_window()
    assert 10 ** 321 < true_min < 10 ** 322
    for lb in (10 ** 400, 10 ** 330, 10 ** 322):
        r = check_certificate(_huge_empty(lb))
        assert not r.ok, lb
    good = int(true_min) // 2
    r = check_certificate(_huge_empty(good))
    assert r.ok, r.reasons
