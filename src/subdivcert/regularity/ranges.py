"""Two-sided C^gamma ranges of a family ``a_t = a0 + t a1``: proved C^gamma, proved not C^gamma, and the gap.

* *Sufficient part*: the ``N_l`` cover of :func:`subdivcert.tension.certify_range` (its public result,
  unchanged), extended at each end by a chain of polytope neighbourhoods (:mod:`.neighbourhood`:
  ``JSR{T_e(b_gamma(t))} < 1`` on whole intervals).
* *Necessary part*: intervals where a product ``T_w(b_(gamma-1)(t))`` has a real eigenvalue beyond
  ``2^-|w|`` and the injectivity hypothesis holds, so ``S_t`` is not C^gamma (:mod:`.necessary`); the
  exact algebraic ``t*`` where that eigenvalue equals ``2^-|w|`` marks the true end.
* *The gap*: what lies between; nothing is claimed there (it contains ``t*``: the boundary case
  ``|lambda| = 2^-|w|`` is not decided).

Search steps that only guide (float JSR estimates to find the crossing and its word) are estimates;
everything returned as proved is in the certificate (kind ``two_sided``, ``docs/certificates.md``),
which the standard-library checker re-proves.  Deterministic: fixed scans, fixed budgets.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

import numpy as np

from ..certificates import FORMAT, family_record, fmt_decimal, fmt_rational
from ..schemes import Family, SchemeError
from . import necessary as N
from .neighbourhood import MAX_STEPS, Neighbourhood, extend
from .spectral import float_matrices, search_words

STOP = Fraction(1, 4 * 10 ** 6)  # the chain stops this close to t* (gap target 1e-5)
SCAN = 48  # float points of the crossing scan
ROOT_WIDTH = Fraction(1, 10 ** 15)
HYPOTHESES = [
    "Dyn 1992 Thm 3.4 / Dyn-Levin 2002 Cor. 4.11: N_l(b_gamma) < 1 implies C^gamma (the range body)",
    "Guglielmi-Protasov 2013 Thm 3.3 / Jungers 2009 Prop 1.4 and Rioul 1992: an invariant polytope with ||T_e(t)||_P <= "
    "rho + |t - t0| M < 1 gives JSR < 1, hence C^gamma on |t - t0| <= delta (subdivcert.regularity.neighbourhood)",
    N.THEOREM_NECESSARY,
    "Sturm 1829: sign variations count the distinct real roots of a square-free polynomial in an interval",
]


@dataclass
class Side:
    """One end of a component: the chain, the necessary piece beyond, and what is left between."""

    direction: int  # +1: upper end, -1: lower end
    frontier: Fraction  # C^gamma is proved up to here (inclusive unless open)
    frontier_open: bool
    chain: list = field(default_factory=list)
    piece: Optional[N.NecessaryPiece] = None
    reason: str = ""

    @property
    def gap(self) -> Optional[tuple]:
        if self.piece is None:
            return None
        inner = self.piece.lo if self.direction > 0 else self.piece.hi
        return (self.frontier, inner) if self.direction > 0 else (inner, self.frontier)


@dataclass
class TwoSidedResult:
    family: Family
    gamma: int
    ell: int
    range_result: object  # tension.RangeResult
    sides: list  # (component index, Side)
    window: tuple

    def c_gamma(self) -> list:
        """Proved C^gamma: ``(lo, hi, open_lo, open_hi)`` per component (the N_l cover and the chains)."""
        out = []
        for ci, c in enumerate(self.range_result.components):
            lo = hi = None
            olo = ohi = False
            for cj, sd in self.sides:
                if cj == ci and sd.direction < 0:
                    lo, olo = sd.frontier, sd.frontier_open
                if cj == ci and sd.direction > 0:
                    hi, ohi = sd.frontier, sd.frontier_open
            out.append((lo, hi, olo, ohi))
        return out

    def not_c_gamma(self) -> list:
        return [sd.piece for _c, sd in self.sides if sd.piece is not None]

    def gaps(self) -> list:
        return [sd.gap for _c, sd in self.sides if sd.gap is not None]

    def record(self) -> dict:
        fam = family_record(self.family)
        comps = []
        for ci, (lo, hi, olo, ohi) in enumerate(self.c_gamma()):
            comps.append({"interval": [fmt_rational(lo), fmt_rational(hi)], "open": [olo, ohi]})
        chains = []
        for ci, sd in self.sides:
            chains.append({"component": ci, "side": "upper" if sd.direction > 0 else "lower",
                           "neighbourhoods": [nb.record() for nb in sd.chain],
                           "necessary": None if sd.piece is None else sd.piece.record(), "note": sd.reason})
        rng = self.range_result.record()
        rng = {k: v for k, v in rng.items() if k not in ("format", "hypotheses", "claim")}
        gaps = [[fmt_rational(a), fmt_rational(b)] for a, b in self.gaps()]
        desc = "; ".join(f"{'(' if o1 else '['}{fmt_decimal(a, 12)}, {fmt_decimal(b, 12)}{')' if o2 else ']'}" for a, b, o1, o2 in self.c_gamma())
        nots = "; ".join(p.interval_text() for p in self.not_c_gamma())
        return {"format": FORMAT, "kind": "two_sided", "family": fam, "gamma": self.gamma, "ell": self.ell,
                "window": [fmt_rational(self.window[0]), fmt_rational(self.window[1])],
                "range": rng, "sides": chains, "c_gamma": comps, "gaps": gaps,
                "claim": f"{fam['name']}: C^{self.gamma} for {fam['param']} in {desc}; not C^{self.gamma} for {fam['param']} in {nots or 'nothing proved'}",
                "hypotheses": HYPOTHESES}

    def text(self) -> str:
        """A readable summary (every number exact, certified or an exact algebraic end)."""
        prm = self.family.param
        iv = lambda a, b, o1, o2: f"{'(' if o1 else '['}{fmt_decimal(a, 12)}, {fmt_decimal(b, 12)}{')' if o2 else ']'}"  # noqa: E731
        lines = [f"{self.family.name}: C^{self.gamma} from both sides, window [{fmt_decimal(self.window[0], 12)}, {fmt_decimal(self.window[1], 12)}]"]
        for lo, hi, o1, o2 in self.c_gamma():
            lines.append(f"  proved C^{self.gamma}:     {prm} in {iv(lo, hi, o1, o2)}")
        for p in self.not_c_gamma():
            lines.append(f"  proved not C^{self.gamma}: {prm} in {p.interval_text()}  (eigenvalue of T_{''.join(map(str, p.word))} "
                         f"beyond 2^-{len(p.word)} at level {p.g0})")
            if p.end is not None:
                e = p.end
                what = (f"{prm}* = {e['rational']}" if "rational" in e else
                        f"{prm}* = {e['decimal']}... (root of {e.get('defining_poly')} in {e['isolating']})")
                lines.append(f"      the true end: {what}")
        for a, b in self.gaps():
            lines.append(f"  undecided:            {prm} in [{fmt_decimal(a, 15)}, {fmt_decimal(b, 15)}] (width {fmt_decimal(b - a, 3, 'up')})"
                         if a != b else f"  undecided:            the point {prm} = {fmt_rational(a)}")
        for ci, sd in self.sides:
            if sd.reason and sd.reason != "ok":
                lines.append(f"  note ({'upper' if sd.direction > 0 else 'lower'} end of component {ci + 1}): {sd.reason}")
        return "\n".join(lines)

    def gap_width(self) -> Optional[Fraction]:
        g = self.gaps()
        return max((b - a for a, b in g), default=None) if g else None


# ------------------------------------------------------------------ the crossing (float search, estimates)
def _jsr_estimate(fm: N.FamilyMatrices, t: float, max_word: int = 8):
    T = fm.at(Fraction(t))
    r = search_words(T, max_word, top=1)
    return r[0] if r else (0.0, ())


def find_crossing(fm: N.FamilyMatrices, start: Fraction, end: Fraction) -> Optional[tuple[float, tuple]]:
    """ESTIMATE: the first ``t`` from ``start`` towards ``end`` where the float JSR of ``T_e(b_gamma(t))`` exceeds 1,
    and the word attaining it there (None if the scan sees none)."""
    a, b = float(start), float(end)
    prev = a
    hit = None
    for k in range(1, SCAN + 1):
        x = a + (b - a) * (k / SCAN) ** 2  # denser near the start
        r, w = _jsr_estimate(fm, x)
        if r > 1 + 1e-12:
            hit = (prev, x)
            break
        prev = x
    if hit is None:
        return None
    lo, hi = hit
    for _ in range(60):
        mid = (lo + hi) / 2
        if _jsr_estimate(fm, mid)[0] > 1 + 1e-12:
            hi = mid
        else:
            lo = mid
    return hi, _jsr_estimate(fm, hi + (hi - lo))[1]


def _eigen_sign(fm0: N.FamilyMatrices, word: tuple, t: float) -> Optional[int]:
    """ESTIMATE: the sign of the real eigenvalue of ``T_w(b_(gamma-1)(t))`` beyond ``2^-|w|`` (None: complex)."""
    T = float_matrices(fm0.at(Fraction(t)))
    P = np.eye(T[0].shape[0])
    for e in word:
        P = T[e] @ P
    ev = np.linalg.eigvals(P)
    c = 2.0 ** -len(word)
    big = [z for z in ev if abs(z) > c * (1 + 1e-9)]
    if not big:
        return None
    z = max(big, key=abs)
    if abs(z.imag) > 1e-9 * abs(z):
        return None
    return 1 if z.real > 0 else -1


def _necessary(family: Family, gamma: int, fm0: N.FamilyMatrices, word: tuple, sign: int, t_c: float, direction: int,
               bound: Fraction) -> tuple[Optional[N.NecessaryPiece], str]:
    """The necessary piece beyond the exact crossing near ``t_c``, up to ``bound`` (exclusive of roots)."""
    import flint

    from ..tension.ends import real_root_boxes, refine, sgn_at

    P, r = N.eigen_polynomial(fm0, word, sign)
    f = N._poly(P)
    if f.is_zero() or f.degree() < 1:
        return None, "eigenvalue polynomial constant"
    boxes = []
    _c, facs = f.factor()
    for g, _e in facs:
        for bx in real_root_boxes(g):
            boxes.append((g, bx))
    if not boxes:
        return None, "no exact crossing"
    g, (blo, bhi) = min(boxes, key=lambda gb: abs(float((gb[1][0] + gb[1][1]) / 2) - t_c))
    if g.degree() == 1:
        cf = g.coeffs()
        ts = Fraction(-int(cf[0]), int(cf[1]))
        inner, open_inner = ts, True
        end = {"rational": fmt_rational(ts), "decimal": fmt_decimal(ts, 20)}
    else:
        a, b = blo, bhi
        if sgn_at(g, a) == 0 or sgn_at(g, b) == 0 or sgn_at(g, a) == sgn_at(g, b):
            a, b = Fraction(float(blo)) - Fraction(1, 10 ** 9), Fraction(float(bhi)) + Fraction(1, 10 ** 9)
            if sgn_at(g, a) == sgn_at(g, b):
                return None, "crossing not isolated"
        a, b = refine(g, a, b, ROOT_WIDTH * max(1, abs(a)))
        end = N.exact_root_record(g, a, b)
        inner, open_inner = (b if direction > 0 else a), False
    # the far end: the bound, or before the next root of P
    far = bound
    for _g, (x, y) in boxes:
        if direction > 0 and x > inner and x < far + 0:
            far = min(far, x)
        if direction < 0 and y < inner and y > far:
            far = max(far, y)
    far_open = far != bound
    span = far - inner
    for _try in range(12):
        lo, hi = (inner, far) if direction > 0 else (far, inner)
        olo, ohi = (open_inner, far_open) if direction > 0 else (far_open, open_inner)
        piece = N.prove_piece(family, gamma, word, sign, lo, hi, olo, ohi, end, fm0, P, r)
        if piece is not None:
            return piece, "ok"
        span = span / 4
        far = inner + span
        far_open = False
        if span == 0:
            break
    return None, "a condition (eigenvalue sign, q, injectivity minor) not proved on the interval"


# ------------------------------------------------------------------ the whole range
def two_sided(family: Family, gamma: int, ell: int = 13, window=None, *, pieces=None, executor=None,
              stop: Fraction = STOP, max_steps: int = MAX_STEPS) -> TwoSidedResult:
    """Proved C^gamma, proved not C^gamma and the gap (module docstring).

    Preconditions: ``gamma >= 1`` and ``(1+z)^(gamma+1) | a_t`` for every ``t`` (raises SchemeError otherwise).
    ``window``, ``pieces``, ``executor`` go to :func:`subdivcert.tension.certify_range` unchanged.
    """
    from .. import tension

    if not isinstance(family, Family):
        raise SchemeError("two-sided ranges need a one-parameter Family")
    if gamma < 1:
        raise SchemeError("two-sided ranges need gamma >= 1 (the necessary side works at level gamma - 1)")
    if family.divisibility_points(gamma) is not None:
        raise SchemeError(f"two-sided ranges need (1+z)^{gamma + 1} | a_t for every {family.param}")
    kw = {}
    if pieces is not None:
        kw["pieces"] = pieces
    if executor is not None:
        kw["executor"] = executor
    rng = tension.certify_range(family, gamma, ell, window, **kw)
    win = rng.window
    fm = N.family_matrices(family, gamma, 1)
    fm0 = N.family_matrices(family, gamma - 1, N.L_WINDOW)
    sides = []
    comps = sorted(rng.components, key=lambda c: c.cover[0][0])
    rng.components = comps
    for ci, c in enumerate(comps):
        nxt_lo = comps[ci + 1].cover[0][0] if ci + 1 < len(comps) else win[1]
        prv_hi = comps[ci - 1].cover[-1][1] if ci > 0 else win[0]
        for direction, end in ((-1, c.lower), (+1, c.upper)):
            if end.type == "degenerate":
                f, f_open = end.t_out, True
            else:
                f, f_open = (c.cover[0][0] if direction < 0 else c.cover[-1][1]), False
            sd = Side(direction, f, f_open)
            sides.append((ci, sd))
            if end.type == "window":
                sd.reason = "the window ends the component"
                continue
            bound = nxt_lo if direction > 0 else prv_hi
            cross = find_crossing(fm, f, bound)
            if cross is None:
                sd.reason = "no crossing of the float JSR estimate up to the next component or the window"
                continue
            t_c, word = cross
            sign = _eigen_sign(fm0, word, t_c + direction * 1e-9 * max(1.0, abs(t_c)))
            if sign is None:
                sd.reason = f"the leading eigenvalue of T_{''.join(map(str, word))} beyond the crossing is complex (not handled)"
                continue
            piece, why = _necessary(family, gamma, fm0, word, sign, t_c, direction, bound)
            sd.piece = piece
            if piece is None:
                sd.reason = why
                continue
            target = piece.lo if direction > 0 else piece.hi
            if abs(target - f) > stop and not f_open:
                chain, f2, why = extend(family, gamma, f, target, direction, stop, max_steps)
                sd.chain, sd.frontier = chain, f2
                sd.reason = why
    return TwoSidedResult(family, gamma, ell, rng, sides, win)


def bench() -> dict:
    """``make bench`` timings (CPU seconds) of the two targets of issue 10 (the gaps beside them)."""
    import time

    from ..families import dfh_tension, dgl_four_point

    out = {}
    for key, fam, g in (("dgl_C1", dgl_four_point(), 1), ("dfh_tension_C2", dfh_tension(), 2)):
        t0 = time.process_time()
        res = two_sided(fam, g)
        t = time.process_time() - t0
        gw = res.gap_width()
        out[f"{key}_seconds_target_120"] = round(t, 2)
        out[f"{key}_gap_target_1e-5"] = None if gw is None else float(gw)
        out[f"{key}_verdict"] = "met" if (t <= 120 and gw is not None and gw <= Fraction(1, 10 ** 5)) else "missed"
    return out
