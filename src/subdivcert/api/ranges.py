"""The result of :func:`subdivcert.omega_range`: the certified parameter set of a
family, its components and their ends, in one notation everywhere.

An end reads as follows (CLI, ``repr``, notebooks):

* an exact algebraic end: its decimal, then ``algebraic, degree d``, then a
  short id — ``0.0440425500842887… (algebraic, degree 13, id 5c1d0e2a)``;
* a degenerate end (``N_l = 1`` exactly at a rational ``t0``, the set is open
  there): ``open at 0``;
* a window end: ``1/4 (window end, included)`` — the set may go on beyond it;
* an end not resolved exactly: ``between a and b (certified bracket)``.

In interval notation (``summary()``), ``(``/``)`` mark an open end and
``[``/``]`` a window end, which is included.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

from ..certificates import family_record, fmt_decimal, fmt_rational
from .base import Result, latex_text
from .numbers import AlgebraicNumber

SCHEMA_RANGE = "subdivcert-range/2"
_GREEK = {"omega": r"\omega", "w": "w", "t": "t"}


def _rational_text(q: Fraction) -> str:
    """A short exact rational as ``p/q``; a long one as a truncated decimal with ``…``."""
    s = fmt_rational(q)
    if len(s) <= 24:
        return s
    return fmt_decimal(q, 15, "down" if q > 0 else "up") + "…"


@dataclass(frozen=True)
class RangeEnd:
    """One end of a component.  ``type`` is the engine's (``bracket``,
    ``degenerate``, ``window``); ``t_in`` is the last point proved inside and
    ``t_out`` the first proved outside (equal for a window end)."""

    side: str  # "lower" | "upper"
    type: str
    t_in: Fraction
    t_out: Fraction
    exact: Optional[AlgebraicNumber] = None
    note: str = ""
    engine_decimal: str = field(default="", compare=False, repr=False)

    @property
    def value(self):
        """The exact end: an :class:`AlgebraicNumber`, a Fraction (degenerate or
        window end), or None when only the bracket ``enclosure`` is certified."""
        if self.exact is not None:
            return self.exact
        if self.type == "degenerate":
            return self.t_out
        if self.type == "window":
            return self.t_in
        return None

    @property
    def open(self) -> Optional[bool]:
        """True: the end is not in the set (``N_l = 1`` there); False: a window end,
        included; None: not resolved."""
        if self.type == "window":
            return False
        if self.exact is not None or self.type == "degenerate":
            return True
        return None

    @property
    def enclosure(self) -> tuple[Fraction, Fraction]:
        """Certified: the end lies in this closed rational interval."""
        if self.exact is not None:
            return self.exact.lo, self.exact.hi
        return min(self.t_in, self.t_out), max(self.t_in, self.t_out)

    def to_sympy(self):
        """The exact end as SymPy (``CRootOf`` or ``Rational``); raises ValueError
        when it is known only to lie in its certified bracket."""
        v = self.value
        if v is None:
            raise ValueError(f"this end is certified only to lie in [{self.enclosure[0]}, {self.enclosure[1]}]: no exact form")
        if isinstance(v, Fraction):
            import sympy

            return sympy.Rational(v.numerator, v.denominator)
        return v.to_sympy()

    def to_flint(self):
        """``flint.fmpq`` for a rational end, a ``flint.arb`` ball for an algebraic one."""
        v = self.value
        if v is None:
            raise ValueError(f"this end is certified only to lie in [{self.enclosure[0]}, {self.enclosure[1]}]: no exact form")
        if isinstance(v, Fraction):
            import flint

            return flint.fmpq(v.numerator, v.denominator)
        return v.to_flint()

    def __float__(self) -> float:
        """A float near the end (an estimate, for plotting)."""
        v = self.value
        return float(v) if v is not None else float((self.t_in + self.t_out) / 2)

    def decimal(self, digits: int = 15) -> str:
        """The end as a number: proved digits of an algebraic end, the exact
        rational otherwise, ``~x`` for an unresolved bracket (its inside point)."""
        v = self.value
        if isinstance(v, AlgebraicNumber):
            return v.decimal(digits)
        if isinstance(v, Fraction):
            return _rational_text(v)
        return "~" + fmt_decimal(self.t_in, 3)

    def text(self, digits: int = 15) -> str:
        if self.exact is not None:
            return self.exact.text(digits)
        if self.type == "degenerate":
            return f"open at {_rational_text(self.t_out)}"
        if self.type == "window":
            return f"{_rational_text(self.t_in)} (window end, included)"
        lo, hi = self.enclosure
        why = f": {self.note}" if self.note else ""
        return f"between {fmt_decimal(lo, 14)} and {fmt_decimal(hi, 14)} (certified bracket, no exact form{why})"

    def to_json(self) -> dict:
        """An END of ``subdivcert-range/2`` (``docs/json.md``)."""
        return {"type": self.type, "t_in": fmt_rational(self.t_in), "t_out": fmt_rational(self.t_out), "open": self.open,
                "exact": None if self.exact is None else self.exact.to_json(self.engine_decimal or None)}

    def __repr__(self) -> str:
        return f"RangeEnd({self.side}: {self.text(13)})"


@dataclass(frozen=True)
class Component:
    """A connected component of the certified set: a whole-interval ``cover``
    (``(lo, hi, bound)`` with ``N_l <= bound < 1`` on ``[lo, hi]``) and two ends."""

    lower: RangeEnd
    upper: RangeEnd
    cover: tuple = field(default=(), repr=False)

    def certifies(self, t) -> bool:
        """True when ``t`` lies in a cover interval (C^gamma proved there); False
        means only "not covered", not "not C^gamma"."""
        t = Fraction(t)
        return any(lo <= t <= hi for lo, hi, _ in self.cover)

    def interval_text(self, digits: int = 13) -> str:
        left = "[" if self.lower.open is False else "("
        right = "]" if self.upper.open is False else ")"
        return f"{left}{self.lower.decimal(digits)}, {self.upper.decimal(digits)}{right}"

    def __repr__(self) -> str:
        return f"Component({self.interval_text()}, cover of {len(self.cover)})"


@dataclass(frozen=True)
class PointNorm:
    """The isolated parameter where ``(1+z)^(gamma+1)`` divides ``a_t``, with the exact norm there."""

    t: Fraction
    ell: int
    norm: Fraction
    inside: bool


@dataclass(frozen=True, repr=False)
class Range(Result):
    """The parameters of ``family`` in ``window`` where ``N_ell(b_gamma(t)) < 1``
    is proved (Dyn 1992 Thm 3.4: those schemes are C^gamma).

    ``kind`` is ``interval`` (the ``components``), ``point`` (``points``),
    ``empty`` (proved: no such t in the window) or ``unknown`` (the budget ran
    out; only the listed components are claimed).  ``undecided`` lists the
    sub-intervals claimed neither way.
    """

    family: object
    gamma: int
    ell: int
    window: Optional[tuple]
    kind: str
    components: tuple = ()
    points: tuple = ()
    undecided: tuple = ()
    reason: str = ""
    engine: object = field(default=None, compare=False)

    @classmethod
    def from_engine(cls, family, res, window) -> "Range":
        """Wrap a ``tension.RangeResult``."""
        def end(e, side):
            ex = None
            if e.exact is not None:
                ex = AlgebraicNumber(tuple(int(c) for c in e.exact.defining_poly), e.exact.isolating[0], e.exact.isolating[1],
                                     family.param)
            return RangeEnd(side, e.type, e.t_in, e.t_out, ex, e.reason, getattr(e.exact, "decimal", "") if e.exact else "")

        comps = tuple(Component(end(c.lower, "lower"), end(c.upper, "upper"), tuple(c.cover)) for c in res.components)
        pts = tuple(PointNorm(p.t, p.ell, p.norm, p.inside) for p in (res.points or []))
        return cls(family, res.gamma, res.ell, None if window is None else (Fraction(window[0]), Fraction(window[1])),
                   res.kind, comps, pts, tuple((Fraction(a), Fraction(b)) for a, b in (res.undecided or [])), res.reason, res)

    # ------------------------------------------------------------ data
    @property
    def param(self) -> str:
        return self.family.param

    def certificate(self) -> dict:
        """The certificate (``docs/certificates.md``, kinds range / point / empty), which
        :func:`subdivcert.check` and ``subdivcert check`` re-prove."""
        return self.engine.record()

    def certifies(self, t) -> bool:
        """True when C^gamma at ``t`` is proved by this result."""
        t = Fraction(t)
        return any(c.certifies(t) for c in self.components) or any(p.inside and p.t == t for p in self.points)

    def to_json(self, **_) -> dict:
        """What ``subdivcert range --json`` prints (schema ``subdivcert-range/2``, ``docs/json.md``)."""
        return {
            "schema": SCHEMA_RANGE,
            "family": family_record(self.family),
            "gamma": self.gamma,
            "ell": self.ell,
            "window": None if self.window is None else [fmt_rational(self.window[0]), fmt_rational(self.window[1])],
            "kind": self.kind,
            "components": [{"lower": c.lower.to_json(), "upper": c.upper.to_json(), "cover_size": len(c.cover)}
                           for c in self.components],
            "points": [{"t": fmt_rational(p.t), "norm": fmt_rational(p.norm), "ell": p.ell, "inside": p.inside} for p in self.points],
            "undecided": [[fmt_rational(a), fmt_rational(b)] for a, b in self.undecided],
            "certificate": self.certificate() if self.engine is not None else None,
        }

    # ------------------------------------------------------------ display
    def summary(self) -> str:
        head = f"{self.family.name} C^{self.gamma} (ell {self.ell}): "
        if self.kind == "point":
            return head + ", ".join(f"{self.param} = {fmt_rational(p.t)} {'certified' if p.inside else 'not certified'}"
                                    for p in self.points)
        if not self.components:
            return head + ("no certified parameter (proved empty)" if self.kind == "empty" else f"{self.kind}")
        s = head + f"{self.param} in " + " ∪ ".join(c.interval_text() for c in self.components)
        if self.kind == "unknown":
            s += " (incomplete: budget exhausted)"
        if self.undecided:
            s += f", {len(self.undecided)} undecided"
        return s

    def text(self) -> str:
        """What ``subdivcert range`` prints."""
        g, p, fam = self.gamma, self.param, self.family
        out = []
        if self.kind == "point":
            out.append(f"{fam.name}: C^{g} needs (1+z)^{g + 1} | a_{p}, which holds only at isolated {p}: point")
        else:
            win = ", ".join(fmt_rational(x) for x in self.window) if self.window else ""
            out.append(f"{fam.name}: C^{g} by N_{self.ell}(b_{g}({p})) < 1, window [{win}]: {self.kind}")
        if len(self.components) > 1:
            out.append(f"  {len(self.components)} connected components")
        for i, c in enumerate(self.components):
            out.append(f"  component {i + 1}: {p} in {c.interval_text()}")
            out.append(f"    lower  {c.lower.text()}")
            out.append(f"    upper  {c.upper.text()}")
            out.append(f"    whole-interval cover: {len(c.cover)} sub-intervals, each with N_{self.ell} <= bound < 1")
        for q in self.points:
            rel = "<" if q.inside else ">="
            out.append(f"  point {p} = {fmt_rational(q.t)} (the only {p} with (1+z)^{g + 1} | a): "
                       f"N_{q.ell}(b_{g}) = {fmt_rational(q.norm)} {rel} 1")
        for a, b in self.undecided:
            out.append(f"  undecided: {p} in [{fmt_decimal(a, 14)}, {fmt_decimal(b, 14)}] (not claimed either way)")
        if self.kind == "unknown" and self.reason:
            out.append(f"  incomplete: {self.reason}")
        return "\n".join(out)

    def _rows(self):
        rows = [(f"component {i + 1}", c.interval_text()) for i, c in enumerate(self.components)]
        for i, c in enumerate(self.components):
            rows += [(f"  lower {i + 1}", c.lower.text()), (f"  upper {i + 1}", c.upper.text())]
        rows += [("undecided", f"[{fmt_decimal(a, 12)}, {fmt_decimal(b, 12)}]") for a, b in self.undecided]
        return rows

    def latex(self) -> str:
        var = _GREEK.get(self.param, self.param)
        if not self.components:
            return r"\text{" + latex_text(self.summary()) + "}"
        parts = []
        for c in self.components:
            left = "[" if c.lower.open is False else "("
            right = "]" if c.upper.open is False else ")"
            parts.append(f"{left}{c.lower.decimal(10)}, {c.upper.decimal(10)}{right}".replace("…", r"\ldots"))
        return rf"C^{{{self.gamma}}}\ \text{{({latex_text(self.family.name)}, }}\ell={self.ell}\text{{) for }} {var} \in " + r" \cup ".join(parts)

    def plot(self, ax=None, estimate: bool = True, samples: int = 200):
        """Shade the certified components on ``ax`` (matplotlib); with ``estimate``
        also draw the float ``N_ell(b_gamma(t))`` curve, labelled an estimate.
        Returns ``ax``."""
        import matplotlib.pyplot as plt

        from .. import norms

        ax = ax if ax is not None else plt.gca()
        for c in self.components:
            ax.axvspan(float(c.lower), float(c.upper), alpha=0.2, color="C0",
                       label=f"certified C^{self.gamma}" if c is self.components[0] else None)
        if estimate and self.components:
            lo = min(float(c.lower) for c in self.components)
            hi = max(float(c.upper) for c in self.components)
            w = (hi - lo) or 1.0
            b0, b1 = self.family.difference(self.gamma)
            xs = [lo - w / 5 + (w * 1.4) * i / samples for i in range(samples + 1)]
            ys = [norms.norm_float(b0 + b1 * Fraction(x), self.ell) for x in xs]
            ax.plot(xs, ys, color="C1", label=f"N_{self.ell}(b_{self.gamma}) (estimate)")
            ax.axhline(1, color="k", lw=0.7)
        ax.set_xlabel(self.param)
        ax.legend(fontsize=8)
        return ax
