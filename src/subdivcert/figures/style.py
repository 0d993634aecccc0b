"""The look of every figure: fonts, colours, line styles, legends, and deterministic bytes.

Nothing here is mathematics.  What it fixes:

* lettering: matplotlib *mathtext* with the Computer Modern fonts that ship
  with matplotlib (the report is set in Latin Modern), so ``$\\varphi''$``,
  ``$\\omega$``, ``$w^*$``, ``$N_{13}(b_\\gamma)$`` and ``$C^\\gamma$`` are set
  as mathematics without a TeX installation (``text.usetex`` is not used: it
  would make the bytes depend on the local TeX).  The text font ``cmr10`` has
  no en dash, section sign or Unicode minus: write those inside ``$...$``
  (``tests/test_figures.py`` fails on any missing glyph);
* colours: the Okabe--Ito palette (Okabe & Ito 2008, "Color Universal
  Design"), distinguishable under the common colour-vision deficiencies, always
  paired with a line style or a hatch, so a grey-scale print still separates
  the curves;
* legends: placed outside the axes (:func:`legend_below`, :func:`legend_right`),
  never over the data;
* bytes: PNG (150 dpi), SVG and PDF with every volatile field removed -- no
  dates, no software/version strings, a fixed ``svg.hashsalt`` -- and
  ``SOURCE_DATE_EPOCH`` pinned while saving, so two runs give byte-identical
  files (``tests/test_figures.py``).
"""
from __future__ import annotations

import io
import os
from contextlib import contextmanager

# Okabe & Ito (2008): black, orange, sky blue, bluish green, vermillion, blue, reddish purple, yellow
OKABE_ITO = ("#000000", "#E69F00", "#56B4E9", "#009E73", "#D55E00", "#0072B2", "#CC79A7", "#F0E442")
# the order used for curves (yellow last: it is faint on white)
CYCLE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442")
LINESTYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 1)), (0, (8, 2)), (0, (3, 1, 1, 1, 1, 1, 1, 1)))
HATCHES = ("////", "\\\\\\\\", "xxx", "...", "|||", "---", "++", "oo", "**", "OO")
POLYGON = "0.55"  # control polygons: mid grey, thin

DPI = 150
RC = {
    "font.family": "serif",
    "font.serif": ["cmr10"],
    "mathtext.fontset": "cm",
    "font.size": 9,
    "axes.titlesize": 9,
    "axes.labelsize": 9,
    "legend.fontsize": 8,
    "xtick.labelsize": 8,
    "ytick.labelsize": 8,
    "axes.formatter.use_mathtext": True,
    "axes.unicode_minus": True,
    "axes.grid": True,
    "grid.alpha": 0.25,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.2,
    "legend.frameon": False,
    "svg.hashsalt": "subdivcert",
    "svg.fonttype": "path",
    "pdf.fonttype": 42,
    "pdf.compression": 6,
    "hatch.linewidth": 0.6,
}
SOURCE_DATE_EPOCH = "0"  # pinned while saving (matplotlib reads it for dates; with the metadata below none is written)


def color(i: int) -> str:
    return CYCLE[i % len(CYCLE)]


def linestyle(i: int):
    return LINESTYLES[i % len(LINESTYLES)]


def new_figure(w: float = 6.4, h: float = 4.0, nrows: int = 1, ncols: int = 1, **kw):
    """``(fig, axes)`` on a bare Agg canvas (no pyplot state), ``axes`` always 2-D."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=DPI, layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    return fig, axes


def legend_below(fig_or_ax, handles=None, labels=None, ncol: int = 2, **kw):
    """A legend under the axes (or under the whole figure), outside the data."""
    from matplotlib.figure import Figure

    if handles is None:
        src = fig_or_ax.axes[0] if isinstance(fig_or_ax, Figure) else fig_or_ax
        handles, labels = src.get_legend_handles_labels()
    if isinstance(fig_or_ax, Figure):
        return fig_or_ax.legend(handles, labels, loc="outside lower center", ncol=ncol, **kw)
    return fig_or_ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=ncol, **kw)


def legend_right(ax, handles=None, labels=None, **kw):
    """A legend to the right of the axes, outside the data."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, **kw)


@contextmanager
def _pinned_epoch():
    """``SOURCE_DATE_EPOCH`` pinned, and fontTools' complaint about the BaKoMa fonts'
    own (pre-1970) ``head`` timestamps silenced: it is about the font file, not our output."""
    import logging

    old = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = SOURCE_DATE_EPOCH
    head_log = logging.getLogger("fontTools.ttLib.tables._h_e_a_d")
    old_level = head_log.level
    head_log.setLevel(logging.ERROR)
    try:
        yield
    finally:
        head_log.setLevel(old_level)
        if old is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = old


PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}
SVG_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}
PNG_METADATA = {"Software": None}


def render_bytes(fig) -> dict[str, bytes]:
    """``{"png": ..., "svg": ..., "pdf": ...}``: the same figure in three formats, deterministic."""
    out = {}
    with _pinned_epoch():
        for fmt, meta in (("png", PNG_METADATA), ("svg", SVG_METADATA), ("pdf", PDF_METADATA)):
            buf = io.BytesIO()
            kw = {"dpi": DPI} if fmt == "png" else {}
            fig.savefig(buf, format=fmt, metadata=meta, **kw)
            out[fmt] = buf.getvalue()
    return out
