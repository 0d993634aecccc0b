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


def _w(expr):
    """Parse a printed entry 'c + k w' into (c, k)."""
    expr = expr.replace(" ", "")
    c, k = F(0), F(0)
    import re

    for sign, num, w in re.findall(r"([+-]?)([0-9/]*)(w?)", expr):
        if not num and not w:
            continue
        v = F(num) if num else F(1)
        if sign == "-":
            v = -v
        if w:
            k += v
        else:
            c += v
    return c, k


# CLLY 2006 Table 1, as printed (extracted text), masks from a_lo to a_hi.
TABLE1 = {
    1: "w, 1-w, 1-w, w",
    2: "w, 1/2, 1-2w, 1/2, w",
    3: "-w, -3/32+w, 5/32+3w, 15/16-3w, 15/16-3w, 5/32+3w, -3/32+w, -w",
    4: "-w, -1/16, 4w, 9/16, 1-6w, 9/16, 4w, -1/16, -w",
    5: "w, 35/2048-w, -45/2048-5w, -63/512+5w, 105/512+10w, 945/1024-10w, 945/1024-10w, 105/512+10w, -63/512+5w, -45/2048-5w, 35/2048-w, w",
    6: "w, 3/256, -6w, -25/256, 15w, 150/256, 1-20w, 150/256, 15w, -25/256, -6w, 3/256, w",
    7: "-w, -231/65536+w, 273/65536+7w, 1001/32768-7w, -1287/32768-21w, -9009/65536+21w, 15015/65536+35w, 15015/16384-35w,"
       " 15015/16384-35w, 15015/165536+35w, -9009/65536+21w, -1287/32768-21w, 1001/32768-7w, 273/65536+7w, -231/65536+w, -w",
    8: "-w, -5/2048, 8w, 49/2048, -28w, -245/2048, 56w, 1225/2048, 1-70w, 1225/2048, 56w, -245/2048, -28w, 49/2048, 8w, -5/2048, -w",
    9: "w, 6435/8388608-w, -7293/8388608-9w, -8415/1048576+9w, 9945/1048576+36w, 85085/2097152-36w, -109395/2097152-84w,"
       " -153153/1048576+84w, 255255/1048576+126w, 3828825/4194304-126w, 3828825/4194304-126w, 255255/1048576+126w,"
       " -153153/1048576+84w, -109395/2097152-84w, 85085/2097152-36w, 9945/1048576+36w, -8415/1048576+9w, -7293/8388608-9w, 6435/8388608-w, w",
    10: "w, 35/65536, -10w, -405/65536, 45w, 567/16384, -120w, -2205/16384, 210w, 19845/32768, -252w+1, 19845/32768, 210w,"
        " -2205/16384, -120w, 567/16384, 45w, -405/65536, -10w, 35/65536, w",
}
# Printed entries that disagree with the construction (reported in the errata by papers.clly2006):
# L = 7, entry 9 (a_{1}): printed 15015/165536 + 35w; the symmetric entry 6 is 15015/65536 + 35w.
KNOWN_MISPRINTS = {(7, 9): (F(15015, 65536), F(35))}


@pytest.mark.parametrize("L", sorted(TABLE1))
def test_clly_table1(L):
    f = fam.clly(L)
    lo = -L if L % 2 == 0 else -L - 1
    printed = [_w(e) for e in TABLE1[L].split(",")]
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
