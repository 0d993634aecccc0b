"""The range engine: search, whole-interval proofs and exact endpoints for ``a_t = a0 + t a1``.

How a window is decided (every step either proves something or leaves a piece "undecided";
nothing is ever claimed from a float):

1. **Outside pieces** are proved by a sign vector (contract v1.1, outside test (b)): for a
   class j and the signs ``eps_n`` of its coefficients at the piece's midpoint m,
   ``N_l(t) >= |sum_n eps_n c_n(t)| >= Q_j(t)``, ``Q_j(m) > 1`` and ``Q_j - 1`` has no real
   root in the open piece (FLINT root isolation; exact signs), so ``Q_j >= 1`` on it.  Such a proof holds on wide intervals: far from
   a component N is large, near one the deciding class has fixed signs and ``Q_j = P_j``
   right up to the endpoint.
2. **Search** (estimates only): float class sums at midpoints; a piece whose proof fails is
   split; a midpoint whose float ``N_l < 1`` starts a component, after a rigorous check of that
   point (split-product enclosure, :mod:`subdivcert.splitprod`).
3. **Ends**: Illinois iterations on the float ``N_l - 1`` from the inside point, then the
   exact phase: the hot classes' signed polynomials ``P_j``, their first root of ``P_j - 1``,
   an irreducible factor over Q, a dyadic bracket of width <= ``1e-12 max(1,|t|)/4`` (so the
   bracket rule holds by construction), the exact-endpoint block, or a degenerate (open) end
   where the root is rational and ``N_l = 1`` there exactly.
4. **Cover** of a component by bisection from the whole component down: an entry is proved
   when every class is either below the rigorous store bound (:mod:`.store`) or bounded one at
   a time, by its exact Taylor bound or by the signed test (contract v1.1, cover test (b));
   next to an end the signed test holds on a wide interval, so no geometric refinement toward
   the end is needed.

A deterministic budget (``max_evals``: float evaluations plus rigorous all-class bounds) stops
the work; what is not decided then is listed as undecided and the kind is ``unknown``:
``empty`` only when the whole window is proved outside.
"""
from __future__ import annotations

import math
from fractions import Fraction
from typing import Callable, Optional

import numpy as np

from .. import norms, splitprod
from ..certificates import family_record
from ..laurent import to_fraction
from ..schemes import Family, SchemeError
from . import ends as E
from .problem import Problem
from .results import Component, End, PointResult, RangeProgress, RangeResult
from .store import build_store
from .window import default_window

HOTMAX = 24  # classes handled one at a time in a cover entry (more: split the entry)
WARMMAX = 512  # a child entry re-centres only its parent's hot classes, unless there are more than this
MAX_EVALS = 600


def _dyadic_mid(lo: Fraction, hi: Fraction) -> Fraction:
    """A short dyadic point in the middle half of ``[lo, hi]`` (readable certificates, exact)."""
    w = hi - lo
    step = Fraction(2) ** math.floor(math.log2(w / 4)) if w > 0 else Fraction(1)
    m = (lo + hi) / 2
    c = Fraction(math.floor(m / step)) * step
    return c if lo < c < hi else m


class _Budget(Exception):
    pass


