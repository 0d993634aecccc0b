"""Every figure of DFH 2005 and CLLY 2006, regenerated from the mathematics, plus the N_13 picture.

``produce(ctx)`` writes ``figures/<name>.png``, ``.svg`` and ``.pdf`` for every
figure in :data:`FIGURES`, and ``figures/figures.json``: per figure its source,
the paper's caption (copied here as data), our caption (LaTeX), and what is the
same as the paper's figure and what is new.

Modules: :mod:`.style` (fonts, colours, legends, deterministic bytes),
:mod:`.sources` (where every plotted number comes from, and what is exact and
what an estimate), :mod:`.dfh` and :mod:`.clly` (one builder per figure).

Determinism: Agg canvas without pyplot, bundled STIX fonts, fixed
``svg.hashsalt``, fixed sizes and dpi, no date/creator/software metadata and
``SOURCE_DATE_EPOCH`` pinned; two runs give byte-identical files
(``tests/test_figures.py``).
"""
from __future__ import annotations

from typing import Callable, Optional

from . import clly, dfh, style
from .sources import (CIRCLE_ANGLES, CLLY_FIG2, CLLY_FIG3_OMEGA, CLLY_TABLE3_OMEGA, CURVE_LEVEL, IRREGULAR,  # noqa: F401
                      MOVED_BY, MOVED_INDEX, PHI_LEVEL, VERY_IRREGULAR, _parse_rows, tightness, certified_ranges,
                      circle_polygon, tight_w, tight_w_estimate)

FORMATS = ("png", "svg", "pdf")

# name -> (source, the paper's caption (data, copied from the paper), builder)
FIGURES: dict[str, tuple[str, str, Callable]] = {**dfh.FIGURES, **clly.FIGURES}


def render(name: str, ctx=None) -> tuple[dict, str, dict]:
    """``({"png": bytes, "svg": bytes, "pdf": bytes}, caption, notes)`` of one figure (deterministic bytes)."""
    import matplotlib

    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; choose from {', '.join(FIGURES)}")
    with matplotlib.rc_context(style.RC):
        fig, caption, notes = FIGURES[name][2](ctx)
        files = style.render_bytes(fig)
    return files, caption, notes


def produce(ctx, names: Optional[list] = None) -> list:
    """Write ``figures/*.{png,svg,pdf}`` and ``figures/figures.json``; no ledger claims."""
    index = {}
    for name in names or list(FIGURES):
        ctx.progress(f"[figures] {name}")
        files, caption, notes = render(name, ctx)
        for fmt in FORMATS:
            ctx.write_bytes(f"figures/{name}.{fmt}", files[fmt])
        source, paper_caption, _ = FIGURES[name]
        index[name] = {"source": source, "paper_caption": paper_caption, "caption": caption,
                       "same_as_paper": notes["same"], "new": notes["new"],
                       "files": [f"figures/{name}.{fmt}" for fmt in FORMATS]}
    ctx.write_json("figures/figures.json", index)
    return []
