"""Every public entry point refuses a mask that is not a convergent binary scheme,
as the CLI does (issue 12: ``smoothness.certify`` used to certify the divergent
mask ``[3/4, 3/2, 3/4]``, ``a(1) = 3``, as C^0, since ``N_1(b_0) = 3/4 < 1``).

Reference: ``a(1) = 2`` and ``a(-1) = 0`` are necessary for convergence
(Dyn 1992, sum rules of order 1); ``N_l(b_gamma) < 1`` alone is not sufficient.
"""
from __future__ import annotations

from fractions import Fraction

import pytest

from subdivcert import holder, smoothness, tension
from subdivcert.cli import main
from subdivcert.schemes import Family, Scheme, SchemeError

DIVERGENT = ["3/4", "3/2", "3/4"]  # (3/4)(1+z)^2: a(1) = 3, a(-1) = 0, N_1(b_0) = 3/4
DIVERGENT_FAMILY = (DIVERGENT, [1, -2, 1])  # a_t(1) = 3 for every t


def test_the_divergent_mask_has_a_small_norm():
    """The test is meaningful: without the check the norm criterion would 'certify' it."""
    from subdivcert import norms

    assert norms.norm_exact(Scheme.from_mask(DIVERGENT).difference(0), 1) < 1


@pytest.mark.parametrize("call", [
    lambda s: smoothness.certify(s, 0),
    lambda s: smoothness.max_smoothness(s),
    lambda s: holder.holder_bounds(s),
    lambda s: holder.lower_bound(s),
], ids=["smoothness.certify", "smoothness.max_smoothness", "holder.holder_bounds", "holder.lower_bound"])
def test_library_refuses_divergent_scheme(call):
    with pytest.raises(SchemeError, match="not a convergent scheme"):
        call(Scheme.from_mask(DIVERGENT))


def test_certify_range_refuses_divergent_family():
    with pytest.raises(SchemeError, match="not a convergent scheme for any t"):
        tension.certify_range(Family.from_masks(*DIVERGENT_FAMILY), 0, 3)


def test_family_whose_sum_depends_on_t_is_refused():
    with pytest.raises(SchemeError, match="a1"):
        Family.from_masks(["1/2", 1, "1/2"], [1, 0, 0]).check_convergence_conditions()


@pytest.mark.parametrize("argv", [
    ["analyze", ",".join(DIVERGENT)],
    ["norm", ",".join(DIVERGENT), "--gamma", "0", "--ell", "1"],
    ["holder", ",".join(DIVERGENT)],
    ["range", "--a0", ",".join(DIVERGENT), "--a1", "1,-2,1", "--gamma", "0", "--ell", "3"],
])
def test_cli_refuses_with_arity_hint(capsys, argv):
    rc = main(argv)
    err = capsys.readouterr().err
    assert rc == 2
    assert len(err.strip().splitlines()) == 1
    assert "only binary (arity 2) schemes are supported" in err and "arity-3" in err


def test_binary_masks_still_pass():
    from subdivcert.families import lookup

    assert smoothness.certify(lookup("dfh"), 2, 4).norm == Fraction(117, 128)  # DFH §3
    Family.from_masks(["1/4", "3/4", "3/4", "1/4"], [1, -1, -1, 1], offset=-2).check_convergence_conditions()
