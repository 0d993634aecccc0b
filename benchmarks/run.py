"""``make bench``: median times and ratios, taken in one run, for ``N_13``.

Cases (issue 2): CLLY S_20 with gamma = 9 at omega = 3/10000000 (inside the
printed Table 4 interval [.00000025, .00000031]) and CLLY S_4 with gamma = 3
at omega = 1/40 (a point with N_13 < 1).  Paths:

* fast certified, float64 (``norms.norm_enclosure``);
* fast certified, fixed-point integers (``norms.norm_enclosure_fixed``; the
  tier used when the float64 bound is too wide, as for S_20/gamma = 9);
* exact (``norms.norm_exact``, FLINT integers);
* the plain SymPy implementation of the same formula
  (``benchmarks/sympy_baseline.py``), checked equal to the exact value at a
  small ell; at ell = 13 it is timed directly when a geometric extrapolation
  from smaller ell predicts it fits the budget, otherwise extrapolated (and
  said so).

Targets (reported, not asserted; issue 2): fast <= 20 ms for S_20/gamma = 9,
exact <= 1 s, fast >= 100x the SymPy baseline.  Then
``benchmarks/bench_tension.py:bench()`` is called if it exists (Table 4 time,
time per certified endpoint vs a float-bisection baseline).

Usage: ``.venv/bin/python benchmarks/run.py [--quick] [--sympy-budget SECONDS]``.
"""
from __future__ import annotations

import argparse
import importlib.util
import os
import statistics
import sys
import time
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from sympy_baseline import norm_sympy  # noqa: E402

from subdivcert import norms  # noqa: E402
from subdivcert.families import clly  # noqa: E402

ELL = 13
CASES = [
    # (label, L, omega, gamma) -- omega values: see module docstring
    ("S_20, gamma=9, omega=3/10000000", 20, Fraction(3, 10 ** 7), 9),
    ("S_4,  gamma=3, omega=1/40", 4, Fraction(1, 40), 3),
]
TARGET_FAST_S20 = 0.020
TARGET_EXACT = 1.0
TARGET_RATIO = 100.0


def median_time(fn, repeat: int):
    ts, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts), out


def fmt_t(t: float) -> str:
    return f"{t * 1e3:9.2f} ms" if t < 10 else f"{t:9.1f} s "


def sympy_time(b, budget: float):
    """(seconds at ELL, how) with how = 'measured' or 'extrapolated from ...'."""
    times = {}
    ell = 6
    while ell <= ELL:
        t, _ = median_time(lambda: norm_sympy(b.coeffs(), b.offset, ell), 1)
        times[ell] = t
        if ell == ELL:
            return t, "measured"
        if ell >= 8:
            ratio = max(times[ell] / times[ell - 1], 1.0)
            predicted = sum(t * ratio ** k for k in range(1, ELL - ell + 1))
            if predicted > budget:
                est = t * ratio ** (ELL - ell)
                return est, f"extrapolated from ell={ell} ({fmt_t(t).strip()}) x {ratio:.2f}^{ELL - ell}"
        ell += 1
    raise AssertionError("unreachable")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--sympy-budget", type=float, default=60.0, help="seconds allowed for the SymPy run at ell = 13 per case")
    args = ap.parse_args(argv)
    rep_fast, rep_slow = (3, 1) if args.quick else (7, 3)

    print(f"make bench: N_{ELL} (median of {rep_fast} runs for the fast paths, {rep_slow} for exact); "
          f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} (shared machine: times vary)")
    print()
    header = f"{'case':34} {'path':34} {'median':>12}  {'vs SymPy':>10}  note"
    print(header)
    print("-" * len(header))
    summary = []
    for label, L, omega, gamma in CASES:
        b = clly(L).at(omega).difference(gamma)
        t_fast, enc = median_time(lambda: norms.norm_enclosure(b, ELL), rep_fast)
        t_fix, encf = median_time(lambda: norms.norm_enclosure_fixed(b, ELL), rep_slow)
        t_ex, v = median_time(lambda: norms.norm_exact(b, ELL), rep_slow)
        # the three agree: the exact value lies in both certified enclosures
        assert enc.lo <= v <= enc.hi and encf.lo <= v <= encf.hi, "enclosure does not contain the exact value"
        # the baseline computes the same formula
        assert norm_sympy(b.coeffs(), b.offset, 6) == norms.norm_exact(b, 6), "SymPy baseline disagrees at ell = 6"
        t_sy, how = sympy_time(b, args.sympy_budget)
        width = float(enc.hi - enc.lo)
        rows = [
            ("fast certified (float64)", t_fast, f"[{float(enc.lo):.12g}, {float(enc.hi):.12g}] width {width:.1e}"),
            ("fast certified (fixed-point)", t_fix, f"width {float(encf.hi - encf.lo):.1e}"),
            ("exact (FLINT)", t_ex, f"N = {float(v):.15g} (exact rational, {len(str(v.denominator))}-digit denominator)"),
            ("SymPy baseline", t_sy, how),
        ]
        for i, (path, t, note) in enumerate(rows):
            print(f"{label if i == 0 else '':34} {path:34} {fmt_t(t):>12}  {t_sy / t:9.1f}x  {note}")
        print()
        summary.append((label, L, t_fast, t_fix, t_ex, t_sy, width, v))

    print("targets (issue 2; reported, not asserted):")
    for label, L, t_fast, t_fix, t_ex, t_sy, width, v in summary:
        # the fast path that is tight enough to be useful: float64 unless its certified width is too wide
        best_fast = t_fast if width <= 1e-6 * max(float(v), 1e-300) else t_fix
        if L == 20:
            ok = "met" if t_fast <= TARGET_FAST_S20 else "NOT met"
            print(f"  {label}: fast float64 {fmt_t(t_fast).strip()} vs <= 20 ms: {ok}"
                  + (f"  (but its certified width {width:.1e} is too wide to decide most questions; the tight "
                     f"fixed-point tier takes {fmt_t(t_fix).strip()})" if best_fast is t_fix else ""))
        ok = "met" if t_ex <= TARGET_EXACT else "NOT met"
        print(f"  {label}: exact {fmt_t(t_ex).strip()} vs <= 1 s: {ok}")
        r = t_sy / t_fast
        ok = "met" if r >= TARGET_RATIO else "NOT met"
        print(f"  {label}: fast float64 / SymPy = {r:.0f}x vs >= 100x: {ok}; "
              f"tight fast path / SymPy = {t_sy / best_fast:.0f}x")
    print()

    bt = HERE / "bench_tension.py"
    if bt.exists():
        spec = importlib.util.spec_from_file_location("bench_tension", bt)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        if hasattr(mod, "bench"):
            print("tension engine (benchmarks/bench_tension.py):")
            sys.stdout.flush()
            mod.bench()
    else:
        print("benchmarks/bench_tension.py not present: Table 4 timing skipped")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
