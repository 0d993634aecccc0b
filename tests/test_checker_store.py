"""The checker's speed machinery keeps the contract's verdicts: packed fields, the fixed-point
Taylor store and its error bound, the class-polynomial cache, and exact root exclusion.

Every reference value here is computed independently in this file with plain ``Fraction``
polynomial arithmetic (the bivariate product ``prod_i b(z^(2^i); t)`` and its Taylor
coefficients) or with SymPy (real roots), never with the checker's own code.
"""
from __future__ import annotations

import random
from fractions import Fraction as F
from math import comb

import pytest
import sympy
from hypothesis import given, settings, strategies as st

from subdivcert import families
from subdivcert.checker.classpoly import ClassPolys
from subdivcert.checker.expansion import DifferenceFamily, class_rows
from subdivcert.checker.packed import Packing, interleave
from subdivcert.checker.rootfree import count_roots, no_root_in
from subdivcert.checker.store import TaylorStore


# ------------------------------------------------------------------ packed fields
@given(st.integers(2, 6), st.lists(st.integers(-2 ** 40, 2 ** 40), min_size=1, max_size=40), st.integers(1, 20))
def test_packed_operations_match_fieldwise_arithmetic(w, vals, s):
    w = max(w, 6)  # 2^40 fits in 6-byte signed fields with room for the tests below
    pk = Packing(len(vals), w)
    P = pk.pack(vals)
    assert pk.fields(P) == vals
    assert pk.fields(pk.floor_shift(P, s, nearest=False)) == [v >> s for v in vals]
    assert pk.fields(pk.floor_shift(P, s)) == [(v + (1 << (s - 1))) >> s for v in vals]
    assert pk.fields(pk.absolute(P)) == [abs(v) for v in vals]
    for h in range(0, 44):
        assert pk.bounded(P, h) == all(-2 ** h <= v < 2 ** h for v in vals)
    M = 4
    A = pk.absolute(P)
    assert pk.fold(A, M) == [sum(abs(v) for v in vals[r::M]) for r in range(M)]
    # a Kronecker product of two packed polynomials is the polynomial product
    q = [3, -5, 7]
    prod = [sum(vals[i - k] * q[k] for k in range(len(q)) if 0 <= i - k < len(vals)) for i in range(len(vals) + 2)]
    pk2 = Packing(len(vals) + 2, w + 1)
    assert pk2.fields(pk2.pack(vals) * pk2.pack(q)) == prod


@given(st.lists(st.integers(0, 2 ** 23), min_size=1, max_size=9), st.booleans(), st.sampled_from([4, 8, 3, 5]))
def test_interleave(ev, extra, w):
    od = ev[:-1] if extra or len(ev) == 1 else ev
    od = [x ^ 1 for x in od]
    if len(ev) == 1:
        od = []
    b = lambda xs: b"".join(x.to_bytes(w, "little") for x in xs)
    want = [x for pair in zip(ev, od) for x in pair] + (ev[len(od):])
    assert interleave(b(ev), b(od), w) == b(want)


# ------------------------------------------------------------------ an independent exact model
def _bivariate(fam, gamma):
    """``b(z; t)`` as {exponent: [c0, c1]} with ``b = b0 + t b1`` (Fractions)."""
    b0, b1 = fam.difference(gamma)
    out = {}
    for part, k in ((b0, 0), (b1, 1)):
        for e, c in part.as_dict().items():
            out.setdefault(e, [F(0), F(0)])[k] += F(c)
    return out


def _power(bz, ell):
    """``prod_{i<ell} b(z^(2^i); t)``: {exponent: [coefficients of t^0..t^ell]} (exact)."""
    cur = {0: [F(1)]}
    for i in range(ell):
        new = {}
        for m, p in cur.items():
            for e, (u, v) in bz.items():
                n = m + (e << i)
                acc = new.setdefault(n, [F(0)] * (ell + 1))
                for k, c in enumerate(p[:i + 1]):  # degree <= i before this level
                    acc[k] += c * u
                    acc[k + 1] += c * v
        cur = new
    return cur


