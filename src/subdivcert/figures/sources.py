"""The data the figures draw, and where each number comes from.

What is exact and what is an estimate
    * phi, phi', phi'' are exact rationals at the dyadic points of the plotted
      grid (:func:`subdivcert.limitfn.derivative_exact`, after certifying
      ``C^k``); the plot joins them by straight lines (float, for the eye).
    * limit curves are ``sum_i P_i phi(x - i)`` at dyadic ``x`` with exact phi
      values rounded once to float (an estimate for plotting, rounding only).
    * curvature of C^2 curves from exact derivative values (float formula);
      for the C^1 schemes (Chaikin, DGL) the three-point curvature of a fine
      sample, labelled "discrete estimate".
    * ``N_13`` curves use :func:`subdivcert.norms.norm_float` -- an ESTIMATE,
      labelled; the certified C^gamma intervals come from the certified ranges
      (``clly2006_table4.csv`` written by the CLLY producer, or
      :func:`subdivcert.tension.certify_range`), never from the curve.
    * the tight DFH scheme uses the exact algebraic w* that
      :mod:`subdivcert.papers.dfh2005` writes to ``dfh2005_wstar.json`` (plotted
      at a 12-digit rational, said in the label); without it a float argmin of
      ``T(w)`` (exact ``T`` at rational ``w``, golden section), labelled an
      ESTIMATE.
"""
from __future__ import annotations

import csv
import io
import math
from fractions import Fraction
from typing import Optional

import numpy as np

from .. import families as F
from .. import limitfn as LF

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


# ------------------------------------------------------------------ helpers
def _frac(s) -> Fraction:
    return Fraction(s)


def _lbl(q: Fraction) -> str:
    """A short decimal for a legend (put it inside ``$...$``: the text font has no minus sign)."""
    return f"{float(q):g}"


def _certified_phi(scheme, k: int, level: int = PHI_LEVEL):
    """(x, values, note): exact phi^(k) on the grid if C^k is certified, else the formal values, noted."""
    try:
        g = LF.derivative_exact(scheme, k, level, check=True)
        return g.x_float(), g.floats(), ""
    except LF.LimitError:
        g = LF.derivative_exact(scheme, k, level, check=False)
        return g.x_float(), g.floats(), f" ($C^{k}$ not certified)"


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
            from ..papers import dfh2005  # type: ignore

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
        out = (w, f"$w^* = {float(mid):.10f}\\ldots$ (exact root, plotted at a 12-digit rational)")
    else:
        w = tight_w_estimate()
        out = (w, f"$w^* \\approx {float(w):.6f}$ (ESTIMATE: float argmin of $T$)")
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
            from .. import tension  # type: ignore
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