class Engine:
    def __init__(self, prob: Problem, window: tuple[Fraction, Fraction], max_evals: int, progress, exact_ends: bool):
        self.prob = prob
        self.wlo, self.whi = window
        self.max_evals = max_evals
        self.progress = progress
        self.exact_ends = exact_ends
        self.evals = 0
        self.stats: dict = {}
        self.components: list[Component] = []
        self.outside: list[tuple] = []
        self.undecided: list[tuple[Fraction, Fraction]] = []
        self.exhausted = False

    # ------------------------------------------------------------------ accounting
    def _tick(self, what: str, n: int = 1):
        self.evals += n
        self.stats[what] = self.stats.get(what, 0) + n
        if self.evals > self.max_evals:
            raise _Budget()

    def floats(self, t: Fraction) -> np.ndarray:
        if t not in self.prob._float_cache:
            self._tick("float_evals")
        return self.prob.float_classes(t)

    # ------------------------------------------------------------------ outside proofs
    def outside_eps(self, j: int, lo: Fraction, hi: Fraction) -> bool:
        """Contract v1.1 outside test (b) with class j: ``Q_j >= 1`` on ``[lo, hi]`` (proved)."""
        cp = self.prob.classes(j)
        m = (lo + hi) / 2
        V, S = cp.int_values(m)
        if sum(abs(v) for v in V) <= S:  # Q_j(m) = N_j(m) <= 1: cannot work
            return False
        eps = [(v > 0) - (v < 0) for v in V]
        Q = cp.combination(eps)
        self.stats["eps_tests"] = self.stats.get("eps_tests", 0) + 1
        return E.no_root_in_open(E.rat_poly_int(Q, cp.den, Fraction(1)), lo, hi)

    # ------------------------------------------------------------------ the search
    def run(self, name: str = "", gamma: int = 0) -> None:
        stack = [(self.wlo, self.whi, ())]
        width = self.whi - self.wlo
        try:
            while stack:
                lo, hi, hints = stack.pop()
                self._piece(lo, hi, hints, stack)
                if self.progress is not None:
                    done = sum(o[1] - o[0] for o in self.outside) + sum(c.cover[-1][1] - c.cover[0][0] for c in self.components)
                    self.progress(RangeProgress(name, gamma, float(done / width), len(self.outside) + len(self.components),
                                                len(stack), self.evals, self.max_evals))
        except _Budget:
            self.exhausted = True
            self.undecided.extend((lo_, hi_) for lo_, hi_, _ in stack)
            self.undecided.append((lo, hi))

    def _piece(self, lo, hi, hints, stack) -> None:
        for j in hints:
            if self.outside_eps(j, lo, hi):
                self.outside.append((lo, hi, Fraction(1), j))
                return
        m = _dyadic_mid(lo, hi)
        S = self.floats(m)
        if float(S.max()) < 1:
            comp = self._component(m, lo, hi)
            if comp is not None:
                c, lo_out, hi_out, jl, ju = comp
                self.components.append(c)
                if hi_out < hi:
                    stack.append((hi_out, hi, (ju,) if ju is not None else ()))
                if lo < lo_out:
                    stack.append((lo, lo_out, (jl,) if jl is not None else ()))
                return
        order = [int(j) for j in np.argsort(-S, kind="stable")[:3]]
        for j in order:
            if j not in hints and self.outside_eps(j, lo, hi):
                self.outside.append((lo, hi, Fraction(1), j))
                return
        if hi - lo <= E.tol(max(abs(lo), abs(hi))) / 64:
            self.undecided.append((lo, hi))
            return
        keep = tuple(dict.fromkeys(list(hints[:1]) + order[:2]))
        stack.append((m, hi, keep))
        stack.append((lo, m, keep))

    # ------------------------------------------------------------------ a component
    def _inside_proved(self, t: Fraction) -> Optional[bool]:
        """Rigorous: True if ``N_l(t) < 1`` (split-product enclosure), False if ``>= 1``, None if undecided."""
        p = self.prob
        self._tick("point_enclosures")
        Dm, Er = splitprod.taylor_split(p.B0, p.B1, p.D, p.ell, t)
        lo, hi = splitprod.class_sums_bounds(Dm, Er, p.e, p.ell)
        if float(hi.max()) < 1:
            return True
        if float(lo.max()) >= 1:
            return False
        return None

    def _component(self, m, lo, hi):
        """The component around the float-inside point ``m`` of ``[lo, hi]``, proved; or None
        (then ``[lo, hi]`` is split further by the caller's search)."""
        if self._inside_proved(m) is not True:
            return None
        ends = {}
        for direction, bound in ((-1, lo), (+1, hi)):
            ends[direction] = self._find_end(m, bound, direction)
            if ends[direction] is None:
                return None
        lo_in = ends[-1]["t_in"]
        hi_in = ends[+1]["t_in"]
        store = build_store(self.prob, lo_in, hi_in)
        self._tick("stores")
        ends_made = {}
        for direction in (-1, +1):
            info = ends[direction]
            for _attempt in range(3):
                e = self._make_end(info, direction, store, m)
                if e is not None or info["kind"] != "root":
                    break
                # not proved at this resolution (signs varying over the float bracket): narrow it
                a, b = self._illinois(info["a"], info["b"], 12)
                info = self._exact_phase(a, b, direction)
                if info is None:
                    break
            if e is None:
                return None
            ends_made[direction] = e
        a = ends_made[-1][0].t_in
        b = ends_made[+1][0].t_in
        cover = self._cover(store, a, b)
        if cover is None:
            return None
        comp = Component(cover, ends_made[-1][0], ends_made[+1][0])
        return comp, ends_made[-1][0].t_out, ends_made[+1][0].t_out, ends_made[-1][1], ends_made[+1][1]

    # ------------------------------------------------------------------ ends
    def _find_end(self, m: Fraction, bound: Fraction, direction: int) -> Optional[dict]:
        """Locate the end beyond ``m`` toward ``bound``: a window cut, or the data of an exact root."""
        window_end = bound == (self.wlo if direction < 0 else self.whi)
        Sb = self.floats(bound)
        if window_end and float(Sb.max()) < 1:
            return {"kind": "window", "t_in": bound}
        a, b = self._illinois(m, bound, 8)
        return self._exact_phase(a, b, direction)

    def _illinois(self, a: Fraction, b: Fraction, halvings: int) -> tuple[Fraction, Fraction]:
        """Narrow a float bracket (``N(a) < 1 <= N(b)``, estimates) by ``2^halvings`` at least,
        by Illinois steps on ``max_j S_j - 1`` (estimates only: the exact phase decides)."""
        fa = float(self.floats(a).max()) - 1
        fb = max(float(self.floats(b).max()) - 1, 1e-300)
        W = abs(b - a)
        side = 0
        for _ in range(4 * halvings + 8):
            if abs(b - a) <= W / 2 ** halvings or abs(b - a) <= E.tol(b) / 4:
                break
            # Illinois step, clamped to the middle 80% of the bracket, rounded to a short dyadic
            x = a + (b - a) * Fraction(min(0.9, max(0.1, fa / (fa - fb))))
            x = _short_between(a, b, x)
            fx = float(self.floats(x).max()) - 1
            if fx < 0:
                a, fa = x, fx
                if side == -1:
                    fb /= 2
                side = -1
            else:
                b, fb = x, max(fx, 1e-300)
                if side == 1:
                    fa /= 2
                side = 1
        return a, b

    def _exact_phase(self, a: Fraction, b: Fraction, direction: int) -> Optional[dict]:
        """The hot classes at the float bracket ``[a, b]`` (a inside): their signed polynomials and
        the first root of ``P_j - 1`` beyond ``a``.  Retries with a narrower bracket if needed."""
        p = self.prob
        for attempt in range(6):
            Sb = self.floats(b)
            Sa = self.floats(a)
            top = float(Sb.max())
            cand = [int(j) for j in np.argsort(-Sb, kind="stable")[:4 + 2 * attempt] if Sb[j] >= min(1.0, top) - 0.05]
            for j in np.argsort(-Sa, kind="stable")[:2]:
                if int(j) not in cand:
                    cand.append(int(j))
            lo_, hi_ = min(a, b), max(a, b)
            mid = (a + b) / 2
            best = None
            for j in cand:
                cp = p.classes(j)
                signs = cp.signs_at(mid)
                P = cp.combination(signs)
                R = E.rat_poly_int(P, cp.den, Fraction(1))
                if R.is_zero():
                    continue
                _, facs = R.factor()
                for f, _mult in facs:
                    if f.degree() < 1:
                        continue
                    for x, y in E.real_root_boxes(f):
                        if y < lo_ or x > hi_:
                            continue
                        key = x if direction > 0 else -y
                        if best is None or key < best[0]:
                            best = (key, j, f, (x, y), signs)
            if best is not None:
                _, j, f, box, signs = best
                return {"kind": "root", "t_in": a, "a": a, "b": b, "class": j, "f": f, "box": box, "hot": cand}
            # no root among the candidates: narrow the bracket by float bisection and retry
            for _ in range(8):
                x = _short_between(a, b, (a + b) / 2)
                if float(self.floats(x).max()) < 1:
                    a = x
                else:
                    b = x
        return None

    def _others_ok(self, store):
        def ok(a: Fraction, b: Fraction, skip: set) -> bool:
            self._tick("store_bounds")
            up = self._upper(store, a, b)
            for j in range(self.prob.M):
                if j in skip or up[j] < 1:
                    continue
                if not self.prob.classes(j).upper(a, b) < 1:
                    return False
            return True
        return ok

    def _make_end(self, info: dict, direction: int, store, m: Fraction):
        """``(End, deciding class)`` for one end, proved as far as it is claimed."""
        p = self.prob
        if info["kind"] == "window":
            t = info["t_in"]
            return End("window", t, t, "window"), None
        f, box, jd = info["f"], info["box"], info["class"]
        t0 = E.rational_root(f)
        if t0 is not None:
            # a rational end: open (degenerate) if N_l(t0) = 1 exactly and the one-sided argument holds
            if self._norm_is_one(t0):
                for k in (12, 20, 28, 36, 44):
                    r = abs(m - t0) / 2 ** k
                    if r > 0 and E.degenerate_ok(p, store, t0, r, -direction):
                        wend = self.wlo if direction < 0 else self.whi
                        if (direction < 0 and t0 >= wend) or (direction > 0 and t0 <= wend):
                            return End("degenerate", t0 - direction * r, t0, "norm"), jd
            width = E.tol(t0) / 8
            lo_b, hi_b = t0 - width, t0 + width
        else:
            width = E.tol(box[0]) / 4
            lo_b, hi_b = E.dyadic_box(f, box, width)
        t_in, t_out = (hi_b, lo_b) if direction < 0 else (lo_b, hi_b)
        wlo, whi = self.wlo, self.whi
        if not (wlo <= t_out <= whi):
            if t0 is not None and (t0 == wlo or t0 == whi):
                t_out = t0  # the root is the window end itself: N(t_out) >= 1 holds there
            else:
                return None
        # N(t_out) >= 1 exactly, by the deciding class alone
        if not p.classes(jd).value_abs(t_out) >= 1:
            return None
        end = End("bracket", t_in, t_out, "norm")
        if self.exact_ends:
            ex, why = E.exact_end(p, info["hot"], {}, jd, f, t_in, t_out, direction, self._others_ok(store))
            end.exact = ex
            if ex is None:
                end.reason = why
        else:
            end.reason = "exact layer skipped on request"
        return end, jd

    def _norm_is_one(self, t: Fraction) -> bool:
        """Exact test ``N_l(t) == 1`` (split enclosure picks the candidate classes, exact sums decide)."""
        p = self.prob
        Dm, Er = splitprod.taylor_split(p.B0, p.B1, p.D, p.ell, t)
        lo, hi = splitprod.class_sums_bounds(Dm, Er, p.e, p.ell)
        if float(lo.max()) > 1 or float(hi.max()) < 1:
            return False
        cands = [j for j in range(p.M) if hi[j] >= 1]
        if len(cands) > 256:
            return norms.norm_exact(p.at(t), p.ell) == 1
        return max(p.classes(j).value_abs(t) for j in cands) == 1

    # ------------------------------------------------------------------ the cover
    def _cover(self, store, a: Fraction, b: Fraction) -> Optional[list]:
        """Bisection from the whole ``[a, b]`` down; a child inherits its parent's per-class
        bounds (valid on the child: monotonicity of the Taylor bound) and re-evaluates only
        the classes that were not below 1 there."""
        if not a < b:
            return None
        todo = [(a, b, None)]
        done = []
        while todo:
            x, y, inherited = todo.pop()
            ent, up = self._entry(store, x, y, inherited)
            if ent is not None:
                done.append(ent)
                continue
            if y - x <= E.tol(max(abs(x), abs(y))):
                return None
            mm = _dyadic_mid(x, y)
            todo.append((mm, y, up))
            todo.append((x, mm, up))
        done.sort(key=lambda e: e[0])
        return done

    def _upper(self, store, x: Fraction, y: Fraction, inherited=None) -> np.ndarray:
        """Rigorous per-class upper bounds on ``[x, y]``: the inherited (parent) bounds or the cheap
        non-re-centred filter, then the re-centred bound for the classes still not below 1 (all of
        them at once when there are many).  Which is used is a speed choice; all are rigorous."""
        up = store.upper_fast(x, y)
        if inherited is not None:
            up = np.minimum(up, inherited)
        warm = [int(j) for j in np.nonzero(up >= 1)[0]]
        if len(warm) > WARMMAX:  # hopeless for this entry (more hot classes than HOTMAX): split it
            return up
        for j, v in store.upper_classes(warm, x, y).items():
            up[j] = min(up[j], v)
        return up

    def _entry(self, store, x: Fraction, y: Fraction, inherited=None):
        """``((x, y, bound, hot) or None, per-class float bounds)``: ``N_l <= bound < 1`` on
        ``[x, y]`` proved, or None; the bounds are passed on to the children."""
        self._tick("store_bounds")
        up = self._upper(store, x, y, inherited)
        hot = [int(j) for j in np.nonzero(up >= 1)[0]]
        if len(hot) > HOTMAX:
            return None, up
        cold = up[up < 1]
        cold_max = Fraction(float(cold.max())) if len(cold) else Fraction(0)
        hb = []
        for j in hot:
            cp = self.prob.classes(j)
            tj = cp.upper(x, y)
            if tj < 1:
                hb.append(tj)
                continue
            sb = E.signed_bound(cp, x, y)
            if sb is None:
                return None, up
            hb.append(sb)
        target = cold_max + (1 - cold_max) / 2  # slack for the checker's own (coarser) filter
        bound = E.short_bound(max(hb + [target]))
        if not bound < 1:
            return None, up
        return (x, y, bound, tuple(hot)), up

    # ------------------------------------------------------------------ the result
    def result(self, frec, gamma, ell) -> RangeResult:
        res = RangeResult(frec, gamma, ell, "interval", (self.wlo, self.whi))
        res.components = sorted(self.components, key=lambda c: c.cover[0][0])
        res.outside = sorted(self.outside, key=lambda o: o[0])
        res.undecided = sorted(self.undecided)
        res.stats = dict(self.stats)
        if self.undecided:
            res.kind = "unknown"
            res.reason = ((f"evaluation budget ({self.max_evals}) exhausted" if self.exhausted else
                           f"{len(self.undecided)} piece(s) not decided")
                          + "; nothing is claimed about the undecided pieces")
        elif not res.components:
            res.kind = "empty"
            res.reason = "norm"
        return res


