"""Every figure of DFH 2005 and CLLY 2006, regenerated from the mathematics, plus the N_13 picture.

``produce(ctx)`` writes ``figures/<name>.png`` and ``figures/<name>.svg`` for
every figure in :data:`FIGURES`, and ``figures/figures.json`` (captions, what
each figure shows, which numbers are exact and which are estimates).

What is exact and what is an estimate
    * phi, phi', phi'' are exact rationals at the dyadic points of the plotted
      grid (:func:`subdivcert.limitfn.derivative_exact`, after certifying
      ``C^k``); the plot joins them by straight lines (float, for the eye).
    * limit curves are ``sum_i P_i phi(x - i)`` at dyadic ``x`` with exact phi
      values rounded once to float (an estimate for plotting, rounding only).
    * curvature of C^2 curves from exact derivative values (float formula);
      for the C^1 schemes (Chaikin, DGL) the three-point curvature of a fine
      sample, labelled "discrete estimate".
    * ``N_13`` curves use :func:`subdivcert.norms.norm_float` — an ESTIMATE,
      labelled; the shaded C^gamma intervals come from the certified ranges
      (``clly2006_table4.csv`` written by the CLLY producer, or
      :func:`subdivcert.tension.certify_range`), never from the curve.
    * the tight DFH scheme uses the exact algebraic w* that
      :mod:`subdivcert.papers.dfh2005` writes to ``dfh2005_wstar.json`` (plotted
      at a 12-digit rational, said in the label); without it a float argmin of
      ``T(w)`` (exact ``T`` at rational ``w``, golden section), labelled an
      ESTIMATE.

Determinism: Agg canvas without pyplot, DejaVu Sans, fixed ``svg.hashsalt``,
fixed sizes and dpi, and no date/creator/software metadata; two runs give
byte-identical files (``tests/test_figures.py``).
"""
from __future__ import annotations

import csv
import io
import math
from fractions import Fraction
from typing import Callable, Optional

import numpy as np

from . import families as F
from . import limitfn as LF
from . import norms
from .smoothness import certify

RC = {
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "svg.hashsalt": "subdivcert",
    "svg.fonttype": "path",
    "axes.grid": True,
    "grid.alpha": 0.3,
    "lines.linewidth": 1.2,
    "legend.fontsize": 7,
    "axes.titlesize": 9,
}
DPI = 110
PHI_LEVEL = 7
CURVE_LEVEL = 6

# ------------------------------------------------------------------ control polygons (our own)
# Fig. 4 / 5: eight points ON the unit circle at irregular angles (degrees), so the
# interpolating circle is the unit circle (curvature 1).
CIRCLE_ANGLES = (0, 40, 95, 135, 180, 228, 270, 318)
# Fig. 6 / 7: an irregular closed polygon.
IRREGULAR = ((0.0, 0.0), (2.0, -0.4), (3.0, 0.8), (2.4, 2.0), (3.6, 3.0), (1.6, 3.4), (0.8, 2.0), (-0.6, 2.6), (-1.0, 1.0))
# CLLY Fig. 3: very irregular spacing (near-coincident points next to long edges).
VERY_IRREGULAR = ((0.0, 0.0), (0.15, 0.05), (3.0, 0.0), (3.1, 0.3), (3.0, 2.5), (2.85, 2.55), (0.3, 2.6), (0.0, 2.4), (-0.1, 1.2))
MOVED_INDEX = 0  # Fig. 7: the bottom-left point of IRREGULAR, moved to the right
MOVED_BY = (0.8, 0.0)

CLLY_FIG2 = {3: ("-7/1000", "0", "2/100", "4/100", "6/100"), 4: ("-2/100", "0", "2/100", "4/100", "6/100")}
CLLY_FIG3_OMEGA = "3/100"
CLLY_TABLE3_OMEGA = "3/100"


def circle_polygon():
    return np.array([(math.cos(math.radians(a)), math.sin(math.radians(a))) for a in CIRCLE_ANGLES])


