"""C^gamma certificates and maximal smoothness against known results.

Sources: B-splines of degree d are C^(d-1) (de Boor); DD 4-point is C^1 and
not C^2 (Daubechies–Lagarias 1992, Hölder exponent 2); DD 6-point C^2
(Deslauriers–Dubuc 1989 / Dyn 1992); DFH eq. (1) is C^2 with N_2 = 117/128 (DFH §3).
"""
from fractions import Fraction as F

import pytest

from subdivcert import families as fam
from subdivcert.schemes import SchemeError
from subdivcert.smoothness import certify, max_smoothness


@pytest.mark.parametrize("d", range(1, 7))
def test_bspline_max(d):
    cert, k = max_smoothness(fam.bspline(d))
    assert k == d + 1 and cert.gamma == d - 1 and cert.ell == 1 and cert.norm == F(1, 2)


def test_dfh_c2():
    c = certify(fam.dfh_four_point(), 2)
    assert (c.ell, c.norm) == (2, F(117, 128))


def test_dd4_c1_not_certified_c2():
    s = fam.deslauriers_dubuc(2)
    assert certify(s, 1) is not None
    assert certify(s, 2, ell_max=10) is None  # "not certified", not "not C^2" (it is C^{2-eps} only)


def test_gamma_beyond_factor_order():
    with pytest.raises(SchemeError, match="factor order"):
        certify(fam.deslauriers_dubuc(2), 4)


def test_record_roundtrip():
    r = certify(fam.dfh_four_point(), 2).record()
    assert r["kind"] == "smoothness" and r["norm"] == "117/128" and r["scheme"]["offset"] == -4
