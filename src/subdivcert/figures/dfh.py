"""The figures of Dyn, Floater, Hormann (2005), §6, regenerated from the mathematics.

Each builder returns ``(fig, caption, notes)``; ``notes`` says what is the same as the
paper's figure (as far as its caption and text tell) and what is new.  Sources of every
number: :mod:`subdivcert.figures.sources`.
"""
from __future__ import annotations

from fractions import Fraction

import numpy as np

from .. import families as F
from .. import limitfn as LF
from . import style as S
from .sources import CURVE_LEVEL, IRREGULAR, MOVED_BY, MOVED_INDEX, PHI_LEVEL, _certified_phi, circle_polygon, tight_w

PHI_NAMES = (r"$\varphi(x)$", r"$\varphi'(x)$", r"$\varphi''(x)$")


def phi_column(axes_col, scheme, title: str, color: str = S.color(0)) -> None:
    """phi, phi', phi'' of ``scheme`` in a column of three axes, each with labelled axes."""
    lo, hi = scheme.support
    for k, ax in enumerate(axes_col):
        x, y, note = _certified_phi(scheme, k)
        ax.plot(x, y, color=color)
        ax.axhline(0, color="0.3", lw=0.5)
        ax.set_xlim(lo, hi)
        ax.set_ylabel(PHI_NAMES[k])
        ax.set_xlabel(r"$x$")
        if note:
            ax.set_title(note.strip(), fontsize=8)
    axes_col[0].set_title(title)


def fig1(ctx):
    w, wlabel = tight_w(ctx)
    fig, ax = S.new_figure(6.4, 6.6, 3, 2)
    phi_column(ax[:, 0], F.dfh_four_point(), "new four-point scheme, eq. (1)")
    phi_column(ax[:, 1], F.dfh_tension().at(w), "tight four-point scheme, eq. (6) at $w = w^*$", S.color(1))
    fig.suptitle(f"DFH Fig. 1 (tight scheme: {wlabel})", fontsize=8)
    caption = (r"DFH Fig.~1: the basic limit function $\varphi$ and its derivatives $\varphi'$, $\varphi''$ of the new "
               r"four-point scheme (left, eq.~(1)) and of the tight four-point scheme (right, eq.~(6) at $w = w^*$); "
               rf"exact values at the points $m/2^{{{PHI_LEVEL}}}$, joined by straight lines.")
    notes = {"same": ["three rows (phi, phi', phi'') and two columns: new four-point (left), tight four-point (right), as the caption says"],
             "new": ["axis labels on every panel", "w* is the exact algebraic minimiser of T(w) (rounded to 12 digits for the mask), not a float",
                     "phi^(k) is drawn only after C^k is certified (exact N_l(b_k) < 1)"]}
    return fig, caption, notes


def fig_2n(n: int, fignum: int):
    def build(ctx):
        fig, ax = S.new_figure(6.4, 2.4, 1, 3)
        scheme = F.dfh_2n_point(n)
        lo, hi = scheme.support
        for k, a in enumerate(ax[0]):
            x, y, note = _certified_phi(scheme, k)
            a.plot(x, y, color=S.color(0))
            a.axhline(0, color="0.3", lw=0.5)
            a.set_xlim(lo, hi)
            a.set_xlabel(r"$x$")
            a.set_ylabel(PHI_NAMES[k])
            a.set_title(PHI_NAMES[k] + note)
        word = {3: "six", 4: "eight"}[n]
        fig.suptitle(f"DFH Fig. {fignum}: the new {word}-point scheme (the $2n$-point family of Sec. 5, $n = {n}$)")
        caption = (rf"DFH Fig.~{fignum}: the basic limit function of the new {word}-point scheme (\S5, $n={n}$) and its first "
                   rf"and second derivative; exact values at the points $m/2^{{{PHI_LEVEL}}}$.")
        notes = {"same": [f"phi, phi', phi'' of the {2 * n}-point scheme of DFH §5, as the caption says"],
                 "new": ["the three functions side by side with their own labelled axes (the paper's arrangement is not told by its caption)",
                         "each derivative drawn only after its C^k is certified"]}
        return fig, caption, notes

    return build


def four_schemes(ctx):
    """The four schemes DFH compare in Figs. 4-6: ``[(label, scheme, C^2 or not)]``."""
    w, wlabel = tight_w(ctx)
    return [
        ("Chaikin", F.chaikin()),
        (r"classical four-point (DGL, $w = 1/16$)", F.dgl_four_point().at(Fraction(1, 16))),
        ("new four-point, eq. (1)", F.dfh_four_point()),
        (r"tight four-point, eq. (6) at $w = w^*$", F.dfh_tension().at(w)),
    ], wlabel


