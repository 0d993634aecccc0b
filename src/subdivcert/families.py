"""Scheme and family builders, each from its defining principle.

No mask here is typed in: every coefficient comes from Lagrange
interpolation, a binomial expansion, a convex combination or a linear system
solved exactly.  The printed masks of the papers are *test data*
(``tests/``, ``papers/``), never inputs.

Index conventions: ``f_{2i+e}^{k+1} = sum_n a_{e-2n} f_{i+n}^k``, so a rule
that evaluates a polynomial through the nodes ``i+n`` at ``i + x`` puts the
weight of node ``n`` on the mask entry ``a_{e-2n}``.
"""
from __future__ import annotations

from fractions import Fraction
from math import comb
from typing import Sequence

from .laurent import Laurent
from .schemes import Family, Scheme, SchemeError


def lagrange_weights(nodes: Sequence[int], x: Fraction) -> list[Fraction]:
    """Weights ``L_n(x)`` of the Lagrange interpolant through integer ``nodes``."""
    x = Fraction(x)
    out = []
    for j in nodes:
        w = Fraction(1)
        for k in nodes:
            if k != j:
                w *= (x - k) / Fraction(j - k)
        out.append(w)
    return out


def _rule(nodes, x, parity) -> dict[int, Fraction]:
    """Mask entries of the rule ``f_{2i+parity} = p(i + x)``, p through nodes ``i+n``."""
    return {parity - 2 * n: w for n, w in zip(nodes, lagrange_weights(nodes, x)) if w != 0}


