"""Re-proving the cover, outside, bracket and degenerate claims of a range certificate
(contract v1.1, ``docs/certificates.md``): exact tests, with fast filters that only decide
which exact tests to run.

**What is proved.**  Every verdict is one of the contract's exact tests on the exact class
polynomials (:mod:`.classpoly`): for a cover entry, every class j passes (a) ``T_j <= bound``
or (b) the signed test; for an outside entry some class passes (a) or (b).  A class is
*settled* without its exact test only by a rigorous upper bound of ``T_j`` (a fixed-point
Taylor store, :mod:`.store`, whose error bound is proved there) that is already ``<= bound``.

**What is only speed.**  The stores themselves (which classes need the exact test), the order
of the classes tried for an outside entry (the entry's hint, classes that worked before,
the largest classes at the midpoint), the hints of the certificate, and the grouping of
consecutive entries below.

**Lemma (monotonicity).**  If ``[lo', hi'] ⊆ [lo, hi]`` then ``T_j(lo', hi') <= T_j(lo, hi)``
for every class j.  *Proof.*  Per coefficient ``c``: with midpoints ``m, m'``, radii
``r, r'`` and ``δ = m' - m``, ``d'_k = sum_{i>=k} C(i,k) d_i δ^(i-k)``, so
``sum_k |d'_k| r'^k <= sum_i |d_i| (|δ| + r')^i <= sum_i |d_i| r^i`` because
``|δ| + r' <= r``.  Sum over the class.  ∎  So an upper bound of ``T_j`` on the hull of a run
of consecutive cover entries is an upper bound on each of them, and a class settled on the
hull (below the smallest bound of the run) is settled on every entry of the run.
"""
from __future__ import annotations

from decimal import Decimal, localcontext
from fractions import Fraction
from math import comb

from .classpoly import ClassPolys
from .expansion import MEMORY_LIMIT, DifferenceFamily
from .result import Reject
from .store import StoreOverflow, TaylorStore

PER_CLASS_MAX = 48  # up to this many open classes: one-class store bounds instead of an all-class pass
HULL_ORDER = 4  # a run of entries is bounded on its hull only if that needs at most this re-centring order
OUTSIDE_TRIES = 8  # classes tried exactly per outside entry before the complete candidate list


def dec(x: Fraction, digits: int = 12) -> str:
    """A short decimal of a rational, for messages only (exact decimal arithmetic, no float)."""
    x = Fraction(x)
    with localcontext() as ctx:
        ctx.prec = digits
        ctx.Emax, ctx.Emin = 10 ** 9, -10 ** 9
        return format(Decimal(x.numerator) / Decimal(x.denominator), f".{digits}g")


