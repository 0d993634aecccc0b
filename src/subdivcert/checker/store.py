"""A fixed-point Taylor store of ``b(t)^[l]`` on an interval, with a proved error bound
(standard library only).  A speed-up of the cover checks, never a verdict on its own.

On the domain ``t = m0 + rho x``, ``|x| <= 1`` (``m0``, ``rho`` dyadic), write
``b(t)^[l]_n = sum_k D_{n,k} x^k``.  The store holds integers ``G_{n,k}`` with
``|G_{n,k}/2^p - D_{n,k}| = |e_{n,k}|`` and a rational ``eps`` with

    sum_{n in class j} sum_k |e_{n,k}| <= eps      for every class j          (*)

It is built by the recursion ``C_lev(z, x) = b(z; x) C_(lev-1)(z^2, x)``, ``C_0 = 1``,
``b(z; x) = sum_t (u_t + x v_t) z^t`` with ``u_t = b0_t + m0 b1_t`` and ``v_t = rho b1_t``
(so ``C_l = b^[l]``), in packed integers (:mod:`.packed`): the even and the odd taps
are two packed polynomials, each level is four Kronecker products per plane ``k``,
and the fields are rounded to ``p_lev`` fractional bits after every level.  The field
width of each level is chosen from a verified bound ``|G| <= 2^h`` of the level before
(:meth:`Packing.bounded`, else the a-priori bound), so every packed operation is in range.

**Error bound (*).**  Let ``CS_m(a) = max_j sum_{n = j mod 2^m} sum_k |a_{n,k}|`` and
``A_m = CS_m(b^[m])`` (exact coefficients; the Taylor bound of the whole domain at level m).
A perturbation ``d`` of level ``lev`` reaches level ``m`` as ``b^[m-lev](z) d(z^(2^(m-lev)))``;
for ``n = t + 2^(m-lev) s`` the class of n fixes the class of t mod ``2^(m-lev)`` and that of
s mod ``2^lev``, so ``CS_m <= A_(m-lev) CS_lev(d)``, and likewise ``A_(a+b) <= A_a A_b``.  The
rounding at level lev is ``<= 2^(-p_lev-1)`` in each of at most ``Nc_lev (K_lev + 1)`` fields of a
class (``Nc_lev`` = ceil(fields / 2^lev), ``K_lev`` = top plane); rounded taps ``b^`` (``= b``
when they are dyadic, the usual case) add ``S_Delta CS_(lev-1)(|g|)``.  So

    eps_m = sum_(lev <= m) (Nc_lev (K_lev + 1) 2^(-p_lev-1) + S_Delta CS_(lev-1)(|g|)) A_(m-lev),

and ``A_m <= (largest class sum of the computed |G|) + eps_m`` a posteriori; for the levels
not computed that way, the submultiplicative bound, or ``S_b^m`` with
``S_b = max over parities of sum_t (|u_t| + |v_t|)``.  All of it is exact rational arithmetic.
The precision ``p_lev`` is chosen from these bounds (speed only: ``eps`` is what is used).

**Bounds on a sub-interval** (:meth:`TaylorStore.upper_bounds`).  For an entry
``[lo, hi]`` inside the domain, let ``x^`` be a dyadic point near its scaled midpoint
and ``r''`` a radius with ``[x^ - r'', x^ + r''] ⊇`` the scaled entry.  The monotonicity
lemma (:mod:`.cover`) and the Taylor expansion about the store centre give, for the
contract's Taylor bound ``T_j`` of the entry and any order ``o``,

    T_j <= sum_{n in j} ( sum_(k <= o) |d''_{n,k}| r''^k + sum_i |D_{n,i}| gamma_i ),

``d''`` the Taylor coefficients at ``x^`` and ``gamma_i = (|x^| + r'')^i - sum_(k <= o) C(i,k)
|x^|^(i-k) r''^k``.  With the store values in place of ``D`` the error is at most
``sum_{n in j} sum_i |e_{n,i}| (|x^| + r'')^i <= eps`` when ``|x^| + r'' <= 1``, plus the rounding
of the packed re-centring (stated there).
"""
from __future__ import annotations

