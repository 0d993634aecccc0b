"""Result objects of the Python API for one scheme: :class:`Smoothness`
(``certify_smoothness``, the CLI's ``analyze``), :class:`Norm` (``norm``),
:class:`Holder` (``holder``), and :class:`CheckReport` (``check``).

Each is immutable, prints what the CLI prints (``text()``), gives the CLI's
``--json`` document (``to_json()``), and shows itself in Jupyter.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Optional

from ..certificates import fmt_decimal, fmt_rational, scheme_record
from .base import Result, latex_rational, latex_text

SCHEMA_ANALYZE = "subdivcert-analyze/1"
SCHEMA_NORM = "subdivcert-norm/1"
SCHEMA_HOLDER = "subdivcert-holder/1"
SCHEMA_CHECK = "subdivcert-check-api/1"


def show_exact(q: Fraction) -> str:
    """``p/q = decimal`` for the terminal; a long rational is abbreviated (``--json`` has it in full)."""
    r = fmt_rational(q)
    if len(r) <= 40:
        return f"{r} = {fmt_decimal(q, 15)}" if q.denominator != 1 else r
    return f"{fmt_decimal(q, 15, 'down' if q > 0 else 'up')}... (truncated; an exact rational with a {len(str(q.denominator))}-digit denominator; --json prints it)"


# ------------------------------------------------------------------ smoothness
@dataclass(frozen=True)
class GammaTry:
    """The outcome for one gamma: certified with the minimal ``ell`` and the exact
    ``norm``, or not certified for ``ell <= ell_max`` ("unknown", not "no")."""

    gamma: int
    certified: bool
    ell: Optional[int] = None
    norm: Optional[Fraction] = None


@dataclass(frozen=True, repr=False)
class Smoothness(Result):
    """Certified smoothness of one scheme: the largest ``gamma`` (of those tried)
    with an exact ``N_ell(b_gamma) < 1`` (Dyn 1992 Thm 3.4), with the scheme's
    properties (support, factor order, reproduction degree, symmetry).

    ``gamma`` is None when not even the first gamma tried is certified.
    """

    scheme: object
    gamma: Optional[int]
    ell: Optional[int]
    norm: Optional[Fraction]
    ell_max: int
    tries: tuple
    properties: dict = field(compare=False)
    cert: object = field(default=None, compare=False)

    @property
    def certified(self) -> bool:
        return self.gamma is not None

    def certificate(self) -> dict:
        """The smoothness certificate (``docs/certificates.md``, kind ``smoothness``)."""
        if self.cert is None:
            raise ValueError(f"{self.scheme.name}: nothing certified for ell <= {self.ell_max}, so there is no certificate")
        return self.cert.record()

    def to_json(self, param: Optional[str] = None) -> dict:
        """What ``subdivcert analyze --json`` prints (``subdivcert-analyze/1``)."""
        props = self.properties
        smooth = None
        if self.cert is not None:
            smooth = {"gamma": self.gamma, "ell": self.ell, "norm": fmt_rational(self.norm),
                      "norm_decimal": fmt_decimal(self.norm, 15), "method": "exact", "certificate": self.cert.record()}
        norms_list = [({"gamma": t.gamma, "certified": True, "ell": t.ell, "norm": fmt_rational(t.norm),
                        "norm_decimal": fmt_decimal(t.norm, 15)} if t.certified
                       else {"gamma": t.gamma, "certified": False, "ell_max": self.ell_max}) for t in self.tries]
        return {
            "schema": SCHEMA_ANALYZE,
            "scheme": scheme_record(self.scheme),
            "param": param,
            "support": list(props["support"]),
            "phi_support": list(props["phi_support"]),
            "factor_order": props["factor_order"],
            "generation_degree": props["generation_degree"],
            "reproduction_degree": props["reproduction_degree"],
            "parametrization_shift": props["parametrization_shift"],
            "symmetry_center": props["symmetric"] or None,
            "ell_max": self.ell_max,
            "smoothness": smooth,
            "norm": smooth["norm"] if smooth else None,
            "norms": norms_list,
        }

    def text(self) -> str:
        """What ``subdivcert analyze`` prints."""
        s, props = self.scheme, self.properties
        k = props["factor_order"]
        tau = Fraction(props["parametrization_shift"])
        kind = "primal" if tau.denominator == 1 else ("dual" if tau.denominator == 2 else "general")
        out = [f"scheme           {s.name}",
               f"mask             [{', '.join(s.mask_strings())}]  (first coefficient at z^{s.offset})",
               f"support          [{props['support'][0]}, {props['support'][1]}]   basic limit function on [{props['phi_support'][0]}, {props['phi_support'][1]}]",
               f"factor order     (1+z)^{k} | a(z): sum rules of order {k}, generation degree {props['generation_degree']}",
               f"reproduction     degree {props['reproduction_degree']} at t_i = i + tau, tau = {tau} ({kind})",
               f"symmetric        {'about ' + props['symmetric'] if props['symmetric'] else 'no'}"]
        for t in self.tries:
            if t.certified:
                out.append(f"gamma = {t.gamma}        N_{t.ell}(b_{t.gamma}) = {show_exact(t.norm)} < 1  (exact)")
            else:
                out.append(f"gamma = {t.gamma}        not certified for ell <= {self.ell_max} (the test is sufficient only: unknown, not 'no')")
        if self.gamma is None:
            out.append("certified        no smoothness certified" + (" (no (1+z) factor)" if k == 0 else f" for ell <= {self.ell_max}"))
        else:
            out.append(f"certified        C^{self.gamma}  by N_{self.ell}(b_{self.gamma}) = {show_exact(self.norm)} < 1 (Dyn 1992 Thm 3.4)")
        return "\n".join(out)

    def summary(self) -> str:
        if self.gamma is None:
            return f"{self.scheme.name}: no smoothness certified for ell <= {self.ell_max}"
        return f"{self.scheme.name} is C^{self.gamma}: N_{self.ell}(b_{self.gamma}) = {_short(self.norm)} < 1"

    def _rows(self):
        return [(f"gamma = {t.gamma}", f"N_{t.ell}(b_{t.gamma}) = {_short(t.norm)} < 1 (exact)" if t.certified
                 else f"not certified for ell <= {self.ell_max} (unknown)") for t in self.tries]

    def latex(self) -> str:
        if self.gamma is None:
            return r"\text{" + latex_text(self.summary()) + "}"
        n = latex_rational(self.norm) if len(fmt_rational(self.norm)) <= 40 else fmt_decimal(self.norm, 12, "up") + r"\ldots"
        return (rf"\text{{{latex_text(self.scheme.name)} is }} C^{{{self.gamma}}}:\ "
                rf"N_{{{self.ell}}}(b_{{{self.gamma}}}) = {n} < 1")


def _short(q: Fraction) -> str:
    r = fmt_rational(q)
    return r if len(r) <= 40 else fmt_decimal(q, 15, "up") + "… (rounded up)"


# ------------------------------------------------------------------ norm
@dataclass(frozen=True, repr=False)
class Norm(Result):
    """``N_ell(b_gamma)``: the exact rational (``method == "exact"``) or a
    certified enclosure ``lo <= N <= hi``; ``less_than_one`` is None when the
    enclosure does not decide it ("unknown")."""

    scheme: object
    gamma: int
    ell: int
    method: str
    tier: str
    value: Optional[Fraction]
    lo: Fraction
    hi: Fraction
    less_than_one: Optional[bool]
    argmax_class: int

    def to_json(self, param: Optional[str] = None) -> dict:
        """What ``subdivcert norm --json`` prints (``subdivcert-norm/1``)."""
        lo, hi = self.lo, self.hi
        return {
            "schema": SCHEMA_NORM, "scheme": scheme_record(self.scheme), "param": param,
            "gamma": self.gamma, "ell": self.ell, "method": self.method, "tier": self.tier,
            "norm": None if self.value is None else fmt_rational(self.value),
            # outward-rounded to 17 significant digits: still a proved enclosure, and short
            "enclosure": [fmt_rational(Fraction(fmt_decimal(lo, 17, "down"))), fmt_rational(Fraction(fmt_decimal(hi, 17, "up")))],
            "lo_decimal": fmt_decimal(lo, 15, "down"), "hi_decimal": fmt_decimal(hi, 15, "up"),
            "less_than_one": self.less_than_one, "argmax_class": self.argmax_class,
        }

    def text(self) -> str:
        """What ``subdivcert norm`` prints."""
        name = f"N_{self.ell}(b_{self.gamma}) of {self.scheme.name}"
        if self.value is not None:
            first = f"{name} = {show_exact(self.value)}  (exact; maximal class j = {self.argmax_class} mod 2^{self.ell})"
        else:
            first = (f"{name} in [{fmt_decimal(self.lo, 15, 'down')}, {fmt_decimal(self.hi, 15, 'up')}]  "
                     f"(certified enclosure, {self.tier} tier; use --exact for the rational)")
        verdict = {True: "< 1: C^%d certified" % self.gamma, False: ">= 1: not certified at this ell",
                   None: "undecided by the enclosure (unknown); rerun with --exact"}[self.less_than_one]
        return first + f"\nN {verdict}"

    def summary(self) -> str:
        if self.value is not None:
            return f"N_{self.ell}(b_{self.gamma}) of {self.scheme.name} = {_short(self.value)} (exact)"
        return (f"N_{self.ell}(b_{self.gamma}) of {self.scheme.name} in [{fmt_decimal(self.lo, 15, 'down')}, "
                f"{fmt_decimal(self.hi, 15, 'up')}] (certified)")

    def latex(self) -> str:
        if self.value is not None and len(fmt_rational(self.value)) <= 40:
            return rf"N_{{{self.ell}}}(b_{{{self.gamma}}}) = {latex_rational(self.value)}"
        return (rf"N_{{{self.ell}}}(b_{{{self.gamma}}}) \in [{fmt_decimal(self.lo, 15, 'down')}, "
                rf"{fmt_decimal(self.hi, 15, 'up')}]")


# ------------------------------------------------------------------ holder
def plain(x):
    """JSON-able view of a holder result field (Fractions as "p/q")."""
    if x is None or isinstance(x, (bool, int, str, float)):
        return x
    if isinstance(x, Fraction):
        return fmt_rational(x)
    if isinstance(x, dict):
        return {str(k): plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [plain(v) for v in x]
    if hasattr(x, "record"):
        return plain(x.record())
    if dataclasses.is_dataclass(x):
        return {f.name: plain(getattr(x, f.name)) for f in dataclasses.fields(x)}
    return str(x)


@dataclass(frozen=True, repr=False)
class Holder(Result):
    """Certified ``lower <= alpha <= upper`` for the Hölder exponent
    ``alpha = sup{s : phi in C^s}``; ``exact`` is the closed form where the bounds
    meet (None: "not determined").  Bounds are None when unknown."""

    scheme: object
    lower: Optional[Fraction]
    upper: Optional[Fraction]
    exact: Optional[str]
    engine: object = field(default=None, compare=False)

    def to_json(self, param: Optional[str] = None) -> dict:
        """What ``subdivcert holder --json`` prints (``subdivcert-holder/1``)."""
        rec = plain(self.engine)
        return {"schema": SCHEMA_HOLDER, "scheme": scheme_record(self.scheme), "param": param,
                "lower": None if self.lower is None else fmt_rational(self.lower),
                "upper": None if self.upper is None else fmt_rational(self.upper), "exact": self.exact, "details": rec}

    def text(self) -> str:
        """What ``subdivcert holder`` prints: each bound with the method that proves it, the polytope
        search's status when it did not close, and what is proved on each side."""
        dec = lambda x, r: "unknown" if x is None else f"{fmt_rational(x)} = {fmt_decimal(x, 10, r)}"  # noqa: E731
        res = self.engine
        lo = getattr(res, "lower", None)
        up = getattr(res, "upper", None)
        how_lo = "from norms"
        if lo is not None and getattr(lo, "method", None) == "polytope":
            how_lo = f"invariant polytope ({lo.polytope.mode}, rho = {lo.polytope.rho}, {len(lo.polytope.vertices)} vertices)"
        elif lo is not None and getattr(lo, "ell", None) is not None:
            how_lo = f"norm N_{lo.ell}(b_{lo.gamma})"
        how_up = "from spectral radii"
        if up is not None and getattr(up, "word", None) is not None:
            how_up = f"eigenvalue of T_{''.join(map(str, up.word))} at gamma = {up.gamma}"
        elif up is None and getattr(res, "upper_reason", ""):
            how_up = res.upper_reason
        lines = [f"Hölder regularity of {self.scheme.name}:",
                 f"  lower bound  {dec(self.lower, 'down')}  (certified, {how_lo})",
                 f"  upper bound  {dec(self.upper, 'up')}  (certified, {how_up})",
                 f"  exact        {self.exact if self.exact is not None else 'not determined (bounds do not meet)'}"]
        st = getattr(res, "polytope_status", "closed")
        if st not in ("closed", None):
            lines.append(f"  polytope     {st}: {getattr(res, 'polytope_reason', '')}")
        lines += [f"  {x}" for x in getattr(res, "statements", ()) or ()]
        return "\n".join(lines)

    def summary(self) -> str:
        lo = "?" if self.lower is None else fmt_rational(self.lower)
        hi = "?" if self.upper is None else fmt_rational(self.upper)
        return f"{self.scheme.name}: {lo} <= alpha <= {hi}" + (f", alpha = {self.exact}" if self.exact else "")

    def latex(self) -> str:
        lo = "?" if self.lower is None else latex_rational(self.lower)
        hi = "?" if self.upper is None else latex_rational(self.upper)
        ex = "" if not self.exact else r",\ \alpha = \text{" + latex_text(self.exact) + "}"
        return rf"{lo} \le \alpha \le {hi}{ex}"


