"""Figures: byte-identical regeneration (PNG, SVG and PDF), metadata stripped, math lettering and
labelled axes on every panel, legends off the data, lenient reading of certified ranges."""
import json
import warnings
from fractions import Fraction
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

from subdivcert import figures as FG  # noqa: E402
from subdivcert.figures import style  # noqa: E402
from subdivcert.reproduce import Context  # noqa: E402

CHEAP = ["dfh_fig2", "clly_table3"]


def _run(tmp: Path, names=CHEAP):
    ctx = Context(tmp)
    FG.produce(ctx, names)
    return {p.name: p.read_bytes() for p in sorted((tmp / "figures").iterdir())}


def test_byte_identical(tmp_path):
    """Two runs give byte-identical PNG, SVG and PDF files (and index)."""
    a = _run(tmp_path / "a")
    b = _run(tmp_path / "b")
    assert set(a) == {f"{n}.{e}" for n in CHEAP for e in ("png", "svg", "pdf")} | {"figures.json"}
    for name in a:
        assert a[name] == b[name], name


def test_pdf_byte_identical_across_epochs(tmp_path, monkeypatch):
    """The PDF does not depend on the clock or on a caller's SOURCE_DATE_EPOCH."""
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1234567890")
    a, _, _ = FG.render("dfh_fig2")
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    b, _, _ = FG.render("dfh_fig2")
    assert a["pdf"] == b["pdf"] and a["pdf"].startswith(b"%PDF-")


def test_no_volatile_metadata(tmp_path):
    files = _run(tmp_path)
    svg = files["dfh_fig2.svg"].decode()
    assert "<dc:date>" not in svg and "Matplotlib v" not in svg
    assert b"Software" not in files["dfh_fig2.png"]
    pdf = files["dfh_fig2.pdf"]
    for key in (b"/CreationDate", b"/ModDate", b"/Producer", b"/Creator", b"Matplotlib"):
        assert key not in pdf, key


def test_index_says_same_and_new(tmp_path):
    _run(tmp_path)
    idx = json.loads((tmp_path / "figures" / "figures.json").read_text())
    assert set(idx) == set(CHEAP)
    for name, e in idx.items():
        assert e["same_as_paper"] and e["new"], name
        assert e["paper_caption"], name  # both are paper figures
        assert e["files"] == [f"figures/{name}.{f}" for f in ("png", "svg", "pdf")]


GENERATED = Path(__file__).resolve().parents[1] / "generated"


def _built(name):
    """Build one figure from the committed generated/ (w*, certified ranges), drawn once:
    a missing glyph (e.g. an en dash in cmr10) is a UserWarning, made an error here."""
    import matplotlib

    with matplotlib.rc_context(style.RC), warnings.catch_warnings():
        warnings.simplefilter("error")
        fig, caption, notes = FG.FIGURES[name][2](Context(GENERATED))
        style.render_bytes(fig)
    return fig


def _check_panels(name):
    fig = _built(name)
    for ax in fig.axes:
        assert ax.get_xlabel() and ax.get_ylabel(), (name, ax.get_title())
        for text in (ax.get_xlabel(), ax.get_ylabel(), ax.get_title()):
            assert "phi" not in text.replace(r"\varphi", "") and "omega" not in text.replace(r"\omega", ""), text
            assert "C^" not in text.replace("$C^", ""), text  # C^gamma only in mathtext


@pytest.mark.parametrize("name", CHEAP)
def test_every_panel_labelled_in_mathtext(name):
    """Axis labels on every panel, and the lettering uses mathtext, not ASCII 'phi' / 'omega'."""
    _check_panels(name)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(set(FG.FIGURES) - set(CHEAP)))
def test_every_panel_labelled_in_mathtext_all(name):
    _check_panels(name)


def test_legend_outside_the_data():
    """A legend placed by style.legend_below / legend_right does not overlap the axes it describes."""
    import matplotlib

    with matplotlib.rc_context(style.RC):
        fig, ax = style.new_figure(4, 3)
        a = ax[0, 0]
        a.plot([0, 1], [0, 1], label="a curve")
        a.set_xlabel("x")
        leg = style.legend_right(a)
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        r = FigureCanvasAgg(fig).get_renderer()
        fig.draw(r)
        assert not leg.get_window_extent(r).overlaps(a.get_window_extent(r))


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
