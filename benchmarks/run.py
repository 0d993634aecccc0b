"""``make bench``: the verification loop's times and ratios, all taken in one run (issue 11, target 6).

Sections (each prints its targets as met / NOT met; nothing is asserted):

1. ``N_13`` per tier against SymPy, for CLLY S_20 with gamma = 9 at omega = 3/10^7 (inside the
   printed Table 4 interval [.00000025, .00000031]) and CLLY S_4 with gamma = 3 at omega = 1/40:
   float64 with the a-priori bound (``norms.norm_enclosure``), the split product
   (``norms.norm_enclosure_split``: the decisive fast tier), fixed-point integers
   (``norms.norm_enclosure_fixed``), exact (``norms.norm_exact``: FLINT product, or exact class
   sums picked by the split enclosure), and the plain SymPy implementation of the same formula
   (``benchmarks/sympy_baseline.py``; timed at l = 13 when an extrapolation says it fits the
   budget, otherwise extrapolated, and said so).  Target 5: one decisive N_13 for S_20/gamma = 9
   in <= 30 ms with width <= 1e-9.
2. ``subdivcert reproduce --jobs J`` into a temporary folder (the command ``make reproduce-tables``
   runs), its wall time and the Table 4 time it reports, against a plain float bisection of the
   same Table 4 ends (60 steps per end, the same J processes, no proof).  Targets 1: reproduce
   <= 3 min, Table 4 <= 60 s.
3. ``subdivcert check --all DIR --jobs J`` on that fresh tree (``make verify-all``), and
   ``check --sample 20``.  Targets 2: <= 10 min, sample of 20 <= 60 s.
4. ``benchmarks/bench_regularity.py:bench()`` if present (issue 10's timings), printed as returned.

Usage: ``.venv/bin/python benchmarks/run.py [--quick] [--jobs J] [--skip-reproduce] [--sympy-budget S]``.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from fractions import Fraction
from pathlib import Path

import subdivcert  # noqa: F401  (one BLAS thread per process, before numpy)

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
TARGET_DECISIVE = 0.030
TARGET_WIDTH = 1e-9
TARGET_REPRODUCE = 180.0
TARGET_TABLE4 = 60.0
TARGET_VERIFY = 600.0
TARGET_SAMPLE = 60.0


def median_time(fn, repeat: int):
    ts, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts), out


def fmt_t(t: float) -> str:
    return f"{t * 1e3:9.2f} ms" if t < 10 else f"{t:9.1f} s "


def met(ok: bool) -> str:
    return "met" if ok else "NOT met"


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


# ---------------------------------------------------------------- 1. N_13 tiers
def section_tiers(args) -> list[str]:
    rep_fast, rep_slow = (3, 1) if args.quick else (9, 3)
    print(f"1. N_{ELL} per tier (median of {rep_fast} runs, {rep_slow} for the slow tiers)")
    header = f"   {'case':34} {'path':40} {'median':>12}  {'vs SymPy':>10}  note"
    print(header)
    print("   " + "-" * (len(header) - 3))
    verdicts = []
    for label, L, omega, gamma in CASES:
        b = clly(L).at(omega).difference(gamma)
        t_fl, enc = median_time(lambda: norms.norm_enclosure(b, ELL), rep_fast)
        t_sp, encs = median_time(lambda: norms.norm_enclosure_split(b, ELL), rep_fast)
        t_fix, encf = median_time(lambda: norms.norm_enclosure_fixed(b, ELL), rep_slow)
        t_ex, v = median_time(lambda: norms.norm_exact(b, ELL), rep_slow)
        Dl, C, e = norms.iterated_integer_coeffs(b, ELL)  # warm-up of the full product below
        t_full, _ = median_time(lambda: max(norms._class_sums_int(*norms.iterated_integer_coeffs(b, ELL)[1:], ELL)), rep_slow)
        for x in (enc, encs, encf):
            assert x.lo <= v <= x.hi, "an enclosure does not contain the exact value"
        assert norm_sympy(b.coeffs(), b.offset, 6) == norms.norm_exact(b, 6), "SymPy baseline disagrees at ell = 6"
        t_sy, how = sympy_time(b, args.sympy_budget)
        rows = [
            ("certified, float64 a-priori bound", t_fl, f"width {float(enc.hi - enc.lo):.1e}"),
            ("certified, split product (decisive tier)", t_sp, f"width {float(encs.hi - encs.lo):.1e}"),
            ("certified, fixed-point integers", t_fix, f"width {float(encf.hi - encf.lo):.1e}"),
            ("exact (norms.norm_exact)", t_ex, f"N = {float(v):.15g} (exact rational)"),
            ("exact, full FLINT product", t_full, "every coefficient of b^[13]"),
            ("SymPy baseline", t_sy, how),
        ]
        for i, (path, t, note) in enumerate(rows):
            print(f"   {label if i == 0 else '':34} {path:40} {fmt_t(t):>12}  {t_sy / t:9.1f}x  {note}")
        print()
        if L == 20:
            w = float(encs.hi - encs.lo)
            verdicts.append(f"target 5, one decisive N_13 for S_20/gamma=9 (split tier): {fmt_t(t_sp).strip()} <= 30 ms and "
                            f"width {w:.1e} <= 1e-9: {met(t_sp <= TARGET_DECISIVE and w <= TARGET_WIDTH)} "
                            f"(float64 tier {fmt_t(t_fl).strip()}, width {float(enc.hi - enc.lo):.1e}; exact {fmt_t(t_ex).strip()})")
    return verdicts


# ---------------------------------------------------------------- 2. reproduce and Table 4
def _float_bisect_task(args):
    """Plain float bisection of N_l(t) = 1 (60 steps) between an inside and an outside point: no proof."""
    L, gamma, a, b = args
    from subdivcert.norms import norm_float

    fam = clly(L)
    f = lambda t: norm_float(fam.at(Fraction(t)).difference(gamma), ELL) - 1  # noqa: E731
    fa = f(a)
    for _ in range(60):
        m = (a + b) / 2
        if (f(m) < 0) == (fa < 0):
            a = m
        else:
            b = m
    return (a + b) / 2


def _bisection_tasks(out: Path) -> list[tuple]:
    """Every bracket end of the regenerated Table 4, from 1% of the component inside to the window end."""
    tasks = []
    for p in sorted((out / "certificates" / "clly2006").glob("S*_C*.json")):
        m = re.match(r"S(\d+)_C(\d+)\.json", p.name)
        rec = json.loads(p.read_text())
        if rec.get("kind") != "range":
            continue
        wlo, whi = (float(Fraction(x)) for x in rec["window"])
        for c in rec["components"]:
            lo, hi = float(Fraction(c["cover"][0][0])), float(Fraction(c["cover"][-1][1]))
            w = hi - lo
            tasks.append((int(m.group(1)), int(m.group(2)), lo + 0.01 * w, wlo))
            tasks.append((int(m.group(1)), int(m.group(2)), hi - 0.01 * w, whi))
    return tasks


def section_reproduce(args, out: Path) -> list[str]:
    print(f"2. subdivcert reproduce --jobs {args.jobs} (what make reproduce-tables runs), into {out}")
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "subdivcert", "reproduce", "--out", str(out), "--jobs", str(args.jobs)],
                       capture_output=True, text=True)
    wall = time.perf_counter() - t
    if p.returncode != 0:
        print("   reproduce FAILED:", p.stderr.strip().splitlines()[-1:])
        return [f"target 1: reproduce failed (exit {p.returncode})"]
    m = re.search(r"Table 4 done in ([0-9.]+) s", p.stderr)
    t4 = float(m.group(1)) if m else float("nan")
    tasks = _bisection_tasks(out)
    t = time.perf_counter()
    with ProcessPoolExecutor(args.jobs) as ex:
        list(ex.map(_float_bisect_task, tasks))
    base = time.perf_counter() - t
    print(f"   reproduce (everything): {fmt_t(wall).strip()} wall")
    print(f"   Table 4 (148 rows, proved, exact ends): {fmt_t(t4).strip()}")
    print(f"   baseline: plain float bisection of the same {len(tasks)} ends, 60 steps each, {args.jobs} processes, "
          f"no proof: {fmt_t(base).strip()}  (proof / guess = {t4 / base:.2f})")
    print()
    return [f"target 1, make reproduce-tables: {fmt_t(wall).strip()} <= 3 min: {met(wall <= TARGET_REPRODUCE)}",
            f"target 1, Table 4: {fmt_t(t4).strip()} <= 60 s: {met(t4 <= TARGET_TABLE4)}; "
            f"float-bisection baseline {fmt_t(base).strip()} (proof faster than the guess: {t4 < base})"]


# ---------------------------------------------------------------- 3. the checker
def section_verify(args, out: Path) -> list[str]:
    print(f"3. the independent checker (standard library only) on {out}")
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "subdivcert", "check", "--all", str(out), "--jobs", str(args.jobs)],
                       capture_output=True, text=True)
    wall = time.perf_counter() - t
    tail = (p.stdout.strip().splitlines() or [""])[-1]
    print(f"   check --all --jobs {args.jobs}: {fmt_t(wall).strip()} (exit {p.returncode}; {tail})")
    t = time.perf_counter()
    q = subprocess.run([sys.executable, "-m", "subdivcert", "check", "--sample", "20", "--all", str(out), "--jobs", str(args.jobs)],
                       capture_output=True, text=True)
    ws = time.perf_counter() - t
    tail_s = (q.stdout.strip().splitlines() or [""])[-1]
    print(f"   check --sample 20: {fmt_t(ws).strip()} (exit {q.returncode}; {tail_s})")
    print()
    return [f"target 2, make verify-all: {fmt_t(wall).strip()} <= 10 min: {met(wall <= TARGET_VERIFY and p.returncode == 0)}",
            f"target 2, check --sample 20: {fmt_t(ws).strip()} <= 60 s: {met(ws <= TARGET_SAMPLE and q.returncode == 0)}"]


# ---------------------------------------------------------------- 4. regularity
def section_regularity() -> list[str]:
    br = HERE / "bench_regularity.py"
    if not br.exists():
        return []
    print("4. regularity engine (benchmarks/bench_regularity.py)")
    spec = importlib.util.spec_from_file_location("bench_regularity", br)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    res = mod.bench() if hasattr(mod, "bench") else {}
    for k, v in (res or {}).items():
        print(f"   {k}: {v}")
    print()
    return [f"regularity: {k} = {v}" for k, v in (res or {}).items() if "target" in k]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="processes for reproduce/check (default: all cores)")
    ap.add_argument("--skip-reproduce", action="store_true", help="skip sections 2 and 3 (reproduce and check)")
    ap.add_argument("--sympy-budget", type=float, default=60.0, help="seconds allowed for the SymPy run at l = 13 per case")
    args = ap.parse_args(argv)
    print(f"make bench: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at the start "
          "(shared machine: times vary; ratios are taken in this one run)")
    print()
    verdicts = section_tiers(args)
    if not args.skip_reproduce:
        tmp = Path(tempfile.mkdtemp(prefix="subdivcert-bench-"))
        try:
            out = tmp / "generated"
            verdicts += section_reproduce(args, out)
            if out.exists():
                verdicts += section_verify(args, out)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    verdicts += section_regularity()
    print(f"targets (issue 11; reported, not asserted; load average now {os.getloadavg()[0]:.1f}):")
    for v in verdicts:
        print("  " + v)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
