"""Convergence studies (subdivcert.approximation).

Reference values: the approximation order of a scheme reproducing degree d
w.r.t. its parametrization is d+1 (DFH Thm 3 for eq. (1): order 4; DFH §5:
order 2n for the 2n-point scheme; Chaikin = quadratic B-spline: order 2).  A
fitted order is an estimate; the tolerance 0.05 is far wider than the
observed deviation (< 0.01 at h = 1/32) and far narrower than one order.
"""
from fractions import Fraction

import mpmath
import pytest

from subdivcert.approximation import convergence_study
from subdivcert.families import chaikin, dfh_2n_point, dfh_four_point, bspline
from subdivcert.schemes import SchemeError


@pytest.mark.parametrize("scheme,order", [(dfh_four_point(), 4), (chaikin(), 2), (dfh_2n_point(3), 6)])
def test_fitted_order(scheme, order):
    st = convergence_study(scheme, "sin", ks=(2, 3, 4, 5), expected_order=order)
    assert abs(st.fitted_order - order) < 0.05
    assert len(st.rows()) == 4 and st.rows()[0][0] == scheme.name


def test_cubic_reproduction_is_exact_for_dfh():
    """DFH Lemma 2: data g(i - 1/2) with g cubic gives the limit g exactly."""
    g = lambda x: 1 - 2 * x + 3 * x ** 2 - 5 * x ** 3
    with mpmath.workdps(60):
        from subdivcert.approximation import limit_samples
        xs = [Fraction(p, 8) for p in range(9)]
        F = limit_samples(dfh_four_point(), g, Fraction(-1, 2), 0, xs, {})
        assert all(abs(f - g(mpmath.mpf(x.numerator) / x.denominator)) < mpmath.mpf(10) ** -50 for f, x in zip(F, xs))


def test_default_tau_is_parametrization_shift():
    assert convergence_study(dfh_four_point(), ks=(1, 2)).tau == Fraction(-1, 2)
    assert convergence_study(bspline(3), ks=(1, 2)).tau == 0


def test_bad_input():
    with pytest.raises(SchemeError):
        convergence_study(chaikin(), ks=(3, 2))
    with pytest.raises(SchemeError):
        convergence_study(chaikin(), "nope")
