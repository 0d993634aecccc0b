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


# ---------------------------------------------------------------- a small tree (finding 2, 3; issue 12 item 5)
import csv  # noqa: E402
import io  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import shutil  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

from subdivcert.certificates import write_manifest  # noqa: E402
from subdivcert.checker import main  # noqa: E402
from subdivcert.checker.claims import check_ledger  # noqa: E402
from subdivcert.ledger import COLUMNS  # noqa: E402

GEN = Path(__file__).resolve().parents[1] / "generated"
CERTS = ["core/dfh_C2.json", "core/dd_2_C0.json", "dfh2005/eq1_N1.json", "dfh2005/eq1_C2_N2.json",
         "clly2006/S1_C1.json", "clly2006/S1_C2.json", "clly2006/S2_C2.json", "dfh2005/tension_C2_l2.json"]
SLOW = ["clly2006/S2_C0.json"]  # a CLLY range certificate: tied here, re-proved by --all only in one test (~10 s)
C = "certificates/"
# rows in the form the producers write them; each follows from its certificate(s) by the rule
ROWS = [
    ("DFH2005", "N1", "||S_b^[1]|| for eq. (1)", "9/8", C + "dfh2005/eq1_N1.json"),
    ("DFH2005", "N2", "||S_b^[2]|| for eq. (1) (C^2 by Dyn-Levin Cor. 4.11)", "117/128", C + "dfh2005/eq1_C2_N2.json"),
    ("CLLY2006", "T1-range-L01", "maximal smoothness of S_1 and its omega range", "C^1 at omega = 1/4", C + "clly2006/S1_C1.json"),
    ("CLLY2006", "T2-L02", "max smoothness: DD 2-point vs S_2 (l <= 13)", "DD C^0 (l = 1), S_L C^2",
     C + "clly2006/S2_C2.json; " + C + "core/dd_2_C0.json"),
    ("DFH2005", "C2-l2", "C^2 for every w in (0, 1/48]", "proved: C^2 for w in (0, 0.0181186217847] (l = 2)",
     C + "dfh2005/tension_C2_l2.json"),
    ("CLLY2006", "T4next-L01-C2", "C^2 (next above the paper's maximum) for some omega, S_1",
     "C^2 not certified for any omega at l = 13 (point-not-inside)", C + "clly2006/S1_C2.json"),
    ("CLLY2006", "Ex1", "omega = 0 gives the L-point Deslauriers-Dubuc scheme (even L)", "exact equality of symbols for L = 2..20", ""),
]


def _ledger(rows) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for paper, cid, st, ours, cert in rows:
        w.writerow([paper, cid, "", st, "", ours, "reproduced", cert, ""])
    return buf.getvalue()


SLOW_ROWS = [
    ("CLLY2006", "T4-L02-C0", "S_2 is C^0 for omega in the printed range (l = 13)", "-0.250000000000 < omega < 0.750000000000",
     C + "clly2006/S2_C0.json"),
    ("CLLY2006", "Thm2-L02", "S_2 keeps the DD smoothness C^0 for |omega| < omega_0", "omega_0 = 0.250000000000 (certified, l = 13)",
     C + "clly2006/S2_C0.json"),
]


