"""The Python API (``import subdivcert as sc``): it agrees with the CLI (same
numbers, same ``--json`` documents), validates as the CLI does, and its exact
ends are exact.

Reference values: DFH 2005 §3 (``N_2(b_2) = 117/128`` for eq. (1)); DFH §4
(the C^2 range of the tension family at ell = 2 ends at the root of
``1280 w^2 + 32 w - 1``, ``w = (sqrt(6) - 1)/80``, and is open at w = 0).
"""
from __future__ import annotations

import dataclasses
import json
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings, strategies as st

import subdivcert as sc
from subdivcert.cli import main


def _cli_json(capsys, argv):
    assert main(argv + ["--json"]) == 0
    return json.loads(capsys.readouterr().out)


def _cli_text(capsys, argv):
    assert main(argv) == 0
    return capsys.readouterr().out


# ------------------------------------------------------------------ agreement with the CLI
def test_smoothness_is_the_cli_analyze(capsys):
    r = sc.certify_smoothness("dfh", ell_max=6)
    assert r.to_json() == _cli_json(capsys, ["analyze", "dfh", "--ell-max", "6"])
    assert r.text() + "\n" == _cli_text(capsys, ["analyze", "dfh", "--ell-max", "6"])
    assert (r.gamma, r.ell, r.norm) == (2, 2, Fraction(117, 128))  # DFH §3


def test_norm_is_the_cli_norm(capsys):
    for exact in (False, True):
        r = sc.norm("dfh", 2, 3, exact=exact)
        argv = ["norm", "dfh", "--gamma", "2", "--ell", "3"] + (["--exact"] if exact else [])
        assert r.to_json() == _cli_json(capsys, argv)
        assert str(r) + "\n" == _cli_text(capsys, argv)


def test_range_is_the_cli_range(capsys):
    r = sc.omega_range("dfh-tension", 2, ell=2)
    assert r.to_json() == _cli_json(capsys, ["range", "dfh-tension", "--gamma", "2", "--ell", "2"])
    assert r.text() + "\n" == _cli_text(capsys, ["range", "dfh-tension", "--gamma", "2", "--ell", "2"])


def test_holder_is_the_cli_holder(capsys):
    h = sc.holder("chaikin")
    assert h.to_json() == _cli_json(capsys, ["holder", "chaikin"])
    assert (h.lower, h.upper, h.exact) == (2, 2, "2")  # the quadratic B-spline is C^1 with a Lipschitz derivative


# ------------------------------------------------------------------ exact ends
def test_exact_end_to_sympy_and_flint():
    (c,) = sc.omega_range("dfh-tension", 2, ell=2).components
    up = c.upper.to_sympy()
    assert sympy.simplify(up - (sympy.sqrt(6) - 1) / 80) == 0  # DFH §4
    assert c.upper.exact.poly == (-1, 32, 1280) and c.upper.exact.degree == 2
    ball = c.upper.to_flint()
    assert ball.contains(c.upper.to_flint()) and "0.0181186217847897" in str(ball)
    assert c.lower.open is True and c.lower.value == 0 and c.lower.to_sympy() == 0
    assert c.lower.text() == "open at 0"


def test_degree13_end_is_a_crootof_in_its_isolating_interval():
    """CLLY Table 4, L = 4, C^3: both ends are algebraic of degree 13 (ell = 13)."""
    r = sc.omega_range("clly:4", 3)
    (c,) = r.components
    for end in (c.lower, c.upper):
        root = end.to_sympy()
        assert isinstance(root, sympy.CRootOf) and sympy.degree(root.expr, root.poly.gens[0]) == 13
        lo, hi = end.exact.lo, end.exact.hi
        assert sympy.Rational(lo.numerator, lo.denominator) <= root <= sympy.Rational(hi.numerator, hi.denominator)
        assert end.text().endswith(f"(algebraic, degree 13, id {end.exact.id})")
        assert len(end.exact.id) == 8
    assert "algebraic, degree 13" in r.text() and "[" not in r.text().splitlines()[2]  # no polynomial dump


@given(st.fractions(min_value=Fraction(1, 1000), max_value=1000, max_denominator=1000))
@settings(max_examples=40, deadline=None)
def test_algebraic_decimal_digits_are_proved(q):
    """Law: the digits printed for the root of t^2 - q lie in the isolating interval's refinement."""
    p, r = q.numerator, q.denominator
    poly = (-p, 0, r)  # r t^2 - p
    hi = Fraction(max(p, r) + 1)
    a = sc.AlgebraicNumber(poly, Fraction(0), hi)
    s = a.decimal(12).rstrip("…")
    d = Fraction(s)
    # truncation toward zero: d <= root < d + one unit in the 12th digit
    assert d * d * r <= p
    unit = Fraction(10) ** (len(s.split(".")[1]) * -1) if "." in s else Fraction(1)
    assert (d + unit) ** 2 * r > p