# ------------------------------------------------------------------ plumbing
def _figure(w=6.4, h=4.0, nrows=1, ncols=1, **kw):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w, h), dpi=DPI)
    axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    return fig, axes


def _render(fig) -> tuple[bytes, bytes]:
    png, svg = io.BytesIO(), io.BytesIO()
    fig.savefig(png, format="png", dpi=DPI, metadata={"Software": None})
    fig.savefig(svg, format="svg", metadata={"Date": None, "Creator": None, "Format": None, "Type": None})
    return png.getvalue(), svg.getvalue()


def _frac(s) -> Fraction:
    return Fraction(s)


def _lbl(q: Fraction) -> str:
    return f"{float(q):g}"


def _certified_phi(scheme, k: int, level: int = PHI_LEVEL):
    """(x, values, note): exact phi^(k) on the grid if C^k is certified, else the formal values, noted."""
    try:
        g = LF.derivative_exact(scheme, k, level, check=True)
        return g.x_float(), g.floats(), ""
    except LF.LimitError:
        g = LF.derivative_exact(scheme, k, level, check=False)
        return g.x_float(), g.floats(), f" (C^{k} not certified)"


# ------------------------------------------------------------------ tight DFH scheme
def tightness(w: Fraction) -> Fraction:
    """DFH §4: T(w) = (phi_w(-1/2) - 1)^2 + 2 sum_{i=1..3} phi_w(i - 1/2)^2, exact at rational w."""
    g = LF.values_exact(F.dfh_tension().at(w), 1)
    return (g.at(Fraction(-1, 2)) - 1) ** 2 + 2 * sum(g.at(Fraction(2 * i - 1, 2)) ** 2 for i in range(1, 4))


def tight_w_estimate(lo: float = 0.005, hi: float = 0.02, iters: int = 40) -> Fraction:
    """ESTIMATE of DFH's w* = argmin T(w): golden section on rationals with denominator 10^9."""
    q = lambda x: Fraction(round(x * 10 ** 9), 10 ** 9)
    r = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - r * (b - a), a + r * (b - a)
    fc, fd = tightness(q(c)), tightness(q(d))
    for _ in range(iters):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - r * (b - a)
            fc = tightness(q(c))
        else:
            a, c, fc = c, d, fd
            d = a + r * (b - a)
            fd = tightness(q(d))
    return q((a + b) / 2)


_TIGHT_CACHE: dict = {}


def tight_w(ctx=None) -> tuple[Fraction, str]:
    """``(rational w used for plotting, label)`` for DFH's tight scheme.

    Sources, in order: ``dfh2005_wstar.json`` in ``ctx.out_dir`` (the exact
    algebraic w* of :mod:`subdivcert.papers.dfh2005`, which runs before this
    producer); ``papers.dfh2005.tight_w()`` if such a function exists; else
    :func:`tight_w_estimate`, labelled an ESTIMATE.  An algebraic w* is
    plotted at the rational with denominator 10^12 nearest to its isolating
    interval (the plot cannot use an irrational mask), and says so.
    """
    import json

    key = str(getattr(ctx, "out_dir", None))
    if key in _TIGHT_CACHE:
        return _TIGHT_CACHE[key]
    iso = None
    p = ctx.out_dir / "dfh2005_wstar.json" if ctx is not None else None
    if p is not None and p.exists():
        try:
            iso = tuple(Fraction(v) for v in json.loads(p.read_text())["isolating"])
        except (KeyError, ValueError, TypeError):
            iso = None
    if iso is None:
        try:
            from .papers import dfh2005  # type: ignore

            fn = getattr(dfh2005, "tight_w", None)
            res = fn() if callable(fn) else None
            cand = getattr(res, "isolating", res)
            if isinstance(cand, tuple) and len(cand) == 2:
                iso = tuple(Fraction(str(v)) if not isinstance(v, Fraction) else v for v in cand)
        except Exception:  # the paper module is optional here
            iso = None
    if iso is not None:
        lo, hi = iso
        mid = (lo + hi) / 2
        w = Fraction(round(mid * 10 ** 12), 10 ** 12)
        out = (w, f"w* = {float(mid):.10f}... (exact root, plotted at a 12-digit rational)")
    else:
        w = tight_w_estimate()
        out = (w, f"w* ~ {float(w):.6f} (ESTIMATE: float argmin of T)")
    _TIGHT_CACHE[key] = out
    return out


