"""The verification report compiles (``make report``), with every generated table
``\\input`` (so every generated ``.tex`` is shown to compile), with an empty
``generated/``, and with hostile ledger text; a LaTeX error is reported as its
first error line with a non-zero exit.

Skipped only when ``pdflatex`` is absent AND ``CI`` is unset; under CI a missing
toolchain fails (``.ci/run`` installs it).
"""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from subdivcert import report
from subdivcert.typeset import specs
from subdivcert.certificates import csv_text
from subdivcert.ledger import COLUMNS

ROOT = Path(__file__).resolve().parents[1]
PROOFS = ROOT / "proofs"
GENERATED = ROOT / "generated"

pytestmark = pytest.mark.slow


@pytest.fixture(autouse=True)
def _need_pdflatex():
    if shutil.which("pdflatex") is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is missing under CI: .ci/run must install texlive-latex-recommended/-extra")
        pytest.skip("pdflatex not installed (install texlive-latex-recommended texlive-latex-extra "
                    "texlive-fonts-recommended lmodern, as .ci/run does)")


def _pdf_ok(p: Path):
    assert p.exists() and p.read_bytes()[:5] == b"%PDF-"


@pytest.fixture(scope="module")
def committed_build(tmp_path_factory):
    """The report built once from the committed generated/ (two pdflatex passes)."""
    pdf = tmp_path_factory.mktemp("build") / "report.pdf"
    rc = report.main([str(pdf), "--generated", str(GENERATED), "--proofs", str(PROOFS)])
    return rc, pdf


def test_report_compiles_with_committed_generated(committed_build):
    rc, pdf = committed_build
    assert rc == 0
    _pdf_ok(pdf)
    # every CSV's LaTeX twin was \input (so it compiled), in the main text or the appendix
    inputs = "".join((pdf.parent / f).read_text() for f in ("tables_dfh2005.tex", "tables_clly2006.tex", "tables_core.tex",
                                                             "tables_regularity.tex", "appendix_tables.tex"))
    for c in GENERATED.glob("*.csv"):
        if c.stem in specs.NOT_TWINNED:
            continue
        assert f"twins/{c.stem}.tex" in inputs, c.name


def test_every_generated_csv_has_a_latex_twin():
    """Each CSV in generated/ has a twin spec (claims.csv is printed as the ledgers), and its twin renders."""
    for c in sorted(GENERATED.glob("*.csv")):
        if c.stem in specs.NOT_TWINNED:
            continue
        assert c.stem in specs.TWINS, f"{c.name} has no LaTeX twin: add one to subdivcert.typeset.specs.TWINS"
        files = specs.twin_files(c.stem, c.read_text())
        assert f"{c.stem}.tex" in files


def test_committed_twins_are_current():
    """generated/<stem>.tex is what the spec makes of generated/<stem>.csv (fails until `make reproduce-tables`
    has rewritten the twins after a change of subdivcert.typeset)."""
    stale = [c.stem for c in sorted(GENERATED.glob("*.csv")) if c.stem in specs.TWINS
             and any(not (GENERATED / n).exists() or (GENERATED / n).read_text() != t
                     for n, t in specs.twin_files(c.stem, c.read_text()).items())]
    assert not stale, f"stale LaTeX twins in generated/ (run make reproduce-tables): {stale}"


def test_zero_overfull_boxes(committed_build):
    """No line of the report sticks out into the margin: every ``Overfull \\hbox`` of the log is <= 1 pt."""
    rc, pdf = committed_build
    assert rc == 0
    log = (pdf.parent / "report.log").read_text(errors="replace")
    bad = report.overfull_boxes(log, tolerance_pt=1.0)
    assert not bad, f"{len(bad)} overfull boxes wider than 1 pt, e.g. {bad[:5]}"


def test_pdf_metadata_and_links(committed_build):
    """hyperref metadata (title, author) and the claim <-> certificate cross-links."""
    rc, pdf = committed_build
    data = pdf.read_bytes()
    assert _info(data, "Title").startswith("subdivcert: a verification report") and _info(data, "Author").startswith("subdivcert")
    claims = (pdf.parent / "claims.tex").read_text()
    certs = (pdf.parent / "certificates.tex").read_text()
    assert r"\hyperlink{cert:" in claims and r"\hypertarget{ledger:" in claims
    assert r"\hypertarget{cert:" in certs and r"\hyperlink{ledger:" in certs