from fractions import Fraction
from math import comb

from .expansion import DifferenceFamily
from .packed import interleave, ones, packing, rewidth

TARGET_BITS = 36  # the store's error bound eps is about 2^-TARGET_BITS (speed only: a looser
# filter sends more classes to the exact tests, never changes a verdict)


class StoreOverflow(ArithmeticError):
    """A store that cannot be built (reserved; callers then use the exact path)."""


def log2_ceil(x: Fraction) -> int:
    """An integer ``>= log2(x)`` for ``x > 0`` (exact integer arithmetic, within 1 of the least)."""
    x = Fraction(x)
    if x <= 0:
        raise ValueError("log2 of a non-positive number")
    return x.numerator.bit_length() - x.denominator.bit_length() + 1


def _dyadic_domain(lo: Fraction, hi: Fraction) -> tuple[Fraction, Fraction]:
    """``(m0, rho)``: ``rho`` a dyadic with a 3-bit mantissa and ``m0`` a multiple of ``2^e / 16``
    (``2^e <= rho``) with ``[lo, hi] ⊆ [m0 - 0.9 rho, m0 + 0.9 rho]``: short exact taps, and a margin
    so that the dyadic points near an entry's midpoint stay inside the domain."""
    c, hw = (lo + hi) / 2, (hi - lo) / 2
    if hw == 0:
        hw = max(abs(c), Fraction(1)) * Fraction(1, 2 ** 40)
    need = hw * 5 / 4  # rho >= 1.25 hw, then |m0 - c| <= 2^e / 32 <= rho / 32
    e = log2_ceil(need)
    while Fraction(2) ** (e - 1) >= need:
        e -= 1
    # 2^(e-1) < need <= 2^e: rho = k 2^(e-3) with k in 5..8, the least such >= need
    unit = Fraction(2) ** (e - 3)
    k = -((-need.numerator * unit.denominator) // (need.denominator * unit.numerator))
    rho = k * unit
    gran = Fraction(2) ** (e - 4)
    m0 = round(c / gran) * gran
    assert m0 - rho * Fraction(9, 10) <= lo and hi <= m0 + rho * Fraction(9, 10)
    return m0, rho


def _parity_sum(xs) -> Fraction:
    return max(sum(xs[0::2], Fraction(0)), sum(xs[1::2], Fraction(0)))


class TaylorStore:
    """The fixed-point Taylor data of ``b(t)^[l]`` on a dyadic domain containing ``[lo, hi]``.

    Precondition: ``fam`` is a :class:`DifferenceFamily`; ``lo <= hi``.  Attributes:
    ``m0, rho`` (the domain ``[m0 - rho, m0 + rho]``), ``p`` (fractional bits), ``K``
    (top plane), ``planes`` (packed ``G_k``), ``eps`` (the bound (*)), ``Nc``.
    Every packed operation is in range by construction (verified field bounds choose the widths).
    """

    def __init__(self, fam: DifferenceFamily, lo: Fraction, hi: Fraction, target: int = TARGET_BITS, at=None):
        self.fam = fam
        if at is not None:  # a point store: the values b(at)^[l] only (domain {at}, one plane)
            self.m0, self.rho = Fraction(at), Fraction(0)
        else:
            self.m0, self.rho = _dyadic_domain(Fraction(lo), Fraction(hi))
        self.target = target
        self._build(0)

    # ---------------------------------------------------------------- building
    def _taps(self):
        fam = self.fam
        D = fam.D
        u = [Fraction(x, D) + self.m0 * Fraction(y, D) for x, y in zip(fam.B0, fam.B1)]
        v = [self.rho * Fraction(y, D) for y in fam.B1]
        return u, v

    def _build(self, extra_bytes: int) -> None:
        fam = self.fam
        l, M = fam.ell, fam.M
        u, v = self._taps()
        K = l if any(v) else 0
        self.K = K
        dens = [x.denominator for x in u + v]
        Sb = _parity_sum([abs(a) + abs(b) for a, b in zip(u, v)])
        ntaps = len(u)
        nz = [1]
        for lev in range(1, l + 1):
            nz.append(2 * (nz[-1] - 1) + ntaps)
        Nc = [-(-nz[lev] // (1 << lev)) for lev in range(l + 1)]
        Kl = [min(lev, K) for lev in range(l + 1)]
        A: dict[int, Fraction] = {}  # A[m] >= max class sum of sum_k |D^(m)_{n,k}| (levels m computed so far)
        Acomp: dict[int, Fraction] = {}  # the same for the computed values G^(m) / 2^p

        def amp(n: int) -> Fraction:
            """An upper bound of A_n: computed, or submultiplicative (A_(a+b) <= A_a A_b), or S_b^n."""
            if n == 0:
                return Fraction(1)
            if n in A:
                return A[n]
            best = Sb ** n if Sb > 0 else Fraction(0)
            for a in A:
                if a < n:
                    best = min(best, A[a] * amp(n - a))
            return best

        def prec(lev: int) -> int:
            # the rounding at level lev, amplified by A_(l - lev), stays below 2^-(target+1) / l
            a = Fraction(Nc[lev] * (Kl[lev] + 1) * l) * max(amp(l - lev), Fraction(1, 2 ** 64))
            return self.target + 1 + max(0, log2_ceil(a))

        if all(d & (d - 1) == 0 for d in dens):  # dyadic: exact fixed-point taps
            f = max(d.bit_length() - 1 for d in dens)
        else:
            f = max(prec(lev) for lev in range(l + 1)) + 24 + max(0, log2_ceil(Sb + 1))
        U = [round(x * 2 ** f) for x in u]
        V = [round(x * 2 ** f) for x in v]
        SD = _parity_sum([abs(Fraction(a, 2 ** f) - x) + abs(Fraction(b, 2 ** f) - y) for a, b, x, y in zip(U, V, u, v)])
        Sint = max(sum(abs(a) + abs(b) for a, b in zip(U[0::2], V[0::2])),
                   sum(abs(a) + abs(b) for a, b in zip(U[1::2], V[1::2])))
        sbits = Sint.bit_length()
        width = lambda hb: max(2, -(-(hb + sbits + 2) // 8) + extra_bytes)  # bytes
        rho_err: list[Fraction] = [Fraction(0)] * (l + 1)  # class-sum error introduced at each level
        p_prev = prec(0)
        hb = p_prev  # |G| <= 2^hb (verified or a priori)
        w = width(hb)
        planes = [1 << p_prev]
        for lev in range(1, l + 1):
            nin, nout = nz[lev - 1], nz[lev]
            ne, no = (nout + 1) // 2, nout // 2
            p_lev = prec(lev)
            s = p_prev + f - p_lev
            if s < 1:  # keep the level exact
                p_lev, s = p_prev + f, 0
            pe, po = packing(ne, w), packing(max(no, 1), w)
            Ue, Uo, Ve, Vo = (packing(max(1, len(c)), w).pack(c) if any(c) else 0
                              for c in (U[0::2], U[1::2], V[0::2], V[1::2]))
            halves = []
            for k in range(Kl[lev] + 1):
                E = (planes[k] * Ue if k < len(planes) and Ue else 0) + (planes[k - 1] * Ve if k >= 1 and Ve else 0)
                O = (planes[k] * Uo if k < len(planes) and Uo else 0) + (planes[k - 1] * Vo if k >= 1 and Vo else 0)
                if s:
                    E = pe.floor_shift(E, s)
                    O = po.floor_shift(O, s) if no else 0
                halves.append((E, O))
            # a verified bound of the new fields (probing upwards), else the a-priori one
            hap = hb + sbits - s + (1 if s else 0)
            h = max(1, hb - p_prev + p_lev)
            while h < min(hap, 8 * w - 3) and not all(pe.bounded(E, h) and (not no or po.bounded(O, h)) for E, O in halves):
                h += 2
            h = min(h, hap)
            # the last level's width serves the evaluations: room for q <= 64 fractional bits of x^ (module docstring)
            w_next = width(h) if lev < l else max(-(-(h + 72) // 8) + extra_bytes, 2)
            wm = min(w, w_next)
            c = 1 << (8 * wm - 1)
            cE, cO = ones(ne, w) * c, ones(no, w) * c
            new = []
            for E, O in halves:
                if no:
                    buf = interleave((E + cE).to_bytes(ne * w, "little"), (O + cO).to_bytes(no * w, "little"), w, w_next)
                    G = int.from_bytes(buf, "little") - ones(nout, w_next) * c
                else:
                    G = rewidth(E, nout, w, w_next, h)
                new.append(G)
            rho_err[lev] = Fraction(Nc[lev] * (Kl[lev] + 1), 2 ** (p_lev + 1)) if s else Fraction(0)
            if SD:
                # class sums of the computed |g| at level lev - 1 (not of the exact values)
                csg = Acomp.get(lev - 1, Fraction(Nc[lev - 1] * (Kl[lev - 1] + 1)) * Fraction(2) ** (hb - p_prev))
                rho_err[lev] += SD * csg
            planes, p_prev, hb, w = new, p_lev, h, w_next
            pk = packing(nout, w)
            if lev <= (l + 1) // 2 and lev < l:  # the amplification A_lev, a posteriori (cheap levels only)
                if hb + (Nc[lev] * (Kl[lev] + 1)).bit_length() < 8 * w:
                    sums = pk.fold(sum(pk.absolute(G) for G in planes), 1 << lev)
                    eps_lev = sum((rho_err[i] * amp(lev - i) for i in range(1, lev + 1)), Fraction(0))
                    Acomp[lev] = Fraction(max(sums), 2 ** p_lev)
                    A[lev] = min(amp(lev), Acomp[lev] + eps_lev)
        self.planes = planes
        self.p = p_prev
        self.w = w
        self.pack = packing(nz[l], w)
        self.nz = nz[l]
        self.Nc = Nc[l]
        self.h = hb
        self.eps = sum((rho_err[i] * amp(l - i) for i in range(1, l + 1)), Fraction(0))
        self._abs = None
        self._bytes = None
        self._rows: dict[int, list[list[int]]] = {}

    # -------------------------------------------------------------- queries
    def contains(self, lo: Fraction, hi: Fraction) -> bool:
        return self.m0 - self.rho <= lo and hi <= self.m0 + self.rho

    def _abs_planes(self):
        if self._abs is None:
            self._abs = [self.pack.absolute(G) for G in self.planes]
        return self._abs

    def _scaled(self, lo: Fraction, hi: Fraction, q: int):
        """``(X, a, r2)``: ``x^ = X/2^q`` near the scaled midpoint, ``a = |x^|``, ``r''``."""
        x0 = ((lo + hi) / 2 - self.m0) / self.rho
        r1 = (hi - lo) / (2 * self.rho)
        X = round(x0 * 2 ** q)
        xh = Fraction(X, 2 ** q)
        r2 = r1 + abs(x0 - xh)
        d = 2 ** (q + 8)  # r'' rounded up to a dyadic (a larger radius only loosens the bound)
        return X, abs(xh), Fraction(-((-r2.numerator * d) // r2.denominator), d)

    def _q_for(self, lo, hi, qmax):
        r1 = (hi - lo) / (2 * self.rho)
        if r1 == 0:
            return qmax
        return max(8, min(qmax, 12 - log2_ceil(r1) + 1 if r1 < 1 else 12))

    def class_position(self, j: int) -> int:
        """Position (from the lowest exponent) of the first coefficient of class ``j``."""
        return (j - self.fam.lowest) % self.fam.M

    def upper_bounds(self, lo: Fraction, hi: Fraction, order: int = 0):
        """All classes at once: ``(S, den, err)`` with ``T_j(lo, hi) <= S[j]/den + err`` for every
        class j (index = exponent mod 2^l), or None if ``[lo, hi]`` is not inside the domain (or the
        evaluation would not fit the packing).

        The stored polynomials are re-centred at the dyadic ``x^`` up to degree ``order``:
        ``V_k = sum_(i>=k) C(i,k) x^^(i-k) G_i`` with the scalars rounded to ``q2`` fractional bits
        and one rounding of each ``V_k`` (error per class ``<= A 2^-(q2+1) + Nc 2^-(p+1)``, ``A`` the
        largest class sum of ``sum_i |G_i|``, i.e. of the domain's Taylor bound).  The higher orders
        are bounded by the tail ``sum_i |G_i| gamma_i``, ``gamma_i = (a + r'')^i - sum_(k <= order)
        C(i,k) a^(i-k) r''^k`` (``a = |x^|``; the binomial expansion of the re-centred ``x^i``).  With
        the store error, ``sum_i |e_i| (a + r'')^i <= eps`` per class (module docstring).  Field sizes
        are bounded exactly and checked against the width.
        """
        if not self.contains(lo, hi):
            return None
        if self.rho == 0:  # a point store at m0 == lo == hi: the class sums of |b(m0)^[l]|
            return self.domain_bounds()
        pk, K, w8, h = self.pack, self.K, 8 * self.w, self.h
        order = max(0, min(order, K))
        q = self._q_for(lo, hi, 64)
        X, a, r2 = self._scaled(lo, hi, q)
        if a + r2 > 1:
            return None
        # scalar precision: the scalar rounding adds <= A 2^-(q2+1) per class (A = largest domain class sum)
        q2 = min(max(24, self.target + 8 + log2_ceil(self._domain_max() + 1)), w8 - 4 - h - K)
        if q2 < 8:
            return None
        G = self.planes
        V, mags = [], []
        for k in range(order + 1):
            acc, tot = 0, 0
            for i in range(k, K + 1):
                e = q * (i - k) - q2  # S_ik = round(C(i,k) X^(i-k) 2^(q2 - q(i-k)))
                v = comb(i, k) * X ** (i - k)
                S_ik = v << -e if e <= 0 else (v + (1 << (e - 1))) >> e
                if S_ik:
                    acc += G[i] * S_ik
                    tot += abs(S_ik)
            if (tot << h) + (1 << q2) >= 1 << (w8 - 1):
                return None
            V.append(pk.floor_shift(acc, q2) if acc else 0)
            mags.append(((tot << h) >> q2) + 1)
        # C = sum_(k <= order) |V_k| R_k + sum_(i > order) |G_i| Gamma_i, weights rounded up to qq bits
        bsum = sum(mags) + (K + 1) * (1 << h) + 2 * (K + 2)
        qq = min(64, w8 - 2 - self.Nc.bit_length() - bsum.bit_length())
        if qq < 0:
            return None
        # integer weights: a = Ai / 2^Q, r'' = Ri / 2^Q (both dyadic), ceil(x 2^qq) of x = n / 2^(Q e)
        Q = q + 8
        Ai, Ri = abs(X) << 8, r2.numerator << (Q - r2.denominator.bit_length() + 1)
        up = lambda n, e: -((-n << qq) >> (Q * e))
        C = 0
        for k in range(order + 1):
            if V[k]:
                C += pk.absolute(V[k]) * up(Ri ** k, k)
        if K > order:
            A = self._abs_planes()
            pw_a = [Ai ** e for e in range(K + 1)]
            pw_r = [Ri ** e for e in range(order + 1)]
            for i in range(order + 1, K + 1):
                gam = (Ai + Ri) ** i - sum(comb(i, k) * pw_a[i - k] * pw_r[k] for k in range(order + 1))
                Gm = up(gam, i)
                if Gm:
                    C += A[i] * Gm
        sums = pk.fold(C, self.fam.M)
        M, low = self.fam.M, self.fam.lowest
        S = [0] * M
        for r0, s in enumerate(sums):
            S[(low + r0) % M] = s
        per = self._domain_max() / 2 ** (q2 + 1) + Fraction(self.Nc, 2 ** (self.p + 1))
        err = self.eps + per * sum((r2 ** k for k in range(order + 1)), Fraction(0))
        return S, 2 ** (self.p + qq), err

    def _domain_max(self) -> Fraction:
        """The largest class sum of ``sum_k |G_k| / 2^p`` (cached)."""
        if getattr(self, "_dmax", None) is None:
            S, den, _ = self.domain_bounds()
            self._dmax = Fraction(max(S), den)
        return self._dmax

    def domain_bounds(self):
        """``(S, den, err)``: ``T_j`` of the whole domain (hence of every sub-interval, by the
        monotonicity lemma) is ``<= S[j]/den + err``."""
        A = self._abs_planes()
        C = sum(A)
        sums = self.pack.fold(C, self.fam.M)
        M, low = self.fam.M, self.fam.lowest
        S = [0] * M
        for r0, s in enumerate(sums):
            S[(low + r0) % M] = s
        return S, 2 ** self.p, self.eps

    # ------------------------------------------------------------ one class
    def class_fields(self, j: int) -> list[list[int]]:
        """``[[G_{n,0}, ..., G_{n,K}] for n in class j]`` (cached)."""
        rows = self._rows.get(j)
        if rows is None:
            if self._bytes is None:
                self._bytes = [self.pack.biased_bytes(G) for G in self.planes]
            w, M = self.w, self.fam.M
            h = 1 << (8 * w - 1)
            fb = int.from_bytes
            r0 = self.class_position(j)
            rows = []
            for i in range(r0, self.nz, M):
                o = i * w
                rows.append([fb(b[o:o + w], "little") - h for b in self._bytes])
            self._rows[j] = rows
        return rows

    def class_upper(self, j: int, lo: Fraction, hi: Fraction):
        """An upper bound of ``T_j(lo, hi)`` from the stored fields of class j alone, or None if
        ``[lo, hi]`` is not inside the domain: the stored polynomials are re-centred exactly at the
        dyadic ``x^`` (integer Taylor shift) and ``sum_k |d'_k| r''^k`` is taken (``r''`` dyadic,
        rounded up).  Error: the re-centred store error is ``<= sum_i |e_i| (|x^| + r'')^i``
        per coefficient, so ``<= eps`` per class."""
        if not self.contains(lo, hi):
            return None
        if self.rho == 0:
            return Fraction(sum(abs(row[0]) for row in self.class_fields(j)), 2 ** self.p) + self.eps
        q = self._q_for(lo, hi, 64)
        X, a, r2 = self._scaled(lo, hi, q)
        if a + r2 > 1:
            return None
        K = self.K
        q2 = q + 8
        R = r2.numerator * (2 ** q2 // r2.denominator)  # r'' = R / 2^q2 (r2 has denominator <= 2^q2)
        Rw = [R ** k << (8 * (K - k)) for k in range(K + 1)]
        tot = 0
        for row in self.class_fields(j):
            e = [row[i] << (q * (K - i)) for i in range(K + 1)]
            for i in range(K - 1, -1, -1):  # Taylor shift by X (integer): e(y) -> e(y + X)
                for m in range(i, K):
                    e[m] += X * e[m + 1]
            tot += sum(abs(x) * w for x, w in zip(e, Rw))
        return Fraction(tot, 2 ** (self.p + q2 * K)) + self.eps