def _short_between(a: Fraction, b: Fraction, x: Fraction) -> Fraction:
    """A short dyadic close to x strictly between a and b (exact; only for readable numbers)."""
    lo, hi = min(a, b), max(a, b)
    w = hi - lo
    k = math.floor(math.log2(w)) - 6 if w > 0 else 0
    step = Fraction(2) ** k
    c = Fraction(math.floor(x / step)) * step
    if lo < c < hi:
        return c
    return (lo + hi) / 2


_TICKED = ("float_evals", "point_enclosures", "stores", "store_bounds")  # the stats that count toward max_evals
PIECES = 4  # sub-windows of a split run (``pieces=`` / ``executor=``): fixed, so the result does not depend on jobs


def certify_range(family: Family, gamma: int, ell: int, window=None, *, progress: Optional[Callable[[RangeProgress], None]] = None,
                  exact_ends: bool = True, max_evals: int = MAX_EVALS, executor=None, pieces: Optional[int] = None) -> RangeResult:
    """The set of t in ``window`` with ``(1+z)^(gamma+1) | a_t`` and ``N_l(b_gamma(t)) < 1``.

    Preconditions: ``family`` is a :class:`Family`, ``gamma >= 0``, ``ell >= 1``;
    ``window`` is ``None`` (then :func:`default_window`, proved to contain the
    whole set) or a pair of rationals ``lo < hi``.  ``progress`` (optional) is called with a
    :class:`RangeProgress` after every decided piece.  See the module docstring for what is
    proved.  Undecided pieces are listed in ``.undecided`` (kind ``unknown``); they are not
    claimed either way.

    Split runs: with ``pieces=P`` or an ``executor`` (a ``concurrent.futures`` executor or
    :class:`~subdivcert.tension.DaskExecutor`), the window is cut into ``P`` (default
    :data:`PIECES`) equal sub-windows, each certified on its own (in parallel through the
    executor), and the results are stitched: a component cut by an inner boundary on both sides
    becomes one component.  The result depends on ``P`` only, never on the executor or the number
    of workers (byte-identical certificates).
    """
    if not isinstance(family, Family):
        raise SchemeError("certify_range needs a one-parameter Family")
    family.check_convergence_conditions()  # a_t(1) = 2 for every t: the theorem needs it
    if gamma < 0 or ell < 1:
        raise SchemeError("need gamma >= 0 and ell >= 1")
    frec = family_record(family)
    pts = family.divisibility_points(gamma)
    if pts is not None:
        return certify_points(family, frec, gamma, ell, pts)
    b0, b1 = family.difference(gamma)
    prob = Problem(b0, b1, ell)
    if window is None:
        window = default_window(family, gamma, ell, prob)
    wlo, whi = to_fraction(window[0]), to_fraction(window[1])
    if not wlo < whi:
        raise SchemeError("window must satisfy lo < hi")
    if pieces is not None or executor is not None:
        P = pieces or PIECES
        cuts = [wlo + (whi - wlo) * k / P for k in range(P + 1)]
        tasks = [((family.name, family.a0, family.a1, family.param), gamma, ell, (cuts[k], cuts[k + 1]), exact_ends, max_evals)
                 for k in range(P)]
        results: list[RangeResult] = []
        if executor is not None:
            for k, r in enumerate(executor.map(_piece_task, tasks)):  # in order, as the pieces finish
                results.append(r)
                if progress is not None:
                    progress(RangeProgress(frec["name"], gamma, (k + 1) / P, _leaves(results), P - k - 1,
                                           _ticks(results), max_evals * P))
        else:
            for k, t in enumerate(tasks):
                results.append(_piece_task(t, _piece_progress(progress, k, P, results, max_evals * P)))
        return stitch(results, frec, gamma, ell, (wlo, whi))
    eng = Engine(prob, (wlo, whi), max_evals, progress, exact_ends)
    eng.run(frec["name"], gamma)
    return eng.result(frec, gamma, ell)


