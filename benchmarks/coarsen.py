"""Build coarse contract-v1.1 range certificates from committed (fine, old-style) ones.

A test harness for the checker's speed on the certificates the new producer will write
(few cover entries, signed entries next to the ends, wide outside entries proved by the
sign-vector test, hints on every entry).  Not a producer: every merged entry is re-proved
with the checker's own exact tests before it is kept, and the output is checked again by
``python -m subdivcert.checker``.

* cover: adjacent entries are merged greedily (pairs, repeatedly) while the merged entry
  passes: bound = the store's rigorous class bound rounded up (a "ball" bound), or, when
  that is >= 1, bound = 1 - 10^-15 with the signed test for the classes that need it;
* outside: each run of consecutive entries becomes one entry with lbound 1 proved by the
  sign-vector (or Taylor lower bound) test of one class, halved until it is;
* hints: the classes that needed an exact test (cover), the class that proved it (outside).

Usage: ``.venv/bin/python benchmarks/coarsen.py IN.json OUT.json``.
"""
from __future__ import annotations

import json
import sys
from decimal import ROUND_CEILING, Decimal, localcontext
from fractions import Fraction as F
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from subdivcert.checker import kinds  # noqa: E402
from subdivcert.checker.cover import CoverVerifier  # noqa: E402
from subdivcert.checker.expansion import DifferenceFamily  # noqa: E402
from subdivcert.checker.result import Reject  # noqa: E402

NEAR_ONE = 1 - F(1, 10 ** 15)


def _up(x: F, digits=10) -> F:
    with localcontext() as ctx:
        ctx.prec = digits
        ctx.rounding = ROUND_CEILING
        return F(Decimal(x.numerator) / Decimal(x.denominator))


def _entry_ok(ver: CoverVerifier, st, lo, hi):
    """``(bound, hot)`` for a merged cover entry the checker accepts, or None."""
    res = st.upper_bounds(lo, hi, ver._order_for(st, lo, hi))
    if res is None:
        return None
    S, den, err = res
    ub = max(F(s, den) for s in S) + err
    for bound in ([_up(ub)] if ub < 1 else []) + [NEAR_ONE]:
        open_ = ver._open_classes(st, lo, hi, bound, None)
        if open_ is None or len(open_) > 64:
            continue
        try:
            for j in open_:
                ok, which, T = ver.cp.cover_ok(j, lo, hi, bound)
                if not ok:
                    raise Reject("")
        except Reject:
            continue
        return bound, sorted(open_)
    return None


def coarsen(obj: dict) -> dict:
    nm, prm, a0, a1 = kinds._family(obj)
    gamma, ell = kinds._gamma_ell(obj)
    b0, b1 = kinds._family_difference(a0, a1, gamma)
    fam = DifferenceFamily(b0, b1, ell)
    ver = CoverVerifier(fam)
    out = json.loads(json.dumps(obj))
    for comp in out.get("components", []):
        cov = [(F(a), F(b), F(c)) for a, b, c, *_ in comp["cover"]]
        st = ver.store_for(*kinds._component_hull(comp, cov))
        ents = [(a, b, c, None) for a, b, c in cov]
        changed = True
        while changed and len(ents) > 1:
            changed = False
            new, i = [], 0
            while i < len(ents):
                if i + 1 < len(ents):
                    got = _entry_ok(ver, st, ents[i][0], ents[i + 1][1])
                    if got is not None:
                        new.append((ents[i][0], ents[i + 1][1], got[0], got[1]))
                        i += 2
                        changed = True
                        continue
                new.append(ents[i])
                i += 1
            ents = new
        final = []
        for a, b, c, hot in ents:
            if hot is None:
                open_ = ver._open_classes(st, a, b, c, None) or []
                hot = sorted(open_)
            final.append([str(a), str(b), str(c), {"hot": hot}])
        comp["cover"] = final
    # outside: runs of consecutive entries, each one entry proved by one class (halving until it is)
    outs = sorted(((F(a), F(b), F(c)) for a, b, c, *_ in obj.get("outside", [])), key=lambda e: e[0])
    runs, cur = [], []
    for e in outs:
        if cur and cur[-1][1] != e[0]:
            runs.append(cur)
            cur = []
        cur.append(e)
    if cur:
        runs.append(cur)
    new_out = []

    def prove(lo, hi, depth=0):
        m = (lo + hi) / 2
        cands = list(ver._good_outside)
        st = ver.store_for(m, m, build=False)
        if st is not None:
            res = st.upper_bounds(m, m)
            if res is not None:
                S, den, err = res
                cands += sorted(range(fam.M), key=lambda j: -S[j])[:8]
        else:
            E = fam.expand(m, F(0)).upper_class_sums()
            cands += sorted(range(fam.M), key=lambda j: -E[j])[:8]
        for j in dict.fromkeys(cands):
            if ver.cp.outside_ok(j, lo, hi, F(1)):
                ver._remember(j)
                new_out.append([str(lo), str(hi), "1", {"class": j}])
                return True
        if depth > 12:
            return False
        return prove(lo, m, depth + 1) and prove(m, hi, depth + 1)

    for run in runs:
        if not prove(run[0][0], run[-1][1]):
            raise SystemExit(f"could not prove the outside run [{run[0][0]}, {run[-1][1]}]")
    if "outside" in out:
        out["outside"] = sorted(new_out, key=lambda e: F(e[0]))
    out["claim"] = obj.get("claim", "") + " [coarsened by benchmarks/coarsen.py for checker timing]"
    return out


if __name__ == "__main__":
    src, dst = sys.argv[1:3]
    obj = json.loads(Path(src).read_text())
    res = coarsen(obj)
    Path(dst).write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
    nc = sum(len(c["cover"]) for c in res.get("components", []))
    print(f"{src}: cover {sum(len(c['cover']) for c in obj.get('components', []))} -> {nc}, "
          f"outside {len(obj.get('outside', []))} -> {len(res.get('outside', []))}")
