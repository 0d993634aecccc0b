"""The tension engine never states a false verdict (issue 14, findings 4 and 5, "What to build" item 4).

* ``empty`` only when the whole window is proved outside; otherwise ``unknown`` with the
  undecided pieces listed (finding 4).
* every bracket end obeys the checker's width rule ``|t_out - t_in| <= 1e-12 max(1, |t_in|)``
  by construction (finding 5).
* a permanent differential property test: every certificate the engine emits on a random small
  window is re-proved by the independent checker, and every verdict agrees with exact point
  evaluations of ``N_l`` at sampled points.
"""
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from subdivcert import norms, tension
from subdivcert.checker import check_certificate
from subdivcert.families import lookup

RULE = Fraction(1, 10 ** 12)


def _exact_norm(fam, gamma, ell, t):
    return norms.norm_exact(fam.at(t).difference(gamma), ell)


def _brackets_within_rule(rec):
    for comp in rec.get("components", []):
        for which in ("lower", "upper"):
            e = comp[which]
            if e["type"] == "bracket" and e.get("out_reason") != "window":
                t_in, t_out = Fraction(e["t_in"]), Fraction(e["t_out"])
                assert abs(t_out - t_in) <= RULE * max(1, abs(t_in)), (which, e)


@pytest.mark.parametrize("name,gamma,ell,window,t_inside", [
    # issue 14 finding 4: `range dgl --gamma 1 --ell 3 --window 0,1/10000000000000` said "empty", yet
    # N_3(b_1) < 1 at w = 866213/10^19 (exact norm below)
    ("dgl", 1, 3, (Fraction(0), Fraction(1, 10 ** 13)), Fraction(866213, 10 ** 19)),
    ("dfh-tension", 2, 2, (Fraction(-1, 10 ** 12), Fraction(1, 10 ** 12)), Fraction(1, 10 ** 12)),
])
def test_no_empty_verdict_with_undecided_pieces(name, gamma, ell, window, t_inside):
    fam = lookup(name)
    assert _exact_norm(fam, gamma, ell, t_inside) < 1  # a point of the window is admissible: "empty" is false
    res = tension.certify_range(fam, gamma, ell, window)
    assert res.kind != "empty"
    rec = res.record()
    assert rec["kind"] == "range"
    if res.kind == "unknown":  # nothing decided: the certificate claims nothing, and says so
        assert res.undecided and rec["undecided"]
    else:  # decided: the admissible point lies in a proved component
        assert res.kind == "interval" and any(c.cover[0][0] <= t_inside <= c.cover[-1][1] for c in res.components)
    out = check_certificate(rec)
    assert out.ok, out.reasons


def test_bracket_width_obeys_the_rule_by_construction():
    """Issue 14 finding 5: this window gave a lower bracket of width 1.03e-12 (> the rule), rejected by
    ``check``.  The end is now the degenerate end at w = 0 (N_2(b_2(0)) = 1 exactly, DFH §4)."""
    fam = lookup("dfh-tension")
    res = tension.certify_range(fam, 2, 2, (Fraction(-901, 25000), Fraction(281, 25000)))
    rec = res.record()
    _brackets_within_rule(rec)
    out = check_certificate(rec)
    assert out.ok, out.reasons
    assert rec["components"][0]["lower"] == {"type": "degenerate", "t0": "0", "side": "right",
                                              "r": rec["components"][0]["lower"]["r"]}


# ---------------------------------------------------------------- the differential property test
_CASES = [("dgl", 0, 2), ("dgl", 1, 3), ("dgl", 1, 4), ("dfh-tension", 0, 2), ("dfh-tension", 1, 2),
          ("dfh-tension", 2, 2), ("dfh-tension", 2, 3)]


def _samples(rec, window):
    """Sample points: the window ends and midpoint, and the middle of every cover/outside interval."""
    a, b = window
    pts = {a, b, (a + b) / 2}
    for comp in rec.get("components", []):
        cov = comp["cover"]
        for lo, hi, *_ in (cov[0], cov[len(cov) // 2], cov[-1]):
            pts.add((Fraction(lo) + Fraction(hi)) / 2)
    for lo, hi, *_ in rec.get("outside", [])[:6]:
        pts.add((Fraction(lo) + Fraction(hi)) / 2)
    return sorted(pts)


def _verdict_at(rec, t):
    """What the certificate claims at t: 'in', 'out' or None (nothing claimed)."""
    for comp in rec.get("components", []):
        if Fraction(comp["cover"][0][0]) <= t <= Fraction(comp["cover"][-1][1]):
            return "in"
    for lo, hi, *_ in rec.get("outside", []):
        if Fraction(lo) <= t <= Fraction(hi):
            return "out"
    return None


@settings(max_examples=200, derandomize=True, database=None, deadline=None, suppress_health_check=list(HealthCheck))
@given(st.sampled_from(_CASES), st.fractions(min_value=-1, max_value=1, max_denominator=10 ** 6),
       st.integers(min_value=-14, max_value=-1), st.integers(min_value=1, max_value=9))
def test_engine_certificates_are_reproved_and_agree_with_exact_points(case, centre, exp10, mant):
    name, gamma, ell = case
    fam = lookup(name)
    centre = centre / 10  # windows around the interesting region |t| <= 1/10 (DGL, DFH tension ends)
    half = Fraction(mant) * Fraction(10) ** exp10
    window = (centre - half, centre + half)
    res = tension.certify_range(fam, gamma, ell, window, max_evals=300)
    rec = res.record()
    out = check_certificate(rec)
    assert out.ok, (rec["kind"], out.reasons)  # every emitted certificate is re-proved by the checker
    _brackets_within_rule(rec)
    for t in _samples(rec, window):
        v = _verdict_at(rec, t)
        N = _exact_norm(fam, gamma, ell, t)
        if v == "in":
            assert N < 1, (t, N)
        elif v == "out":
            assert N >= 1, (t, N)
    if res.kind == "empty":
        assert not res.undecided
        for t in _samples(rec, window):
            assert _exact_norm(fam, gamma, ell, t) >= 1, t