# ------------------------------------------------------------------ certified ranges
def _parse_rows(rows) -> dict:
    """{(L, gamma): [(lo, hi), ...]} from a CSV of certified ranges, read leniently."""
    out: dict = {}

    def pick(row, names):
        for k in row:
            if k is not None and k.strip().lower() in names and row[k] not in (None, ""):
                return row[k]
        return None

    for row in rows:
        Lv = pick(row, {"l", "L".lower()})
        gv = pick(row, {"gamma", "smoothness", "c", "k"})
        if Lv is None or gv is None:
            continue
        kind = (row.get("kind") or "").strip().lower()
        if kind and kind not in ("interval", "range", "point"):
            continue  # empty, point-not-inside, ...: nothing certified
        try:
            L = int(Lv)
            g = int(str(gv).replace("C^", "").replace("C", ""))
        except ValueError:
            continue
        lo = hi = None
        for k, v in row.items():
            if k is None or v in (None, ""):
                continue
            kl = k.lower()
            try:
                fv = float(Fraction(v.strip()))
            except (ValueError, ZeroDivisionError):
                continue
            if "pub" in kl or "paper" in kl:
                continue
            if ("low" in kl or kl.endswith("lo") or "_lo" in kl or "left" in kl) and lo is None:
                lo = fv
            elif ("up" in kl or kl.endswith("hi") or "_hi" in kl or "right" in kl) and hi is None:
                hi = fv
        if lo is None and hi is None:
            pv = pick(row, {"point", "omega", "value"})
            if pv:
                try:
                    lo = hi = float(Fraction(pv))
                except ValueError:
                    pass
        if lo is not None and hi is not None:
            out.setdefault((L, g), []).append((lo, hi))
    return out


def certified_ranges(ctx, L: int, gammas, use_engine: bool = True) -> tuple[dict, str]:
    """``({gamma: [(lo, hi), ...]}, source)`` of certified C^gamma omega-ranges of S_L.

    Sources, in order: ``clly2006_table4.csv`` in ``ctx.out_dir``; the tension
    engine; none (empty dict, source ``"band not available"``).
    """
    p = ctx.out_dir / "clly2006_table4.csv" if ctx is not None else None
    if p is not None and p.exists():
        with open(p, newline="") as fh:
            parsed = _parse_rows(csv.DictReader(fh))
        got = {g: parsed[(L, g)] for g in gammas if (L, g) in parsed}
        if got:
            return got, "certified (clly2006_table4.csv)"
    if use_engine:
        try:
            from . import tension  # type: ignore
        except ImportError:
            tension = None
        if tension is not None and hasattr(tension, "certify_range"):
            got = {}
            for g in gammas:
                try:
                    res = tension.certify_range(F.clly(L), g, 13)
                except Exception:
                    continue
                iv = []
                for comp in getattr(res, "components", []) or []:
                    iv.append((float(comp.lower.t_in), float(comp.upper.t_in)))
                for pt in getattr(res, "points", []) or []:
                    iv.append((float(pt), float(pt)))
                if iv:
                    got[g] = iv
            if got:
                return got, "certified (subdivcert.tension.certify_range, l = 13)"
    return {}, "band not available"


# ------------------------------------------------------------------ figure builders
def _phi_panel(axes_col, scheme, title):
    for k, ax in enumerate(axes_col):
        x, y, note = _certified_phi(scheme, k)
        ax.plot(x, y, color="C0")
        ax.set_title(f"{title}: " + ("phi" if k == 0 else "phi" + "'" * k) + note)
        ax.axhline(0, color="k", lw=0.5)


