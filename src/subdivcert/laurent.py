"""Exact Laurent polynomials with rational coefficients.

A :class:`Laurent` is ``z**offset * p(z)`` where ``p`` is a python-flint
``fmpq_poly`` whose constant term is non-zero (or ``p == 0``, then
``offset == 0``).  Every operation is exact; nothing here rounds.

What is proved here: nothing is *claimed*; every result is an exact rational
computation, and a division that does not go exactly raises
:class:`NotDivisible` instead of returning a remainder silently.
"""
from __future__ import annotations

from fractions import Fraction
from typing import Iterable, Sequence, Union

import flint

Rational = Union[int, Fraction, "flint.fmpq"]


class NotDivisible(ArithmeticError):
    """Raised when an exact division leaves a non-zero remainder."""


def to_fraction(x) -> Fraction:
    """Convert an int, Fraction, fmpq, fmpz or a string ``"p/q"`` to Fraction.

    Floats are refused: a float is never an exact input.
    """
    t = type(x)
    if t is Fraction:
        return x
    if t is _FMPQ:  # the hot case (exact matrices): no isinstance chain
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, Fraction):
        return x
    if isinstance(x, bool):
        raise TypeError("bool is not a rational")
    if isinstance(x, int):
        return Fraction(x)
    if isinstance(x, flint.fmpq):
        return Fraction(int(x.p), int(x.q))
    if isinstance(x, flint.fmpz):
        return Fraction(int(x))
    if isinstance(x, str):
        s = x.strip()
        if not s:
            raise ValueError("empty rational")
        return Fraction(s)
    if isinstance(x, float):
        raise TypeError("floats are not exact; pass a Fraction or a 'p/q' string")
    try:  # sympy Rational and friends
        import sympy

        if isinstance(x, sympy.Rational):
            return Fraction(int(x.p), int(x.q))
    except ImportError:  # pragma: no cover
        pass
    raise TypeError(f"cannot read {x!r} as an exact rational")


_FMPQ = flint.fmpq


def to_fmpq(x) -> "flint.fmpq":
    """Convert what :func:`to_fraction` reads to fmpq (an fmpq is returned as it is: fmpq is immutable)."""
    t = type(x)
    if t is _FMPQ:
        return x
    if t is Fraction:
        return _FMPQ(x.numerator, x.denominator)
    f = to_fraction(x)
    return flint.fmpq(f.numerator, f.denominator)


def _one_plus_z_pow(k: int) -> "flint.fmpq_poly":
    return flint.fmpq_poly([1, 1]) ** k


