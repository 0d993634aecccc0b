"""Registry names re-derived from first principles (standard library only).

A certificate's ``name`` is a claim too: ``dd:4 is C^2`` is false even if the
mask beside it (DFH eq. (1)) is C^2.  This module rebuilds the mask of every
registry name from its defining construction, independently of the fast path
(``subdivcert.families``): Lagrange interpolation weights in closed form
(``L_n(x) = prod_{k != n} (x - k)/(n - k)``), binomial coefficients, and, for
CLLY's S_L, the exact solution of the moment systems written in Lagrange form
(the solution of ``sum_n w_n n^k = x^k - s omega f^k`` (k < L) over L nodes is
``w_n = L_n(x) - s omega L_n(f)``), where the fast path solves them with FLINT.

Index convention (``docs/certificates.md``): ``(S f)_i = sum_j a_{i-2j} f_j``,
so the rule ``f_{2i+e} = sum_n w_n f_{i+n}`` puts ``w_n`` on ``a_{e-2n}``.

:func:`identify` returns ``None`` for a name that is not a registry name (the
claim then names the mask, never the label), the rebuilt Laurent polynomial(s)
for a registry name, and raises :class:`~.result.Reject` when the name is a
registry name whose mask differs.

Names (``subdivcert list``): ``chaikin``, ``bspline:D``, ``dd:2N``, ``dgl`` (family
in w), ``dfh``, ``dfh-tension`` (family in w), ``dfh2n:N``, ``clly:L`` (family in
omega), and a family instance ``NAME@P=q`` (the family at the parameter P = q).
"""
from __future__ import annotations

import re
from fractions import Fraction
from math import comb

from .result import Reject

MAX_SIZE = 256  # largest size parameter rebuilt (bspline:D, dd:2N, dfh2n:N, clly:L); larger is refused

Laurent = tuple[int, list[Fraction]]  # (offset, coefficients), trimmed


def _trim(d: dict) -> Laurent:
    d = {k: Fraction(v) for k, v in d.items() if v != 0}
    if not d:
        return 0, []
    lo, hi = min(d), max(d)
    return lo, [d.get(k, Fraction(0)) for k in range(lo, hi + 1)]


def trim(off: int, c: list[Fraction]) -> Laurent:
    return _trim({off + i: x for i, x in enumerate(c)})


def _lagrange(nodes, x: Fraction) -> dict:
    x = Fraction(x)
    out = {}
    for n in nodes:
        w = Fraction(1)
        for k in nodes:
            if k != n:
                w *= (x - k) / (n - k)
        out[n] = w
    return out


def _put(d: dict, weights: dict, parity: int, scale=1) -> None:
    for n, w in weights.items():
        d[parity - 2 * n] = d.get(parity - 2 * n, 0) + scale * w


