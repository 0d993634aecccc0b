"""Schemes (a finite mask) and one-parameter families (affine in the parameter).

Conventions (``../DESIGN`` "The mathematics, fixed once"):

* ``(S f)_i = sum_j a_{i-2j} f_j`` and ``a(z) = sum_n a_n z**n``.
* ``b_gamma(z) = 2**gamma a(z) / (1+z)**(gamma+1)`` is the gamma-th difference
  scheme; it exists exactly when ``(1+z)**(gamma+1)`` divides ``a``.
* A :class:`Family` is ``a_t = a0 + t*a1`` with ``a0``, ``a1`` exact.  Every
  coefficient of ``b_gamma(t)^[l]`` is then a polynomial in ``t`` of degree at
  most ``l``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Optional

from .laurent import Laurent, NotDivisible, to_fraction


class SchemeError(ValueError):
    """A mask that cannot be used for what was asked (bad input, not a bug)."""


@dataclass(frozen=True)
class Scheme:
    """A stationary binary subdivision scheme given by its symbol ``a(z)``."""

    name: str
    symbol: Laurent
    description: str = ""

    @classmethod
    def from_mask(cls, mask, offset: int = 0, name: str = "user", description: str = "") -> "Scheme":
        if len(mask) == 0:
            raise SchemeError("empty mask")
        sym = Laurent.from_coeffs(list(mask), offset)
        if sym.is_zero():
            raise SchemeError("the mask is identically zero")
        return cls(name, sym, description)

    @property
    def mask(self) -> list[Fraction]:
        return self.symbol.coeffs()

    @property
    def offset(self) -> int:
        return self.symbol.offset

    @property
    def support(self) -> tuple[int, int]:
        """Support ``[lo, hi]`` of the mask."""
        return self.symbol.support

    def factor_order(self) -> int:
        """Largest k with (1+z)^k | a(z)."""
        return self.symbol.one_plus_z_order()

    def check_convergence_conditions(self) -> None:
        """Raise :class:`SchemeError` unless ``a(1) = 2`` and ``a(-1) = 0``.

        These are necessary for convergence (Dyn 1992, sum rules of order 1);
        they are not sufficient.
        """
        _check_sums(self.symbol(1), self.symbol(-1), "")

    def difference(self, gamma: int) -> Laurent:
        """``b_gamma = 2**gamma a / (1+z)**(gamma+1)``; raises SchemeError if it does not divide."""
        if gamma < 0:
            raise SchemeError("gamma must be >= 0")
        try:
            return self.symbol.divide_one_plus_z(gamma + 1) * (2 ** gamma)
        except NotDivisible:
            raise SchemeError(
                f"(1+z)^{gamma + 1} does not divide a(z) of {self.name}: factor order is {self.factor_order()}, so gamma <= {self.factor_order() - 1}"
            ) from None

    def mask_strings(self) -> list[str]:
        return [str(c) for c in self.mask]


def _check_sums(s1, sm1, where: str) -> None:
    """The necessary conditions ``a(1) = 2``, ``a(-1) = 0`` (``sm1 = None``: not
    checked here) of a convergent binary scheme, with a hint when ``a(1)`` is an integer m >= 3: an arity-m mask sums to m."""
    if s1 == 2 and (sm1 is None or sm1 == 0):
        return
    msg = f"not a convergent scheme{where}: a(1) = {s1} (need 2)" + ("" if sm1 is None else f", a(-1) = {sm1} (need 0)")
    s1 = to_fraction(s1)
    if s1.denominator == 1 and s1 >= 3:
        msg += (f"; only binary (arity 2) schemes are supported, and a(1) = {s1} looks like an arity-{s1} mask"
                f" (the mask of an arity-m scheme sums to m)")
    raise SchemeError(msg)


@dataclass(frozen=True)
class Family:
    """``a_t(z) = a0(z) + t * a1(z)``, a one-parameter family of schemes."""

    name: str
    a0: Laurent
    a1: Laurent
    param: str = "t"
    description: str = ""
    instance_name: Optional[Callable[[Fraction], str]] = field(default=None, compare=False, repr=False)

    @classmethod
    def from_masks(cls, a0, a1, offset: int = 0, name: str = "user", param: str = "t",
                   description: str = "user family a0 + t a1") -> "Family":
        """``a_t = a0 + t a1`` from two masks of exact rationals whose first
        coefficients both belong to ``z**offset``.

        >>> Family.from_masks(["1/4", "3/4", "3/4", "1/4"], [1, -1, -1, 1], offset=-2).at("1/16").mask_strings()
        ['5/16', '11/16', '11/16', '5/16']
        """
        if len(a0) == 0 or len(a1) == 0:
            raise SchemeError("empty mask")
        fam = cls(name, Laurent.from_coeffs(list(a0), offset), Laurent.from_coeffs(list(a1), offset), param, description)
        if fam.a1.is_zero():
            raise SchemeError("a1 is identically zero: that is a single scheme (use Scheme.from_mask)")
        return fam

    def check_convergence_conditions(self) -> None:
        """Raise :class:`SchemeError` unless ``a_t(1) = 2`` for every t
        (``a0(1) = 2``, ``a1(1) = 0``); necessary for convergence, not sufficient.

        ``a_t(-1) = 0`` is the divisibility by ``(1+z)``, which
        :meth:`divisibility_points` decides (for every t, or isolated t).
        """
        s0, s1 = self.a0(1), self.a1(1)
        if s1 != 0:
            raise SchemeError(f"a_{self.param}(1) = {s0} + {s1} {self.param} is not 2 for every {self.param} "
                              f"(need a1(1) = 0): not a family of convergent schemes")
        _check_sums(s0, None, f" for any {self.param}")

    def at(self, t) -> Scheme:
        tq = to_fraction(t)
        nm = self.instance_name(tq) if self.instance_name else f"{self.name}@{self.param}={tq}"
        return Scheme(nm, self.a0 + self.a1 * tq, f"{self.description} at {self.param} = {tq}".strip())

    def symbolic(self):
        """The symbol as a SymPy expression in ``z`` and the parameter symbol."""
        import sympy

        z, t = sympy.symbols("z " + self.param)
        return sympy.expand(self.a0.to_sympy(z) + t * self.a1.to_sympy(z)), z, t

    def factor_order(self) -> int:
        """Largest k with (1+z)^k dividing a_t for *every* t (both parts)."""
        k0 = self.a0.one_plus_z_order() if not self.a0.is_zero() else 10 ** 9
        k1 = self.a1.one_plus_z_order() if not self.a1.is_zero() else 10 ** 9
        return min(k0, k1)

    def difference(self, gamma: int) -> tuple[Laurent, Laurent]:
        """``(b0, b1)`` with ``b_gamma(t) = b0 + t b1`` valid for all t.

        Raises SchemeError when (1+z)^(gamma+1) does not divide both parts;
        use :meth:`divisibility_points` for the isolated parameters then.
        """
        k = gamma + 1
        try:
            b0 = self.a0.divide_one_plus_z(k) * (2 ** gamma) if not self.a0.is_zero() else Laurent.zero()
            b1 = self.a1.divide_one_plus_z(k) * (2 ** gamma) if not self.a1.is_zero() else Laurent.zero()
        except NotDivisible:
            raise SchemeError(f"(1+z)^{k} does not divide a_t for all {self.param} (family factor order {self.factor_order()})") from None
        return b0, b1

    def divisibility_points(self, gamma: int) -> Optional[list[Fraction]]:
        """The exact parameters t with (1+z)^(gamma+1) | a_t.

        Returns ``None`` when it divides for every t, otherwise a (possibly
        empty) list of rationals.  Exact: remainders modulo (1+z)^(gamma+1)
        are affine in t, so the set is empty, one point, or everything.
        """
        import flint

        k = gamma + 1
        m = flint.fmpq_poly([1, 1]) ** k
        # Remainders of the *polynomials* z^(-lo) a0, z^(-lo) a1 (a common shift keeps divisibility).
        lo = min(x.offset for x in (self.a0, self.a1) if not x.is_zero())
        r0 = _poly_of(self.a0.shift(-lo)) % m
        r1 = _poly_of(self.a1.shift(-lo)) % m
        if r0 == 0 and r1 == 0:
            return None
        if r1 == 0:
            return []
        # need r0 + t r1 == 0: t = -r0/r1 coefficientwise, consistent
        c0 = list(r0.coeffs()) + [0] * (k + 1)
        c1 = list(r1.coeffs()) + [0] * (k + 1)
        t = None
        for x, y in zip(c0, c1):
            x, y = to_fraction(x), to_fraction(y)
            if y != 0:
                cand = -x / y
                if t is None:
                    t = cand
                elif t != cand:
                    return []
            elif x != 0:
                return []
        return [t] if t is not None else []


def _poly_of(L: Laurent):
    import flint

    assert L.is_zero() or L.offset >= 0
    if L.is_zero():
        return flint.fmpq_poly(0)
    return flint.fmpq_poly([0] * L.offset + list(L.poly.coeffs()))
