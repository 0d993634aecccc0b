"""check --claims on Hölder rows (issue 14 finding 3, extended to the regularity ledger): the row's
`exactly E` / `[A, B]` must follow from the named polytope / spectral / holder certificates.

Reference: DFH 2005 eq. (1) (= dfh2n:2): alpha = 2 - log2(9/16) exactly (DFH §3; the two-vertex
invariant polytope and the eigenvalue 9/16 of T_0, subdivcert.regularity)."""
import csv
import json

import pytest

from subdivcert.checker.claims import check_ledger
from subdivcert.families import dfh_four_point
from subdivcert.regularity.holder import certificates, holder_bounds

HEADER = ["paper", "claim_id", "location", "statement", "published", "ours", "status", "certificate", "evidence"]


@pytest.fixture(scope="module")
def certs(tmp_path_factory):
    root = tmp_path_factory.mktemp("ledger")
    res = holder_bounds(dfh_four_point())
    out = certificates(res)
    (root / "certificates").mkdir()
    for kind, rec in out.items():
        (root / "certificates" / f"dfh_{kind}.json").write_text(json.dumps(rec))
    return root, res


def _ledger(root, ours, cert="certificates/dfh_holder.json"):
    p = root / "claims.csv"
    with p.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(HEADER)
        w.writerow(["REGULARITY", "x", "here", "Hölder exponent of the dfh scheme", "2.67", ours, "improved", cert, ""])
    return check_ledger(p)


def test_exact_row_ties(certs):
    root, res = certs
    assert res.exact == "2 - log2(9/16)"
    rep = _ledger(root, "exactly 2 - log2(9/16)")
    assert rep.tied == 1 and not rep.failures


def test_bracket_row_ties_and_says_no_more(certs):
    root, res = certs
    from subdivcert.certificates import fmt_decimal

    lo, hi = res.lower.value, res.upper.value
    good = f"[{fmt_decimal(lo, 10, 'down')}, {fmt_decimal(hi, 10, 'up')}]"
    assert not _ledger(root, good).failures
    # a lower end above the proved lower bound, an upper end below the proved upper bound, a wrong closed form
    for bad in (f"[{fmt_decimal(hi, 10, 'up')}, {fmt_decimal(hi, 10, 'up')}]", f"[{fmt_decimal(lo, 10, 'down')}, {fmt_decimal(lo, 10, 'down')}]",
                "exactly 2 - log2(9/17)", "exactly 3", "[2.83, 2.84] and 7"):
        assert _ledger(root, bad).failures, bad
    # an upper bound alone cannot tie a two-sided bracket
    assert _ledger(root, good, cert="certificates/dfh_spectral.json").failures
