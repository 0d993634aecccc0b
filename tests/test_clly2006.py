"""CLLY 2006: transcribed data, sign restoration, the producer on small L."""
import csv
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from subdivcert import norms
from subdivcert.families import clly
from subdivcert.papers import clly2006
from subdivcert.reproduce import Context


def test_restore_sign():
    """Project notes on the extraction of Table 4: `25` is -.25, `09247323` is -.09247323, `.0` is 0."""
    assert clly2006.restore_sign("25") == Fraction(-1, 4)
    assert clly2006.restore_sign("09247323") == Fraction("-0.09247323")
    assert clly2006.restore_sign(".0") == 0
    assert clly2006.restore_sign(".95574250") == Fraction("0.9557425")
    assert clly2006.table4_published(20, 9) == ("interval", Fraction("0.00000025"), Fraction("0.00000031"))
    assert clly2006.table4_published(2, 3) is None  # the lone 0 is an empty cell
    assert clly2006.table4_published(1, 1) == ("point", Fraction(1, 4))


def test_parse_affine():
    assert clly2006.parse_affine("-3/32+w") == (Fraction(-3, 32), 1)
    assert clly2006.parse_affine("1-2w") == (1, -2)
    assert clly2006.parse_affine("-252w+1") == (1, -252)
    assert clly2006.parse_affine("-w") == (0, -1)


@pytest.mark.parametrize("L", range(1, 11))
def test_table1_masks(L):
    """Table 1 (p. 354) vs the masks solved from systems (4)-(8): all agree except the L = 7 print
    `15015/165536` (surely 15015/65536: the mirror entry and the sum rule a(1) = 2 say so)."""
    fam = clly(L)
    lo = min(fam.a0.support[0], fam.a1.support[0])
    hi = max(fam.a0.support[1], fam.a1.support[1])
    d0, d1 = fam.a0.as_dict(), fam.a1.as_dict()
    ours = [(d0.get(n, 0), d1.get(n, 0)) for n in range(lo, hi + 1)]
    printed = [clly2006.parse_affine(s) for s in clly2006.TABLE1_MASKS[L]]
    bad = [i for i, (p, o) in enumerate(zip(printed, ours)) if p != o]
    assert len(printed) == len(ours)
    assert bad == ([9] if L == 7 else [])
    if L == 7:
        assert ours[9] == (Fraction(15015, 65536), 35)


def test_row_s3_c2_differs_with_evidence():
    """S_3 C^2 (Table 4 prints .03079863, .08593042): our certified range is wider on both sides.
    Evidence: N_13 at both published endpoints is < 1 (exact rationals), so neither is an end."""
    L, g, rec, summ = clly2006._row_task((3, 2, 13))
    c = summ["components"][0]
    assert abs(float(c["lower"]) - 0.0307742588541) < 1e-12
    assert abs(float(c["upper"]) - 0.0859357911466) < 1e-12
    assert summ["evidence"]["lower"] < 1 and summ["evidence"]["upper"] < 1
    assert rec["components"][0]["lower"]["exact"]["decimal"].startswith("0.030774258854")


def test_produce_small(tmp_path):
    """The producer for L = 1..3 writes the tables, certificates and ledger rows."""
    ctx = Context(tmp_path, None, lambda m: None)
    claims = clly2006.produce(ctx, Ls=range(1, 4))
    ids = {c.claim_id: c for c in claims}
    assert ids["Ex2"].status == "reproduced"
    assert ids["DFH-5/128"].status == "reproduced"
    assert ids["T4-L01-C1"].status == "reproduced"
    assert ids["support-phi"].status == "differs"  # odd L: [-L-1, L], not [-L, L]
    rows = list(csv.DictReader(open(tmp_path / "clly2006_table4.csv")))
    assert {(r["L"], r["gamma"]) for r in rows} >= {("1", "0"), ("2", "1"), ("3", "2"), ("3", "3")}
    for r in rows:
        assert (tmp_path / r["certificate"]).exists()
    assert (tmp_path / "clly2006_table4.tex").read_text().count("tabular") >= 2
    # every ledger row that names a certificate follows from it (issue 14 finding 3: ends truncated toward
    # the inside, the DD certificate named beside S_L's); the core producer's DD 2-point certificate is copied
    from subdivcert.checker.claims import check_ledger
    from subdivcert.ledger import ledger_csv

    core = Path(__file__).resolve().parents[1] / "generated" / "certificates" / "core" / "dd_2_C0.json"
    (tmp_path / "certificates" / "core").mkdir(parents=True, exist_ok=True)
    (tmp_path / "certificates" / "core" / "dd_2_C0.json").write_bytes(core.read_bytes())
    (tmp_path / "claims.csv").write_text(ledger_csv(claims))
    rep = check_ledger(tmp_path / "claims.csv")
    assert rep.tied >= 15 and not rep.failures, rep.failures