def fig_dfh1(ctx):
    w, wlabel = tight_w(ctx)
    fig, ax = _figure(8.0, 7.0, 3, 2)
    _phi_panel(ax[:, 0], F.dfh_four_point(), "new four-point")
    _phi_panel(ax[:, 1], F.dfh_tension().at(w), "tight")
    fig.suptitle(f"DFH Fig. 1: new four-point (eq. 1) and tight scheme, {wlabel}", fontsize=9)
    fig.tight_layout()
    return fig, f"DFH Fig. 1: phi, phi', phi'' of the new four-point scheme (eq. 1) and of the tight scheme (eq. 6 at {wlabel}); exact values at the points m/2^{PHI_LEVEL}."


def _fig_dfh_2n(n, fignum):
    def build(ctx):
        fig, ax = _figure(5.0, 7.0, 3, 1)
        _phi_panel(ax[:, 0], F.dfh_2n_point(n), f"DFH {2 * n}-point")
        fig.suptitle(f"DFH Fig. {fignum}: the {2 * n}-point scheme", fontsize=9)
        fig.tight_layout()
        return fig, f"DFH Fig. {fignum}: phi, phi', phi'' of the DFH {2 * n}-point scheme (dfh_2n_point({n})); exact values at m/2^{PHI_LEVEL}."

    return build


def _four_schemes(ctx):
    w, wlabel = tight_w(ctx)
    return [
        ("Chaikin", F.chaikin(), ":"),
        ("classical 4-point (DGL w=1/16)", F.dgl_four_point().at(Fraction(1, 16)), "--"),
        ("new four-point (DFH eq. 1)", F.dfh_four_point(), "-"),
        ("tight four-point", F.dfh_tension().at(w), "-."),
    ], wlabel


def _curves_figure(ctx, P, title, caption):
    schemes, wlabel = _four_schemes(ctx)
    fig, ax = _figure(6.0, 6.0)
    a = ax[0, 0]
    Pc = np.vstack([P, P[:1]])
    a.plot(Pc[:, 0], Pc[:, 1], "o-", color="0.6", lw=0.8, ms=4, label="control polygon")
    for i, (name, s, ls) in enumerate(schemes):
        _, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
        c = np.vstack([c, c[:1]])
        a.plot(c[:, 0], c[:, 1], ls, color=f"C{i}", label=name)
    a.set_aspect("equal")
    a.legend(loc="best")
    a.set_title(f"{title}\n(tight: {wlabel})")
    fig.tight_layout()
    return fig, caption


def fig_dfh4(ctx):
    return _curves_figure(ctx, circle_polygon(), "DFH Fig. 4: closed polygon on a circle",
                          "DFH Fig. 4: limit curves of Chaikin, DGL w = 1/16, the new and the tight four-point schemes from eight points on the unit circle at irregular angles (our polygon).")


def fig_dfh6(ctx):
    return _curves_figure(ctx, np.array(IRREGULAR), "DFH Fig. 6: irregular polygon",
                          "DFH Fig. 6: the same four schemes on an irregular closed polygon (our polygon).")


def fig_dfh5(ctx):
    schemes, wlabel = _four_schemes(ctx)
    P = circle_polygon()
    fig, ax = _figure(6.4, 4.0)
    a = ax[0, 0]
    for i, (name, s, ls) in enumerate(schemes):
        try:
            x, k = LF.curvature(s, P, CURVE_LEVEL, closed=True, check=True)
            lab = name + " (exact phi', phi'')"
        except LF.LimitError:  # only C^1: discrete curvature of the sample
            x, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
            k = LF.discrete_curvature(c)
            lab = name + " (discrete estimate, C^1 only)"
        a.plot(x, k, ls, color=f"C{i}", label=lab)
    a.axhline(1.0, color="k", ls="--", lw=1.0, label="interpolating circle (curvature 1)")
    a.set_xlabel("parameter x of c(x) = sum_i P_i phi(x - i)")
    a.set_ylabel("curvature")
    a.set_ylim(0.0, 2.5)
    a.legend(loc="upper right")
    a.set_title(f"DFH Fig. 5: curvature of the Fig. 4 curves\n(tight: {wlabel})")
    fig.tight_layout()
    return fig, "DFH Fig. 5: curvature of the Fig. 4 curves against the curvature 1 of the interpolating circle (dashed). C^2 schemes: exact derivative values; C^1 schemes: three-point curvature of the level-6 sample (an estimate that need not converge)."


