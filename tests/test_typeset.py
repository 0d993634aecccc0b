"""Typesetting: ledger prose with its mathematics, SymPy formulas, table cells (one format per
column), algebraic and degenerate ends.  Reference strings are the issue's examples (issue 13:
"Cˆ2", "l<=16", "N_ell", "-5*z**3/128" set as text) and strings the producers write."""
from fractions import Fraction

from hypothesis import given, settings, strategies as st

from subdivcert.typeset import math as M
from subdivcert.typeset import specs
from subdivcert.typeset.tables import Alg, cell, parse_root, render, root_cell, sig


def test_prose_sets_mathematics_in_math_mode():
    assert M.prose("C^2 for every w") == "$C^{2}$ for every $w$"
    assert M.prose("l <= 16") == r"$\ell \le 16$"
    assert M.prose("N_ell(b_2) = 117/128 < 1") == r"$N_{\ell}(b_{2}) = 117/128 < 1$"
    assert M.prose("omega_0 = 1.2e-07") == r"$\omega_{0} = 1.2\times10^{-7}$"
    assert M.prose("the L-point scheme") == "the $L$-point scheme"
    assert M.prose("a point w*") == "a point $w^*$"
    assert M.prose("(1+z)^L divides a(z)") == "$(1+z)^{L}$ divides $a(z)$"


def test_prose_formulas_come_from_sympy_latex():
    got = M.prose("-5*z**3/128 - 7*z**2/128")
    assert got == r"$- \frac{5 z^{3}}{128} - \frac{7 z^{2}}{128}$"
    assert M.prose("alpha = -40*w**2/(8*w - 1)") == r"$\alpha = - \frac{40 w^{2}}{8 w - 1}$"


def test_english_stays_text():
    for s in ("the rules of eq. (1) are a cubic", "DD 4-point", "Deslauriers-Dubuc", "reproduced"):
        assert "$" not in M.prose(s).replace(r"\$", ""), s


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=0x2200), max_size=40))
def test_prose_never_fails_and_balances_dollars(s):
    """Any text becomes LaTeX with balanced math shifts (escaped dollars aside)."""
    out = M.prose(s)
    assert out.replace(r"\$", "").count("$") % 2 == 0


def test_formula_keeps_written_form_and_breaks_long_fractions():
    assert M.formula("2 - log2(9/16)") == r"2 - \log_2\left(\frac{9}{16}\right)"
    assert M.formula("4*w*(-5*z + 8) + 1/z") == r"4 w \left(- 5 z + 8\right) + \frac{1}{z}"
    long = M.formula("(26664960*w**6 + 1249280*w**5 - 593152*w**4 + 70656*w**3 + 13872*w**2 - 416*w + 3)/(32*(8*w - 1)**2)")
    assert long.startswith(r"\bigl(26664960 w^{6}") and r"\frac" not in long
    assert M.formula("not a formula") is None


def test_cells_have_one_format_per_kind():
    assert cell("int", "-4") == "$-4$"
    assert cell("rational", "-10/40") == "$-1/4$"
    assert cell("decimal", "2.44e-08") == r"$2.44\times10^{-8}$"
    assert cell("sci:3", "9.52655441309e-4") == r"$9.53\times10^{-4}$"
    assert cell("sig:8", "-0.135385549114") == "$-0.13538555$"
    assert cell("gamma", "3") == "$C^{3}$" and cell("gamma", "C^2") == "$C^{2}$"
    assert sig("0.25", 8) == "0.25000000"


def test_algebraic_end_reads_root_of_p_near():
    """'the root of P near 0.0307742588541, P of degree 13 (Appendix)' (issue 13), linked to the appendix."""
    s = "root of (-1)*t^0+(32)*t^1+(1280)*t^2 in [3/200, 2/100] = 0.018118621784789726227..."
    coeffs, lo, hi, dec = parse_root(s)
    assert coeffs == (-1, 32, 1280) and lo == Fraction(3, 200) and dec.startswith("0.0181186")
    a = Alg("alg:x", "Q_2", coeffs, lo, hi, dec, "w")
    assert root_cell(a) == r"root of \hyperref[alg:x]{$Q_2$} near $0.0181186217847$ (degree 2)"
    assert root_cell(Alg("alg:y", "P", (1, 4), Fraction(-1), Fraction(0), "-0.25")) == "$-1/4$ (exact)"


def test_degenerate_end_reads_zero_open():
    """DFH eq. (6), C^2 at w = 0: N_l(b_2(0)) = 1 exactly (Chaikin), the range is open there."""
    csv_text = ("ell,kind,components,lower_t_in,upper_end_lo,upper_end_hi,upper_end_decimal,upper_end_defining_poly,lower_end,lower_t_out\n"
                "2,interval,1,5/4398046511104,3/200,1/50,0.018118621784789726227,-1 32 1280,degenerate,0\n")
    tex = render(specs.DFH_C2_RANGE, csv_text)
    assert "$0$ (open)" in tex and "4398046511104" not in tex
    assert r"root of \hyperref[alg:dfh:c2:l2]{$Q_{2}$} near $0.0181186217847$ (degree 2)" in tex


def test_long_tables_are_longtables():
    tex = render(specs.CLLY_THEOREM3, "L,omega,tau,k0,levels,max_error_estimate\n1,1/4,-1/2,1,4,3.096551e-02\n")
    assert r"\begin{longtable}" in tex and r"\endhead" in tex and r"$3.10\times10^{-2}$" in tex