def _closed(c):
    return np.vstack([c, c[:1]])


def _curves(ctx, P, title, reference_circle: bool):
    schemes, wlabel = four_schemes(ctx)
    fig, ax = S.new_figure(6.4, 6.6, 2, 2, sharex=True, sharey=True)
    for i, (a, (name, s)) in enumerate(zip(ax.flat, schemes)):
        if reference_circle:
            t = np.linspace(0, 2 * np.pi, 361)
            a.plot(np.cos(t), np.sin(t), color="0.75", lw=0.6, ls=(0, (1, 1)), label="unit circle (through the points)")
        Pc = _closed(P)
        a.plot(Pc[:, 0], Pc[:, 1], "o-", color=S.POLYGON, lw=0.7, ms=3, label="control polygon")
        _, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
        c = _closed(c)
        a.plot(c[:, 0], c[:, 1], color=S.color(0), label="limit curve")
        a.set_aspect("equal", adjustable="box")
        a.set_title(f"({'abcd'[i]}) {name}")
        a.set_xlabel(r"$x$")
        a.set_ylabel(r"$y$")
    S.legend_below(fig, *ax[0, 0].get_legend_handles_labels(), ncol=3)
    fig.suptitle(f"{title} (tight scheme: {wlabel})", fontsize=8)
    return fig


def fig4(ctx):
    fig = _curves(ctx, circle_polygon(), "DFH Fig. 4: eight points on the unit circle", True)
    caption = (r"DFH Fig.~4: limit curves of (a) Chaikin's scheme, (b) the classical four-point scheme ($w=1/16$), "
               r"(c) the new four-point scheme and (d) the tight four-point scheme, from eight points on the unit circle "
               r"at irregular angles (our polygon; the paper's is not given).")
    notes = {"same": ["the four schemes compared in DFH §6 (Chaikin, classical four-point, new four-point, tight four-point)",
                      "control points on a circle, so that Fig. 5 can compare with the curvature of the interpolating circle"],
             "new": ["our own eight points (the paper's polygon is not given)", "one panel per scheme with the circle dotted, instead of overlaid curves",
                     "axis labels and equal aspect ratio"]}
    return fig, caption, notes


def fig6(ctx):
    fig = _curves(ctx, np.array(IRREGULAR), "DFH Fig. 6: an irregular closed polygon", False)
    caption = (r"DFH Fig.~6: the same four schemes as in Fig.~4 on an irregular closed polygon of nine points "
               r"(our polygon).")
    notes = {"same": ["the four schemes of Fig. 4 on a second, irregular control polygon"],
             "new": ["our own polygon (the paper's is not given)", "one panel per scheme", "axis labels"]}
    return fig, caption, notes


def fig5(ctx):
    schemes, wlabel = four_schemes(ctx)
    P = circle_polygon()
    fig, ax = S.new_figure(6.4, 4.6, 2, 2, sharex=True, sharey=True)
    for i, (a, (name, s)) in enumerate(zip(ax.flat, schemes)):
        try:
            x, k = LF.curvature(s, P, CURVE_LEVEL, closed=True, check=True)
            how = r"exact $\varphi'$, $\varphi''$"
        except LF.LimitError:  # only C^1: discrete curvature of the sample
            x, c = LF.limit_curve(s, P, CURVE_LEVEL, closed=True, check=False)
            k = LF.discrete_curvature(c)
            how = r"only $C^1$: three-point estimate"
        a.plot(x, k, color=S.color(0), label="curvature of the limit curve")
        a.axhline(1.0, color="k", ls="--", lw=0.9, label="interpolating circle (curvature 1)")
        a.set_title(f"({'abcd'[i]}) {name}\n{how}", fontsize=8)
        a.set_xlim(0, len(P))
        a.set_ylim(0.0, 2.5)
        a.set_xlabel(r"parameter $t$ of the curve $c(t) = \Sigma_i\, P_i\, \varphi(t-i)$")
        a.set_ylabel(r"curvature $\kappa(t)$")
    S.legend_below(fig, *ax[0, 0].get_legend_handles_labels(), ncol=2)
    fig.suptitle(f"DFH Fig. 5: curvature of the curves of Fig. 4 (tight scheme: {wlabel})", fontsize=8)
    caption = (r"DFH Fig.~5: curvature of the curves of Fig.~4; the dashed line is the curvature 1 of the interpolating "
               r"circle. $C^2$ schemes (c, d): from exact values of $c'$ and $c''$ at the points $m/2^{6}$. "
               r"$C^1$ schemes (a, b): three-point (Menger) curvature of the level-6 sample, an estimate that need not "
               r"converge (their curvature is discontinuous or does not exist); the axis is clipped at 2.5.")
    notes = {"same": ["curvature of the Fig. 4 curves against the dashed curvature of the interpolating circle, as the caption says"],
             "new": ["one panel per scheme with the legend below the panels, so no curve runs under it",
                     "the C^1 schemes are marked as three-point estimates (their curvature is not a function); y-axis clipped at 2.5"]}
    return fig, caption, notes


