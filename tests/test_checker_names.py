"""The checker binds names to masks (issue 14 finding 1).

Its own standard-library constructions (``subdivcert.checker.names``) rebuild every registry
mask from first principles; they are compared here with the fast path's builders
(``subdivcert.families``: FLINT linear solves for CLLY), which is an independent derivation of
the same masks.  Reference masks from the papers: DFH 2005 eq. (1) (``[-5, -7, 35, 105, 105,
35, -7, -5]/128`` on [-4, 3]); DD 4-point ``[-1, 0, 9, 16, 9, 0, -1]/16`` (Dubuc 1986).
"""
from __future__ import annotations

import copy
import json
import time
from fractions import Fraction as F
from pathlib import Path

import pytest

from subdivcert.certificates import family_record, scheme_record
from subdivcert.checker import check_certificate, names
from subdivcert.families import lookup
from subdivcert.schemes import Family

GEN = Path(__file__).resolve().parents[1] / "generated" / "certificates"


def _load(rel):
    return json.loads((GEN / rel).read_text("utf-8"))


@pytest.mark.parametrize("rel,new_name", [
    ("core/dfh_C2.json", "dd:4"),                   # DD 4-point is only C^1 (the audit's example)
    ("dfh2005/tension_C2_l2.json", "dgl"),          # DGL is never C^2
    ("clly2006/S1_C1.json", "clly:3"),              # a point certificate renamed
    ("core/bspline_3_C2.json", "bspline:4"),        # same length? no: bspline:4 has 6 coefficients
    ("core/dd_4_C1.json", "chaikin"),
    ("dfh2005/tension_C2_l2.json", "clly:3"),
])
def test_renamed_certificate_is_rejected(rel, new_name):
    rec = _load(rel)
    assert check_certificate(rec).ok
    bad = copy.deepcopy(rec)
    (bad.get("scheme") or bad.get("family"))["name"] = new_name
    res = check_certificate(bad)
    assert not res.ok
    assert new_name in res.reasons[0] and ("does not match" in res.reasons[0] or "coefficients" in res.reasons[0]
                                             or "parameter" in res.reasons[0] or "single scheme" in res.reasons[0])
    assert res.claim.startswith("(claimed, not re-proved)")


def test_a_raw_mask_is_printed_as_a_mask():
    rec = _load("core/dfh_C2.json")
    for label in ("user", "DD 4-point", "dfh "):
        r = copy.deepcopy(rec)
        r["scheme"]["name"] = label
        res = check_certificate(r)
        assert res.ok
        assert res.claim.startswith("the mask [-5/128, -7/128, 35/128, 105/128") and label.strip() not in res.claim
        assert "(first coefficient at z^-4) is C^2" in res.claim


def test_registry_name_is_printed_when_it_matches():
    res = check_certificate(_load("core/dfh_C2.json"))
    assert res.ok and res.claim.startswith("dfh is C^2")
    assert any("re-derived from its construction" in c for c in res.checked)


def test_family_instance_name():
    rec = _load("dfh2005/tension_w1_48_C2.json")
    assert rec["scheme"]["name"] == "dfh-tension@w=1/48"
    assert check_certificate(rec).ok
    for wrong in ("dfh-tension@w=1/47", "dfh-tension@omega=1/48", "dgl@w=1/48"):
        r = copy.deepcopy(rec)
        r["scheme"]["name"] = wrong
        assert not check_certificate(r).ok, wrong


def test_family_parameter_name_is_bound():
    rec = _load("dfh2005/tension_C2_l2.json")
    rec["family"]["param"] = "omega"
    assert not check_certificate(rec).ok


def test_huge_name_parameter_is_refused_quickly():
    """``dd:100000`` is refused from its length before any construction (issue 14 finding 8)."""
    rec = _load("core/dd_4_C1.json")
    for nm in ("dd:100000", "clly:100000", "bspline:100000", "dfh2n:" + "9" * 4000):
        r = copy.deepcopy(rec)
        (r.get("scheme") or r.get("family"))["name"] = nm
        t0 = time.process_time()
        assert not check_certificate(r).ok
        assert time.process_time() - t0 < 30  # hang guard only (>= 100x the expected time)


REFERENCE = {
    "dfh": (-4, [F(c, 128) for c in (-5, -7, 35, 105, 105, 35, -7, -5)]),  # DFH 2005 eq. (1)
    "dd:4": (-3, [F(c, 16) for c in (-1, 0, 9, 16, 9, 0, -1)]),           # Dubuc 1986
    "chaikin": (-2, [F(1, 4), F(3, 4), F(3, 4), F(1, 4)]),                 # DFH §1
}


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_checker_constructions_match_published_masks(name):
    assert names.scheme_of(name, len(REFERENCE[name][1])) == REFERENCE[name]


_NAMES = (["chaikin", "dfh", "dgl", "dfh-tension"] + [f"bspline:{d}" for d in range(0, 10)]
          + [f"dd:{2 * n}" for n in range(1, 12)] + [f"dfh2n:{n}" for n in range(1, 12)] + [f"clly:{L}" for L in range(1, 23)])


@pytest.mark.parametrize("name", _NAMES)
def test_checker_constructions_agree_with_the_fast_path(name):
    """Two independent derivations (stdlib closed-form Lagrange vs the fast path's FLINT solves)."""
    obj = lookup(name)
    if isinstance(obj, Family):
        rec = family_record(obj)
        lo = lambda r: (r["offset"], [F(x) for x in r["mask"]])  # noqa: E731
        assert names.identify_family(name, rec["param"], lo(rec["a0"]), lo(rec["a1"])) == name
        inst = scheme_record(obj.at(F(3, 7)))
        assert names.identify_scheme(inst["name"], (inst["offset"], [F(x) for x in inst["mask"]])) == inst["name"]
    else:
        rec = scheme_record(obj)
        assert names.scheme_of(name, len(rec["mask"])) == (rec["offset"], [F(x) for x in rec["mask"]])