def _info(pdf: bytes, key: str) -> str:
    """A string entry of the PDF's Info dictionary (literal string, octal escapes decoded)."""
    import re

    m = re.search(rb"/" + key.encode() + rb"\s*\(((?:\\.|[^\\)])*)\)", pdf)
    assert m, f"no /{key} in the PDF"
    raw = re.sub(rb"\\([0-7]{3})", lambda g: bytes([int(g.group(1), 8)]), m.group(1))
    return re.sub(rb"\\(.)", rb"\1", raw).decode("latin-1")


def test_overfull_boxes_parses_the_log():
    log = ("(/x/report.tex (/x/twins/t.tex\nOverfull \\hbox (53.54106pt too wide) in paragraph at lines 185--185\n)"
           "\nOverfull \\hbox (0.5pt too wide) in alignment at lines 3--4\n)")
    assert report.overfull_boxes(log, 1.0) == [(53.54106, "t.tex: in paragraph at lines 185--185")]
    assert len(report.overfull_boxes(log)) == 2


def _build_from(tmp_path, capsys, files: dict[str, str]):
    """Build the report (one pdflatex pass) from a fresh generated/ holding ``files``."""
    gen = tmp_path / "gen"
    gen.mkdir()
    for name, text in files.items():
        (gen / name).write_text(text)
    pdf = tmp_path / "b" / "report.pdf"
    rc = report.main([str(pdf), "--generated", str(gen), "--proofs", str(PROOFS), "--runs", "1"])
    return rc, capsys.readouterr().err, pdf


def test_report_compiles_without_generated(tmp_path, capsys):
    rc, err, pdf = _build_from(tmp_path, capsys, {})
    assert rc == 0, err
    _pdf_ok(pdf)


def test_hostile_ledger_text_compiles(tmp_path, capsys):
    nasty = r"50% of $x_1$ & #2 {a} \alpha ~ ^ γ ≤ ω ∈ ‖b‖ ∞ — “q” – ☃ é"
    rows = [["DFH2005", "N2", "§3, proof", nasty, "117/128", nasty, "reproduced", "certificates/x_y.json", nasty],
            ["CLLY2006", "t4-L20-C9", "Table 4", "an interval", "[.00000025, .00000031]", "(2.5e-7, 3.1e-7)", "differs", "", "N_13 = 1.0001"],
            ["DFH2005", "weird id {x}", "§4", "unsafe id is only listed", "", "", "unverifiable", "", "why"],
            ["core", "named-schemes", "generated/schemes.csv", "a paper without a section of its own", "", "", "reproduced", "", ""]]
    rc, err, pdf = _build_from(tmp_path, capsys, {"claims.csv": csv_text(COLUMNS, rows)})
    assert rc == 0, err
    _pdf_ok(pdf)
    claims = (pdf.parent / "claims.tex").read_text()
    assert r"\section{Other ledger rows}" in claims and "claimledger@core" in claims
    assert "claim@dfh2005@N2@status" in claims


def test_generated_table_with_unicode_compiles(tmp_path, capsys):
    table = "\\begin{tabular}{ll}\nγ ≤ ω & ☃ \\\\\n\\end{tabular}\n"  # ☃ is unknown: shown as [U+2603]
    rc, err, pdf = _build_from(tmp_path, capsys, {"clly2006_unicode.tex": table})
    assert rc == 0, err
    assert "U+2603" in err  # the warning names the unknown character
    _pdf_ok(pdf)


def test_latex_error_is_reported(tmp_path, capsys):
    broken = "\\begin{tabular}{ll}\n\\undefinedmacro & x \\\\\n\\end{tabular}\n"
    rc, err, _ = _build_from(tmp_path, capsys, {"dfh2005_broken.tex": broken})
    assert rc != 0
    lines = [l for l in err.splitlines() if l.strip()]
    assert len(lines) == 1 and "Undefined control sequence" in lines[0]


def test_tex_text_escapes_specials():
    s = report.tex_text(r"a_b $c$ 50% #1 {x} \y γ")
    for bad in ("$c$", " % ", "{x}"):
        assert bad not in s
    assert r"\_" in s and r"\$" in s and r"\%" in s and r"\#" in s and r"\textbackslash{}" in s
    assert r"\ensuremath{\gamma}" in s


def test_report_pdf_is_byte_identical_across_builds(tmp_path, capsys):
    """Same inputs, same bytes: no date, trailer id or build path in the PDF (one pass each)."""
    pdfs = []
    for d in ("one", "two"):
        pdf = tmp_path / d / "report.pdf"
        assert report.main([str(pdf), "--generated", str(GENERATED), "--proofs", str(PROOFS), "--runs", "1"]) == 0
        pdfs.append(pdf.read_bytes())
    assert pdfs[0] == pdfs[1]
