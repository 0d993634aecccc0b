"""Progress bars (tqdm, stderr) for range, holder, check and reproduce: they fire
(``--progress``), never change stdout or the outputs, and ``--quiet`` silences them.

Reference for the range used: DFH §4, the C^2 range of the tension family at
ell = 2 is (0, (sqrt(6) - 1)/80) (a fast run: a few hundred nodes).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from subdivcert.cli import main

CERT = str(Path(__file__).resolve().parents[1] / "generated" / "certificates" / "core" / "dfh_C2.json")

RUNS = [
    ["range", "dfh-tension", "--gamma", "2", "--ell", "2"],
    ["holder", "chaikin"],
    ["check", CERT],
]


def _run(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.mark.parametrize("argv", RUNS, ids=[a[0] for a in RUNS])
def test_progress_fires_and_leaves_stdout_alone(capsys, argv):
    rc0, out0, err0 = _run(capsys, argv)
    rc1, out1, err1 = _run(capsys, argv + ["--progress"])
    assert rc0 == rc1 == 0
    assert out0 == out1  # display only
    assert err0 == ""  # not a terminal: no bar by default
    assert "it/s" in err1 or "/s" in err1 or "%" in err1, err1  # tqdm's rate or percentage
    rc2, out2, err2 = _run(capsys, argv + ["--quiet"])
    # check's --quiet is also the checker's (only failures and the total on stdout)
    assert rc2 == 0 and err2 == "" and (out2 == out0 or argv[0] == "check")


def test_range_progress_reports_the_share_decided(capsys):
    rc, out, err = _run(capsys, RUNS[0] + ["--progress"])
    assert rc == 0
    assert "100.0%" in err  # the whole window decided by the end


def test_reproduce_bars_do_not_change_outputs(tmp_path, capsys):
    a, b = tmp_path / "a", tmp_path / "b"
    assert main(["reproduce", "--only", "core", "--out", str(a), "--progress"]) == 0
    err = capsys.readouterr().err
    assert "certify_task" in err and "task/s" in err
    assert main(["reproduce", "--only", "core", "--out", str(b), "--quiet"]) == 0
    assert capsys.readouterr().err == ""
    fa = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    fb = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    assert fa == fb and all((a / p).read_bytes() == (b / p).read_bytes() for p in fa)


def test_api_progress_callback_gets_fractions():
    import subdivcert as sc

    seen = []
    sc.omega_range("dfh-tension", 2, ell=2, progress=seen.append)
    assert seen and seen[-1].fraction == pytest.approx(1.0) and all(0 <= e.fraction <= 1 for e in seen)
    assert [e.fraction for e in seen] == sorted(e.fraction for e in seen)  # monotone
