"""C^gamma certificates from ``N_l(b_gamma) < 1`` (exact), minimal l, maximal smoothness.

Theorem used (Dyn 1992, Thm 3.4 and §3.3; Dyn–Levin 2002, Cor. 4.11; DFH §3;
CLLY Thm 1): if ``(1+z)^(gamma+1)`` divides ``a`` and the difference scheme
``b_gamma = 2^gamma a / (1+z)^(gamma+1)`` satisfies ``N_l(b_gamma) < 1`` for
some ``l >= 1``, then the scheme converges and its limit functions are
``C^gamma``.  The condition is sufficient, not necessary: a failure up to
``l_max`` means "not certified", never "not C^gamma".

What is proved here: every certificate carries ``N_l`` as an exact rational
(from :func:`subdivcert.norms.norm_exact`).  The fast enclosure is only used to
skip hopeless l (a proved lower bound >= 1), which is a speed-up.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

from . import norms
from .certificates import FORMAT, fmt_decimal, fmt_rational, scheme_record
from .schemes import Scheme, SchemeError

HYPOTHESES = [
    "Dyn 1992, Thm 3.4 / Dyn-Levin 2002, Cor. 4.11: N_l(b_gamma) < 1 for some l implies C^gamma",
]


@dataclass(frozen=True)
class SmoothnessCertificate:
    scheme: Scheme
    gamma: int
    ell: int
    norm: Fraction  # exact N_ell(b_gamma)

    def record(self) -> dict:
        return {
            "format": FORMAT,
            "kind": "smoothness",
            "claim": f"{self.scheme.name} is C^{self.gamma}: N_{self.ell}(b_{self.gamma}) = {self.norm} < 1",
            "hypotheses": HYPOTHESES,
            "scheme": scheme_record(self.scheme),
            "gamma": self.gamma,
            "ell": self.ell,
            "norm": fmt_rational(self.norm),
        }


def certify(scheme: Scheme, gamma: int, ell_max: int = 16, ell_min: int = 1) -> Optional[SmoothnessCertificate]:
    """The certificate with the smallest ``l`` in ``[ell_min, ell_max]`` with
    ``N_l(b_gamma) < 1`` (exact), or ``None`` if none (undecided: "unknown").

    Precondition, checked (:class:`SchemeError`): ``a(1) = 2`` and ``a(-1) = 0``;
    the theorem needs them, and ``N_l(b_gamma) < 1`` alone does not imply convergence.
    """
    scheme.check_convergence_conditions()
    b = scheme.difference(gamma)
    for ell in range(ell_min, ell_max + 1):
        enc = norms.norm_enclosure(b, ell)
        if enc.lo >= 1:
            continue  # proved >= 1 at this l
        v = norms.norm_exact(b, ell)
        if v < 1:
            return SmoothnessCertificate(scheme, gamma, ell, v)
    return None


def max_smoothness(scheme: Scheme, ell_max: int = 16) -> tuple[Optional[SmoothnessCertificate], int]:
    """The largest certified gamma (and its certificate) with l <= ell_max.

    Returns ``(cert, k)`` where k is the factor order; ``cert`` is None when not
    even C^0 is certified.  gamma ranges over 0..k-1 (the admissible ones).
    """
    scheme.check_convergence_conditions()
    k = scheme.factor_order()
    best = None
    for gamma in range(0, k):
        c = certify(scheme, gamma, ell_max)
        if c is None:
            break
        best = c
    return best, k


# ---------------------------------------------------------------- producer
def _named_schemes():
    from .families import registry

    return [(n, s) for n, s in registry().items() if isinstance(s, Scheme)]


def _certify_task(name: str):
    from .families import lookup
    from .reproduction import analyze_properties

    s = lookup(name)
    cert, k = max_smoothness(s, ell_max=16)
    props = analyze_properties(s)
    return name, cert, k, props


def produce(ctx):
    """``schemes.csv`` (+ ``.tex``) and one smoothness certificate per named scheme."""
    names = [n for n, _ in _named_schemes()]
    ctx.progress(f"[core] certifying {len(names)} named schemes")
    results = ctx.map(_certify_task, names)
    rows = []
    for name, cert, k, props in results:
        certfile = ""
        if cert is not None:
            certfile = f"certificates/core/{name.replace(':', '_')}_C{cert.gamma}.json"
            ctx.write_json(certfile, cert.record())
        rows.append([
            name, props["support"][0], props["support"][1], props["phi_support"][0], props["phi_support"][1], k,
            props["generation_degree"], props["reproduction_degree"], props["parametrization_shift"], props["symmetric"],
            cert.gamma if cert else "", cert.ell if cert else "", fmt_rational(cert.norm) if cert else "",
            fmt_decimal(cert.norm) if cert else "", certfile,
        ])
    header = ["name", "mask_lo", "mask_hi", "phi_lo", "phi_hi", "factor_order", "generation_degree", "reproduction_degree",
              "parametrization_shift", "symmetric", "gamma", "ell", "norm_exact", "norm_decimal", "certificate"]
    ctx.write_table("schemes", header, rows)
    return []
