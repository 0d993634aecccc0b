"""Hypothesis fuzzing of the independent checker: single-field mutations of valid certificates.

Every mutation is either rejected (``ok == False`` or ``CertificateFormatError``),
or accepted -- and then an *independent oracle* (the core library:
``subdivcert.schemes``/``subdivcert.norms``, and SymPy for the class polynomials of
the small range certificate) must confirm that the mutated claim is still true,
e.g. a looser cover bound still below 1, a scheme shifted by ``z^k`` (``N_l`` is
shift invariant), ``t_out`` moved further out.  The case that occurred is
reported with ``hypothesis.event`` (``pytest --hypothesis-show-statistics``).

Base certificates and sources: DFH 2005 §3 (``N_1(b_2) = 9/8``,
``N_2(b_2) = 117/128``); DD 4-point C^1 (Dyn 1992); CLLY L = 1, C^1 only at
omega = 1/4; DFH §4 tension family, C^2 on ``(0, (sqrt(6)-1)/80)`` (hand-built
in ``test_checker.build_dfh_range``).
"""
from __future__ import annotations

import copy
from decimal import Decimal
from fractions import Fraction as F

import pytest
import sympy
from hypothesis import event, given
from hypothesis import strategies as st

from subdivcert import families, norms
from subdivcert.certificates import FORMAT, family_record, scheme_record
from subdivcert.checker import CertificateFormatError, check_certificate
from subdivcert.schemes import Scheme, SchemeError
from subdivcert.smoothness import certify

from test_checker import W, _class_polys, _taylor_bound, _taylor_lower, build_dfh_range  # noqa: E402


def _base_certs():
    out = {
        "dfh-smoothness": certify(families.dfh_four_point(), 2).record(),
        "dd4-smoothness": certify(families.deslauriers_dubuc(2), 1).record(),
        "dfh-norm": {"format": FORMAT, "kind": "norm", "claim": "", "hypotheses": [],
                     "scheme": scheme_record(families.dfh_four_point()), "gamma": 2, "ell": 1, "norm": "9/8"},
        "clly1-point": {"format": FORMAT, "kind": "point", "claim": "", "hypotheses": [],
                        "family": family_record(families.clly(1)), "gamma": 1, "ell": 1, "t": "1/4",
                        "norm": str(norms.norm_exact(families.clly(1).at(F(1, 4)).difference(1), 1)), "inside": True},
        "dfh-tension-range": build_dfh_range(),
    }
    for k, v in out.items():
        assert check_certificate(v).ok, k
    return out


BASE = None


def base():
    global BASE
    if BASE is None:
        BASE = _base_certs()
    return BASE


