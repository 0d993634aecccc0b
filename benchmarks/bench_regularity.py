"""Timings of the regularity engine (``make bench``; ratios in one run, never asserted in tests).

``bench(ns=range(3, 11))`` returns a dict (seconds, wall clock, in process):

* ``dfh_proof_seconds`` — ``holder_bounds`` for the DFH 2n-point schemes ``n in ns`` in total:
  the norm bound, the invariant polytope search plus its exact rational certificate, and the
  spectral upper bound with its exact eigenvalue and injectivity proof (target <= 60 s, issue 10);
* ``dfh_float_bruteforce_seconds`` — the plain float baseline of the upper side: ``max rho(T_w)^(1/|w|)``
  over every simple word of length <= 10 of the reduced system (numpy; an estimate, no proof);
* ``dfh_float_polytope_seconds`` — the plain float baseline of the lower side: the same invariant
  polytope search in floats only (no exact vertices, no witnesses re-proved);
* ``proof_over_float`` — ``dfh_proof_seconds`` / the sum of the two baselines;
* ``dfh_closed`` — for each n, ``exact`` / ``bracket`` / ``unknown: <reason>``.

The DGL two-sided C^1 range (issue 10 item 6) is not implemented in this module's engine yet; no key.
"""
from __future__ import annotations

import time


def bench(ns=range(3, 11)) -> dict:
    import numpy as np

    from subdivcert.families import dfh_2n_point
    from subdivcert.regularity import polytope, spectral
    from subdivcert.regularity.holder import holder_bounds

    out = {"dfh_closed": {}}
    t0 = time.perf_counter()
    for n in ns:
        r = holder_bounds(dfh_2n_point(n))
        out["dfh_closed"][n] = "exact" if r.exact else ("bracket" if r.polytope_status == "closed" else f"unknown: {r.polytope_reason}")
    out["dfh_proof_seconds"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    radii = {}
    for n in ns:
        rs = polytope.reduced_system(dfh_2n_point(n))
        radii[n] = spectral.float_spectral_radius(rs.T, 10)
    out["dfh_float_bruteforce_seconds"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    for n in ns:
        rs = polytope.reduced_system(dfh_2n_point(n))
        Tf = spectral.float_matrices(rs.T)
        starts = []
        for M in Tf:
            ev, vec = np.linalg.eig(M)
            v = vec[:, int(np.argmax(abs(ev)))].real
            starts.append(v / np.abs(v).max())
        polytope._search(Tf, radii[n][0] * (1 + polytope.RELAX), starts, polytope.MAX_VERTICES, {})
    out["dfh_float_polytope_seconds"] = time.perf_counter() - t0
    base = out["dfh_float_bruteforce_seconds"] + out["dfh_float_polytope_seconds"]
    out["proof_over_float"] = out["dfh_proof_seconds"] / base if base else None
    return out


if __name__ == "__main__":  # pragma: no cover
    import json
    print(json.dumps(bench(), indent=1, sort_keys=True, default=str))
