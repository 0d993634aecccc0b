"""Generation/reproduction degrees and parametrization shifts.

Sources: DD 2n-point reproduces degree 2n-1 primal (Deslauriers–Dubuc 1989);
B-splines reproduce only linears (CLLY §1; Dyn 1992); DFH Lemma 2: cubic
precision with the shift g(i - 1/2); DFH §4: the tight scheme only O(h^2);
CLLY §2: S_L reproduces Pi_{<L}, even L primal, odd L with the 1/2 shift.
"""
from fractions import Fraction as F

import pytest
from hypothesis import given, strategies as st

from subdivcert import families as fam
from subdivcert import reproduction as rp


@pytest.mark.parametrize("n", range(1, 8))
def test_dd(n):
    s = fam.deslauriers_dubuc(n)
    assert rp.reproduction_degree(s) == 2 * n - 1 and rp.parametrization_shift(s) == 0


@pytest.mark.parametrize("n", range(1, 8))
def test_dfh_2n(n):
    s = fam.dfh_2n_point(n)
    assert rp.reproduction_degree(s) == 2 * n - 1 and rp.parametrization_shift(s) == F(-1, 2)


@pytest.mark.parametrize("d", range(1, 6))
def test_bspline(d):
    assert rp.reproduction_degree(fam.bspline(d)) == 1
    assert rp.generation_degree(fam.bspline(d)) == d


@given(st.integers(1, 12), st.fractions(min_value=-1, max_value=1, max_denominator=1000))
def test_clly_reproduces_below_L(L, w):
    s = fam.clly(L).at(w)
    assert rp.reproduction_degree(s) >= L - 1
    assert rp.parametrization_shift(s) == (0 if L % 2 == 0 else F(-1, 2))


def test_tension_family_only_quadratic_off_1_128():
    f = fam.dfh_tension()
    assert rp.reproduction_degree(f.at(F(1, 64))) == 1  # DFH §4: accuracy only O(h^2) off w = 1/128
    assert rp.reproduction_degree(f.at(F(1, 128))) == 3


def test_symmetry():
    assert rp.symmetry_center(fam.dfh_four_point()) == F(-1, 2)
    assert rp.symmetry_center(fam.deslauriers_dubuc(3)) == 0