# ---------------------------------------------------------------- B-splines
def bspline(degree: int) -> Scheme:
    """Degree-d B-spline (Lane–Riesenfeld): ``a(z) = (1+z)^(d+1) / 2^d``.

    Offset ``-((d+2)//2)``: the quadratic case is Chaikin in the DFH
    indexing (support [-2, 1]) and the cubic case is ``[1,4,6,4,1]/8`` on [-2, 2].
    """
    if degree < 0:
        raise SchemeError("B-spline degree must be >= 0")
    sym = (Laurent.one_plus_z(degree + 1) * Fraction(1, 2 ** degree)).shift(-((degree + 2) // 2))
    return Scheme(f"bspline:{degree}", sym, f"degree-{degree} B-spline (Lane-Riesenfeld)")


def chaikin() -> Scheme:
    """Chaikin corner cutting: ``f_{2i} = 3/4 f_i + 1/4 f_{i+1}``, ``f_{2i+1} = 1/4 f_i + 3/4 f_{i+1}``.

    Built as the rules of linear interpolation at 1/4 and 3/4 (DFH §1), which
    is the degree-2 B-spline.
    """
    d = {}
    d.update(_rule([0, 1], Fraction(1, 4), 0))
    d.update(_rule([0, 1], Fraction(3, 4), 1))
    return Scheme("chaikin", Laurent.from_dict(d), "Chaikin corner cutting")


# ---------------------------------------------------- Deslauriers-Dubuc
def deslauriers_dubuc(n: int) -> Scheme:
    """The interpolatory 2n-point DD scheme: ``f_{2i} = f_i``, ``f_{2i+1} = p(i+1/2)``
    with p of degree 2n-1 through the nodes ``i-n+1, ..., i+n``."""
    if n < 1:
        raise SchemeError("DD scheme needs n >= 1")
    d = {0: Fraction(1)}
    d.update(_rule(list(range(-n + 1, n + 1)), Fraction(1, 2), 1))
    return Scheme(f"dd:{2 * n}", Laurent.from_dict(d), f"Deslauriers-Dubuc {2 * n}-point")


# ---------------------------------------------------------------- DGL
def dgl_four_point() -> Family:
    """Dyn–Gregory–Levin 4-point scheme with tension w:
    ``f_{2i+1} = (1/2 + w)(f_i + f_{i+1}) - w (f_{i-1} + f_{i+2})``, ``f_{2i} = f_i``.

    Built as linear interpolation (w = 0) plus w times the perturbation
    ``(f_i + f_{i+1}) - (f_{i-1} + f_{i+2})``.  w = 1/16 is DD 4-point.
    """
    lin = {0: Fraction(1)}
    lin.update(_rule([0, 1], Fraction(1, 2), 1))
    pert = {1 - 2 * n: Fraction(c) for n, c in ((-1, -1), (0, 1), (1, 1), (2, -1))}
    return Family("dgl", Laurent.from_dict(lin), Laurent.from_dict(pert), "w", "Dyn-Gregory-Levin 4-point with tension w")


# ---------------------------------------------------------------- DFH
def dfh_2n_point(n: int) -> Scheme:
    """DFH §5: degree 2n-1 Lagrange interpolation through the 2n nodes nearest the
    interval, evaluated at 1/4 (even rule) and 3/4 (odd rule).  n = 1 is
    Chaikin, n = 2 is DFH eq. (1)."""
    if n < 1:
        raise SchemeError("the DFH 2n-point scheme needs n >= 1")
    nodes = list(range(-n + 1, n + 1))
    d = {}
    d.update(_rule(nodes, Fraction(1, 4), 0))
    d.update(_rule(nodes, Fraction(3, 4), 1))
    return Scheme(f"dfh2n:{n}", Laurent.from_dict(d), f"DFH {2 * n}-point (Lagrange at 1/4, 3/4)")


def dfh_four_point() -> Scheme:
    """DFH eq. (1): the cubic (n = 2) case of :func:`dfh_2n_point`."""
    s = dfh_2n_point(2)
    return Scheme("dfh", s.symbol, "DFH 2005 eq. (1), C^2 four-point")


def dfh_tension() -> Family:
    """DFH eq. (6): ``a_w = (1 - 128 w) chaikin + 128 w dfh``  (DFH §4, 'a perturbation of Chaikin').

    w = 0 is Chaikin, w = 1/128 is eq. (1).
    """
    c = chaikin().symbol
    d = dfh_four_point().symbol
    return Family("dfh-tension", c, (d - c) * 128, "w", "DFH 2005 eq. (6), tension family")


# ---------------------------------------------------------------- CLLY
def clly_sign(L: int) -> int:
    """Sign rule of CLLY Table 1: the outermost mask entry is ``sign * omega`` with
    ``sign = (-1)**floor((L-1)/2)`` (+ for L = 1, 2, 5, 6, 9, 10; - for L = 3, 4, 7, 8).

    Equivalently the end entry of the symmetric null vector, a signed
    binomial, is taken with the sign that makes ``omega > 0`` move the mask
    towards the smoother B-spline-like side.  Inferred from Table 1 (L <= 10)
    and extended to every L; the Table 4 comparison checks the extension.
    """
    return -1 if ((L - 1) // 2) % 2 else 1


def _solve_affine_stencil(nodes: Sequence[int], x: Fraction, L: int, free_node: int, sign: int):
    """Weights ``w_n`` (n in nodes) with ``sum w_n n^k = x^k`` for k < L, and
    ``w_free = sign * omega``.  Returns (particular at omega=0, d/d omega), exact."""
    import flint

    from .laurent import to_fmpq, to_fraction

    others = [n for n in nodes if n != free_node]
    assert len(others) == L
    M = flint.fmpq_mat([[to_fmpq(Fraction(n) ** k) for n in others] for k in range(L)])
    rhs0 = flint.fmpq_mat([[to_fmpq(Fraction(x) ** k)] for k in range(L)])
    rhs1 = flint.fmpq_mat([[to_fmpq(-sign * Fraction(free_node) ** k)] for k in range(L)])
    s0 = M.solve(rhs0)
    s1 = M.solve(rhs1)
    p0 = {n: to_fraction(s0[i, 0]) for i, n in enumerate(others)}
    p1 = {n: to_fraction(s1[i, 0]) for i, n in enumerate(others)}
    p0[free_node] = Fraction(0)
    p1[free_node] = Fraction(sign)
    return p0, p1


def clly(L: int) -> Family:
    """CLLY 2006 §2, the quasi-interpolatory scheme S_L with tension omega.

    * L = 2N even: odd rule = L-point DD (system (4)); even rule reproduces
      Pi_{<L} at 0 from the 2N+1 nodes -N..N (system (5)), one free weight.
    * L = 2N+1 odd: rules at 1/4 (system (7)) and 3/4 (system (8)) from the
      2N+2 nodes -N..N+1, each with one free weight.

    The free weight is the outermost mask entry, set to ``clly_sign(L) * omega``
    (see :func:`clly_sign`).  Support of the mask: [-L, L] (even), [-L-1, L] (odd).
    """
    if L < 1:
        raise SchemeError("CLLY S_L needs L >= 1")
    a0, a1 = {}, {}
    sg = clly_sign(L)
    if L % 2 == 0:
        N = L // 2
        odd = _rule(list(range(-N + 1, N + 1)), Fraction(1, 2), 1)
        a0.update(odd)
        # even rule: a_{-2n}, n = -N..N; outermost entry a_{-L} is node n = N
        p0, p1 = _solve_affine_stencil(list(range(-N, N + 1)), Fraction(0), L, N, sg)
        for n in p0:
            a0[-2 * n] = p0[n]
            a1[-2 * n] = p1[n]
    else:
        N = (L - 1) // 2
        nodes = list(range(-N, N + 2))
        # even rule at 1/4: outermost entry a_{-L-1} is node n = N+1
        p0, p1 = _solve_affine_stencil(nodes, Fraction(1, 4), L, N + 1, sg)
        for n in p0:
            a0[-2 * n] = p0[n]
            a1[-2 * n] = p1[n]
        # odd rule at 3/4: outermost entry a_{L} = a_{1-2n} with n = -N
        q0, q1 = _solve_affine_stencil(nodes, Fraction(3, 4), L, -N, sg)
        for n in q0:
            a0[1 - 2 * n] = q0[n]
            a1[1 - 2 * n] = q1[n]
    fam = Family(
        f"clly:{L}",
        Laurent.from_dict({k: v for k, v in a0.items() if v != 0}),
        Laurent.from_dict({k: v for k, v in a1.items() if v != 0}),
        "omega",
        f"CLLY 2006 S_{L} with tension omega",
    )
    return fam


# ---------------------------------------------------------------- registry
def _registry():
    reg: dict[str, object] = {}
    reg["chaikin"] = chaikin()
    for d in range(0, 8):
        reg[f"bspline:{d}"] = bspline(d)
    for n in range(1, 11):
        reg[f"dd:{2 * n}"] = deslauriers_dubuc(n)
    reg["dgl"] = dgl_four_point()
    reg["dfh"] = dfh_four_point()
    reg["dfh-tension"] = dfh_tension()
    for n in range(1, 11):
        reg[f"dfh2n:{n}"] = dfh_2n_point(n)
    for L in range(1, 21):
        reg[f"clly:{L}"] = clly(L)
    return reg


_REG = None


def registry() -> dict:
    """Every named scheme and family (built once, from first principles)."""
    global _REG
    if _REG is None:
        _REG = _registry()
    return _REG


def lookup(name: str):
    """Resolve a registry name to a Scheme or Family.

    Parametric names not listed by default are built on demand:
    ``bspline:D``, ``dd:2N``, ``dfh2n:N``, ``clly:L`` for any positive size.
    Raises SchemeError for an unknown name.
    """
    reg = registry()
    if name in reg:
        return reg[name]
    if ":" in name:
        kind, _, arg = name.partition(":")
        try:
            k = int(arg)
        except ValueError:
            raise SchemeError(f"unknown scheme or family {name!r}") from None
        if kind == "bspline" and k >= 0:
            return bspline(k)
        if kind == "dd" and k >= 2 and k % 2 == 0:
            return deslauriers_dubuc(k // 2)
        if kind == "dfh2n" and k >= 1:
            return dfh_2n_point(k)
        if kind == "clly" and k >= 1:
            return clly(k)
    raise SchemeError(f"unknown scheme or family {name!r} (see `subdivcert list`)")
