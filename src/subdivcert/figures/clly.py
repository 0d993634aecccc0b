"""The figures of Choi, Lee, Lee, Yoon (2006), §5, and the N_13 picture behind their Table 4.

Each builder returns ``(fig, caption, notes)``; ``notes`` says what is the same as the
paper's figure (as far as its caption and text tell) and what is new.  The certified
C^gamma ranges are read from ``clly2006_table4.csv`` (:func:`sources.certified_ranges`);
the curves are estimates and are labelled so.
"""
from __future__ import annotations

from fractions import Fraction

import numpy as np

from .. import families as F
from .. import limitfn as LF
from .. import norms
from . import style as S
from .sources import (CLLY_FIG2, CLLY_FIG3_OMEGA, CLLY_TABLE3_OMEGA, CURVE_LEVEL, PHI_LEVEL, VERY_IRREGULAR,
                      _certified_phi, _frac, _lbl, certified_ranges)


def _words(src: str) -> str:
    """The source of a certified range in words (the text font has no underscore)."""
    return {"certified (clly2006_table4.csv)": "the certified ranges of Table 4",
            "certified (subdivcert.tension.certify_range, l = 13)": r"tension engine, $\ell = 13$"}.get(src, src)


def fig2(ctx):
    fig, ax = S.new_figure(6.4, 3.3, 1, 2)
    for a, (L, oms) in zip(ax[0], sorted(CLLY_FIG2.items())):
        fam = F.clly(L)
        for i, om in enumerate(oms):
            q = _frac(om)
            x, y, note = _certified_phi(fam.at(q), 0)
            a.plot(x, y, color=S.color(i), ls=S.linestyle(i), label=rf"$\omega = {_lbl(q)}${note}")
        a.axhline(0, color="0.3", lw=0.5)
        lo, hi = fam.at(_frac(oms[0])).support
        a.set_xlim(lo, hi)
        a.set_title(f"({'ab'[L - 3]}) $S_{L}$")
        a.set_xlabel(r"$x$")
        a.set_ylabel(r"$\varphi(x)$")
        S.legend_below(a, ncol=3, fontsize=7)
    fig.suptitle(r"CLLY Fig. 2: the effect of the tension $\omega$ on the basic limit function $\varphi$ of $S_3$ and $S_4$", fontsize=8)
    caption = (r"CLLY Fig.~2: basic limit functions of (a) $S_3$ for $\omega=-0.007, 0, 0.02, 0.04, 0.06$ and (b) $S_4$ for "
               rf"$\omega=-0.02, 0, 0.02, 0.04, 0.06$; exact values at $m/2^{{{PHI_LEVEL}}}$, convergence certified.")
    notes = {"same": ["(a) S_3 and (b) S_4 at the tension values the caption lists"],
             "new": ["colour and line style per omega, legend below each panel", "axis labels", "convergence certified before plotting"]}
    return fig, caption, notes


def fig3(ctx):
    P = np.array(VERY_IRREGULAR)
    om = _frac(CLLY_FIG3_OMEGA)
    fig, ax = S.new_figure(6.4, 3.4, 1, 2, sharex=True, sharey=True)
    for i, (a, (name, s)) in enumerate(zip(ax[0], [("(A) four-point Deslauriers-Dubuc", F.deslauriers_dubuc(2)),
                                                     (rf"(B) $S_4$, $\omega = {_lbl(om)}$", F.clly(4).at(om))])):
        Pc = np.vstack([P, P[:1]])
        a.plot(Pc[:, 0], Pc[:, 1], "o-", color=S.POLYGON, lw=0.7, ms=3, label="control polygon")
        _, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
        c = np.vstack([c, c[:1]])
        a.plot(c[:, 0], c[:, 1], color=S.color(0), label="limit curve")
        a.set_aspect("equal", adjustable="box")
        a.set_title(name)
        a.set_xlabel(r"$x$")
        a.set_ylabel(r"$y$")
    S.legend_below(fig, *ax[0, 0].get_legend_handles_labels(), ncol=2)
    fig.suptitle("CLLY Fig. 3: very irregular control points; the interpolatory DD curve twists near the short edges", fontsize=8)
    caption = (r"CLLY Fig.~3: (A) the four-point Deslauriers--Dubuc scheme and (B) $S_4$ with $\omega=0.03$ on very "
               r"irregular control points (our polygon; the paper's is not given).")
    notes = {"same": ["(A) 4-point DD against (B) S_4 with omega = 0.03 on very irregular control points"],
             "new": ["our own polygon (near-coincident points next to long edges)", "axis labels"]}
    return fig, caption, notes


# near omega -> 0 the maximal curvature blows up (S_4 at omega = 0 is DD 4-point, only C^1): finer points there
CLLY_FIG4_OMEGAS = tuple(sorted({Fraction(k, 4000) for k in (1, 2, 3, 4, 6)} | {Fraction(k, 500) for k in range(1, 39)}))


