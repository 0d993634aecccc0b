"""Coefficients of ``b(t)^[l]`` for ``b(t) = b0 + t b1``, exactly, at a point or
as Taylor polynomials on an interval (standard library only).

On ``[c - r, c + r]`` write ``t = c + r x`` with ``|x| <= 1``.  Then
``b(t)^[l]_n = sum_k D_{n,k} x^k / scale`` with integers ``D_{n,k}`` computed
in one Kronecker product (:mod:`.kronecker`) of the factors
``U(z^(2^i)) + x V(z^(2^i))``.  In the notation of ``docs/certificates.md``
(``s = t - c``, ``c_n(c + s) = sum_k d_{n,k} s^k``): ``d_{n,k} r^k =
D_{n,k} / scale``, so every bound there is read off the ``D`` directly:

* Taylor upper bound: ``N_l(t) <= max_j sum_{n in j} sum_k |D_{n,k}| / scale``;
* fixed sign of ``c_n`` on the interval: ``|D_{n,0}| > sum_{k>=1} |D_{n,k}|``;
* lower bound ``|c_n(t)| >= max(0, |D_{n,0}| - sum_{k>=1} |D_{n,k}|) / scale``.

These are the triangle inequality for a polynomial on ``|x| <= 1``; nothing
else is assumed.  Class index = exponent mod ``2^l`` (exponent of the
coefficient in ``b^[l]``, whose lowest exponent is ``offset (2^l - 1)``).
"""
from __future__ import annotations

from fractions import Fraction
from math import lcm

from . import kronecker
from .result import Reject
from .symbol import Sym, align

MEMORY_LIMIT = 2 * 2 ** 30  # bytes of packed integer the checker agrees to build


