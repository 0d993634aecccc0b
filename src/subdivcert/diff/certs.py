"""Semantic comparison of two certificates (``docs/certificates.md``, format ``subdivcert-cert/1``).

What a certificate *claims* and what only *proves* it, kind by kind:

========== ======================================== ==========================================
kind       claim (a change is ``verdict``/``value``) proof (a change is ``proof``)
========== ======================================== ==========================================
norm       scheme, gamma, ell, ``N_ell == norm``     --
smoothness scheme, C^gamma; ``norm`` at the same ell  ell (another witness), ``bound``
point      family, gamma, t, inside, norm (same ell) ell
empty      family, gamma, window                     outside intervals, reason, ell
range      family, gamma, ell, window, components,   covers, ``outside``, ``undecided`` pieces,
           each end as a number (exact root,         the bracket around an exact end, its
           degenerate t0, window end) or, without    isolating interval and defining polynomial
           an exact value, its bracket ``[t_in,      (same root), the class/sign hints
           t_out]``
========== ======================================== ==========================================

The kind label (``interval``, ``point``, ``point-not-inside``, ``empty``, ``unknown``,
``norm``, ``smoothness``) is the verdict: a range certificate whose claim the producer
marked ``INCOMPLETE`` is ``unknown``.  ``claim`` and ``_decimal`` texts are renderings
(``bytes``); ``hypotheses`` are what the proof relies on (``proof``).  Every comparison is
exact (:mod:`.algebraic`); the diff re-proves nothing (``subdivcert check`` does), but it
refuses (exit 2) a record it cannot read.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

from ..checker import parse
from ..checker.result import CertificateFormatError
from .algebraic import AlgebraicNumber, NotIsolated, count_roots, difference, same_number
from .change import Change, DiffInputError, enclosure, rat, signed_rational

FORMAT_PREFIX = "subdivcert-cert/"
KNOWN_FORMATS = ("subdivcert-cert/1",)
CLAIM_KEYS = {"format", "kind", "claim", "hypotheses", "scheme", "family", "gamma", "ell", "norm", "bound",
              "t", "inside", "window", "components", "outside", "undecided", "reason"}


def is_certificate(obj) -> bool:
    return isinstance(obj, dict) and isinstance(obj.get("format"), str) and obj["format"].startswith(FORMAT_PREFIX)


def kind_label(c: dict) -> str:
    k = c.get("kind")
    if k == "point":
        return "point" if c.get("inside", True) else "point-not-inside"
    if k == "range":
        if "INCOMPLETE" in str(c.get("claim", "")):
            return "unknown"
        return "interval" if c.get("components") else "empty"
    return str(k)


# ------------------------------------------------------------------ numbers
def poly_text(p) -> str:
    s = "[" + ", ".join(str(Fraction(c)) for c in p) + "]"
    return s if len(s) <= 48 else f"a degree-{len(p) - 1} polynomial"


def number_text(a: AlgebraicNumber) -> str:
    q = a.exact_rational()
    if q is not None:
        return rat(q)
    n = a.narrowed(Fraction(1, 10 ** 12))
    return f"root of {poly_text(a.poly)} in {enclosure(n.lo, n.hi, 12).lstrip('+')}"


@dataclass
class EndValue:
    """What an END claims: an exact number (``number``) or only an enclosure ``[lo, hi]``."""

    number: Optional[AlgebraicNumber]
    lo: Fraction
    hi: Fraction
    open: Optional[bool]  # open at the end (N = 1 there), closed (window cut), None = not known
    text: str
    error: str = ""


def end_value(end: dict, what: str) -> EndValue:
    typ = parse.field(end, "type", what)
    if typ == "degenerate":
        t0 = parse.rational(parse.field(end, "t0", what), what + ".t0")
        return EndValue(AlgebraicNumber.rational(t0), t0, t0, True, f"{rat(t0)} (open: N = 1 there)")
    t_in = parse.rational(parse.field(end, "t_in", what), what + ".t_in")
    t_out = parse.rational(parse.field(end, "t_out", what), what + ".t_out")
    if end.get("out_reason") == "window" or typ == "window":
        return EndValue(AlgebraicNumber.rational(t_in), t_in, t_in, False, f"{rat(t_in)} (the window end)")
    lo, hi = min(t_in, t_out), max(t_in, t_out)
    ex = end.get("exact")
    if isinstance(ex, dict):
        dp = parse.rlist(parse.field(ex, "defining_poly", what + ".exact"), what + ".exact.defining_poly")
        iso = parse.rlist(parse.field(ex, "isolating", what + ".exact"), what + ".exact.isolating", 2)
        try:
            a = AlgebraicNumber.from_record(dp, iso[0], iso[1])
        except NotIsolated as e:
            return EndValue(None, lo, hi, True, f"in {enclosure(lo, hi, 12).lstrip('+')} (bracket)", error=str(e))
        return EndValue(a, a.lo, a.hi, True, number_text(a))
    return EndValue(None, lo, hi, None, f"in {enclosure(lo, hi, 12).lstrip('+')} (bracket, no exact value)")


def _inside(a: AlgebraicNumber, lo: Fraction, hi: Fraction) -> bool:
    """Exactly: is the number in ``[lo, hi]``?  (A root of its polynomial in the overlap of the intervals.)"""
    L, H = max(a.lo, lo), min(a.hi, hi)
    return L <= H and count_roots(a.sq, L, H) >= 1


def _move(a: AlgebraicNumber, b: AlgebraicNumber) -> tuple[str, dict]:
    d_lo, d_hi = difference(a, b)
    word = "up" if d_lo > 0 else "down"
    return f"moved {word} by {enclosure(d_lo, d_hi)}", {"move": [str(d_lo), str(d_hi)]}


def compare_end(old: dict, new: dict, file: str, where: str) -> list[Change]:
    if old == new:
        return []
    o, n = end_value(old, where), end_value(new, where)
    exact = {"old": old, "new": new}
    if o.error or n.error:
        bad = o.error or n.error
        return [Change("value", file, where, "end", o.text, n.text, f"unknown: {bad} (run subdivcert check)", exact=exact)]
    if o.number is not None and n.number is not None:
        if same_number(o.number, n.number):
            return [Change("proof", file, where, "end", o.text, n.text, _representation(old, new, o, n), exact=exact)]
        detail, mv = _move(o.number, n.number)
        return [Change("value", file, where, "end", o.text, n.text, detail, exact={**exact, **mv})]
    if o.number is not None or n.number is not None:
        num, enc = (n, o) if n.number is not None else (o, n)
        inside = _inside(num.number, enc.lo, enc.hi)
        gained = n.number is not None
        detail = (("now exact" if gained else "no longer exact") + "; "
                  + ("the exact value lies in the bracket (consistent)" if inside else "the exact value is outside the bracket: the end moved"))
        return [Change("value", file, where, "end", o.text, n.text, detail, exact=exact)]
    if max(o.lo, n.lo) <= min(o.hi, n.hi):
        detail = "brackets overlap (consistent; the end may not have moved)"
        return [Change("value", file, where, "end", o.text, n.text, detail, exact=exact)]
    detail = f"moved {'up' if n.lo > o.hi else 'down'} by {enclosure(n.lo - o.hi, n.hi - o.lo)}"
    return [Change("value", file, where, "end", o.text, n.text, detail,
                   exact={**exact, "move": [str(n.lo - o.hi), str(n.hi - o.lo)]})]


def _representation(old: dict, new: dict, o: EndValue, n: EndValue) -> str:
    parts = []
    if old.get("type") != new.get("type") or o.open != n.open:
        parts.append(f"end type {old.get('type')} -> {new.get('type')}")
    oe, ne = old.get("exact") or {}, new.get("exact") or {}
    if oe.get("defining_poly") != ne.get("defining_poly"):
        parts.append("defining polynomial changed (same root: gcd and isolating-interval overlap)")
    if oe.get("isolating") != ne.get("isolating"):
        parts.append("isolating interval changed")
    if (old.get("t_in"), old.get("t_out"), old.get("r")) != (new.get("t_in"), new.get("t_out"), new.get("r")):
        parts.append("bracket changed")
    if any(oe.get(k) != ne.get(k) for k in ("poly", "classes", "signs", "class")):
        parts.append("class/sign hints changed")
    if oe.get("decimal") != ne.get("decimal"):
        parts.append("decimal rendering changed")
    return "same number; " + ", ".join(parts or ["record changed"])


# ------------------------------------------------------------- certificates
def summary(c: dict) -> str:
    """A one-line statement of what the certificate claims (its kind label and values)."""
    k = kind_label(c)
    g, ell = c.get("gamma"), c.get("ell")

    def num(key):
        return rat(parse.rational(c[key], key)) if c.get(key) is not None else "?"

    if k == "smoothness":
        val = f"= {num('norm')}" if c.get("norm") else f"<= {num('bound')}"
        return f"smoothness: C^{g} by N_{ell}(b_{g}) {val} < 1"
    if k == "norm":
        return f"norm: N_{ell}(b_{g}) = {num('norm')}"
    if k.startswith("point"):
        return f"{k}: t = {num('t')}, N_{ell}(b_{g}) = {num('norm')}"
    if k == "empty":
        return f"empty: no t in {_win(c.get('window'))} (C^{g}, l = {ell})"
    comps = c.get("components") or []
    ends = []
    for i, comp in enumerate(comps):
        lo = end_value(comp["lower"], f"components[{i}].lower").text
        hi = end_value(comp["upper"], f"components[{i}].upper").text
        ends.append(f"({lo} .. {hi})")
    return f"{k}: C^{g}, l = {ell}: " + ("; ".join(ends) if ends else "no component")


def compare_certificates(file: str, old: dict, new: dict) -> list[Change]:
    """The classified changes from certificate ``old`` to ``new`` (both already parsed JSON)."""
    try:
        return _compare(file, old, new)
    except (CertificateFormatError, KeyError, TypeError, AttributeError, IndexError) as e:
        raise DiffInputError(f"{file}: corrupt certificate: {e}") from None


def _compare(file: str, old: dict, new: dict) -> list[Change]:
    fo, fn = old.get("format"), new.get("format")
    if fo != fn:
        raise DiffInputError(f"{file}: two different schema versions ({fo} and {fn}); compare trees of one format")
    if fo not in KNOWN_FORMATS:
        raise DiffInputError(f"{file}: unknown certificate format {fo!r} (this diff reads {', '.join(KNOWN_FORMATS)})")
    out: list[Change] = []
    ko, kn = kind_label(old), kind_label(new)
    if ko != kn:
        return [Change("verdict", file, "", "kind", summary(old), summary(new), f"kind {ko} -> {kn}")]
    subject = "scheme" if "scheme" in old or "scheme" in new else "family"
    if old.get(subject) != new.get(subject):
        out.append(Change("value", file, "", subject, _mask_text(old.get(subject)), _mask_text(new.get(subject)),
                          f"the {subject} itself changed"))
    if old.get("gamma") != new.get("gamma"):
        out.append(Change("value", file, "", "gamma", str(old.get("gamma")), str(new.get("gamma")), "a different smoothness order"))
    k = old.get("kind")
    same_ell = old.get("ell") == new.get("ell")
    if k in ("norm", "smoothness", "point"):
        if not same_ell:
            cls = "value" if k == "norm" else "proof"
            out.append(Change(cls, file, "", "ell", str(old.get("ell")), str(new.get("ell")),
                              "another witness level (the claim is unchanged)" if cls == "proof" else "a different norm"))
        if k == "point" and old.get("t") != new.get("t"):
            out.append(_rational_change(file, "", "t", old.get("t"), new.get("t")))
        if old.get("norm") != new.get("norm"):
            cls = "value" if same_ell else "proof"
            out.append(_rational_change(file, "", "norm", old.get("norm"), new.get("norm"), cls,
                                        "" if same_ell else f"at l = {new.get('ell')} instead of {old.get('ell')}"))
        if old.get("bound") != new.get("bound"):
            out.append(Change("proof", file, "", "bound", str(old.get("bound")), str(new.get("bound")), "the proved bound < 1"))
    if k in ("range", "empty"):
        if not same_ell:
            out.append(Change("value" if k == "range" else "proof", file, "", "ell", str(old.get("ell")), str(new.get("ell")),
                              "the set is N_ell < 1 for another ell" if k == "range" else "another level proves emptiness"))
        if old.get("window") != new.get("window"):
            out.append(Change("value", file, "", "window", _win(old.get("window")), _win(new.get("window")), "the searched window changed"))
        if old.get("reason") != new.get("reason"):
            out.append(Change("proof", file, "", "reason", str(old.get("reason")), str(new.get("reason")), "how emptiness is proved"))
    if k == "range":
        out += _compare_components(file, old.get("components") or [], new.get("components") or [])
    for key in ("outside", "undecided"):
        if (old.get(key) or []) != (new.get(key) or []):
            out.append(Change("proof", file, "", key, f"{len(old.get(key) or [])} intervals", f"{len(new.get(key) or [])} intervals",
                              "proved N >= 1 there" if key == "outside" else "pieces not claimed either way"))
    if old.get("hypotheses") != new.get("hypotheses"):
        out.append(Change("proof", file, "", "hypotheses", None, None, "the theorems the proof relies on changed"))
    for key in sorted((set(old) | set(new)) - CLAIM_KEYS):
        if old.get(key) != new.get(key):
            cls = "bytes" if key.endswith(("_decimal", "_estimate")) else "value"
            out.append(Change(cls, file, "", key, _short(old.get(key)), _short(new.get(key)), "a field this diff does not interpret"))
    if not any(c.semantic for c in out) and old.get("claim") != new.get("claim"):
        out.append(Change("bytes", file, "", "claim text", None, None, "rendering of the claim (not trusted)"))
    return out


def _compare_components(file: str, old: list, new: list) -> list[Change]:
    if len(old) != len(new):
        o = summary({"kind": "range", "components": old})
        n = summary({"kind": "range", "components": new})
        return [Change("value", file, "", "components", o.split(": ", 1)[1], n.split(": ", 1)[1], f"{len(old)} -> {len(new)} components")]
    out = []
    for i, (co, cn) in enumerate(zip(old, new)):
        for side in ("lower", "upper"):
            out += compare_end(co[side], cn[side], file, f"component {i + 1} {side} end")
        if co.get("cover") != cn.get("cover"):
            a, b = len(co.get("cover") or []), len(cn.get("cover") or [])
            word = "coarser" if b < a else "finer" if b > a else "same size"
            out.append(Change("proof", file, f"component {i + 1}", "cover", f"{a} intervals", f"{b} intervals", f"cover changed ({word})"))
    return out


def _rational_change(file, where, what, old, new, cls="value", note="") -> Change:
    o = parse.rational(old, what) if old is not None else None
    n = parse.rational(new, what) if new is not None else None
    detail = note
    ex = {"old": old, "new": new}
    if o is not None and n is not None:
        detail = (f"changed by {signed_rational(n - o)}" + (f" ({note})" if note else ""))
        ex["move"] = [str(n - o)] * 2
    return Change(cls, file, where, what, rat(o) if o is not None else None, rat(n) if n is not None else None, detail, exact=ex)


def _win(w) -> str:
    return "[" + ", ".join(rat(parse.rational(x, "window")) for x in w) + "]" if isinstance(w, list) else str(w)


def _mask_text(rec) -> str:
    if not isinstance(rec, dict):
        return str(rec)
    if "mask" in rec:
        return f"{rec.get('name')} mask {_short(rec['mask'])} at z^{rec.get('offset')}"
    return f"{rec.get('name')}: a0 {_short((rec.get('a0') or {}).get('mask'))}, a1 {_short((rec.get('a1') or {}).get('mask'))}"


def _short(x) -> str:
    s = x if isinstance(x, str) else repr(x)
    return s if len(s) <= 60 else s[:57] + "..."
