"""Exact class polynomials of ``b(t)^[l]`` and the contract's one-class tests (standard library only).

For each class j the coefficients ``c_n(t)`` (``n = j mod 2^l``) are computed once, exactly, as
integer polynomials in t over the common denominator ``D^l`` (:func:`.expansion.class_rows` at
centre 0, radius 1) and cached.  On an interval ``[c - r, c + r]`` an exact integer Taylor shift
gives ``c_n(c + r x) = sum_k D_{n,k} x^k / (D Q)^l`` (``Q`` the common denominator of c and r):
the same integers as :func:`.expansion.class_rows` at ``(c, r)`` (tested).  From these rows, with
``x in [-1, 1]`` (``docs/certificates.md``, range contract v1.1):

* Taylor bound ``T_j = sum_n sum_k |D_{n,k}|`` (over the scale);
* outside (a): ``sum_n max(0, |D_{n,0}| - sum_{k>=1} |D_{n,k}|)``;
* cover (b), signed: with ``F = {n : |D_{n,0}| > sum_{k>=1} |D_{n,k}|}`` (the sign of ``c_n`` is
  fixed on the interval), ``U = sum_{n not in F} sum_k |D_{n,k}|`` and
  ``P(x) = sum_{n in F} sgn(D_{n,0}) D_n(x)``: ``P(0) < bound - U`` and ``P - (bound - U)`` has no
  root in the open ``(-1, 1)``, so ``P <= bound - U`` on ``[-1, 1]``;
* outside (b), sign vector: ``eps_n = sgn D_{n,0} = sgn c_n(c)``, ``Q(x) = sum_n eps_n D_n(x)``:
  ``Q(0) > lbound`` and ``Q - lbound`` has no root in the open ``(-1, 1)``, so ``Q >= lbound`` on
  ``[-1, 1]`` (an end point may be a root: an outside entry may reach a degenerate end).

The polynomial inequalities are decided exactly by :func:`.rootfree.no_root_in_open`.
"""
from __future__ import annotations

from fractions import Fraction
from math import lcm

from .expansion import DifferenceFamily, class_rows
from .rootfree import no_root_in_open


class ClassPolys:
    """Cache of the exact class polynomials of one :class:`DifferenceFamily`."""

    def __init__(self, fam: DifferenceFamily):
        self.fam = fam
        self._c0: dict[int, tuple[list[int], list[list[int]]]] = {}
        self.n_classes = 0  # statistics: class polynomials computed
        self.n_shifts = 0  # statistics: (class, interval) shifts

    def centre0(self, j: int) -> tuple[list[int], list[list[int]]]:
        """``(exponents, rows)``: ``c_n(t) = sum_k rows[i][k] t^k / D^l`` for ``n = exponents[i]``."""
        v = self._c0.get(j)
        if v is None:
            rows, _ = class_rows(self.fam, j, Fraction(0), Fraction(1))
            ex = sorted(rows)
            v = self._c0[j] = (ex, [rows[n] for n in ex])
            self.n_classes += 1
        return v

    def rows_at(self, j: int, c: Fraction, r: Fraction) -> tuple[dict[int, list[int]], int]:
        """The same ``({n: [D_{n,0..l}]}, scale)`` as ``class_rows(fam, j, c, r)``, from the cache."""
        c, r = Fraction(c), Fraction(r)
        ex, rows = self.centre0(j)
        l = self.fam.ell
        Q = lcm(c.denominator, r.denominator)
        p, pr = c.numerator * (Q // c.denominator), r.numerator * (Q // r.denominator)
        Qp = [1]
        for _ in range(l):
            Qp.append(Qp[-1] * Q)
        out = {}
        for n, a in zip(ex, rows):
            # sum_k a_k (p + pr x)^k Q^(l - k), Horner in (p + pr x)
            acc = [a[l]]
            for k in range(l - 1, -1, -1):
                new = [p * x for x in acc] + [0]
                for i, x in enumerate(acc):
                    new[i + 1] += pr * x
                new[0] += a[k] * Qp[l - k]
                acc = new
            out[n] = acc
        self.n_shifts += 1
        return out, (self.fam.D * Q) ** l

    def _rows(self, j, lo, hi):
        return self.rows_at(j, (lo + hi) / 2, (hi - lo) / 2)

    # ------------------------------------------------------------ the contract's numbers
    def upper(self, j: int, lo: Fraction, hi: Fraction) -> Fraction:
        """The exact Taylor bound ``T_j`` on ``[lo, hi]``."""
        rows, S = self._rows(j, lo, hi)
        return Fraction(sum(sum(map(abs, row)) for row in rows.values()), S)

    def lower(self, j: int, lo: Fraction, hi: Fraction) -> Fraction:
        """Outside test (a)'s number ``sum_n max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k)``."""
        rows, S = self._rows(j, lo, hi)
        return Fraction(sum(max(0, abs(row[0]) - sum(map(abs, row[1:]))) for row in rows.values()), S)

    def value_sum(self, j: int, t: Fraction) -> Fraction:
        """Exact ``sum_{n in j} |c_n(t)|``."""
        rows, S = self.rows_at(j, Fraction(t), Fraction(0))
        return Fraction(sum(abs(row[0]) for row in rows.values()), S)

    def cover_ok(self, j: int, lo: Fraction, hi: Fraction, bound: Fraction) -> tuple[bool, str, Fraction]:
        """Cover entry, class j: test (a) ``T_j <= bound``, else test (b) (signed).
        Returns ``(ok, which, T_j)``."""
        rows, S = self._rows(j, lo, hi)
        T = sum(sum(map(abs, row)) for row in rows.values())
        if T * bound.denominator <= bound.numerator * S:
            return True, "a", Fraction(T, S)
        L1 = self.fam.ell + 1
        P = [0] * L1
        U = 0
        for row in rows.values():
            if abs(row[0]) > sum(map(abs, row[1:])):
                s = 1 if row[0] > 0 else -1
                for k in range(L1):
                    P[k] += s * row[k]
            else:
                U += sum(map(abs, row))
        # P(x) / S <= bound - U / S on [-1, 1]  <=  R(x) = P(x) den - (num S - U den): R(0) < 0 and no root in
        # the open (-1, 1) (then R < 0 there and R <= 0 at the ends, by continuity)
        R = [x * bound.denominator for x in P]
        R[0] -= bound.numerator * S - U * bound.denominator
        ok = R[0] < 0 and no_root_in_open(R, Fraction(-1), Fraction(1))
        return ok, "b", Fraction(T, S)

    def outside_ok(self, j: int, lo: Fraction, hi: Fraction, lb: Fraction) -> str | None:
        """Outside entry, class j: ``'a'`` or ``'b'`` for the test that holds, or None."""
        rows, S = self._rows(j, lo, hi)
        low = sum(max(0, abs(row[0]) - sum(map(abs, row[1:]))) for row in rows.values())
        if low * lb.denominator >= lb.numerator * S:
            return "a"
        L1 = self.fam.ell + 1
        Q = [0] * L1
        for row in rows.values():
            if row[0]:
                s = 1 if row[0] > 0 else -1
                for k in range(L1):
                    Q[k] += s * row[k]
        # Q(x) / S >= lb on [-1, 1]  <=  R(x) = Q(x) den - num S: R(0) > 0 and no root in the open (-1, 1)
        # (then R > 0 there and R >= 0 at the ends: an end may be a root, e.g. a degenerate end where N = 1)
        R = [x * lb.denominator for x in Q]
        R[0] -= lb.numerator * S
        if R[0] > 0 and no_root_in_open(R, Fraction(-1), Fraction(1)):
            return "b"
        return None