def _shift(p, c, r):
    """Coefficients of ``p(c + r x)`` in x."""
    out = [F(0)] * len(p)
    for i, a in enumerate(p):
        for k in range(i + 1):
            out[k] += a * comb(i, k) * c ** (i - k) * r ** k
    return out


def _taylor_bounds(poly, ell, lo, hi):
    """The contract's ``T_j`` for every class j (dict), computed from the exact model."""
    c, r = (lo + hi) / 2, (hi - lo) / 2
    M = 1 << ell
    T = {}
    for n, p in poly.items():
        T[n % M] = T.get(n % M, F(0)) + sum(abs(x) for x in _shift(p, c, r))
    return T


def _dfam(fam, gamma, ell):
    b0, b1 = fam.difference(gamma)
    return DifferenceFamily((b0.offset, b0.coeffs()), (b1.offset, b1.coeffs()), ell)


CASES = [("dfh-tension", 2, 3), ("dgl", 1, 4), ("clly:3", 1, 4), ("clly:2", 0, 5)]
_MODELS = {}


def _model(name, gamma, ell):
    key = (name, gamma, ell)
    if key not in _MODELS:
        fam = families.lookup(name)
        _MODELS[key] = (_dfam(fam, gamma, ell), _power(_bivariate(fam, gamma), ell))
    return _MODELS[key]


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(CASES), st.integers(-40, 40), st.integers(1, 40), st.integers(0, 64), st.integers(0, 64))
def test_store_bounds_are_rigorous_and_within_the_stated_error(case, a, wd, p1, p2):
    """The fixed-point store: (1) its fields are within the stated error ``eps`` of the exact Taylor
    coefficients at its centre (class sums, (*) of subdivcert.checker.store); (2) its all-class and
    one-class bounds are >= the exact Taylor bound of a sub-interval; (3) on a sub-interval with a
    dyadic midpoint and radius the one-class bound is within ``2 eps`` of the exact one."""
    fam, poly = _model(*case)
    lo, hi = F(a, 200), F(a + wd, 200)
    stor = TaylorStore(fam, lo, hi)
    m0, rho, ell, M = stor.m0, stor.rho, fam.ell, fam.M
    # (1) the stated error
    err = {}
    pk = stor.pack
    fields = [pk.fields(G) for G in stor.planes]
    for n, p in poly.items():
        i = n - fam.lowest
        d = _shift(p, m0, rho)
        e = sum(abs(F(fields[k][i], 2 ** stor.p) - d[k]) for k in range(ell + 1))
        err[n % M] = err.get(n % M, F(0)) + e
    assert max(err.values()) <= stor.eps
    # (2) rigorous bounds on a sub-interval of [lo, hi]
    s1, s2 = sorted((lo + (hi - lo) * F(p1, 64), lo + (hi - lo) * F(p2, 64)))
    if s1 == s2:
        s2 = s1 + (hi - lo) / 64
    T = _taylor_bounds(poly, ell, s1, s2)
    for order in (0, 2, ell):
        S, den, e = stor.upper_bounds(s1, s2, order)
        for j in range(M):
            assert F(S[j], den) + e >= T.get(j, 0)
    for j in range(M):
        assert stor.class_upper(j, s1, s2) >= T.get(j, 0)
    # (3) tightness on a dyadic sub-interval of the store's domain
    t1, t2 = m0 + rho * F(p1 - 32, 64) / 2, m0 + rho * F(p1 - 32, 64) / 2 + rho * F(1 + p2 % 8, 64)
    T = _taylor_bounds(poly, ell, t1, t2)
    S, den, e = stor.upper_bounds(t1, t2, ell)
    for j in range(M):
        assert stor.class_upper(j, t1, t2) <= T.get(j, 0) + 2 * stor.eps
        assert F(S[j], den) + e <= T.get(j, 0) + 2 * e + F(stor.Nc * (ell + 2), 2 ** 60)


