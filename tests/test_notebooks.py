"""The paper notebooks end with their rows of the claims ledger, and would fail
(``make test`` runs them under nbval) if the ledger had none: their last cell
asserts it.  The lookup is case-insensitive (the ledger says ``DFH2005``).

The notebooks use only public names: ``subdivcert.<module>.<name>`` with no
leading underscore (issue 12: ``figures._tightness`` was called).
"""
from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
PAPERS = {"dfh2005": "DFH2005", "clly2006": "CLLY2006"}


def _cells(name):
    nb = json.loads((NOTEBOOKS / f"{name}.ipynb").read_text())
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]


def _ledger_namespace(name, generated: Path):
    setup = next(c for c in _cells(name) if "def ledger_rows" in c)
    code = "\n".join(l for l in setup.splitlines() if not l.lstrip().startswith("%"))
    ns: dict = {}
    exec(compile(code, f"{name}.ipynb:setup", "exec"), ns)
    ns["GENERATED"] = generated
    return ns


@pytest.mark.parametrize("name", sorted(PAPERS))
def test_last_cell_prints_the_ledger_rows(name, capsys):
    last = _cells(name)[-1]
    ns = _ledger_namespace(name, ROOT / "generated")
    exec(compile(last, f"{name}.ipynb:last", "exec"), ns)
    with open(ROOT / "generated" / "claims.csv", newline="") as fh:
        expected = sum(1 for r in csv.DictReader(fh) if r["paper"] == PAPERS[name])
    assert expected > 0
    assert len(ns["rows"]) == expected
    assert f"{expected} {PAPERS[name]} rows" in capsys.readouterr().out


@pytest.mark.parametrize("name", sorted(PAPERS))
def test_last_cell_fails_on_an_empty_ledger(name, tmp_path):
    (tmp_path / "claims.csv").write_text("paper,claim_id,location,statement,published,ours,status,certificate,evidence\n")
    ns = _ledger_namespace(name, tmp_path)
    with pytest.raises(AssertionError, match="no .* rows"):
        exec(compile(_cells(name)[-1], f"{name}.ipynb:last", "exec"), ns)


@pytest.mark.parametrize("name", ["dfh2005", "clly2006", "explore_tension"])
def test_notebooks_use_public_names_only(name):
    for src in _cells(name):
        assert not re.search(r"\b(sc|figures|families|limitfn|norms|reproduction|tension|smoothness)\._\w", src), src[:200]


def test_notebooks_use_the_project_kernel():
    for p in NOTEBOOKS.glob("*.ipynb"):
        assert json.loads(p.read_text())["metadata"]["kernelspec"]["name"] == "subdivcert", p.name
