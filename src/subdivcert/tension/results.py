"""Result types of the tension engine and their certificate records (``docs/certificates.md``)."""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import NamedTuple, Optional

from ..certificates import FORMAT, fmt_decimal, fmt_rational

HYPOTHESES = [
    "Dyn 1992, Thm 3.4 / Dyn-Levin 2002, Cor. 4.11: N_l(b_gamma) < 1 for some l implies C^gamma",
    "every coefficient of b_gamma(t)^[l] is a polynomial in t of degree <= l (a_t affine in t)",
]


class RangeProgress(NamedTuple):
    """What :func:`subdivcert.tension.certify_range` reports to its ``progress`` callback after
    each decided piece (display only; ``str()`` is a one-line summary)."""

    family: str
    gamma: int
    fraction: float  # width of the window decided so far / width of the window
    leaves: int  # pieces decided (outside entries and components)
    pending: int
    evals: int  # evaluations so far (float and rigorous all-class)
    max_evals: int  # the budget

    def __str__(self) -> str:
        return (f"{self.family} C^{self.gamma}: {100 * self.fraction:.1f}% of the window decided, {self.leaves} leaves, "
                f"{self.pending} pending, {self.evals}/{self.max_evals} evaluations")


@dataclass
class ExactEndpoint:
    classes: list[int]
    signs: dict[int, list[int]]
    poly: list[Fraction]  # P_j(t) - 1, low degree first
    defining_poly: list[int]
    isolating: tuple[Fraction, Fraction]
    decimal: str
    cls: int

    def record(self) -> dict:
        return {
            "classes": list(self.classes),
            "signs": {str(j): s for j, s in sorted(self.signs.items())},
            "poly": [fmt_rational(c) for c in self.poly],
            "defining_poly": [str(c) for c in self.defining_poly],
            "isolating": [fmt_rational(self.isolating[0]), fmt_rational(self.isolating[1])],
            "decimal": self.decimal,
            "class": self.cls,
        }


@dataclass
class End:
    type: str  # 'bracket' | 'degenerate' (open at t0 = t_out, exact) | 'window'
    t_in: Fraction
    t_out: Fraction
    out_reason: str = "norm"
    exact: Optional[ExactEndpoint] = None
    reason: str = ""  # why no exact endpoint (when exact is None)

    def record(self) -> dict:
        if self.type == "degenerate":  # open at t0 = t_out; the cover reaches t_in = t0 -/+ r
            side = "right" if self.t_in > self.t_out else "left"
            return {"type": "degenerate", "t0": fmt_rational(self.t_out), "r": fmt_rational(abs(self.t_in - self.t_out)), "side": side}
        d = {"type": self.type, "t_in": fmt_rational(self.t_in), "t_out": fmt_rational(self.t_out), "out_reason": self.out_reason}
        if self.exact is not None:
            d["exact"] = self.exact.record()
        if self.reason:
            d["note"] = self.reason
        return d

    def decimal(self, digits: int = 12) -> str:
        """The end for a claim's text: a decimal, or ``open at t0`` for a degenerate end
        (the set is open at the exact t0, where ``N_l = 1``), never a bare ``0``."""
        if self.type == "degenerate":
            return f"open at {fmt_decimal(self.t_out, digits)}"
        if self.exact is not None:
            return fmt_decimal((self.exact.isolating[0] + self.exact.isolating[1]) / 2, digits)
        return fmt_decimal(self.t_in, digits)


def _entry(lo, hi, v, hint: Optional[dict]) -> list:
    e = [fmt_rational(lo), fmt_rational(hi), fmt_rational(v)]
    if hint:
        e.append(hint)
    return e


@dataclass
class Component:
    """``cover`` entries ``(lo, hi, bound, hot)``: N_l <= bound < 1 on [lo, hi]; ``hot`` the classes
    bounded one at a time (exact Taylor bound or the signed test), a hint for the checker."""

    cover: list[tuple]
    lower: End
    upper: End

    def record(self) -> dict:
        return {"cover": [_entry(c[0], c[1], c[2], {"hot": sorted(c[3])} if len(c) > 3 and c[3] else None)
                          for c in self.cover],
                "lower": self.lower.record(), "upper": self.upper.record()}


@dataclass
class PointResult:
    t: Fraction
    ell: int
    norm: Fraction
    inside: bool


def _outside_records(outside) -> list:
    return [_entry(o[0], o[1], o[2], {"class": o[3]} if len(o) > 3 and o[3] is not None else None) for o in outside]


@dataclass
class RangeResult:
    family: dict  # family_record
    gamma: int
    ell: int
    kind: str  # 'interval' | 'point' | 'empty' | 'unknown' (not everything decided: no claim beyond the parts proved)
    window: Optional[tuple[Fraction, Fraction]] = None
    components: list[Component] = field(default_factory=list)
    outside: list[tuple] = field(default_factory=list)  # (lo, hi, lbound, class or None)
    points: list[PointResult] = field(default_factory=list)
    undecided: list[tuple[Fraction, Fraction]] = field(default_factory=list)
    reason: str = ""
    stats: dict = field(default_factory=dict)

    def record(self) -> dict:
        """The certificate dict (``docs/certificates.md``, kinds range/point/empty).

        For kind ``unknown`` the dict is a kind ``range`` certificate of the components found so
        far (each still fully proved) with the undecided pieces listed; the claim says so."""
        fam = self.family
        base = {"format": FORMAT, "family": fam, "gamma": self.gamma, "hypotheses": HYPOTHESES}
        if self.kind == "point":
            p = self.points[0]
            base.update({"kind": "point", "ell": p.ell, "t": fmt_rational(p.t), "norm": fmt_rational(p.norm), "inside": p.inside,
                         "claim": f"{fam['name']}: (1+z)^{self.gamma + 1} | a_t only at {fam['param']} = {p.t}; "
                                  f"N_{p.ell}(b_{self.gamma}) = {p.norm} {'<' if p.inside else '>='} 1"})
            return base
        if self.kind == "empty":
            base.update({"kind": "empty", "ell": self.ell, "reason": self.reason or "norm",
                         "outside": _outside_records(self.outside),
                         "claim": f"{fam['name']}: no {fam['param']} in the window with N_{self.ell}(b_{self.gamma}) < 1"})
            if self.window is not None:
                base["window"] = [fmt_rational(self.window[0]), fmt_rational(self.window[1])]
            return base
        comps = [c.record() for c in self.components]
        desc = "; ".join(f"({c.lower.decimal()}, {c.upper.decimal()})" for c in self.components)
        if self.kind == "unknown":
            desc = (desc + "; " if desc else "") + "INCOMPLETE: " + self.reason
        base.update({"kind": "range", "ell": self.ell, "window": [fmt_rational(self.window[0]), fmt_rational(self.window[1])],
                     "components": comps,
                     "outside": _outside_records(self.outside),
                     "claim": f"{fam['name']}: N_{self.ell}(b_{self.gamma}) < 1 for {fam['param']} in {desc}"
                              + (" (several components)" if len(comps) > 1 else "")})
        if self.undecided:
            base["undecided"] = [[fmt_rational(a), fmt_rational(b)] for a, b in self.undecided]
        return base