def fig_dfh7(ctx):
    w, wlabel = tight_w(ctx)
    P = np.array(IRREGULAR)
    Q = P.copy()
    Q[MOVED_INDEX] += MOVED_BY
    fig, ax = _figure(8.0, 4.2, 1, 2)
    for a, (name, s) in zip(ax[0], [("new four-point", F.dfh_four_point()), ("tight four-point", F.dfh_tension().at(w))]):
        for pts, ls, lab in ((P, "-", "original"), (Q, "--", f"point {MOVED_INDEX} moved")):
            Pc = np.vstack([pts, pts[:1]])
            a.plot(Pc[:, 0], Pc[:, 1], "o" + ls, color="0.7", lw=0.6, ms=3)
            _, c = LF.limit_curve(s, pts, CURVE_LEVEL, closed=True, check=False)
            c = np.vstack([c, c[:1]])
            a.plot(c[:, 0], c[:, 1], ls, color="C0" if ls == "-" else "C3", label=lab)
        a.set_aspect("equal")
        a.set_title(name)
        a.legend(loc="best")
    assert F.dfh_four_point().support == (-4, 3)
    fig.suptitle(f"DFH Fig. 7: locality, point {MOVED_INDEX} moved (phi supported on [-4, 3]: only x in ({MOVED_INDEX - 4}, {MOVED_INDEX + 3}) mod n changes)\ntight: {wlabel}", fontsize=8)
    fig.tight_layout()
    return fig, "DFH Fig. 7: locality of the basic functions: one control point moved to the right (dashed); only the part of the curve over the support of phi(x - i) changes."


def fig_clly2(ctx):
    fig, ax = _figure(8.0, 3.6, 1, 2)
    for a, (L, oms) in zip(ax[0], sorted(CLLY_FIG2.items())):
        fam = F.clly(L)
        for i, om in enumerate(oms):
            q = _frac(om)
            x, y, note = _certified_phi(fam.at(q), 0)
            a.plot(x, y, color=f"C{i}", label=f"omega = {_lbl(q)}{note}")
        a.axhline(0, color="k", lw=0.5)
        a.set_title(f"({'ab'[L - 3]}) S_{L}")
        a.legend()
    fig.suptitle("CLLY Fig. 2: phi of S_3 and S_4 for several omega (exact at m/2^7)", fontsize=9)
    fig.tight_layout()
    return fig, "CLLY Fig. 2: basic limit functions of S_3 (omega = -0.007, 0, 0.02, 0.04, 0.06) and S_4 (omega = -0.02, 0, 0.02, 0.04, 0.06); exact values, convergence certified."


def fig_clly3(ctx):
    P = np.array(VERY_IRREGULAR)
    om = _frac(CLLY_FIG3_OMEGA)
    fig, ax = _figure(8.0, 4.2, 1, 2)
    for a, (name, s) in zip(ax[0], [("(A) DD 4-point", F.deslauriers_dubuc(2)), (f"(B) S_4, omega = {_lbl(om)}", F.clly(4).at(om))]):
        Pc = np.vstack([P, P[:1]])
        a.plot(Pc[:, 0], Pc[:, 1], "o-", color="0.6", lw=0.8, ms=4)
        _, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
        c = np.vstack([c, c[:1]])
        a.plot(c[:, 0], c[:, 1], color="C0")
        a.set_aspect("equal")
        a.set_title(name)
    fig.suptitle("CLLY Fig. 3: very irregular control points; the interpolatory DD curve twists near the short edges", fontsize=8)
    fig.tight_layout()
    return fig, "CLLY Fig. 3: the 4-point DD scheme (A) against S_4 with omega = 3/100 (B) on very irregular control points (our polygon)."


