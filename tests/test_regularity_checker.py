"""The regularity certificate kinds (polytope, spectral, holder): the stdlib checker accepts what the engine writes
and rejects any changed number (tamper tests).

Reference values: DFH eq. (1) exponent 2 - log2(9/16) (upper: eigenvalue 9/16 of T_0 at gamma = 2; lower: the
reduced system's polytope at rho = 9/4); DD 4-point exponent 2, not attained (Daubechies-Lagarias 1992 §4).
"""
import copy
from fractions import Fraction

import pytest

from subdivcert.checker import check_certificate
from subdivcert.checker import linalg, limitvalues
from subdivcert.families import bspline, deslauriers_dubuc, dfh_2n_point, dfh_four_point
from subdivcert.regularity.holder import certificates, holder_bounds


@pytest.fixture(scope="module")
def dfh_certs():
    return certificates(holder_bounds(dfh_four_point()))


@pytest.fixture(scope="module")
def relaxed_certs():
    return certificates(holder_bounds(dfh_2n_point(3)))  # irrational leading eigenvalue: relaxed polytope


@pytest.fixture(scope="module")
def dd4_certs():
    return certificates(holder_bounds(deslauriers_dubuc(2)))


def _ok(c):
    return check_certificate(c).ok


def test_accepts_engine_certificates(dfh_certs, relaxed_certs, dd4_certs):
    for certs in (dfh_certs, relaxed_certs, dd4_certs):
        for kind in ("polytope", "spectral", "holder"):
            r = check_certificate(certs[kind])
            assert r.ok, (kind, r.reasons)
            assert r.hypotheses
    assert "2 - log2(9/16) exactly" in check_certificate(dfh_certs["holder"]).claim
    assert "alpha = 2 exactly" in check_certificate(dd4_certs["holder"]).claim
    assert "exactly" not in check_certificate(relaxed_certs["holder"]).claim  # a bracket only


def _tamper(c, path, fn):
    c = copy.deepcopy(c)
    obj = c
    for key in path[:-1]:
        obj = obj[key]
    obj[path[-1]] = fn(obj[path[-1]])
    return c


def _smaller(x):
    return str(Fraction(x) * Fraction(999999, 1000000))


def _larger(x):
    return str(Fraction(x) * Fraction(1000001, 1000000))


@pytest.mark.parametrize("which", ["dfh", "relaxed"])
def test_polytope_tampered(which, dfh_certs, relaxed_certs):
    c = (dfh_certs if which == "dfh" else relaxed_certs)["polytope"]
    assert _ok(c)
    assert not _ok(_tamper(c, ["rho"], _smaller))  # a smaller rho: some witness fails
    assert not _ok(_tamper(c, ["lower"], lambda x: str(Fraction(x) + Fraction(1, Fraction(x).denominator))))
    assert not _ok(_tamper(c, ["lower"], lambda x: str(Fraction(x) - Fraction(1, 10 ** 12))))  # refused: denominator too large
    assert not _ok(_tamper(c, ["vertices", 0, 0], lambda x: str(Fraction(x) * 2 + 1)))
    assert not _ok(_tamper(c, ["witnesses", 0, "c", 0, 1], lambda x: str(Fraction(x) + Fraction(1, 1000))))
    assert not _ok(_tamper(c, ["witnesses"], lambda w: w[1:]))  # a (vertex, letter) pair without witness
    assert not _ok(_tamper(c, ["gamma"], lambda g: g + 1))
    assert not _ok(_tamper(c, ["scheme", "mask", 0], _larger))  # a different scheme (a(1) != 2)


@pytest.mark.parametrize("which", ["dfh", "relaxed"])
def test_spectral_tampered(which, dfh_certs, relaxed_certs):
    c = (dfh_certs if which == "dfh" else relaxed_certs)["spectral"]
    assert _ok(c)
    assert not _ok(_tamper(c, ["upper"], lambda x: str(Fraction(x) - Fraction(1, Fraction(x).denominator))))
    assert not _ok(_tamper(c, ["upper"], lambda x: str(Fraction(x) + Fraction(1, 10 ** 12))))  # refused: denominator too large
    assert not _ok(_tamper(c, ["abs_lower"], _larger))
    assert not _ok(_tamper(c, ["eigenvalue", "isolating", 0], lambda x: str(Fraction(x) / 2)))  # may hold 2 roots or 0
    assert not _ok(_tamper(c, ["eigenvalue", "defining_poly", 0], lambda x: str(int(x) + 1)))
    assert not _ok(_tamper(c, ["word"], lambda w: w + [1]))
    assert not _ok(_tamper(c, ["smoothness", "ell"], lambda e: 1 if which == "relaxed" else e) | {"gamma": c["gamma"] + 1})


def test_spectral_boundary_tampered(dd4_certs):
    c = dd4_certs["spectral"]
    assert _ok(c) and "boundary" in c
    assert not _ok(_tamper(c, ["boundary", "lambda"], lambda x: str(-Fraction(x) * 2)))
    assert not _ok(_tamper(c, ["upper"], lambda x: str(Fraction(x) - Fraction(1, 10))))


def test_holder_tampered(dfh_certs, dd4_certs, relaxed_certs):
    assert not _ok(_tamper(dfh_certs["holder"], ["lower", "rho"], _larger))  # still a valid bound, but not exact
    assert not _ok(_tamper(relaxed_certs["holder"], ["exact"], lambda x: "3 - log2(1/2)"))
    assert not _ok(_tamper(dd4_certs["holder"], ["upper", "upper"], lambda x: "3"))


def test_checker_phi_values_match_fast_path():
    """The checker's phi at dyadic points equals subdivcert.limitfn.values_exact (independent code)."""
    from subdivcert.limitfn import values_exact
    for s in (dfh_four_point(), deslauriers_dubuc(3), bspline(3)):
        M = 3
        grid = values_exact(s, M)
        vals = limitvalues.dyadic_values((s.offset, list(s.mask)), M)
        lo, hi = s.support
        for p in range(lo * 2 ** M, hi * 2 ** M + 1):
            assert vals[p] == grid.at(Fraction(p, 2 ** M))


def test_checker_charpoly_matches_flint():
    import flint
    T = linalg.transitions((dfh_four_point().difference(2).offset, dfh_four_point().difference(2).coeffs()), 2)
    P = linalg.word_product(T, [0, 2, 1])
    M = flint.fmpq_mat(len(P), len(P), [flint.fmpq(x.numerator, x.denominator) for r in P for x in r])
    assert linalg.charpoly(P) == [Fraction(int(c.p), int(c.q)) for c in M.charpoly().coeffs()]
