"""Timings of the regularity engine (``make bench``; ratios in one run, never asserted in tests).

``bench(ns=range(3, 11))`` returns a dict; times are CPU seconds of this process
(``time.process_time``: the machine is shared, so wall clock says little), with the load beside them:

* ``dfh_n3_10_seconds_target_60`` — ``holder_bounds`` for the DFH 2n-point schemes ``n in ns`` in total:
  the invariant polytope search plus its exact rational certificate, the spectral upper bound with its
  exact eigenvalue and injectivity proof (issue 10 target: <= 60 s);
* ``dfh_n3_10_verdict`` — ``"met"`` / ``"missed"`` against that target;
* ``dfh_closed`` — for each n, ``exact`` / ``bracket <width>`` / ``unknown: <reason>``;
* ``dfh_float_bruteforce_seconds`` — the plain float baseline of the upper side: ``max rho(T_w)^(1/|w|)``
  over every simple word of length <= 10 of the reduced system (numpy; an estimate, no proof);
* ``dfh_float_polytope_seconds`` — the plain float baseline of the lower side: the same invariant
  polytope search in floats only (no exact vertices, no witness re-proved);
* ``proof_over_float`` — proof time / the sum of the two baselines;
* ``regularity_producer_seconds_target_25`` — every task of the ``regularity`` producer (the schemes of
  :func:`subdivcert.regularity.tables._schemes` and the CLLY two-sided rows), in process (budget: 25 s);
* the two-sided C^gamma ranges (:mod:`subdivcert.regularity.ranges`), when ``ranges=True``:
  ``dgl_C1_seconds_target_120`` / ``dfh_tension_C2_seconds_target_120`` and their gaps
  (``*_gap_target_1e-5``).
"""
from __future__ import annotations

import os
import time


def _load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:  # pragma: no cover
        return "unknown"


def bench(ns=range(3, 11), producer: bool = True, ranges: bool = True) -> dict:
    import subdivcert  # noqa: F401  (first: one BLAS thread per process, set before numpy is imported)
    import numpy as np

    from subdivcert.families import dfh_2n_point
    from subdivcert.regularity import polytope, search, spectral
    from subdivcert.regularity.holder import holder_bounds

    out = {"load_before": _load(), "dfh_closed": {}}
    t0 = time.process_time()
    for n in ns:
        r = holder_bounds(dfh_2n_point(n))
        if r.exact:
            out["dfh_closed"][n] = "exact"
        elif r.polytope_status == "closed":
            out["dfh_closed"][n] = f"bracket {float(r.upper.value - r.lower.value):.2e}"
        else:
            out["dfh_closed"][n] = f"unknown: {r.polytope_reason}"
    t = time.process_time() - t0
    out["dfh_n3_10_seconds_target_60"] = round(t, 2)
    out["dfh_n3_10_verdict"] = "met" if t <= 60 else "missed"
    t0 = time.process_time()
    radii = {}
    for n in ns:
        rs = polytope.reduced_system(dfh_2n_point(n))
        radii[n] = spectral.float_spectral_radius(rs.T, 10)
    out["dfh_float_bruteforce_seconds"] = round(time.process_time() - t0, 2)
    t0 = time.process_time()
    for n in ns:
        rs = polytope.reduced_system(dfh_2n_point(n))
        Tf = spectral.float_matrices(rs.T)
        S = search.Search(Tf, radii[n][0] * (1 + polytope.RELAX), polytope.MAX_VERTICES, polytope.is_mirror_symmetric(rs.T))
        for s, M in enumerate(Tf):
            ev, vec = np.linalg.eig(M)
            v = vec[:, int(np.argmax(abs(ev)))].real
            S.add_start(v / np.abs(v).max(), s)
        S.run()
    out["dfh_float_polytope_seconds"] = round(time.process_time() - t0, 2)
    base = out["dfh_float_bruteforce_seconds"] + out["dfh_float_polytope_seconds"]
    out["proof_over_float"] = round(t / base, 2) if base else None
    if producer:
        from subdivcert.regularity import tables

        t0 = time.process_time()
        for item in tables._schedule():
            tables._any_task(item)
        tp = time.process_time() - t0
        out["regularity_producer_seconds_target_25"] = round(tp, 2)
        out["regularity_producer_verdict"] = "met" if tp <= 25 else "missed"
    if ranges:
        try:
            from subdivcert.regularity import ranges as rg
        except ImportError:  # pragma: no cover - not built yet
            rg = None
        if rg is not None:
            out.update(rg.bench())
    out["load_after"] = _load()
    return out


if __name__ == "__main__":  # pragma: no cover
    import json
    print(json.dumps(bench(), indent=1, sort_keys=True, default=str))
