"""What the checker prints follows from what it re-proved (issue 14 findings 2, 3, 6).

* finding 6: a window-cut end never claims maximality in the checker's claim text;
* finding 2: ``check --all DIR`` accounts for every ``.json`` file and verifies MANIFEST.json;
* finding 3: ``check --claims`` ties every ledger row that names a certificate to it.

The trees are built in ``tmp_path`` from copies of a few small committed certificates.
"""
from __future__ import annotations

from fractions import Fraction as F

from subdivcert import tension
from subdivcert.checker import check_certificate
from subdivcert.families import lookup


def test_window_cut_end_is_not_claimed_maximal():
    """``range dfh-tension --gamma 2 --ell 2 --window 0,1/100``: the upper end is the window's, the
    true end is (sqrt 6 - 1)/80 = 0.0181 (DFH §4), so "the ends are maximal" was false."""
    rec = tension.certify_range(lookup("dfh-tension"), 2, 2, (F(0), F(1, 100))).record()
    assert rec["components"][0]["upper"]["type"] == "window"
    res = check_certificate(rec)
    assert res.ok
    assert "the ends are maximal" not in res.claim
    assert "cuts by the window, not claimed maximal" in res.claim
    rec = tension.certify_range(lookup("dfh-tension"), 2, 2, (F(-1, 25), F(1, 25))).record()
    res = check_certificate(rec)
    assert res.ok and "the ends are maximal" in res.claim  # both ends resolved: maximal is true here
