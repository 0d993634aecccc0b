"""Exact Laurent polynomials: algebraic laws (hypothesis) and (1+z)-factoring."""
from fractions import Fraction

import pytest
from hypothesis import given, strategies as st

from subdivcert.laurent import Laurent, NotDivisible, to_fraction

rat = st.fractions(min_value=-10, max_value=10, max_denominator=64)
polys = st.builds(lambda cs, off: Laurent.from_coeffs(cs, off), st.lists(rat, min_size=1, max_size=8), st.integers(-6, 6))


@given(polys, st.integers(0, 5))
def test_factor_and_multiply_back(p, k):
    """(p (1+z)^k) / (1+z)^k == p, and the (1+z) order adds up."""
    q = p * Laurent.one_plus_z(k)
    assert q.divide_one_plus_z(k) == p
    if not p.is_zero():
        assert q.one_plus_z_order() == p.one_plus_z_order() + k


@given(polys)
def test_division_that_does_not_go_raises(p):
    if p.is_zero():
        return
    k = p.one_plus_z_order()
    with pytest.raises(NotDivisible):
        p.divide_one_plus_z(k + 1)


@given(polys, polys, st.fractions(min_value=-3, max_value=3, max_denominator=16).filter(lambda x: x != 0))
def test_product_evaluates(p, q, x):
    assert (p * q)(x) == p(x) * q(x)
    assert (p + q)(x) == p(x) + q(x)


@given(polys, st.integers(0, 3), st.fractions(min_value=-2, max_value=2, max_denominator=8).filter(lambda x: x != 0))
def test_upsample_is_substitution(p, k, x):
    assert p.upsample(k)(x) == p(x ** (2 ** k))


@given(polys, st.integers(-5, 5))
def test_shift_and_reflect(p, k):
    if p.is_zero():
        return
    assert p.shift(k).shift(-k) == p
    assert p.reflect().reflect() == p
    assert p.shift(k).support == (p.support[0] + k, p.support[1] + k)


def test_integer_form_and_offsets():
    p = Laurent.from_coeffs(["-5/128", "8/128", "0", "1/2"], -3)
    D, ints = p.integer_form()
    assert D == 128 and ints == [-5, 8, 0, 64]
    assert p.support == (-3, 0)
    assert Laurent.from_coeffs([0, 0, 1], 0).offset == 2


def test_floats_are_refused():
    with pytest.raises(TypeError):
        to_fraction(0.1)
    assert to_fraction("-5/128") == Fraction(-5, 128)