def _piece_task(args, progress=None) -> RangeResult:
    """Top-level (picklable) task of a split run: one sub-window."""
    (name, a0, a1, param), gamma, ell, window, exact_ends, max_evals = args
    return certify_range(Family(name, a0, a1, param), gamma, ell, window, exact_ends=exact_ends, max_evals=max_evals,
                         progress=progress)


def _ticks(results) -> int:
    return sum(v for r in results for k, v in r.stats.items() if k in _TICKED)


def _leaves(results) -> int:
    return sum(len(r.components) + len(r.outside) for r in results)


def _piece_progress(progress, k: int, P: int, done: list, budget: int):
    """Piece ``k`` of ``P`` reports its progress as a share of the whole window, its counts
    added to those of the ``done`` pieces (display only)."""
    if progress is None:
        return None
    evals, leaves = _ticks(done), _leaves(done)
    return lambda ev: progress(ev._replace(fraction=(k + ev.fraction) / P, leaves=leaves + ev.leaves,
                                           pending=ev.pending + P - k - 1, evals=evals + ev.evals, max_evals=budget))


def stitch(results: list[RangeResult], frec: dict, gamma: int, ell: int, window) -> RangeResult:
    """One result from the results of consecutive sub-windows (see :func:`certify_range`).

    A component whose upper end is a window cut at an inner boundary ``b`` and the next piece's
    component whose lower end is a window cut at ``b`` are one component (their covers meet at
    ``b``).  A window cut at an inner boundary without its partner is not an end: that component
    is dropped and its span listed as undecided (never claimed)."""
    wlo, whi = window
    res = RangeResult(frec, gamma, ell, "interval", (wlo, whi))
    comps: list[Component] = []
    for r in results:
        res.outside.extend(r.outside)
        res.undecided.extend(r.undecided)
        for k, v in r.stats.items():
            res.stats[k] = res.stats.get(k, 0) + v
        for c in r.components:
            if comps and comps[-1].upper.type == "window" and c.lower.type == "window" \
                    and comps[-1].upper.t_in == c.lower.t_in and comps[-1].upper.t_in not in (wlo, whi):
                prev = comps.pop()
                c = Component(prev.cover + c.cover, prev.lower, c.upper)
            comps.append(c)
    for c in comps:
        inner = [e for e in (c.lower, c.upper) if e.type == "window" and e.t_in not in (wlo, whi)]
        if inner:
            res.undecided.append((c.cover[0][0], c.cover[-1][1]))
        else:
            res.components.append(c)
    res.outside.sort(key=lambda o: o[0])
    res.undecided.sort()
    if res.undecided:
        res.kind = "unknown"
        res.reason = f"{len(res.undecided)} piece(s) not decided; nothing is claimed about the undecided pieces"
    elif not res.components:
        res.kind = "empty"
        res.reason = "norm"
    return res


def certify_points(family, frec, gamma, ell, pts) -> RangeResult:
    if not pts:
        return RangeResult(frec, gamma, ell, "empty", reason="divisibility")
    res = RangeResult(frec, gamma, ell, "point")
    for t in pts:
        b = family.at(t).difference(gamma)
        best = None
        for l in range(1, ell + 1):
            v = norms.norm_exact(b, l)
            if v < 1:
                best = (l, v)
                break
        if best is None:
            best = (ell, norms.norm_exact(b, ell))
        res.points.append(PointResult(t, best[0], best[1], best[1] < 1))
    return res