def _build(root: Path, rows=ROWS, certs=CERTS) -> Path:
    for rel in certs:
        (root / C / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(GEN / C / rel, root / C / rel)
    (root / "notes.json").write_text('{"not": "a certificate"}\n')
    (root / "claims.csv").write_text(_ledger(rows))
    write_manifest(root, non_certificates=["notes.json"])
    return root


@pytest.fixture
def tree(tmp_path):
    return _build(tmp_path / "gen")


def _run(argv, capsys):
    rc = main(argv)
    return rc, capsys.readouterr().out


def test_small_tree_passes(tree, capsys):
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 0, out
    assert "consistent (sha256, nothing missing or extra)" in out
    assert f"{len(ROWS)} rows: {len(ROWS) - 1} tied to their certificates, 1 name no certificate" in out
    assert "8 re-proved, 0 not re-proved, 0 unreadable, 0 tree problem(s), 0 ledger row(s) not tied" in out


def test_small_tree_with_a_clly_range_passes_and_a_forged_end_fails(tmp_path, capsys):
    tree = _build(tmp_path / "gen", ROWS + SLOW_ROWS, CERTS + SLOW)
    rc, out = _run(["--all", str(tree), "--quiet"], capsys)
    assert rc == 0, out
    rows = ROWS + [(p, c, s, o.replace("0.750000000000", "0.75000000001"), f) for p, c, s, o, f in SLOW_ROWS]
    tree = _build(tmp_path / "gen2", rows, CERTS + SLOW)
    rc, out = _run(["--all", str(tree), "--quiet"], capsys)
    assert rc == 1 and "(T4-L02-C0): says more than its certificate" in out


def _rehash(tree):
    write_manifest(tree, non_certificates=["notes.json"])


def test_renamed_certificate_fails_the_run(tree, capsys):
    p = tree / C / "core/dfh_C2.json"
    obj = json.loads(p.read_text())
    obj["scheme"]["name"] = "dd:4"
    p.write_text(json.dumps(obj, sort_keys=True, indent=1) + "\n")
    _rehash(tree)  # a consistent manifest: only the name binding can catch it
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and "FAIL" in out and "the name dd:4" in out


@pytest.mark.parametrize("content", ['{"format": "subdivcert-cert/1 ", "kind": "norm"}', '{"claim": "anything"}', "{not json",
                                     '{"format": "subdivcert-cert/1", "kind": "nonsense"}'])
@pytest.mark.parametrize("in_manifest", [True, False])
def test_forged_json_fails_the_run(tree, capsys, content, in_manifest):
    """Issue 14 finding 2: such a file was "(skipped 1 JSON files)" with exit 0."""
    (tree / C / "core" / "forged.json").write_text(content)
    if in_manifest:
        _rehash(tree)
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1
    assert "forged.json: not a valid certificate" in out
    assert ("extra file, not in" in out) != in_manifest


def test_forged_json_cannot_hide_as_a_dotfile_or_under_a_subfolder(tree, capsys):
    (tree / ".hidden.json").write_text('{"claim": "x"}')
    rc, out = _run(["--all", str(tree / C)], capsys)  # a sub-tree: the manifest of its parent applies
    assert rc == 0, out
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and ".hidden.json: extra file" in out


def test_manifest_inconsistencies_fail_the_run(tree, capsys):
    p = tree / C / "clly2006/S1_C1.json"
    obj = json.loads(p.read_text())
    obj["claim"] = obj["claim"] + " "  # still a valid certificate, but not the file the manifest hashed
    p.write_text(json.dumps(obj, sort_keys=True, indent=1) + "\n")
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and "S1_C1.json: sha256 differs" in out
    _rehash(tree)
    os.unlink(tree / C / "clly2006/S2_C2.json")
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and "S2_C2.json: listed in" in out and "but missing" in out
    assert "S2_C2.json: cannot read" in out or "not re-proved" in out or "row" in out  # its ledger row is not tied either
    _rehash(tree)
    m = json.loads((tree / "MANIFEST.json").read_text())
    m["non_certificates"].append("nowhere.json")
    (tree / "MANIFEST.json").write_text(json.dumps(m))
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and "non-certificate nowhere.json is not in the file list" in out


def test_no_manifest_every_json_must_be_a_certificate(tree, capsys):
    os.unlink(tree / "MANIFEST.json")
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 1 and "notes.json: not a valid certificate" in out and "no MANIFEST.json" in out
    os.unlink(tree / "notes.json")
    rc, out = _run(["--all", str(tree)], capsys)
    assert rc == 0, out


@pytest.mark.parametrize("row,old,new,why", [
    ("T4-L02-C0", "0.750000000000", "0.750000000001", "outside the proved set"),   # an end moved outward
    ("T4-L02-C0", "-0.250000000000", "-0.25000000001", "outside the proved set"),
    ("T4-L02-C0", "0.750000000000", "0.74999", "within one unit"),               # inside, but not the end
    ("C2-l2", "0.0181186217847]", "0.0181186217848]", "outside the proved set"),
    ("C2-l2", "(0, ", "(0.0000001, ", "within one unit"),                        # the degenerate end is 0
    ("C2-l2", "(l = 2)", "(l = 3)", "l = 2"),
    ("T1-range-L01", "C^1 at", "C^2 at", "does not prove C^2"),                  # more smoothness
    ("T1-range-L01", "omega = 1/4", "omega = 1/5", "point certificate inside at 1/5"),
    ("T2-L02", "(l = 1)", "(l = 2)", "l = "),                                   # a wrong ell
    ("T2-L02", "DD C^0", "DD C^1", "does not prove C^1"),                        # a wrong clause subject
    ("N2", "117/128", "117/129", "the norm is 117/128"),
    ("T4next-L01-C2", "C^2 not certified", "C^1 not certified", "proving nothing inside"),
    ("Thm2-L02", "0.250000000000", "0.250000000001", "not inside a component"),
])
def test_a_row_that_says_more_than_its_certificate_fails(tmp_path, capsys, row, old, new, why):
    rows = [(p, c, s, (o.replace(old, new) if c == row else o), f) for p, c, s, o, f in ROWS + SLOW_ROWS]
    assert rows != ROWS + SLOW_ROWS
    tree = _build(tmp_path / "gen", rows, CERTS + SLOW)
    rep = check_ledger(tree / "claims.csv")  # ties only (fast); --all does the same after re-proving
    assert len(rep.failures) == 1 and row in rep.failures[0] and why in rep.failures[0], rep.failures
    if row not in ("T4-L02-C0", "Thm2-L02"):  # those need the slow certificate (re-proved in the test above)
        tree = _build(tmp_path / "gen2", [r for r in rows if r[1] not in ("T4-L02-C0", "Thm2-L02")])
        rc, out = _run(["--all", str(tree)], capsys)
        assert rc == 1 and f"({row}): says more than its certificate" in out


def test_statement_subject_is_bound(tmp_path):
    rows = [(p, c, (s.replace("S_2", "S_3") if c == "T2-L02" else s), o, f) for p, c, s, o, f in ROWS]
    rep = check_ledger(_build(tmp_path / "gen", rows) / "claims.csv")
    assert len(rep.failures) == 1 and "S_3" in rep.failures[0]


def test_claims_alone_ties_without_reproving(tree, capsys):
    rc, out = _run(["--claims", str(tree / "claims.csv")], capsys)
    assert rc == 0 and "0 re-proved" in out and "tied to certificate contents only" in out


def test_row_naming_a_missing_certificate_fails(tmp_path):
    rows = ROWS + [("CLLY2006", "X", "S_9 is C^0", "C^0", C + "clly2006/S9_C0.json")]
    rep = check_ledger(_build(tmp_path / "gen", rows) / "claims.csv")
    assert len(rep.failures) == 1 and "S9_C0.json" in rep.failures[0]


def test_the_committed_ledger_ties_in_seconds():
    """The full claims.csv is tied to certificate contents without re-proving (the re-proof of the same
    files is check --all's job).  Rows that print range ends rounded to nearest instead of truncated
    toward the inside (written before issue 14) are listed as failures until generated/ is regenerated;
    this test only asserts that the tie runs, and that every failure is one the rule explains."""
    if not (GEN / "claims.csv").is_file():
        pytest.skip("no committed ledger")
    rep = check_ledger(GEN / "claims.csv")
    assert rep.rows > 200 and rep.tied > 50 and not rep.unreadable
    for f in rep.failures:
        assert "says more than its certificate" in f


# ---------------------------------------------------------------- the CI interface (issue 12 item 5)
def test_a_directory_means_all(tree, capsys):
    rc1, out1 = _run([str(tree)], capsys)
    rc2, out2 = _run(["--all", str(tree)], capsys)
    assert rc1 == rc2 == 0 and out1 == out2


def test_quiet_prints_only_failures_and_a_total(tree, capsys):
    rc, out = _run([str(tree), "--quiet"], capsys)
    assert rc == 0 and out.strip().count("\n") == 0 and out.startswith("8 re-proved")
    (tree / "forged.json").write_text("{}")
    rc, out = _run([str(tree), "--quiet"], capsys)
    lines = out.strip().splitlines()
    assert rc == 1 and all(l.startswith("FAIL") for l in lines[:-1]) and "re-proved" in lines[-1]


def test_json_summary(tree, capsys):
    rc, out = _run([str(tree), "--json"], capsys)
    rep = json.loads(out)
    assert rc == 0 and rep["schema"] == "subdivcert-check/1" and rep["totals"]["exit"] == 0
    assert len(rep["files"]) == 8 and all(f["status"] == "ok" and f["claim"] for f in rep["files"])
    assert all(1 <= i <= len(rep["hypotheses"]) for f in rep["files"] for i in f["hypotheses"])
    assert rep["trees"][0]["problems"] == [] and rep["claims"][0]["tied"] == len(ROWS) - 1


def test_hypotheses_printed_once(tree, capsys):
    rc, out = _run([str(tree)], capsys)
    assert out.count("Dyn 1992 Thm 3.4") == 1 and out.count("relies on: [1]") >= 8


def test_verbose_is_documented(capsys):
    from subdivcert.cli import main as cli_main

    assert cli_main(["check", "--help"]) == 0
    out = capsys.readouterr().out
    for opt in ("--verbose", "--quiet", "--json", "--claims", "a directory means --all DIR"):
        assert opt in out


def test_special_files_are_refused(tmp_path, capsys):
    """Issue 14 finding 8: ``check FIFO`` hung and ``check /dev/zero`` read 7.5 GB."""
    fifo = tmp_path / "fifo.json"
    os.mkfifo(fifo)
    rc, out = _run([str(fifo)], capsys)
    assert rc == 2 and "not a regular file" in out
    if os.path.exists("/dev/zero"):
        rc, out = _run(["/dev/zero"], capsys)
        assert rc == 2 and "not a regular file" in out
    d = tmp_path / "d"
    d.mkdir()
    os.mkfifo(d / "x.json")
    rc, out = _run(["--all", str(d)], capsys)
    assert rc == 1 and "not a regular file" in out