def _leaves(obj, path=()):
    """Paths of the numeric leaves (JSON ints and rational strings) the claim depends on."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            if k in ("claim", "hypotheses", "format", "kind", "note", "name", "param"):
                continue
            yield from _leaves(v, path + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _leaves(v, path + (i,))
    elif isinstance(obj, bool):
        yield path
    elif isinstance(obj, int):
        yield path
    elif isinstance(obj, str):
        try:
            F(obj) if "/" in obj or obj.lstrip("-").isdigit() else Decimal(obj)
            yield path
        except Exception:
            pass


def _get(obj, path):
    for p in path:
        obj = obj[p]
    return obj


def _set(obj, path, value):
    for p in path[:-1]:
        obj = obj[p]
    obj[path[-1]] = value


def _mutate(value, op, k):
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return [value + 1, value - 1, 0, -value, value + 2 ** k][op % 5]
    if "/" not in value and not value.lstrip("-").isdigit():  # a decimal string
        d = Decimal(value)
        return str(d + Decimal(1).scaleb(d.adjusted() - 19 + (op % 3) - 1) * (1 if op % 2 else -1))
    x = F(value)
    eps = F(1, 2 ** k)
    return str([x + eps, x - eps, x * (1 + eps), x * (1 - eps), -x, F(0), x + 1, x / 2][op % 8])


# ------------------------------------------------------------------ oracles (independent of the checker)
def _scheme_claim_true(rec) -> bool:
    try:
        s = Scheme.from_mask([F(c) for c in rec["scheme"]["mask"]], rec["scheme"]["offset"])
        b = s.difference(rec["gamma"])
    except (SchemeError, ValueError, KeyError, TypeError):
        return False
    if not isinstance(rec["ell"], int) or not 1 <= rec["ell"] <= 12:
        return False
    N = norms.norm_exact(b, rec["ell"])
    if F(rec["norm"]) != N:
        return False
    if rec["kind"] == "smoothness":
        return N < 1 and s.symbol(1) == 2
    return True


def _point_claim_true(rec) -> bool:
    fam = families.clly(1)
    if rec["family"] != family_record(fam) or not isinstance(rec["gamma"], int) or rec["gamma"] < 0:
        return False
    pts = fam.divisibility_points(rec["gamma"])
    if pts is None or pts != [F(rec["t"])] or not 1 <= rec["ell"] <= 12:
        return False
    N = norms.norm_exact(fam.at(F(rec["t"])).difference(rec["gamma"]), rec["ell"])
    return N == F(rec["norm"]) and (N < 1) == rec["inside"]


def _range_claim_true(rec, orig, path) -> str | None:
    """The reason the mutated range claim is still true, or None (independent: SymPy + core norms)."""
    fam = families.dfh_tension()
    if rec["family"] != orig["family"] or rec["gamma"] != 2 or rec["ell"] != 2:
        return None
    cp = _class_polys(fam, 2, 2)
    b0, b1 = fam.difference(2)
    w0, w1 = F(rec["window"][0]), F(rec["window"][1])
    comp, ocomp = rec["components"][0], orig["components"][0]
    cover = [tuple(F(x) for x in e) for e in comp["cover"]]
    if any(a != c for (_, a, _), (c, _, _) in zip(cover, cover[1:])) or not (w0 <= cover[0][0] and cover[-1][1] <= w1):
        return None
    if comp["lower"] != ocomp["lower"]:
        return None  # the degenerate end is tied to the cover (t0 + r == cover start): any single change breaks it
    for e, oe in zip(comp["cover"], ocomp["cover"]):
        if e != oe:
            lo, hi, bd = (F(x) for x in e)
            if not (bd < 1 and _taylor_bound(cp, lo, hi) <= bd):
                return None
    for e in rec["outside"]:
        lo, hi, lb = (F(x) for x in e)
        if not (lb >= 1 and w0 <= lo < hi <= w1 and _taylor_lower(cp, lo, hi) >= lb):
            return None
    up, oup = comp["upper"], ocomp["upper"]
    t_in, t_out = F(up["t_in"]), F(up["t_out"])
    if t_in != cover[-1][1] or not (t_in < t_out <= w1) or t_out - t_in > F(1, 10 ** 12) * max(1, abs(t_in)):
        return None
    if norms.norm_exact(b0 + b1 * t_out, 2) < 1:
        return None
    ex, oex = up["exact"], oup["exact"]
    for k in ("classes", "signs", "poly", "defining_poly", "class"):
        if ex[k] != oex[k]:
            return None
    Q = lambda q: sympy.Rational(q.numerator, q.denominator)  # noqa: E731
    iso = [F(x) for x in ex["isolating"]]
    dp = sympy.Poly([int(c) for c in reversed(ex["defining_poly"])], W)
    real = sympy.real_roots(dp)
    roots = [r for r in real if Q(t_in) <= r <= Q(t_out)]
    if not (t_in <= iso[0] <= iso[1] <= t_out) or len([r for r in real if Q(iso[0]) <= r <= Q(iso[1])]) != 1 or len(roots) != 1:
        return None
    d = F(Decimal(ex["decimal"]))
    u = F(10) ** Decimal(ex["decimal"]).as_tuple().exponent
    if not (Q(d) <= roots[0] < Q(d + u)):  # truncated toward the inside (below) of the upper end
        return None
    return "the mutated range claim is still true (independent SymPy/core recomputation)"


def _why_true(name, rec, orig, path) -> str | None:
    try:
        if name.endswith(("smoothness", "norm")):
            return "still true (independent recomputation with subdivcert.norms)" if _scheme_claim_true(rec) else None
        if name.endswith("point"):
            return "still true (core divisibility points + norms)" if _point_claim_true(rec) else None
        return _range_claim_true(rec, orig, path)
    except (ValueError, TypeError, KeyError, ZeroDivisionError, IndexError, SchemeError):
        return None


@given(data=st.data())  # max_examples and deadline=None come from the profile in tests/conftest.py
def test_single_field_mutations_are_rejected_or_still_true(data):
    certs = base()
    name = data.draw(st.sampled_from(sorted(certs)), label="certificate")
    orig = certs[name]
    paths = list(_leaves(orig))
    path = data.draw(st.sampled_from(paths), label="field")
    op = data.draw(st.integers(0, 39), label="op")
    k = data.draw(st.integers(1, 64), label="k")
    rec = copy.deepcopy(orig)
    old = _get(rec, path)
    new = _mutate(old, op, k)
    if new == old:
        event("no-op mutation")
        return
    _set(rec, path, new)
    try:
        res = check_certificate(rec)
    except CertificateFormatError:
        event("rejected: malformed")
        return
    if not res.ok:
        event("rejected: claim not re-proved")
        return
    why = _why_true(name, rec, orig, path)
    assert why is not None, f"checker accepted a mutation the oracle calls false: {name} {path}: {old!r} -> {new!r}"
    event(f"accepted: {why} ({'/'.join(map(str, path[:2]))})")


# Deterministic examples of the accepted-but-true cases, so each case is exercised in every run.
def test_looser_cover_bound_still_below_one_is_accepted():
    rec = copy.deepcopy(base()["dfh-tension-range"])
    e = rec["components"][0]["cover"][0]
    e[2] = str((F(e[2]) + 1) / 2)  # looser, still < 1
    assert check_certificate(rec).ok and _range_claim_true(rec, base()["dfh-tension-range"], ()) is not None


def test_shifted_scheme_is_accepted_and_true():
    """A shifted mask keeps its norm; under the registry name it is no longer ``dfh`` (the name
    binds the mask, issue 14 finding 1), so it is accepted only without a registry name."""
    rec = copy.deepcopy(base()["dfh-smoothness"])
    rec["scheme"]["offset"] -= 3
    assert not check_certificate(rec).ok
    rec["scheme"]["name"] = "user"
    assert check_certificate(rec).ok and _scheme_claim_true(rec)


@pytest.mark.parametrize("name", ["dfh-smoothness", "dfh-norm", "clly1-point", "dfh-tension-range"])
def test_every_field_bumped_once(name):
    """Deterministic sweep: every numeric leaf + 1/2^40 (or +1 for ints): rejected or still true."""
    orig = base()[name]
    for path in _leaves(orig):
        rec = copy.deepcopy(orig)
        old = _get(rec, path)
        _set(rec, path, _mutate(old, 0, 40))
        try:
            ok = check_certificate(rec).ok
        except CertificateFormatError:
            continue
        if ok:
            assert _why_true(name, rec, orig, path) is not None, (name, path)