class DifferenceFamily:
    """``b(t) = b0 + t b1`` (a single scheme is ``b1 = 0``), for a fixed ``l``."""

    def __init__(self, b0: Sym, b1: Sym, ell: int):
        lo, (c0, c1) = align(b0, b1)
        if not c0:
            raise Reject("the difference symbol is identically zero")
        D = 1
        for x in c0 + c1:
            D = lcm(D, x.denominator)
        self.D = D
        self.B0 = [int(x * D) for x in c0]
        self.B1 = [int(x * D) for x in c1]
        self.offset = lo
        self.ell = ell
        self.M = 1 << ell
        self.ntaps = len(c0)
        self.lowest = lo * (self.M - 1)  # lowest exponent of b^[l]
        self.nz = kronecker.iterated_length(self.ntaps, ell)

    # ---------------------------------------------------------------- sizes
    def _guard(self, extra_bits: int, deg: int) -> None:
        bits = max(abs(x) for x in self.B0 + self.B1).bit_length() + extra_bits
        est = kronecker.estimate_bytes(self.ntaps, self.ell, bits, deg)
        if est > MEMORY_LIMIT:
            raise Reject(f"too large for this checker: about {est // 2 ** 20} MiB for l = {self.ell} "
                         f"({self.nz} coefficients); not re-proved")

    def class_of_position(self, r0: int) -> int:
        """Class of the coefficient at index ``r0 (mod 2^l)`` counted from the lowest exponent."""
        return (self.lowest + r0) % self.M

    # ------------------------------------------------------------- a point
    def class_sums_at(self, t: Fraction) -> list[Fraction]:
        """Exact ``sum_{n in j} |b(t)^[l]_n|`` for every class ``j`` (index = exponent mod 2^l)."""
        t = Fraction(t)
        p, q = t.numerator, t.denominator
        self._guard(max(p.bit_length(), q.bit_length()) + 1, 0)
        taps = [[q * x + p * y] for x, y in zip(self.B0, self.B1)]
        digits, _ = kronecker.iterate(taps, self.ell)
        scale = (self.D * q) ** self.ell
        M = self.M
        out = [Fraction(0)] * M
        for r0 in range(min(M, len(digits))):
            out[self.class_of_position(r0)] = Fraction(sum(map(abs, digits[r0::M])), scale)
        return out

    def norm_at(self, t: Fraction) -> Fraction:
        return max(self.class_sums_at(t))

    # ---------------------------------------------------------- an interval
    def expand(self, c: Fraction, r: Fraction) -> "Expansion":
        """The Taylor data on ``[c - r, c + r]`` (``r >= 0``)."""
        c, r = Fraction(c), Fraction(r)
        if r < 0:
            raise Reject("negative radius")
        Q = lcm(c.denominator, r.denominator)
        p, pr = c.numerator * (Q // c.denominator), r.numerator * (Q // r.denominator)
        # b(c + r x) = (Q B0 + p B1 + x pr B1) / (D Q)
        self._guard(max(abs(p).bit_length(), Q.bit_length(), pr.bit_length()) + 2, 1)
        taps = [[Q * x + p * y, pr * y] for x, y in zip(self.B0, self.B1)]
        digits, L1 = kronecker.iterate(taps, self.ell)
        return Expansion(self, c, r, digits, L1, (self.D * Q) ** self.ell)


class Expansion:
    """``b(c + r x)^[l]_n = sum_k digits[n*L1 + k] x^k / scale``."""

    def __init__(self, fam: DifferenceFamily, c, r, digits, L1, scale):
        self.fam, self.c, self.r, self.digits, self.L1, self.scale = fam, c, r, digits, L1, scale

    def coeff(self, i: int) -> list[int]:
        """``D_{i,0..L1-1}`` for the coefficient at index ``i`` from the lowest exponent."""
        return self.digits[i * self.L1:(i + 1) * self.L1]

    def indices_of_class(self, j: int) -> list[int]:
        """Indices ``i`` (ascending exponent) of the coefficients in class ``j``."""
        fam = self.fam
        r0 = (j - fam.lowest) % fam.M
        return list(range(r0, fam.nz, fam.M))

    def upper_class_sums(self) -> list[Fraction]:
        """Per class ``j``: ``sum_{n in j} sum_k |D_{n,k}| / scale``, an upper bound of the
        class sum on the whole interval (the Taylor bound of the contract)."""
        fam, L1, d = self.fam, self.L1, self.digits
        M = fam.M
        stride = M * L1
        out = [Fraction(0)] * M
        for r0 in range(min(M, fam.nz)):
            s = 0
            base = r0 * L1
            for k in range(L1):
                s += sum(map(abs, d[base + k::stride]))
            out[fam.class_of_position(r0)] = Fraction(s, self.scale)
        return out

    def lower_class_sums(self) -> list[Fraction]:
        """Per class: ``sum_{n in j} max(0, |D_{n,0}| - sum_{k>=1} |D_{n,k}|) / scale``,
        a lower bound of the class sum on the whole interval."""
        fam, L1, d = self.fam, self.L1, self.digits
        M = fam.M
        acc = [0] * M
        for i in range(fam.nz):
            row = d[i * L1:(i + 1) * L1]
            v = abs(row[0]) - sum(map(abs, row[1:]))
            if v > 0:
                acc[i % M] += v
        out = [Fraction(0)] * M
        for r0 in range(min(M, fam.nz)):
            out[fam.class_of_position(r0)] = Fraction(acc[r0], self.scale)
        return out


# ------------------------------------------------------------------ one class at a time
def class_rows(fam: DifferenceFamily, j: int, c: Fraction, r: Fraction) -> tuple[dict[int, list[int]], int]:
    """Class ``j`` only: ``{exponent n: [D_{n,0}, ..., D_{n,l}]}`` and ``scale``, the same
    numbers as :meth:`DifferenceFamily.expand` gives for that class (tested).

    Recursion ``b^[l](z) = b^[l-1](z) b(z^(2^(l-1)))``: a coefficient of class
    ``j mod 2^l`` at level l is ``sum_k f_k c^{l-1}_{n - 2^(l-1) e_k}`` with
    ``c^{l-1}`` of class ``j mod 2^(l-1)``, so one class needs only one class of
    the level below (``f_k = U_k + x V_k``, ``e_k`` the tap exponents).
    """
    c, r = Fraction(c), Fraction(r)
    Q = lcm(c.denominator, r.denominator)
    p, pr = c.numerator * (Q // c.denominator), r.numerator * (Q // r.denominator)
    taps = [(fam.offset + k, Q * x + p * y, pr * y) for k, (x, y) in enumerate(zip(fam.B0, fam.B1))]
    taps = [t for t in taps if t[1] or t[2]]
    L1 = fam.ell + 1
    cur: dict[int, list[int]] = {}
    for e, u, v in taps:
        if (e - j) % 2 == 0:
            cur[e] = [u, v] + [0] * (L1 - 2)
    for lev in range(2, fam.ell + 1):
        half, mod = 1 << (lev - 1), 1 << lev
        jl = j % mod
        new: dict[int, list[int]] = {}
        for m, row in cur.items():
            for e, u, v in taps:
                n = m + half * e
                if (n - jl) % mod:
                    continue
                acc = new.get(n)
                if acc is None:
                    acc = new[n] = [0] * L1
                if u:
                    for d in range(lev):
                        if row[d]:
                            acc[d] += u * row[d]
                if v:
                    for d in range(lev):
                        if row[d]:
                            acc[d + 1] += v * row[d]
        cur = new
    return cur, (fam.D * Q) ** fam.ell


def class_upper(fam: DifferenceFamily, j: int, lo: Fraction, hi: Fraction) -> Fraction:
    """Taylor upper bound of the class-j sum on ``[lo, hi]`` (one class of the contract's bound)."""
    rows, scale = class_rows(fam, j, (lo + hi) / 2, (hi - lo) / 2)
    return Fraction(sum(sum(map(abs, row)) for row in rows.values()), scale)


def class_lower(fam: DifferenceFamily, j: int, lo: Fraction, hi: Fraction) -> Fraction:
    """``sum_{n in j} max(0, |D_{n,0}| - sum_{k>=1} |D_{n,k}|) / scale`` on ``[lo, hi]``."""
    rows, scale = class_rows(fam, j, (lo + hi) / 2, (hi - lo) / 2)
    return Fraction(sum(max(0, abs(row[0]) - sum(map(abs, row[1:]))) for row in rows.values()), scale)
