"""Masks built from first principles against the printed masks.

Sources: DFH 2005 eq. (1), (6) and §1; CLLY 2006 Table 1, Examples 1–2 and the
remark after Example 2; Dyn–Gregory–Levin 1987 (w = 1/16 is DD 4-point).
"""
from fractions import Fraction as F

import pytest

from subdivcert import families as fam
from subdivcert.laurent import Laurent


def rule_mask(even, odd):
    """Mask from printed rules: ``even[n]`` / ``odd[n]`` weigh ``f_{i+n}`` in ``f_{2i}`` / ``f_{2i+1}``."""
    d = {}
    for n, c in even.items():
        d[-2 * n] = F(c)
    for n, c in odd.items():
        d[1 - 2 * n] = F(c)
    return Laurent.from_dict(d)


def test_dfh_eq1():
    # DFH 2005 eq. (1)
    printed = rule_mask({-1: "-7/128", 0: "105/128", 1: "35/128", 2: "-5/128"}, {-1: "-5/128", 0: "35/128", 1: "105/128", 2: "-7/128"})
    assert fam.dfh_four_point().symbol == printed
    assert fam.dfh_four_point().support == (-4, 3)  # DFH abstract: support [-4, 3]


@pytest.mark.parametrize("w", [F(0), F(1, 128), F(1, 48), F(-3, 7)])
def test_dfh_tension_eq6(w):
    # DFH 2005 eq. (6)
    printed = rule_mask({-1: -7 * w, 0: F(3, 4) + 9 * w, 1: F(1, 4) + 3 * w, 2: -5 * w}, {-1: -5 * w, 0: F(1, 4) + 3 * w, 1: F(3, 4) + 9 * w, 2: -7 * w})
    assert fam.dfh_tension().at(w).symbol == printed


def test_dfh_tension_endpoints():
    # DFH §4: w = 0 is Chaikin, w = 1/128 is eq. (1)
    assert fam.dfh_tension().at(0).symbol == fam.chaikin().symbol == fam.bspline(2).symbol
    assert fam.dfh_tension().at(F(1, 128)).symbol == fam.dfh_four_point().symbol


def test_dgl_and_dd():
    # DGL 1987: w = 1/16 gives the 4-point DD scheme [-1, 0, 9, 16, 9, 0, -1]/16
    assert fam.dgl_four_point().at(F(1, 16)).symbol == fam.deslauriers_dubuc(2).symbol
    assert fam.deslauriers_dubuc(2).mask == [F(c, 16) for c in (-1, 0, 9, 16, 9, 0, -1)]


def test_bsplines():
    # Lane–Riesenfeld: cubic B-spline mask [1,4,6,4,1]/8 (CLLY Example 2)
    assert fam.bspline(3).mask == [F(c, 8) for c in (1, 4, 6, 4, 1)]
    assert fam.bspline(2).mask == [F(c, 4) for c in (1, 3, 3, 1)]


# CLLY 2006 Table 1 as printed is transcribed once, in the paper module (with its provenance).
from subdivcert.papers.clly2006 import TABLE1_MASKS, parse_affine  # noqa: E402


# Printed entries that disagree with the construction (reported in the errata by papers.clly2006):
# L = 7, entry 9 (a_{1}): printed 15015/165536 + 35w; the symmetric entry 6 is 15015/65536 + 35w.
KNOWN_MISPRINTS = {(7, 9): (F(15015, 65536), F(35))}


@pytest.mark.parametrize("L", sorted(TABLE1_MASKS))
def test_clly_table1(L):
    f = fam.clly(L)
    lo = -L if L % 2 == 0 else -L - 1
    printed = [parse_affine(e) for e in TABLE1_MASKS[L]]
    ours = [(f.a0.coeff(lo + i), f.a1.coeff(lo + i)) for i in range(len(printed))]
    assert f.a0.support[0] >= lo and f.a1.support == (lo, lo + len(printed) - 1)
    for i, (p, o) in enumerate(zip(printed, ours)):
        if (L, i) in KNOWN_MISPRINTS:
            assert p != o and o == KNOWN_MISPRINTS[(L, i)]
        else:
            assert p == o, (L, i, p, o)


@pytest.mark.parametrize("N", range(1, 11))
def test_clly_example1_dd(N):
    # CLLY Example 1: omega = 0 gives the 2N-point DD scheme
    assert fam.clly(2 * N).at(0).symbol == fam.deslauriers_dubuc(N).symbol


def test_clly_example2_and_dfh():
    # CLLY Example 2: L=1, omega=1/4 -> quadratic B-spline; L=2, omega=1/8 -> cubic B-spline
    assert fam.clly(1).at(F(1, 4)).mask == fam.bspline(2).mask
    assert fam.clly(2).at(F(1, 8)).mask == fam.bspline(3).mask
    # CLLY after Example 2: L = 3, omega = 5/128 gives DFH
    assert fam.clly(3).at(F(5, 128)).symbol == fam.dfh_four_point().symbol


@pytest.mark.parametrize("L", range(1, 21))
def test_clly_smoothing_factor(L):
    # CLLY eq. (11): (1+z)^L | a(z) for all omega
    assert fam.clly(L).factor_order() >= L


@pytest.mark.parametrize("n", range(1, 11))
def test_dfh_2n_point(n):
    s = fam.dfh_2n_point(n)
    assert s.support == (-2 * n, 2 * n - 1)  # DFH §5: support [-2n, 2n-1]
    assert s.symbol(1) == 2 and s.symbol(-1) == 0


def test_registry_and_lookup():
    reg = fam.registry()
    assert "clly:20" in reg and "dfh-tension" in reg and "dd:4" in reg
    assert fam.lookup("clly:25").name == "clly:25"
    with pytest.raises(ValueError):
        fam.lookup("nope:3")
