"""Re-proving many cover / outside intervals of one family quickly, with the same verdicts.

A cover entry ``[lo, hi, bound]`` is accepted iff its Taylor bound (the maximum
over classes j of ``T_j(lo, hi) = sum_{n in j} sum_k |d_{n,k}| r^k``) is
``<= bound``.  Computing all ``2^l`` classes costs one full Kronecker product
(:meth:`DifferenceFamily.expand`); a single class is ~1000x cheaper
(:func:`class_upper`).  The speed-up rests on one lemma.

**Lemma (monotonicity).**  If ``[lo', hi'] ⊆ [lo, hi]`` then
``T_j(lo', hi') <= T_j(lo, hi)`` for every class j.  *Proof.*  Per
coefficient ``c``: with midpoints ``m, m'``, radii ``r, r'`` and ``δ = m' - m``,
``d'_k = sum_{i>=k} C(i,k) d_i δ^(i-k)``, so ``sum_k |d'_k| r'^k <=
sum_i |d_i| (|δ| + r')^i <= sum_i |d_i| r^i`` because ``|δ| + r' <= r``.  Sum
over the class.  ∎

So per-class upper bounds ``U_j`` of ``T_j`` over the hull of a run of
consecutive cover entries (the envelope bound of
:meth:`DifferenceFamily.envelope_upper`, which is ``>= T_j``, three cheap
univariate products) are valid on every entry; only the "hot" classes with
``U_j > bound`` are recomputed per entry, one class at a time, or the run is
split and the hulls recomputed, whichever is cheaper.  Timing only chooses the
order of work, never the verdict.  An entry is rejected exactly when some
class has ``T_j > bound``, i.e. exactly when the contract rejects it.

Outside entries ``[lo, hi, lbound]`` need one class j with
``L_j = sum_{n in j} max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k) >= lbound``.
The same lemma holds the other way round for these lower bounds: if
``I' ⊆ I`` then ``L_j(I') >= L_j(I)``.  *Proof.*  Per coefficient,
``|d'_0| = |c(m')| >= |d_0| - sum_{i>=1} |d_i| |δ|^i`` and
``sum_{k>=1} |d'_k| r'^k <= sum_i |d_i| ((|δ| + r')^i - |δ|^i)``, so
``|d'_0| - sum_{k>=1} |d'_k| r'^k >= |d_0| - sum_{i>=1} |d_i| (|δ| + r')^i
>= |d_0| - sum_{i>=1} |d_i| r^i``; ``max(0, .)`` and the class sum keep the
order.  ∎  So a run of consecutive outside entries is accepted at once when one
class has ``L_j >= max lbound`` on the run's hull; otherwise the run is halved,
and a single entry gets the classes that worked before, the largest classes at
its midpoint, and finally all classes (the contract's full test) before it is
rejected.
"""
from __future__ import annotations

import bisect
import time
from fractions import Fraction

from .expansion import DifferenceFamily, class_lower, class_upper, float_down, float_up
from .result import Reject


