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
        s1 = self.symbol(1)
        sm1 = self.symbol(-1)
        if s1 != 2 or sm1 != 0:
            raise SchemeError(f"not a convergent scheme: a(1) = {s1} (need 2), a(-1) = {sm1} (need 0)")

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


@dataclass(frozen=True)
class Family:
    """``a_t(z) = a0(z) + t * a1(z)``, a one-parameter family of schemes."""

    name: str
    a0: Laurent
    a1: Laurent
    param: str = "t"
    description: str = ""
    instance_name: Optional[Callable[[Fraction], str]] = field(default=None, compare=False, repr=False)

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