def fig4(ctx):
    vals = [LF.graph_curvature_max(F.clly(4).at(om), 7, check=False)[0] for om in CLLY_FIG4_OMEGAS]
    ranges, src = certified_ranges(ctx, 4, [2, 3])
    fig, ax = S.new_figure(6.4, 3.6)
    a = ax[0, 0]
    xs = [float(o) for o in CLLY_FIG4_OMEGAS]
    a.plot(xs, vals, "o-", ms=2.5, color=S.color(0), label=r"$\max_x \kappa(x)$ (estimate, level-7 grid)")
    c2_hi = max(hi for lo, hi in ranges[2]) if 2 in ranges else 0.0769
    if 3 in ranges:
        for n, (lo, hi) in enumerate(ranges[3]):
            a.axvspan(lo, hi, facecolor="none", edgecolor=S.color(1), hatch="////", lw=0.0, alpha=0.5,
                      label=r"certified $C^3$ ($\ell = 13$)" if n == 0 else None)
            for e in (lo, hi):
                a.axvline(e, color=S.color(1), ls=":", lw=1.2)
    else:
        a.text(0.5, 0.9, f"$C^3$ band: {src}", transform=a.transAxes, ha="center")
    a.set_yscale("log")
    a.set_xlim(0, c2_hi)
    a.set_xlabel(r"tension $\omega$")
    a.set_ylabel(r"$\max_x\, |\varphi''(x)|\,/\,(1+\varphi'(x)^2)^{3/2}$")
    a.legend(loc="upper right", frameon=True, framealpha=0.9)
    c2 = (rf"certified $C^2$ on the whole axis, $0 < \omega < {c2_hi:.7f}$" if 2 in ranges else r"$C^2$ range not available")
    a.set_title(f"CLLY Fig. 4: $S_4$, maximal curvature of $\\varphi$; {c2}")
    caption = (r"CLLY Fig.~4: maximal curvature $|\varphi''|/(1+\varphi'^2)^{3/2}$ of the basic limit function of $S_4$ for "
               rf"$0<\omega<{c2_hi:.4f}$, where $S_4$ is certified $C^2$ (estimate: maximum over the level-7 grid of exact "
               r"$\varphi'$, $\varphi''$); log scale, since the curvature grows without bound as $\omega\to0$ "
               rf"(at $\omega=0$, $S_4$ is the four-point DD scheme, only $C^1$). Between the dotted lines (hatched): the "
               rf"certified $C^3$ range ({_words(src)}).")
    notes = {"same": ["maximal curvature of phi of S_4 over the C^2 range 0 < omega < 0.0769", "C^3 range between two vertical dotted lines"],
             "new": ["log y-axis and extra points near omega -> 0, where the curvature blows up",
                     "the C^3 range is the certified one (l = 13, exact endpoints), hatched between the dotted lines",
                     "no C^2 shading: the whole plotted range is certified C^2, said in the title"]}
    return fig, caption, notes


def table3(ctx):
    om = _frac(CLLY_TABLE3_OMEGA)
    fig, ax = S.new_figure(6.4, 2.4, 1, 3, sharey=True)
    for i, (a, (name, s)) in enumerate(zip(ax[0], [("cubic B-spline", F.bspline(3)), ("four-point DD", F.deslauriers_dubuc(2)),
                                                     (rf"$S_4$, $\omega = {_lbl(om)}$", F.clly(4).at(om))])):
        x, y, _ = _certified_phi(s, 0)
        a.plot(x, y, color=S.color(0))
        a.axhline(0, color="0.3", lw=0.5)
        a.set_title(name)
        a.set_xlim(-4, 4)
        a.set_xlabel(r"$x$")
        a.set_ylabel(r"$\varphi(x)$")
    fig.suptitle(r"CLLY Table 3: basic limit functions side by side (exact values at $m/2^7$)", fontsize=8)
    caption = (r"CLLY Table~3 (its pictures): $\varphi$ of the cubic B-spline, of the four-point DD scheme and of $S_4$ "
               r"($\omega = 3/100$), on a common axis.")
    notes = {"same": ["the three basic limit functions CLLY compare in Table 3"],
             "new": ["a common x-range [-4, 4] and shared y-axis, axis labels", "omega = 3/100 for S_4 (the paper does not say which omega)"]}
    return fig, caption, notes


# (lo, hi, step) of a coarse grid, plus a finer one where the high-order bands are
NORM_GRIDS = {4: (-0.16, 0.26, 0.005), 6: (-0.07, 0.09, 0.002)}
NORM_FINE = {4: (0.0, 0.08, 0.001), 6: (-0.004, 0.03, 0.0005)}
NORM_ELL = 13


def _grid_points(lo, hi, st) -> set:
    n = int(round((hi - lo) / st))
    return {Fraction(round((lo + i * st) * 10 ** 6), 10 ** 6) for i in range(n + 1)}


def _norm_curve(L: int, g: int, grid):
    b0, b1 = F.clly(L).difference(g)
    return [norms.norm_float(b0 + b1 * q, NORM_ELL) for q in grid]