class CoverVerifier:
    def __init__(self, fam: DifferenceFamily):
        self.fam = fam
        self.t_env = None  # seconds per envelope (three univariate products), measured
        self.t_class = None  # seconds per class, measured (running average)
        self.n_env = self.n_class = self.n_full = 0
        self._good_outside: list[int] = []

    # ------------------------------------------------------------ timing
    def _envelope(self, lo, hi):
        t = time.perf_counter()
        U = self.fam.envelope_upper((lo + hi) / 2, (hi - lo) / 2)
        self.t_env = time.perf_counter() - t if self.t_env is None else self.t_env
        self.n_env += 1
        return U

    def _class_up(self, j, lo, hi):
        t = time.perf_counter()
        v = class_upper(self.fam, j, lo, hi)
        dt = time.perf_counter() - t
        self.t_class = dt if self.t_class is None else 0.9 * self.t_class + 0.1 * dt
        self.n_class += 1
        return v

    # ------------------------------------------------------------- cover
    def verify_cover(self, cover: list[tuple[Fraction, Fraction, Fraction]], what: str) -> None:
        """Raise :class:`Reject` naming the first entry whose Taylor bound exceeds its bound."""
        self._node(cover, list(range(len(cover))), None, what)

    def _reject(self, cover, i, tb, what):
        lo, hi, bd = cover[i]
        raise Reject(f"{what}[{i}] = [{lo}, {hi}]: Taylor bound {float(tb):.17g} exceeds the claimed bound {bd}")

    def _node(self, cover, items, U, what, refined=False):
        """``U``: per-class upper bounds of ``T_j`` valid on every entry of ``items`` (or None)."""
        M = self.fam.M
        lo, hi = cover[items[0]][0], cover[items[-1]][1]
        if U is None or len(items) > 1:
            V = self._envelope(lo, hi)  # upper bounds of T_j(hull) >= T_j(entry) (lemma)
            U = V if U is None else [min(a, b) for a, b in zip(U, V)]
        order = sorted(range(M), key=lambda j: -U[j])  # classes by decreasing U_j (floats rounded up)
        neg = [-U[j] for j in order]  # increasing
        # hot classes of entry i: the prefix of `order` with U_j > (bound_i rounded down); the
        # others have T_j <= U_j <= bound_i exactly
        hot = [order[:bisect.bisect_left(neg, -float_down(cover[i][2]))] for i in items]
        npairs = sum(len(h) for h in hot)
        if len(items) == 1 and not refined and npairs > 1 and npairs * (self.t_class or 1) > 2 * self.t_env:
            V = self._envelope(lo, hi)  # the entry's own envelope: fewer hot classes
            return self._node(cover, items, [min(a, b) for a, b in zip(U, V)], what, True)
        if self.t_class is None and npairs:
            i0 = next(k for k, h in enumerate(hot) if h)
            self._class_up(hot[i0][0], *cover[items[i0]][:2])  # calibrate the per-class cost
        # direct when cheap, or when a split cannot help much (few hot classes per entry)
        direct = len(items) == 1 or npairs * (self.t_class or 0) <= 2 * self.t_env or npairs <= 4 * len(items)
        if direct:
            for i, hs in zip(items, hot):
                lo, hi, bd = cover[i]
                if len(hs) * (self.t_class or 0) > 8 * self.t_env:  # cheaper: all classes at once
                    self.n_full += 1
                    tb = max(self.fam.expand((lo + hi) / 2, (hi - lo) / 2).upper_class_sums())
                    if tb > bd:
                        self._reject(cover, i, tb, what)
                    continue
                for j in hs:
                    tb = self._class_up(j, lo, hi)
                    if tb > bd:
                        self._reject(cover, i, tb, what)
            return
        h = len(items) // 2
        self._node(cover, items[:h], U, what)
        self._node(cover, items[h:], U, what)

    def others_below_one(self, lo, hi, skip) -> tuple[bool, int, Fraction]:
        """Every class not in ``skip`` has Taylor bound < 1 on ``[lo, hi]`` (contract test;
        the envelope only decides which classes need the exact per-class bound)."""
        U = self._envelope(lo, hi)
        for j in range(self.fam.M):
            if j in skip or U[j] < 1:
                continue
            v = self._class_up(j, lo, hi)
            if not v < 1:
                return False, j, v
        return True, -1, Fraction(0)

    # ----------------------------------------------------------- outside
    def verify_outside_all(self, outside: list[tuple[Fraction, Fraction, Fraction]]):
        """Index of the first outside entry that is not re-proved, or None (all re-proved)."""
        return self._runs(outside, sorted(range(len(outside)), key=lambda i: outside[i][0]))

    def _runs(self, outside, order):
        """Split the (sorted) entries into contiguous runs and re-prove each run."""
        runs, cur = [], []
        for i in order:
            if cur and outside[cur[-1]][1] != outside[i][0]:
                runs.append(cur)
                cur = []
            cur.append(i)
        if cur:
            runs.append(cur)
        for run in runs:
            bad = self._out_node(outside, run)
            if bad is not None:
                return bad
        return None

    def _out_node(self, outside, items):
        """Accept the entries of a run whose lbound the hull's lower bound already proves
        (lemma above), recurse on the rest; small runs where that does not pay go entry by entry."""
        if len(items) == 1:
            return None if self.verify_outside(*outside[items[0]]) else items[0]
        lo, hi = outside[items[0]][0], outside[items[-1]][1]
        L = max([class_lower(self.fam, j, lo, hi) for j in self._good_outside[:1]], default=Fraction(0))
        rest = [i for i in items if outside[i][2] > L]
        if len(rest) == len(items) and len(items) > 64:
            h = len(items) // 2
            bad = self._out_node(outside, items[:h])
            return bad if bad is not None else self._out_node(outside, items[h:])
        if 2 * len(rest) > len(items):  # the hull did not pay: one entry at a time
            for i in rest:
                if not self.verify_outside(*outside[i]):
                    return i
            return None
        return self._runs(outside, rest)  # contiguous sub-runs of the remaining entries

    def verify_outside(self, lo: Fraction, hi: Fraction, lb: Fraction) -> bool:
        """True iff some class has Taylor lower bound >= lb on [lo, hi] (the contract's test).

        Tried in order (each a sufficient condition, the last one the contract's test
        itself): classes that worked before; the envelope lower bound of every class
        (``<= L_j``, :meth:`DifferenceFamily.envelope_lower`); the exact ``L_j`` of the
        classes with the largest envelope lower bounds; all classes exactly."""
        for j in list(self._good_outside):
            if class_lower(self.fam, j, lo, hi) >= lb:
                return True
        env = self.fam.envelope_lower((lo + hi) / 2, (hi - lo) / 2)
        order = sorted(range(self.fam.M), key=lambda j: -env[j])
        if env[order[0]] >= float_up(lb.numerator, lb.denominator):
            self._remember(order[0])
            return True
        for j in order[:6]:
            if class_lower(self.fam, j, lo, hi) >= lb:
                self._remember(j)
                return True
        self.n_full += 1
        low = self.fam.expand((lo + hi) / 2, (hi - lo) / 2).lower_class_sums()
        j = max(range(self.fam.M), key=lambda j: low[j])
        if low[j] >= lb:
            self._remember(j)
            return True
        return False

    def _remember(self, j):
        if j in self._good_outside:
            self._good_outside.remove(j)
        self._good_outside.insert(0, j)
        del self._good_outside[3:]

    # --------------------------------------------------------- at a point
    def at_least_one_at(self, t: Fraction, candidates) -> tuple[bool, Fraction]:
        """Is ``N_l(t) >= 1``?  Exact: a single class sum >= 1 proves it; else all classes."""
        for j in candidates:
            v = class_upper(self.fam, j, t, t + 0)  # radius 0: the exact class sum at t
            if v >= 1:
                return True, v
        N = self.fam.norm_at(t)
        return N >= 1, N
