"""Timings of the tension engine (``make bench``; ratios taken in one run, never asserted in tests).

``bench()`` returns a dict:
  * ``table4_seconds`` — CLLY Table 4 rows (all three layers) for ``Ls`` (default a small
    sample L = 1..6; pass ``Ls=range(1, 21)`` for the whole table), run in process;
  * ``endpoint_certified_seconds`` — mean time per certified endpoint (cover + bracket +
    exact root) on the sample rows;
  * ``endpoint_float_bisection_seconds`` — mean time per endpoint by a plain float
    bisection of ``norm_float(t) - 1`` (an estimate, no proof) to 1e-12;
  * ``ratio`` — certified / float baseline.
"""
from __future__ import annotations

import time
from fractions import Fraction


def _float_bisect(fam, gamma, ell, a: float, b: float, tol: float = 1e-12) -> float:
    """Plain float bisection of N_l(t) = 1 between a (inside) and b (outside): an estimate only."""
    from subdivcert.norms import norm_float

    def f(t):
        return norm_float(fam.at(Fraction(t)).difference(gamma), ell) - 1

    fa = f(a)
    while abs(b - a) > tol * max(1.0, abs(a)):
        m = (a + b) / 2
        if (f(m) < 0) == (fa < 0):
            a = m
        else:
            b = m
    return (a + b) / 2


def bench(Ls=range(1, 7)) -> dict:
    from subdivcert.families import clly
    from subdivcert.papers import clly2006
    from subdivcert.tension import certify_range

    tasks = [t for t in clly2006.table4_tasks(Ls)]
    t0 = time.perf_counter()
    ends = 0
    float_times = []
    for L, gamma, ell in tasks:
        fam = clly(L)
        if fam.divisibility_points(gamma) is not None:
            continue
        r = certify_range(fam, gamma, ell)
        for c in r.components:
            for e in (c.lower, c.upper):
                if e.type != "bracket":
                    continue
                ends += 1
                # baseline: float bisection from a point 1% inside to a point 1% outside the end
                w = float(c.cover[-1][1] - c.cover[0][0])
                a = float(e.t_in) + (0.01 * w if e is c.lower else -0.01 * w)
                b = float(e.t_out) + (-0.01 * w if e is c.lower else 0.01 * w)
                s = time.perf_counter()
                _float_bisect(fam, gamma, ell, a, b)
                float_times.append(time.perf_counter() - s)
    total = time.perf_counter() - t0
    fl = sum(float_times)
    cert_per_end = (total - fl) / max(ends, 1)
    fl_per_end = fl / max(len(float_times), 1)
    return {"table4_rows": len(tasks), "table4_Ls": f"{min(Ls)}..{max(Ls)}", "table4_seconds": total - fl,
            "endpoints": ends, "endpoint_certified_seconds": cert_per_end, "endpoint_float_bisection_seconds": fl_per_end,
            "ratio": cert_per_end / fl_per_end if fl_per_end else None}


if __name__ == "__main__":
    import json

    print(json.dumps(bench(), indent=1))