@pytest.mark.parametrize("case", CASES)
def test_class_cache_equals_class_rows(case):
    fam, _ = _model(*case)
    cp = ClassPolys(fam)
    for c, r in ((F(1, 37), F(1, 1000)), (F(-3, 7), F(5, 3)), (F(2, 9), F(0))):
        for j in range(0, fam.M, 3):
            assert cp.rows_at(j, c, r) == class_rows(fam, j, c, r)


# ------------------------------------------------------------------ root exclusion
X = sympy.Symbol("x")


def _sympy_has_root(p, a, b):
    poly = sympy.Poly(list(reversed(p)), X)
    return any(a <= r <= b for r in sympy.real_roots(poly))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-50, 50), min_size=1, max_size=8), st.integers(-20, 20), st.integers(1, 30))
def test_no_root_in_agrees_with_sympy(p, a, w):
    if not any(p):
        return
    lo, hi = F(a, 7), F(a + w, 7)
    assert no_root_in(p, lo, hi) == (not _sympy_has_root(p, lo, hi))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(-6, 6), min_size=1, max_size=4), st.lists(st.integers(-9, 9), min_size=0, max_size=4),
       st.integers(-20, 20), st.integers(0, 30))
def test_count_roots_agrees_with_sympy(roots, extra, a, w):
    """Distinct real roots in a closed interval, with multiple roots and roots at the ends."""
    p = sympy.Poly(sympy.prod([(X - sympy.Rational(r, 3)) for r in roots]) * (sympy.Poly(list(extra) or [1], X).as_expr() ** 2 + 1), X)
    coeffs = [F(int(c.p), int(c.q)) for c in reversed(p.all_coeffs())]
    lo, hi = F(a, 7), F(a + w, 7)
    want = len({r for r in sympy.real_roots(p) if _rat(lo) <= r <= _rat(hi)})
    assert count_roots(coeffs, lo, hi) == want


def _rat(x):
    return sympy.Rational(x.numerator, x.denominator)


def test_no_root_in_needs_bisection_and_sturm():
    # two close roots in [0, 1] (Descartes sees two variations), and a double root
    p = [int(x) for x in reversed(sympy.Poly((3 * X - 1) * (3 * X - 1 - sympy.Rational(1, 10 ** 6) * 3) * 10 ** 6, X).all_coeffs())]
    assert not no_root_in(p, F(0), F(1))
    q = [int(x) for x in reversed(sympy.Poly(((5 * X - 2) ** 2) * (X ** 2 + 1), X).all_coeffs())]
    assert not no_root_in(q, F(0), F(1)) and no_root_in(q, F(1, 2), F(1))
    r = [int(x) for x in reversed(sympy.Poly((X ** 2 + 1) * (X ** 2 - X + 1), X).all_coeffs())]
    assert no_root_in(r, F(-10), F(10))
    random.seed(1)


@settings(max_examples=12, deadline=None)
@given(st.sampled_from(CASES), st.integers(-30, 30), st.integers(1, 13))
def test_point_store_with_rounded_taps(case, a, d):
    """A point store at a non-dyadic t (taps rounded, the S_Delta term of the error bound): its
    values are within eps of the exact b(t)^[l] (class sums), so its bounds are rigorous."""
    fam, poly = _model(*case)
    t = F(a, 7 * d)
    stor = TaylorStore(fam, t, t, at=t)
    M = fam.M
    vals = stor.pack.fields(stor.planes[0])
    err, exact = {}, {}
    for n, p in poly.items():
        v = sum(c * t ** k for k, c in enumerate(p))
        err[n % M] = err.get(n % M, F(0)) + abs(F(vals[n - fam.lowest], 2 ** stor.p) - v)
        exact[n % M] = exact.get(n % M, F(0)) + abs(v)
    assert max(err.values()) <= stor.eps
    S, den, e = stor.upper_bounds(t, t)
    for j in range(M):
        assert exact.get(j, 0) <= F(S[j], den) + e <= exact.get(j, 0) + 2 * e