class CoverVerifier:
    """The cover / outside / end checks of one family (one certificate)."""

    def __init__(self, fam: DifferenceFamily):
        self.fam = fam
        self.cp = ClassPolys(fam)
        self._stores: list[TaylorStore] = []
        self._good_outside: list[int] = []
        self.stats = {"stores": 0, "store_passes": 0, "class_store": 0, "exact": 0, "signed": 0, "full": 0, "roots": 0}

    # ------------------------------------------------------------ stores
    def store_size_ok(self, planes: int | None = None) -> bool:
        """Would a store fit the checker's memory limit (planes, their absolute values, bytes)?"""
        fam = self.fam
        planes = (fam.ell + 1 if any(fam.B1) else 1) if planes is None else planes
        return fam.nz * planes * 40 * 3 <= MEMORY_LIMIT

    def _point_store(self, t: Fraction):
        st = self.store_for(t, t, build=False)
        if st is None and self.store_size_ok(1):
            try:
                st = TaylorStore(self.fam, t, t, at=t)
                self.stats["stores"] += 1
                self._stores.append(st)
            except StoreOverflow:
                st = None
        return st

    def class_sum_above(self, t: Fraction, bound: Fraction):
        """``(j, v)`` for a class whose exact sum ``sum_{n in j} |c_n(t)|`` exceeds ``bound``, or None
        when every class is ``<= bound`` (so ``N_l(t) <= bound``).  A point store settles most classes
        (rigorous upper bounds); the others are summed exactly."""
        st = self._point_store(t)
        if st is None:
            sums = self.fam.class_sums_at(t)
            bad = [j for j in range(self.fam.M) if sums[j] > bound]
            return (bad[0], sums[bad[0]]) if bad else None
        S, den, err = st.upper_bounds(t, t)
        lim = (bound - err) * den
        thr = lim.numerator // lim.denominator
        for j in range(self.fam.M):
            if S[j] > thr:
                self.stats["exact"] += 1
                v = self.cp.value_sum(j, t)
                if v > bound:
                    return j, v
        return None

    def store_for(self, lo: Fraction, hi: Fraction, build: bool = True):
        """A fixed-point store whose domain contains ``[lo, hi]`` (speed only; None if too large)."""
        for st in self._stores:
            if st.contains(lo, hi):
                return st
        if not build or not self.store_size_ok():
            return None
        try:
            st = TaylorStore(self.fam, lo, hi)
        except StoreOverflow:
            return None
        self.stats["stores"] += 1
        self._stores.append(st)
        return st

    def _open_classes(self, st, lo, hi, bound, classes, strict=False):
        """Classes of ``classes`` (None: all) NOT proved ``T_j <= bound`` (``< bound`` if strict) on
        ``[lo, hi]`` by the store; None if the store does not contain the interval.

        Tiers (speed only; each is a rigorous upper bound of ``T_j``): the all-class packed bound of
        order 0, then of a higher order where many classes stay open, then one-class bounds."""
        M = self.fam.M
        settled = (lambda v: v < bound) if strict else (lambda v: v <= bound)

        def packed(order, cand):
            res = st.upper_bounds(lo, hi, order)
            self.stats["store_passes"] += 1
            if res is None:
                return None
            S, den, err = res
            lim = (bound - err) * den  # S_j / den + err <= bound  <=>  S_j <= lim (S_j an integer)
            thr = (lim.numerator // lim.denominator) if not strict else -((-lim.numerator) // lim.denominator) - 1
            return [j for j in cand if S[j] > thr]

        if classes is None or len(classes) > PER_CLASS_MAX:
            cand = range(M) if classes is None else classes
            open_ = packed(self._order_for(st, lo, hi), cand)
            if open_ is None:
                open_ = packed(0, cand)
                if open_ is None:
                    return None
            classes = open_
            if len(classes) > 4 * PER_CLASS_MAX:
                return classes
        out = []
        for j in classes:
            v = st.class_upper(j, lo, hi)
            self.stats["class_store"] += 1
            if v is None or not settled(v):
                out.append(j)
        return out

    @staticmethod
    def _order_for(st, lo, hi) -> int:
        """Re-centring order for a packed bound: the smallest k with ``C(K, k+1) r^(k+1) <= 2^-16``
        (r the entry's radius in store units; speed only)."""
        if st.rho == 0 or st.K == 0:
            return 0
        r = (hi - lo) / (2 * st.rho)
        for k in range(0, st.K + 1):
            if comb(st.K, k + 1) * r ** (k + 1) <= Fraction(1, 2 ** 16):
                return k
        return st.K

    # ------------------------------------------------------------- cover
    def verify_cover(self, cover, what: str, hints=None) -> None:
        """Raise :class:`Reject` naming the first entry (and class) that fails the contract.

        ``cover``: consecutive ``(lo, hi, bound)``; ``hints``: per entry a list of classes
        (untrusted: tried first, speed only)."""
        hints = hints or [None] * len(cover)
        st = self.store_for(cover[0][0], cover[-1][1])
        if st is None:
            for i in range(len(cover)):
                self._leaf_full(cover, i, what)
            return
        self._node(st, cover, list(range(len(cover))), None, what, hints)

    def _node(self, st, cover, items, classes, what, hints):
        lo, hi = cover[items[0]][0], cover[items[-1]][1]
        if len(items) > 3 and self._order_for(st, lo, hi) > HULL_ORDER:  # a wide run: no hull pass, split
            h = len(items) // 2
            self._node(st, cover, items[:h], classes, what, hints)
            self._node(st, cover, items[h:], classes, what, hints)
            return
        if len(items) > 3:  # a narrow run: settle what the hull settles (monotonicity lemma)
            bmin = min(cover[i][2] for i in items)
            open_ = self._open_classes(st, lo, hi, bmin, classes)
            if open_ is None:
                open_ = list(range(self.fam.M)) if classes is None else classes
            if not open_:
                return
            if len(items) > 2 and len(open_) > 2:
                h = len(items) // 2
                self._node(st, cover, items[:h], open_, what, hints)
                self._node(st, cover, items[h:], open_, what, hints)
                return
            classes = open_
        for i in items:
            self._leaf(st, cover, i, classes, what, hints[i])

    def _leaf(self, st, cover, i, classes, what, hint):
        lo, hi, bd = cover[i]
        open_ = self._open_classes(st, lo, hi, bd, classes)
        if open_ is None:
            return self._leaf_full(cover, i, what)
        if hint:
            first = [j for j in hint if j in set(open_)]
            open_ = first + [j for j in open_ if j not in set(first)]
        for j in open_:
            self._exact_cover(cover, i, j, what)

    def _exact_cover(self, cover, i, j, what):
        lo, hi, bd = cover[i]
        self.stats["exact"] += 1
        ok, which, T = self.cp.cover_ok(j, lo, hi, bd)
        if which == "b":
            self.stats["signed"] += 1
            self.stats["roots"] += ok
        if not ok:
            raise Reject(f"{what}[{i}] = [{lo}, {hi}]: class {j} has Taylor bound {dec(T, 17)} > the claimed bound {bd} "
                         f"and fails the signed test")

    def _leaf_full(self, cover, i, what):
        """No store: the full exact expansion of the entry (all classes), then the signed test."""
        lo, hi, bd = cover[i]
        self.stats["full"] += 1
        ub = self.fam.expand((lo + hi) / 2, (hi - lo) / 2).upper_class_sums()
        for j in range(self.fam.M):
            if ub[j] > bd:
                self._exact_cover(cover, i, j, what)

    # ------------------------------------------------------ brackets, points
    def others_below_one(self, lo, hi, skip) -> tuple[bool, int, Fraction]:
        """Every class not in ``skip`` has Taylor bound ``< 1`` on ``[lo, hi]`` (the contract's test;
        the store only decides which classes need their exact bound)."""
        st = self.store_for(lo, hi, build=False) or self.store_for(lo, hi)
        open_ = self._open_classes(st, lo, hi, Fraction(1), None, strict=True) if st is not None else None
        if open_ is None:
            ub = self.fam.expand((lo + hi) / 2, (hi - lo) / 2).upper_class_sums()
            open_ = [j for j in range(self.fam.M) if not ub[j] < 1]
        for j in open_:
            if j in skip:
                continue
            self.stats["exact"] += 1
            v = self.cp.upper(j, lo, hi)
            if not v < 1:
                return False, j, v
        return True, -1, Fraction(0)

    def at_least_one_at(self, t: Fraction, candidates) -> tuple[bool, Fraction]:
        """Is ``N_l(t) >= 1``?  Exact: one class sum ``>= 1`` proves it (candidates first, then the
        largest classes by a store bound); otherwise the exact value of every class."""
        tried = set()
        for j in candidates:
            tried.add(j)
            v = self.cp.value_sum(j, t)
            if v >= 1:
                return True, v
        st = self.store_for(t, t, build=False)
        if st is not None:
            res = st.upper_bounds(t, t)
            if res is not None:
                S, den, err = res
                order = sorted((j for j in range(self.fam.M) if j not in tried), key=lambda j: -S[j])
                for j in order[:OUTSIDE_TRIES]:
                    if Fraction(S[j], den) + err < 1:
                        break
                    v = self.cp.value_sum(j, t)
                    if v >= 1:
                        return True, v
        N = self.fam.norm_at(t)
        return N >= 1, N

    def degenerate_open(self, t0: Fraction, r: Fraction) -> list[int]:
        """Classes whose two-sided Taylor bound on ``[t0 - r, t0 + r]`` is not proved ``< 1`` by a store
        (the others pass the contract's first alternative: ``q_0 + sum max(q'_k, 0) r^k <= T_j``)."""
        lo, hi = t0 - r, t0 + r
        st = self.store_for(lo, hi, build=False) or self.store_for(lo, hi)
        open_ = self._open_classes(st, lo, hi, Fraction(1), None, strict=True) if st is not None else None
        if open_ is None:
            ub = self.fam.expand(t0, r).upper_class_sums()
            open_ = [j for j in range(self.fam.M) if not ub[j] < 1]
        return open_

    # ----------------------------------------------------------- outside
    def verify_outside_all(self, outside, hints=None):
        """Index of the first outside entry that is not re-proved, or None (all re-proved)."""
        hints = hints or [None] * len(outside)
        for i in sorted(range(len(outside)), key=lambda i: outside[i][0]):
            if not self.verify_outside(*outside[i], hint=hints[i]):
                return i
        return None

    def verify_outside(self, lo: Fraction, hi: Fraction, lb: Fraction, hint=None) -> bool:
        """True iff some class passes test (a) or (b) on ``[lo, hi]`` with ``lbound``.

        Complete: after the hinted and remembered classes, every class whose class sum at the
        midpoint may reach ``lbound`` (a rigorous store bound, or the exact expansion) is tried;
        a class with ``sum_n |c_n(m)| < lbound`` passes neither test (both imply that sum ``>= lbound``).
        """
        tried = []
        first = ([hint] if hint is not None else []) + [j for j in self._good_outside if j != hint]
        for j in first:
            tried.append(j)
            if self._outside_class(j, lo, hi, lb):
                return True
        m = (lo + hi) / 2
        cands = None
        st = self.store_for(m, m, build=False)
        if st is None and self.store_size_ok(1):
            try:
                st = TaylorStore(self.fam, m, m, at=m)  # not kept: a new midpoint each time
                self.stats["stores"] += 1
            except StoreOverflow:
                st = None
        if st is not None:
            res = st.upper_bounds(m, m)
            if res is not None:
                S, den, err = res
                lim = (lb - err) * den
                cands = sorted((j for j in range(self.fam.M) if S[j] >= lim and j not in tried), key=lambda j: -S[j])
        if cands is None:  # no store: the exact expansion at the midpoint ranks every class
            self.stats["full"] += 1
            E = self.fam.expand(m, Fraction(0))
            S = E.upper_class_sums()
            cands = sorted((j for j in range(self.fam.M) if S[j] >= lb and j not in tried), key=lambda j: -S[j])
        for j in cands:
            if self._outside_class(j, lo, hi, lb):
                return True
        return False

    def _outside_class(self, j, lo, hi, lb) -> bool:
        self.stats["exact"] += 1
        which = self.cp.outside_ok(j, lo, hi, lb)
        if which is None:
            return False
        self.stats["roots"] += which == "b"
        self._remember(j)
        return True

    def _remember(self, j):
        if j in self._good_outside:
            self._good_outside.remove(j)
        self._good_outside.insert(0, j)
        del self._good_outside[3:]