def _shade(a, ranges: dict, colors=None, alpha=0.12, label_fmt="certified C^{g}"):
    for j, g in enumerate(sorted(ranges)):
        for n, (lo, hi) in enumerate(ranges[g]):
            col = f"C{g}" if colors is None else colors[j]
            lab = label_fmt.format(g=g) if n == 0 else None
            if hi > lo:
                a.axvspan(lo, hi, color=col, alpha=alpha, label=lab)
            else:
                a.axvline(lo, color=col, ls=":", label=lab)


CLLY_FIG4_OMEGAS = tuple(Fraction(k, 500) for k in range(1, 39))  # 0.002 .. 0.076


def fig_clly4(ctx):
    vals = [LF.graph_curvature_max(F.clly(4).at(om), 7, check=False)[0] for om in CLLY_FIG4_OMEGAS]
    ranges, src = certified_ranges(ctx, 4, [2, 3])
    fig, ax = _figure(6.4, 4.0)
    a = ax[0, 0]
    a.plot([float(o) for o in CLLY_FIG4_OMEGAS], vals, "o-", ms=3, label="max_x curvature of phi (estimate, level-7 grid)")
    if 3 in ranges:
        for n, (lo, hi) in enumerate(ranges[3]):
            a.axvline(lo, color="C3", ls=":", label=f"C^3 band, {src}" if n == 0 else None)
            a.axvline(hi, color="C3", ls=":")
    else:
        a.text(0.5, 0.9, f"C^3 {src}", transform=a.transAxes, ha="center")
    if 2 in ranges:
        _shade(a, {2: ranges[2]}, alpha=0.06, label_fmt="C^{g}, " + src)
    a.set_xlabel("omega")
    a.set_ylabel("maximal curvature of the graph of phi")
    a.set_xlim(0, 0.0769)
    a.legend(loc="upper left")
    a.set_title("CLLY Fig. 4: S_4, 0 < omega < 0.0769")
    fig.tight_layout()
    return fig, f"CLLY Fig. 4: maximal curvature |phi''|/(1+phi'^2)^(3/2) of the basic limit function of S_4 (estimate: maximum over the level-7 grid of exact phi', phi''); dotted lines: C^3 band, {src}."


def fig_clly_table3(ctx):
    om = _frac(CLLY_TABLE3_OMEGA)
    fig, ax = _figure(9.0, 3.0, 1, 3, sharey=True)
    for a, (name, s) in zip(ax[0], [("cubic B-spline", F.bspline(3)), ("DD 4-point", F.deslauriers_dubuc(2)), (f"S_4, omega = {_lbl(om)}", F.clly(4).at(om))]):
        x, y, _ = _certified_phi(s, 0)
        a.plot(x, y, color="C0")
        a.axhline(0, color="k", lw=0.5)
        a.set_title(name)
        a.set_xlim(-4, 4)
    fig.suptitle("CLLY Table 3: basic limit functions side by side (exact at m/2^7)", fontsize=9)
    fig.tight_layout()
    return fig, "CLLY Table 3: phi of the cubic B-spline, of DD 4-point and of S_4 (omega = 3/100)."


# (lo, hi, step) of a coarse grid, plus a finer one where the high-order bands are
NORM_GRIDS = {4: (-0.16, 0.26, 0.005), 6: (-0.07, 0.09, 0.002)}
NORM_FINE = {4: (0.0, 0.08, 0.001), 6: (-0.004, 0.03, 0.0005)}


def _grid_points(lo, hi, st) -> set:
    n = int(round((hi - lo) / st))
    return {Fraction(round((lo + i * st) * 10 ** 6), 10 ** 6) for i in range(n + 1)}
