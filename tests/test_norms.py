"""N_l: exact anchors, laws (hypothesis), and the certified fast path."""
from fractions import Fraction as F
from fractions import Fraction

import pytest
from hypothesis import given, settings, strategies as st

from subdivcert import families as fam
from subdivcert import norms
from subdivcert.laurent import Laurent

rat = st.fractions(min_value=-2, max_value=2, max_denominator=32)
masks = st.builds(lambda cs, off: Laurent.from_coeffs(cs, off), st.lists(rat, min_size=1, max_size=6).filter(lambda c: any(c)), st.integers(-4, 4))


def test_dfh_anchor():
    # DFH 2005 §3: ||S_b^[1]|| = 9/8 and ||S_b^[2]|| = 117/128 for eq. (1)
    b = fam.dfh_four_point().difference(2)
    assert norms.norm_exact(b, 1) == F(9, 8)
    assert norms.norm_exact(b, 2) == F(117, 128)


def test_dfh_b2_expansion():
    # DFH 2005 §3: b^[2] = (1/1024)(25z^3 - 40z^2 - 170z + 24 + 103z^-1 + 272z^-2 - 596z^-3 + 272z^-4 + 103z^-5 + 24z^-6 - 170z^-7 - 40z^-8 + 25z^-9)
    # printed for the mirrored symbol; our b is b_printed(1/z) up to a shift, so compare reflected and shifted.
    # The printed middle coefficient -596 is a misprint: the product gives +596 (-5*8 + 26*26 - 5*8);
    # the paper's own norm computation uses |596|, so N_2 = 117/128 is unaffected (errata: papers.dfh2005).
    b = fam.dfh_four_point().difference(2)
    b2 = b * b.dilate(2)
    printed = [25, -40, -170, 24, 103, 272, -596, 272, 103, 24, -170, -40, 25]
    ours = [c * 1024 for c in b2.reflect().coeffs()]
    assert [i for i in range(13) if ours[i] != printed[i]] == [6]
    assert ours[6] == 596


@given(masks, st.integers(1, 4), st.integers(1, 3))
def test_submultiplicative(b, l, m):
    """N_{l+m}(b) <= N_l(b) N_m(b) (the l-step scheme is a composition)."""
    assert norms.norm_exact(b, l + m) <= norms.norm_exact(b, l) * norms.norm_exact(b, m)


@given(masks, st.integers(1, 7))
def test_enclosure_contains_exact(b, l):
    enc = norms.norm_enclosure(b, l)
    v = norms.norm_exact(b, l)
    assert enc.lo <= v <= enc.hi


@given(masks, st.integers(1, 5), st.integers(-5, 5))
def test_shift_and_reflection_invariance(b, l, k):
    v = norms.norm_exact(b, l)
    assert norms.norm_exact(b.shift(k), l) == v
    assert norms.norm_exact(b.reflect(), l) == v


@given(masks, st.integers(1, 5))
def test_class_sums_match_definition(b, l):
    """Direct evaluation of the definition with the class = exponent mod 2^l."""
    c = Laurent.one()
    for i in range(l):
        c = c * b.upsample(i)
    M = 2 ** l
    sums = [F(0)] * M
    for n, v in c.as_dict().items():
        sums[n % M] += abs(v)
    assert norms.class_sums_exact(b, l) == sums


def test_fast_path_clly20_routine():
    # issue 2: N_13 of CLLY S_20, gamma = 9 (about 2.5e5 coefficients) must be routine
    b = fam.clly(20).at(F(3, 10 ** 7)).difference(9)
    assert norms.iterated_length(b, 13) > 2.4e5
    enc = norms.norm_enclosure(b, 13)
    assert enc.lo <= enc.hi
    assert enc.lo > 0


def test_memory_refusal():
    b = fam.dfh_four_point().difference(2)
    with pytest.raises(norms.NormTooLarge, match="GiB"):
        norms.norm_exact(b, 40)
    with pytest.raises(ValueError):
        norms.norm_exact(b, 0)


@given(masks, st.integers(1, 7), st.integers(8, 80))
def test_fixed_point_enclosure_contains_exact(b, l, prec):
    enc = norms.norm_enclosure_fixed(b, l, prec)
    assert enc.lo <= norms.norm_exact(b, l) <= enc.hi


@settings(max_examples=15, deadline=None)
@given(st.integers(2, 12), st.fractions(min_value=-1, max_value=1, max_denominator=997), st.integers(0, 3), st.integers(9, 10))
def test_norm_exact_by_classes_equals_the_full_product(L, t, gamma, ell):
    """norms.norm_exact_by_classes (split enclosure picks the candidate classes, exact class sums
    decide) == the maximum over the full exact FLINT product, on CLLY schemes at random omega."""
    from subdivcert.families import clly

    fam = clly(L)
    if fam.factor_order() < gamma + 1:
        return
    b = fam.at(t).difference(gamma)
    Dl, C, e = norms.iterated_integer_coeffs(b, ell)
    full = Fraction(max(norms._class_sums_int(C, e, ell)), Dl)
    assert norms.norm_exact_by_classes(b, ell) == full


def test_split_enclosure_contains_the_exact_norm():
    """norms.norm_enclosure_split on CLLY S_20, gamma = 9 at omega = 3/10^7 (Table 4's printed range):
    contains the exact N_13 and is far narrower than the float64 tier (issue 11 target 5: <= 1e-9)."""
    from subdivcert.families import clly

    b = clly(20).at(Fraction(3, 10 ** 7)).difference(9)
    v = norms.norm_exact(b, 13)
    enc = norms.norm_enclosure_split(b, 13)
    assert enc.lo <= v <= enc.hi and enc.hi - enc.lo <= Fraction(1, 10 ** 9)
    wide = norms.norm_enclosure(b, 13)
    assert wide.hi - wide.lo > 1000 * (enc.hi - enc.lo)