class Laurent:
    """``z**offset * poly(z)``, exact, immutable."""

    __slots__ = ("_poly", "_offset")

    def __init__(self, poly: "flint.fmpq_poly", offset: int = 0):
        if not isinstance(poly, flint.fmpq_poly):
            poly = flint.fmpq_poly(poly)
        offset = int(offset)
        if poly == 0:
            self._poly, self._offset = flint.fmpq_poly(0), 0
            return
        # normalise: strip factors of z so that the constant term is non-zero
        cs = poly.coeffs()
        k = 0
        while cs[k] == 0:
            k += 1
        if k:
            poly = flint.fmpq_poly(cs[k:])
        self._poly, self._offset = poly, offset + k

    def __reduce__(self):  # picklable for process pools / Dask
        return (_from_strings, ([str(c) for c in self._poly.coeffs()], self._offset))

    # ---- construction -------------------------------------------------
    @classmethod
    def from_coeffs(cls, coeffs: Sequence, offset: int = 0) -> "Laurent":
        """``coeffs[i]`` is the coefficient of ``z**(offset + i)``."""
        return cls(flint.fmpq_poly([to_fmpq(c) for c in coeffs]), offset)

    @classmethod
    def from_dict(cls, d: dict) -> "Laurent":
        if not d:
            return cls.zero()
        lo = min(d)
        hi = max(d)
        return cls.from_coeffs([d.get(n, 0) for n in range(lo, hi + 1)], lo)

    @classmethod
    def zero(cls) -> "Laurent":
        return cls(flint.fmpq_poly(0), 0)

    @classmethod
    def one(cls) -> "Laurent":
        return cls(flint.fmpq_poly([1]), 0)

    @classmethod
    def monomial(cls, n: int, c=1) -> "Laurent":
        return cls(flint.fmpq_poly([to_fmpq(c)]), n)

    @classmethod
    def one_plus_z(cls, k: int = 1) -> "Laurent":
        return cls(_one_plus_z_pow(k), 0)

    # ---- access -------------------------------------------------------
    @property
    def poly(self) -> "flint.fmpq_poly":
        return self._poly

    @property
    def offset(self) -> int:
        """Lowest exponent with a non-zero coefficient (0 for the zero polynomial)."""
        return self._offset

    def is_zero(self) -> bool:
        return self._poly == 0

    @property
    def support(self) -> tuple[int, int]:
        """``(lo, hi)``: lowest and highest exponent with a non-zero coefficient."""
        if self.is_zero():
            raise ValueError("the zero polynomial has no support")
        return self._offset, self._offset + self._poly.degree()

    def coeffs(self) -> list[Fraction]:
        """Coefficients from ``z**offset`` up to the top, as Fractions."""
        return [to_fraction(c) for c in self._poly.coeffs()]

    def as_dict(self) -> dict[int, Fraction]:
        return {self._offset + i: c for i, c in enumerate(self.coeffs()) if c != 0}

    def coeff(self, n: int) -> Fraction:
        i = n - self._offset
        if self.is_zero() or i < 0 or i > self._poly.degree():
            return Fraction(0)
        return to_fraction(self._poly[i])

    def integer_form(self) -> tuple[int, list[int]]:
        """``(D, ints)`` with ``self == (1/D) * z**offset * sum(ints[i] z**i)``, D > 0 minimal."""
        cs = self.coeffs()
        D = 1
        for c in cs:
            D = D * c.denominator // _gcd(D, c.denominator)
        return D, [int(c * D) for c in cs]

    # ---- arithmetic ---------------------------------------------------
    def _align(self, other: "Laurent"):
        lo = min(self._offset, other._offset)
        x = flint.fmpq_poly([0] * (self._offset - lo) + list(self._poly.coeffs())) if not self.is_zero() else flint.fmpq_poly(0)
        y = flint.fmpq_poly([0] * (other._offset - lo) + list(other._poly.coeffs())) if not other.is_zero() else flint.fmpq_poly(0)
        return x, y, lo

    def __add__(self, other):
        other = _coerce(other)
        if self.is_zero():
            return other
        if other.is_zero():
            return self
        x, y, lo = self._align(other)
        return Laurent(x + y, lo)

    __radd__ = __add__

    def __neg__(self):
        return Laurent(-self._poly, self._offset)

    def __sub__(self, other):
        return self + (-_coerce(other))

    def __rsub__(self, other):
        return _coerce(other) - self

    def __mul__(self, other):
        if isinstance(other, Laurent):
            return Laurent(self._poly * other._poly, self._offset + other._offset)
        c = to_fmpq(other)
        return Laurent(self._poly * c, self._offset)

    __rmul__ = __mul__

    def __truediv__(self, c):
        if isinstance(c, Laurent):
            raise TypeError("use exact_div for polynomial division")
        return self * (1 / to_fraction(c))

    def __pow__(self, k: int):
        if k < 0:
            raise ValueError("negative powers are not Laurent polynomials in general")
        return Laurent(self._poly ** k, self._offset * k)

    def __eq__(self, other):
        if not isinstance(other, Laurent):
            try:
                other = _coerce(other)
            except TypeError:
                return NotImplemented
        return self._offset == other._offset and self._poly == other._poly

    def __hash__(self):
        return hash((self._offset, tuple(str(c) for c in self._poly.coeffs())))

    def shift(self, k: int) -> "Laurent":
        """Multiply by ``z**k``."""
        return Laurent(self._poly, self._offset + k) if not self.is_zero() else self

    def dilate(self, m: int) -> "Laurent":
        """``a(z) -> a(z**m)`` for an integer ``m >= 1``."""
        if m < 1:
            raise ValueError("dilation factor must be >= 1")
        if self.is_zero() or m == 1:
            return self
        cs = self._poly.coeffs()
        out = [0] * (m * (len(cs) - 1) + 1)
        out[::m] = cs
        return Laurent(flint.fmpq_poly(out), self._offset * m)

    def upsample(self, k: int) -> "Laurent":
        """``a(z) -> a(z**(2**k))``."""
        return self.dilate(2 ** k)

    def __call__(self, x):
        """Exact evaluation at a rational (or fmpq/sympy) ``x``; ``x = 0`` needs offset >= 0."""
        xq = to_fraction(x)
        if xq == 0 and self._offset < 0:
            raise ZeroDivisionError("Laurent polynomial with negative powers at z = 0")
        val = Fraction(0)
        for c in reversed(self.coeffs()):
            val = val * xq + c
        return val * xq ** self._offset

    def reflect(self) -> "Laurent":
        """``a(z) -> a(1/z)``."""
        if self.is_zero():
            return self
        lo, hi = self.support
        return Laurent.from_coeffs(list(reversed(self.coeffs())), -hi)

    # ---- (1+z)-factoring ---------------------------------------------
    def exact_div(self, d: "Laurent") -> "Laurent":
        """Exact quotient ``self / d``; raises :class:`NotDivisible` otherwise."""
        if d.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        if self.is_zero():
            return self
        q, r = divmod(self._poly, d._poly)
        if r != 0:
            raise NotDivisible("the division does not go exactly")
        return Laurent(q, self._offset - d._offset)

    def divide_one_plus_z(self, k: int) -> "Laurent":
        """``self / (1+z)**k`` exactly; raises :class:`NotDivisible` if it does not divide."""
        if k < 0:
            raise ValueError("k must be >= 0")
        if k == 0:
            return self
        try:
            return self.exact_div(Laurent(_one_plus_z_pow(k)))
        except NotDivisible:
            raise NotDivisible(f"(1+z)^{k} does not divide the symbol (largest power: {self.one_plus_z_order()})") from None

    def one_plus_z_order(self) -> int:
        """Largest ``k`` with ``(1+z)**k`` dividing ``self`` (the order of the root at z = -1)."""
        if self.is_zero():
            raise ValueError("every power of (1+z) divides 0")
        p = self._poly
        k = 0
        one_plus_z = flint.fmpq_poly([1, 1])
        while True:
            q, r = divmod(p, one_plus_z)
            if r != 0:
                return k
            p, k = q, k + 1

    def __repr__(self):
        if self.is_zero():
            return "Laurent(0)"
        terms = [f"({c})*z^{n}" for n, c in sorted(self.as_dict().items())]
        return "Laurent(" + " + ".join(terms) + ")"

    def to_sympy(self, z=None):
        import sympy

        z = z if z is not None else sympy.Symbol("z")
        return sum((sympy.Rational(c.numerator, c.denominator) * z ** n for n, c in self.as_dict().items()), sympy.Integer(0))


def _from_strings(cs, offset):
    return Laurent(flint.fmpq_poly([flint.fmpq(*map(int, (c.split("/") + ["1"])[:2])) for c in cs]), offset)


def _gcd(a: int, b: int) -> int:
    import math

    return math.gcd(a, b)


def _coerce(x) -> Laurent:
    if isinstance(x, Laurent):
        return x
    f = to_fraction(x)
    return Laurent.monomial(0, f) if f != 0 else Laurent.zero()


def product(items: Iterable[Laurent]) -> Laurent:
    out = Laurent.one()
    for it in items:
        out = out * it
    return out
