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


def test_report_compiles_with_committed_generated(tmp_path, capsys):
    pdf = tmp_path / "build" / "report.pdf"
    rc = report.main([str(pdf), "--generated", str(GENERATED), "--proofs", str(PROOFS)])
    err = capsys.readouterr().err
    assert rc == 0, err
    _pdf_ok(pdf)
    # every generated table was \input (so it compiled)
    inputs = (pdf.parent / "tables_dfh2005.tex").read_text() + (pdf.parent / "tables_clly2006.tex").read_text() \
        + (pdf.parent / "tables_core.tex").read_text()
    for t in GENERATED.glob("*.tex"):
        if t.name.startswith(("dfh2005_", "clly2006_", "schemes")):
            assert t.name in inputs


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