# ------------------------------------------------------------------ validation
@pytest.mark.parametrize("call", [
    lambda: sc.certify_smoothness(["3/4", "3/2", "3/4"]),
    lambda: sc.norm(["3/4", "3/2", "3/4"], 0, 1),
    lambda: sc.holder(["3/4", "3/2", "3/4"]),
    lambda: sc.omega_range(sc.family(["3/4", "3/2", "3/4"], [1, -2, 1]), 0, ell=3),
], ids=["certify_smoothness", "norm", "holder", "omega_range"])
def test_api_refuses_divergent_masks(call):
    with pytest.raises(sc.SchemeError, match="only binary"):
        call()


@pytest.mark.parametrize("call,match", [
    (lambda: sc.scheme("dfh", param="1/2"), "single scheme"),
    (lambda: sc.scheme("clly:4"), "family in omega"),
    (lambda: sc.scheme("clly:4", param=0.1), "float"),
    (lambda: sc.scheme([]), "empty"),
    (lambda: sc.certify_smoothness("dfh", ell_max=0), "ell_max"),
    (lambda: sc.norm("dfh", -1, 2), "gamma"),
    (lambda: sc.omega_range("dgl", 1, window=("1/4", "1/8")), "empty window"),
    (lambda: sc.omega_range("dgl", 1, jobs=0), "jobs must be"),
    (lambda: sc.check("/nonexistent/file.json"), "cannot read"),
], ids=["param-on-scheme", "family-without-param", "float-param", "empty-mask", "ell0", "gamma<0", "window", "jobs", "check-path"])
def test_api_bad_input_is_one_line(call, match):
    with pytest.raises(ValueError, match=match) as e:
        call()
    assert "\n" not in str(e.value)


def test_api_refuses_huge_ell_before_work():
    from subdivcert.norms import NormTooLarge

    with pytest.raises(NormTooLarge):
        sc.norm("dfh", 2, 40, exact=True)


# ------------------------------------------------------------------ results
def test_results_are_immutable_and_display():
    results = [sc.certify_smoothness("dfh"), sc.norm("dfh", 2, 2, exact=True), sc.omega_range("dfh-tension", 2, ell=2),
               sc.holder("chaikin"), sc.check(sc.certify_smoothness("dfh"))]
    for r in results:
        assert dataclasses.is_dataclass(r)
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(r, dataclasses.fields(r)[0].name, None)
        assert repr(r).startswith(type(r).__name__ + "(") and "\n" not in repr(r)
        assert r._repr_html_().startswith("<div>")
        assert r._repr_latex_().startswith("$") and r._repr_latex_().endswith("$")
        json.dumps(r.to_json())


def test_check_reproves_api_results_and_files(tmp_path):
    r = sc.omega_range("dgl", 1, ell=6, window=("1/100", "1/10"))
    assert sc.check(r).ok
    p = tmp_path / "c.json"
    p.write_text(json.dumps(r.certificate()))
    assert sc.check(p).ok and sc.check(tmp_path).ok
    bad = r.certificate()
    bad["components"][0]["cover"][0][2] = "1/100"  # a bound no Taylor bound can meet
    rep = sc.check(bad)
    assert not rep.ok and rep.failed


def test_omega_range_jobs_do_not_change_the_result():
    """The API splits the window as `subdivcert range` does (tension.PIECES pieces), so
    jobs and executors change only the wall time."""
    serial = sc.omega_range("dfh-tension", 2, ell=2)
    parallel = sc.omega_range("dfh-tension", 2, ell=2, jobs=2)
    assert json.dumps(parallel.to_json(), sort_keys=True) == json.dumps(serial.to_json(), sort_keys=True)


def test_family_from_masks_and_point_ranges():
    fam = sc.Family.from_masks(["1/4", "3/4", "3/4", "1/4"], [1, -1, -1, 1], offset=-2)
    r = sc.omega_range(fam, 1, ell=4)  # (1+z)^2 | a_t only at t = 0, where N_1(b_1) = 1/2
    assert r.kind == "point" and r.points[0].t == 0 and r.points[0].inside and r.certifies(0)