# ---------------------------------------------------------------- the constructions
def bspline(deg: int) -> Laurent:
    """``(1+z)^(d+1) / 2^d``, first coefficient at ``z^-((d+2)//2)`` (Lane-Riesenfeld)."""
    return _trim({-((deg + 2) // 2) + i: Fraction(comb(deg + 1, i), 2 ** deg) for i in range(deg + 2)})


def chaikin() -> Laurent:
    """Linear interpolation at 1/4 (even rule) and 3/4 (odd rule) through nodes 0, 1 (DFH §1)."""
    d: dict = {}
    _put(d, _lagrange([0, 1], Fraction(1, 4)), 0)
    _put(d, _lagrange([0, 1], Fraction(3, 4)), 1)
    return _trim(d)


def dd(n: int) -> Laurent:
    """DD 2n-point: ``f_{2i} = f_i``; ``f_{2i+1}`` the degree-(2n-1) interpolant through i-n+1..i+n at i + 1/2."""
    d = {0: Fraction(1)}
    _put(d, _lagrange(range(-n + 1, n + 1), Fraction(1, 2)), 1)
    return _trim(d)


def dgl() -> tuple[Laurent, Laurent]:
    """DGL: ``f_{2i+1} = (1/2 + w)(f_i + f_{i+1}) - w (f_{i-1} + f_{i+2})``, ``f_{2i} = f_i``."""
    a0 = {0: Fraction(1)}
    _put(a0, _lagrange([0, 1], Fraction(1, 2)), 1)
    a1: dict = {}
    _put(a1, {-1: -1, 0: 1, 1: 1, 2: -1}, 1)
    return _trim(a0), _trim(a1)


def dfh2n(n: int) -> Laurent:
    """DFH §5: the degree-(2n-1) interpolant through the nodes -n+1..n at 1/4 (even) and 3/4 (odd)."""
    d: dict = {}
    nodes = range(-n + 1, n + 1)
    _put(d, _lagrange(nodes, Fraction(1, 4)), 0)
    _put(d, _lagrange(nodes, Fraction(3, 4)), 1)
    return _trim(d)


def dfh_tension() -> tuple[Laurent, Laurent]:
    """DFH eq. (6): ``a_w = (1 - 128 w) chaikin + 128 w dfh``: a0 = chaikin, a1 = 128 (dfh - chaikin)."""
    c, f = dict(_items(chaikin())), dict(_items(dfh2n(2)))
    return _trim(c), _trim({k: 128 * (f.get(k, 0) - c.get(k, 0)) for k in set(c) | set(f)})


def clly_sign(L: int) -> int:
    """CLLY Table 1's sign of omega in the outermost entry: ``(-1)^floor((L-1)/2)`` (docs of families.clly_sign)."""
    return -1 if ((L - 1) // 2) % 2 else 1


def clly(L: int) -> tuple[Laurent, Laurent]:
    """CLLY 2006 §2, S_L: rules reproducing Pi_{<L} with one free (outermost) weight ``sign * omega``.

    Even L = 2N: odd rule = DD L-point (system (4)); even rule at 0 from nodes -N..N, free node N (system (5)).
    Odd L = 2N+1: even rule at 1/4, free node N+1; odd rule at 3/4, free node -N; nodes -N..N+1 (systems (7), (8)).
    """
    s = clly_sign(L)
    a0: dict = {}
    a1: dict = {}

    def stencil(nodes, x, free, parity):
        others = [n for n in nodes if n != free]
        _put(a0, _lagrange(others, x), parity)
        _put(a1, _lagrange(others, Fraction(free)), parity, -s)
        _put(a1, {free: Fraction(s)}, parity)

    if L % 2 == 0:
        N = L // 2
        _put(a0, _lagrange(range(-N + 1, N + 1), Fraction(1, 2)), 1)
        stencil(range(-N, N + 1), Fraction(0), N, 0)
    else:
        N = (L - 1) // 2
        nodes = range(-N, N + 2)
        stencil(nodes, Fraction(1, 4), N + 1, 0)
        stencil(nodes, Fraction(3, 4), -N, 1)
    return _trim(a0), _trim(a1)


def _items(s: Laurent):
    off, c = s
    return ((off + i, x) for i, x in enumerate(c))


# ---------------------------------------------------------------- the registry
_SCHEMES = {"chaikin": chaikin, "dfh": lambda: dfh2n(2)}
_FAMILIES = {"dgl": ("w", dgl), "dfh-tension": ("w", dfh_tension)}
_SIZED = {  # name -> (least size, expected mask length from the size, builder)
    "bspline": (0, lambda d: d + 2, bspline),
    "dd": (2, lambda k: 2 * k - 1, lambda k: dd(k // 2)),
    "dfh2n": (1, lambda n: 4 * n, dfh2n),
}
_NAME = re.compile(r"^([a-z0-9-]+)(?::([0-9]+))?$")
_INSTANCE = re.compile(r"^(.+)@([A-Za-z_]+)=(-?[0-9]+(?:/[0-9]+)?)$")


def _sized(kind: str, arg: str, length: int):
    if len(arg) > 6 or int(arg) > MAX_SIZE:
        raise Reject(f"the name {kind}:{arg} is beyond this checker's size limit {MAX_SIZE} for re-deriving names")
    return int(arg)


def scheme_of(name: str, length: int):
    """The rebuilt ``(offset, coefficients)`` of a registry *scheme* name, or None if not a scheme name.
    ``length`` is the certificate's mask length (a cheap guard before any construction)."""
    m = _NAME.match(name)
    if not m:
        return None
    kind, arg = m.group(1), m.group(2)
    if arg is None:
        return _SCHEMES[kind]() if kind in _SCHEMES else None
    if kind in _SIZED:
        least, size, build = _SIZED[kind]
        k = _sized(kind, arg, length)
        if k < least or (kind == "dd" and k % 2):
            return None
        if size(k) != length:
            raise Reject(f"the name {name} means a mask of {size(k)} coefficients, the certificate has {length}")
        return build(k)
    return None


def family_of(name: str):
    """``(param, a0, a1)`` of a registry *family* name, or None."""
    m = _NAME.match(name)
    if not m:
        return None
    kind, arg = m.group(1), m.group(2)
    if arg is None:
        if kind in _FAMILIES:
            prm, build = _FAMILIES[kind]
            return (prm,) + build()
        return None
    if kind == "clly":
        L = _sized(kind, arg, 0)
        return ("omega",) + clly(L) if L >= 1 else None
    return None


def _show(s: Laurent) -> str:
    off, c = s
    return f"[{', '.join(str(x) for x in c)}] from z^{off}"


def identify_scheme(name: str, mask: Laurent):
    """Check a scheme record's name against its mask.

    Returns the name to print (the registry name, or ``None`` when the name is not a registry
    name: the claim then shows the mask).  Raises :class:`Reject` when a registry name (or a
    family instance ``NAME@P=q``) does not match the mask exactly."""
    mask = trim(*mask)
    inst = _INSTANCE.match(name)
    if inst:
        fam = family_of(inst.group(1))
        if fam is None:
            return None
        prm, a0, a1 = fam
        if inst.group(2) != prm:
            raise Reject(f"the name {name}: the family {inst.group(1)} has the parameter {prm}, not {inst.group(2)}")
        q = Fraction(inst.group(3))
        d = dict(_items(a0))
        for k, v in _items(a1):
            d[k] = d.get(k, 0) + q * v
        want = _trim(d)
        if want != mask:
            raise Reject(f"the name {name} does not match the mask: {inst.group(1)} at {prm} = {q} is {_show(want)}")
        return name
    want = scheme_of(name, len(mask[1]))
    if want is None:
        if family_of(name) is not None:
            raise Reject(f"the name {name} is a family; a single mask needs {name}@P=q")
        return None
    if want != mask:
        raise Reject(f"the name {name} does not match the mask: {name} is {_show(want)}")
    return name


def identify_family(name: str, param: str, a0: Laurent, a1: Laurent):
    """Check a family record's name (and parameter name) against ``a0``, ``a1``; as :func:`identify_scheme`."""
    fam = family_of(name)
    if fam is None:
        if scheme_of(name, len(trim(*a0)[1])) is not None:
            raise Reject(f"the name {name} is a single scheme, not a family")
        return None
    prm, w0, w1 = fam
    if param != prm:
        raise Reject(f"the family {name} has the parameter {prm}, not {param}")
    if (w0, w1) != (trim(*a0), trim(*a1)):
        raise Reject(f"the name {name} does not match the family: {name} is a0 = {_show(w0)}, a1 = {_show(w1)}")
    return name


def family_text(param: str, a0: Laurent, a1: Laurent) -> str:
    """How a family without a registry name is named in a claim."""
    return f"the family a0 + {param} a1 with a0 = {mask_text(a0)[9:]}, a1 = {mask_text(a1)[9:]}"


def mask_text(mask: Laurent) -> str:
    """How a mask without a registry name is named in a claim."""
    off, c = trim(*mask)
    body = ", ".join(str(x) for x in c)
    if len(body) > 120:
        body = body[:100] + f", ... ({len(c)} coefficients)"
    return f"the mask [{body}] (first coefficient at z^{off})"
