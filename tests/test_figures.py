"""Figures: byte-identical regeneration, metadata stripped, lenient reading of certified ranges."""
from fractions import Fraction
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

from subdivcert import figures as FG  # noqa: E402
from subdivcert.reproduce import Context  # noqa: E402

CHEAP = ["dfh_fig2", "clly_table3"]


def _run(tmp: Path):
    ctx = Context(tmp)
    FG.produce(ctx, CHEAP)
    return {p.name: p.read_bytes() for p in sorted((tmp / "figures").iterdir())}


def test_byte_identical(tmp_path):
    a = _run(tmp_path / "a")
    b = _run(tmp_path / "b")
    assert set(a) == {f"{n}.{e}" for n in CHEAP for e in ("png", "svg")} | {"figures.json"}
    for name in a:
        assert a[name] == b[name], name


def test_no_volatile_metadata(tmp_path):
    files = _run(tmp_path)
    svg = files["dfh_fig2.svg"].decode()
    assert "<dc:date>" not in svg and "Matplotlib v" not in svg
    assert b"Software" not in files["dfh_fig2.png"]


def test_unknown_figure():
    with pytest.raises(ValueError):
        FG.render("no-such-figure")


def test_parse_ranges_lenient():
    rows = [
        {"L": "4", "gamma": "3", "lower_decimal": "0.0202561353", "upper_decimal": "0.0440425500", "published_lower": "0.02026201"},
        {"L": "1", "gamma": "1", "point": "1/4"},
        {"L": "x", "gamma": "1"},
        # the layout of clly2006_table4.csv (subdivcert.papers.clly2006)
        {"L": "4", "gamma": "2", "ell": "13", "kind": "interval", "lower": "0.0000000000001", "upper": "0.0769523274",
         "lower_exact": "", "published_lower": "0", "published_upper": "0.07693204", "diff_lower": "1e-13", "seconds": "1.2"},
        {"L": "2", "gamma": "3", "ell": "13", "kind": "point-not-inside", "lower": "1/8", "upper": "1/8"},
        {"L": "5", "gamma": "5", "ell": "13", "kind": "empty", "lower": "", "upper": ""},
    ]
    got = FG._parse_rows(rows)
    assert got[(4, 3)] == [(0.0202561353, 0.04404255)]
    assert got[(1, 1)] == [(0.25, 0.25)]
    assert got[(4, 2)] == [(1e-13, 0.0769523274)]
    assert (2, 3) not in got and (5, 5) not in got


def test_tight_w_estimate_brackets_published():
    """DFH §4: 'the global minimum of T(w) is obtained for w* ~ 0.013723' (6 decimals)."""
    w = FG.tight_w_estimate(iters=30)
    assert abs(float(w) - 0.013723) < 5e-6


def test_tightness_at_published_points():
    """DFH §4 table: T(0) = 0.093750 (= 3/32 exactly), T(1/128) = 0.022336."""
    assert FG.tightness(Fraction(0)) == Fraction(3, 32)
    assert abs(float(FG.tightness(Fraction(1, 128))) - 0.022336) < 5e-7
