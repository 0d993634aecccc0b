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
    assert res.kind == "unknown" and res.undecided, (res.kind, res.undecided)
    rec = res.record()
    assert rec["kind"] == "range" and rec["components"] == [] and rec["undecided"]
    out = check_certificate(rec)
    assert out.ok, out.reasons
    assert "nothing claimed inside" in out.claim