NORM_ELL = 13


def _norm_curve(L: int, g: int, grid):
    b0, b1 = F.clly(L).difference(g)
    return [norms.norm_float(b0 + b1 * q, NORM_ELL) for q in grid]


def fig_norms(ctx):
    fig, ax = _figure(8.0, 7.0, 2, 1)
    caps = []
    for a, L in zip(ax[:, 0], sorted(NORM_GRIDS)):
        lo, hi, st = NORM_GRIDS[L]
        grid = sorted(_grid_points(lo, hi, st) | _grid_points(*NORM_FINE[L]))
        gam = list(range(0, F.clly(L).factor_order()))
        # CSV only: the engine takes minutes for all ten (L, gamma) ranges at l = 13
        ranges, src = certified_ranges(ctx, L, gam, use_engine=False)
        if not ranges:
            src = "certified bands not available (run the clly2006 producer first)"
        _shade(a, ranges)
        xs = [float(q) for q in grid]
        for g in gam:
            a.plot(xs, _norm_curve(L, g, grid), color=f"C{g}", label=f"N_13(b_{g}) (estimate)")
        a.axhline(1.0, color="k", lw=0.8)
        a.set_yscale("log")
        a.set_ylim(0.05, 20)
        a.set_xlim(lo, hi)
        a.set_xlabel("omega")
        a.set_title(f"S_{L}: N_13(b_gamma(omega)), float estimate")
        a.text(0.01, 0.02, f"shaded: C^gamma ranges, {src}", transform=a.transAxes, fontsize=7)
        a.legend(loc="upper right", ncol=2)
        caps.append(f"S_{L}: {src}")
    fig.tight_layout()
    return fig, "N_13(b_gamma(omega)) against omega for S_4 and S_6 (float estimates), the picture behind CLLY Table 4; shaded intervals are the certified C^gamma ranges (" + "; ".join(caps) + ")."


FIGURES: dict[str, tuple[str, Callable]] = {
    "dfh_fig1": ("DFH Fig. 1", fig_dfh1),
    "dfh_fig2": ("DFH Fig. 2", _fig_dfh_2n(3, 2)),
    "dfh_fig3": ("DFH Fig. 3", _fig_dfh_2n(4, 3)),
    "dfh_fig4": ("DFH Fig. 4", fig_dfh4),
    "dfh_fig5": ("DFH Fig. 5", fig_dfh5),
    "dfh_fig6": ("DFH Fig. 6", fig_dfh6),
    "dfh_fig7": ("DFH Fig. 7", fig_dfh7),
    "clly_fig2": ("CLLY Fig. 2", fig_clly2),
    "clly_fig3": ("CLLY Fig. 3", fig_clly3),
    "clly_fig4": ("CLLY Fig. 4", fig_clly4),
    "clly_table3": ("CLLY Table 3", fig_clly_table3),
    "clly_norms": ("new", fig_norms),
}


def render(name: str, ctx=None) -> tuple[bytes, bytes, str]:
    """``(png, svg, caption)`` of one figure (deterministic bytes)."""
    import matplotlib

    if name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}; choose from {', '.join(FIGURES)}")
    with matplotlib.rc_context(RC):
        fig, caption = FIGURES[name][1](ctx)
        png, svg = _render(fig)
    return png, svg, caption


def produce(ctx, names: Optional[list] = None) -> list:
    """Write ``figures/*.png``, ``figures/*.svg`` and ``figures/figures.json``; no ledger claims."""
    index = {}
    for name in names or list(FIGURES):
        ctx.progress(f"[figures] {name}")
        png, svg, caption = render(name, ctx)
        ctx.write_bytes(f"figures/{name}.png", png)
        ctx.write_bytes(f"figures/{name}.svg", svg)
        index[name] = {"source": FIGURES[name][0], "caption": caption, "files": [f"figures/{name}.png", f"figures/{name}.svg"]}
    ctx.write_json("figures/figures.json", index)
    return []