def fig7(ctx):
    w, wlabel = tight_w(ctx)
    P = np.array(IRREGULAR)
    Q = P.copy()
    Q[MOVED_INDEX] += MOVED_BY
    n = len(P)
    s0 = F.dfh_four_point()
    lo, hi = s0.support
    assert (lo, hi) == (-4, 3)
    fig, ax = S.new_figure(6.4, 3.9, 1, 2, sharex=True, sharey=True)
    for a, (name, s) in zip(ax[0], [("new four-point, eq. (1)", s0), (rf"tight four-point, $w = w^* \approx {float(w):.10f}$", F.dfh_tension().at(w))]):
        for pts, ls, lab in ((P, "-", "original (full)"), (Q, "--", rf"$P_{MOVED_INDEX}$ moved right (dashed)")):
            Pc = _closed(pts)
            a.plot(Pc[:, 0], Pc[:, 1], "o", color=S.POLYGON, ls=ls, lw=0.6, ms=3)
            _, c = LF.limit_curve(s, pts, CURVE_LEVEL, closed=True, check=False)
            a.plot(*_closed(c).T, ls=ls, color=S.color(0) if ls == "-" else S.color(1), label=lab)
        a.annotate(rf"$P_{MOVED_INDEX}$", P[MOVED_INDEX], xytext=(-14, -10), textcoords="offset points", fontsize=8)
        a.set_aspect("equal", adjustable="box")
        a.set_title(name)
        a.set_xlabel(r"$x$")
        a.set_ylabel(r"$y$")
    S.legend_below(fig, *ax[0, 0].get_legend_handles_labels(), ncol=2)
    a0, a1 = MOVED_INDEX + lo, MOVED_INDEX + hi
    wrapped = rf"$({a0 % n}, {n}) \cup [0, {a1})$" if a0 < 0 else rf"$({a0}, {a1})$"
    fig.suptitle(rf"DFH Fig. 7: locality. The curve is $c(t) = \Sigma_i\, P_i\, \varphi(t-i)$ and $\varphi$ is supported on $[{lo}, {hi}]$," "\n"
                 rf"so moving $P_{MOVED_INDEX}$ changes $c(t)$ only for $t \in ({a0}, {a1})$. The polygon is closed ($n = {n}$ points):" "\n"
                 rf"indices and $t$ are taken mod $n$, so the changed arc is $t \in$ {wrapped}; the rest of the curve stays.", fontsize=8)
    caption = (r"DFH Fig.~7: locality of the basic functions: the bottom-left control point $P_0$ (full curve) is moved to "
               rf"the right (dashed curve); since $\varphi$ is supported on $[{lo},{hi}]$, only the arc $c(t)$ with "
               rf"$t\in({MOVED_INDEX + lo},{MOVED_INDEX + hi})$ (indices and parameters modulo $n={n}$, the polygon is closed) changes.")
    notes = {"same": ["the bottom-left control point moved to the right, original full and moved dashed, as the caption says"],
             "new": ["both the new and the tight four-point scheme", "the title says which parameter range changes and why (mod n: the polygon is closed)",
                     "our own polygon"]}
    return fig, caption, notes


# name -> (source, the paper's caption as printed (DFH 2005, §6; data, for figures.json), builder)
FIGURES = {
    "dfh_fig1": ("DFH Fig. 1", "The basic limit function and its first and second derivative of the new four-point (left) and the tight four-point scheme (right).", fig1),
    "dfh_fig2": ("DFH Fig. 2", "Basic limit function of the new six-point scheme, and its first and second derivative.", fig_2n(3, 2)),
    "dfh_fig3": ("DFH Fig. 3", "Basic limit function of the new eight-point scheme, and its first and second derivative.", fig_2n(4, 3)),
    "dfh_fig4": ("DFH Fig. 4", "Comparison of subdivision results.", fig4),
    "dfh_fig5": ("DFH Fig. 5", "Curvature plot of the curves in Figure 4. The dashed line indicates the curvature of the interpolating circle.", fig5),
    "dfh_fig6": ("DFH Fig. 6", "Comparison of subdivision results.", fig6),
    "dfh_fig7": ("DFH Fig. 7", "Locality of the basis functions, visualized by moving the bottom left control point (full curve) to the right (dashed curve).", fig7),
}