def norms_figure(ctx):
    from matplotlib.patches import Patch

    fig = S.new_figure(6.4, 7.6)[0]
    fig.clear()
    gs = fig.add_gridspec(4, 1, height_ratios=[3, 1.1, 3, 1.3])
    caps = []
    for r, L in enumerate(sorted(NORM_GRIDS)):
        a = fig.add_subplot(gs[2 * r])
        strip = fig.add_subplot(gs[2 * r + 1], sharex=a)
        lo, hi, st = NORM_GRIDS[L]
        grid = sorted(_grid_points(lo, hi, st) | _grid_points(*NORM_FINE[L]))
        gam = list(range(0, F.clly(L).factor_order()))
        # CSV only: the engine takes minutes for all ten (L, gamma) ranges at l = 13
        ranges, src = certified_ranges(ctx, L, gam, use_engine=False)
        if not ranges:
            src = "certified ranges not available (run the clly2006 producer first)"
        xs = [float(q) for q in grid]
        for g in gam:
            a.plot(xs, _norm_curve(L, g, grid), color=S.color(g), ls=S.linestyle(g), label=rf"$N_{{13}}(b_{g})$")
        a.axhline(1.0, color="k", lw=0.8)
        a.text(hi, 1.0, r"$1$ ", ha="right", va="bottom", fontsize=8)
        a.set_yscale("log")
        a.set_ylim(0.05, 20)
        a.set_xlim(lo, hi)
        a.set_ylabel(r"$N_{13}(b_\gamma(\omega))$ (estimate)")
        a.set_title(rf"$S_{L}$: $N_{{13}}(b_\gamma(\omega))$, float estimate; $S_{L}$ is $C^\gamma$ where the curve is below 1")
        a.set_xlabel(r"tension $\omega$")
        S.legend_right(a, title="estimate")
        # the certified ranges: one row per gamma, colour and hatch of its curve, no overlap
        handles = []
        for g in gam:
            for n, (x0, x1) in enumerate(ranges.get(g, [])):
                if x1 > x0:
                    strip.barh(g, x1 - x0, left=x0, height=0.7, color=S.color(g), alpha=0.35, hatch=S.HATCHES[g],
                               edgecolor=S.color(g), lw=0.8)
                else:
                    strip.plot([x0], [g], "|", color=S.color(g), ms=8)
            if g not in ranges:
                strip.text(0.5 * (lo + hi), g, rf"no certified $C^{g}$ range", ha="center", va="center", fontsize=7, color="0.3")
            if g in ranges:
                handles.append(Patch(facecolor=S.color(g), alpha=0.35, hatch=S.HATCHES[g], edgecolor=S.color(g), label=rf"$C^{g}$"))
        strip.set_yticks(gam, [rf"$C^{g}$" for g in gam])
        strip.set_ylim(-0.6, gam[-1] + 0.6)
        strip.invert_yaxis()
        strip.grid(axis="y", visible=False)
        strip.set_xlabel(r"tension $\omega$")
        strip.set_ylabel("certified")
        strip.set_title(rf"certified $C^\gamma$ ranges of $S_{L}$ ($\ell = 13$; {_words(src)})", fontsize=8)
        if handles:
            S.legend_right(strip, handles, [h.get_label() for h in handles], title="certified")
        caps.append(rf"$S_{L}$: {_words(src)}")
    caption = (r"$N_{13}(b_\gamma(\omega))$ against $\omega$ for $S_4$ and $S_6$ (float estimates), the picture behind CLLY "
               r"Table~4; under each plot, the certified $C^\gamma$ ranges, one row per $\gamma$ ("
               + "; ".join(caps) + ").")
    notes = {"same": ["not a figure of the paper: it shows what CLLY's Table 4 is computed from"],
             "new": ["the whole figure: N_13 curves (estimates, log axis) with the certified ranges below them, one row per gamma, "
                     "colour and hatch as the curve, so overlapping ranges stay distinguishable"]}
    return fig, caption, notes


# name -> (source, the paper's caption as printed (CLLY 2006, pp. 358-359; data, for figures.json), builder)
FIGURES = {
    "clly_fig2": ("CLLY Fig. 2", "The effect of the tension ω on the shape of the basic limit functions of S_L with L = 3, 4. Here, for (a), ω = −0.007, 0, 0.02, 0.04, 0.06 from the top at x = −1/2 and for (b), ω = −0.02, 0, 0.02, 0.04, 0.06 from the top at the origin.", fig2),
    "clly_fig3": ("CLLY Fig. 3", "(A) The 4-point Deslauriers–Dubuc scheme. (B) The scheme S_L with L = 4 and ω = 0.03.", fig3),
    "clly_fig4": ("CLLY Fig. 4", "The curvatures of the basic limit functions of S_L with L = 4 and 0 < ω < 0.0769, where S_L is C². The spot between two vertical dotted lines indicates the area of C³ smoothness.", fig4),
    "clly_table3": ("CLLY Table 3", "Comparison of basic limit functions of cubic B-spline, the 4-point Deslauriers–Dubuc (DD) scheme, and the scheme S_L with L = 4", table3),
    "clly_norms": ("new", "", norms_figure),
}