# ------------------------------------------------------------------ check
@dataclass(frozen=True)
class CheckItem:
    """One certificate re-proved (or not) by the independent checker."""

    source: str
    ok: bool
    kind: str
    claim: str
    reasons: tuple = ()
    hypotheses: tuple = field(default=(), repr=False)


@dataclass(frozen=True, repr=False)
class CheckReport(Result):
    """The independent checker's verdicts (standard library only, no shared code
    with the fast path).  ``ok`` is True only when every certificate was re-proved."""

    items: tuple

    @property
    def ok(self) -> bool:
        return bool(self.items) and all(i.ok for i in self.items)

    @property
    def failed(self) -> tuple:
        return tuple(i for i in self.items if not i.ok)

    def to_json(self, **_) -> dict:
        return {"schema": SCHEMA_CHECK, "ok": self.ok, "re_proved": sum(i.ok for i in self.items),
                "not_re_proved": len(self.failed),
                "files": [{"source": i.source, "ok": i.ok, "kind": i.kind, "claim": i.claim, "reasons": list(i.reasons)}
                          for i in self.items]}

    def text(self) -> str:
        out = [f"{'OK  ' if i.ok else 'FAIL'} {i.source}: {i.claim}" + ("" if i.ok else f" ({'; '.join(i.reasons)})")
               for i in self.items]
        return "\n".join(out + [self.summary()])

    def summary(self) -> str:
        return f"{sum(i.ok for i in self.items)} re-proved, {len(self.failed)} not re-proved"

    def _rows(self):
        return [(("OK" if i.ok else "FAIL") + " " + i.source, i.claim if i.ok else "; ".join(i.reasons)) for i in self.items]
