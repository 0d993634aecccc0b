"""``check --claims claims.csv``: tie every ledger row that names a certificate to it (standard library only).

The rule (``docs/certificates.md``, "The claims ledger"):

* A row is *tied* when its ``certificate`` cell names one or more files ``certificates/**.json``
  (separated by ``;``, an ``#anchor`` is dropped).  Every named file must exist beside the
  ledger and be a certificate; its name is re-derived (:mod:`.names`).  Under ``--all`` it must
  also have been re-proved in the same run; alone, ``--claims`` ties the rows to the files'
  contents and the re-proof is ``--all``'s job on the same files.
* The ``ours`` cell is split into clauses at top-level ``,``, ``;`` and `` and ``.  In each
  clause every statement of the forms below is tied to *one* named certificate (the same one
  for the whole clause, so "DD C^0 (l = 1), S_L C^2" binds each clause to its own file), and
  after removing them no digit may remain (an untied number is "more than the certificate").
* The ``statement`` cell (the paper's claim) binds the subject: ``S_k`` needs a named ``clly:k``
  certificate, ``C^k`` one with gamma = k (its ``l`` is the paper's; ours is tied in ``ours``).

Statements tied in ``ours`` (``NUM``: an integer, ``p/q`` or a decimal; a decimal's unit ``u``
is its last printed digit, an integer or ``p/q`` is exact, ``u = 0``):

* ``C^k``: some named certificate proves C^gamma with gamma >= k (smoothness; a point inside;
  a range with a component);
* ``C^k not certified``: a named certificate with gamma = k proves nothing inside (a point
  outside, kind empty, or a range without components);
* ``l = k``: a named certificate with ell = k;
* a subject ``DD`` or ``S_L`` / ``S_k``: the certificate is a ``dd:*`` / ``clly:*`` (``clly:k``) scheme;
* ``N_k(...) = NUM`` or ``N_k = NUM``, optionally followed by ``< 1`` or ``>= 1`` (and a clause
  that is a bare NUM): a named certificate with ell = k (any ell for a bare NUM) whose exact norm
  is NUM (``u = 0``) or within ``u/2`` of it (rounded to nearest), and compares with 1 as stated;
* ``P = q`` (P = omega, w or t; q exact): a point certificate, inside, at t = q;
* ``A < P < B`` (``<=`` for a closed end), ``(A, B)``, ``(A, B]``, ``[A, B)``, ``[A, B]``: a
  component of a named range certificate contains the interval (each printed end is on the
  inside of the proved end: *truncated toward the inside*), and each printed end is within
  ``u`` of the true end (it is maximal to its digits): the true end is proved (an exact root,
  a degenerate end, or a bracket whose outer point is within ``u``), never a window cut;
* ``P_0 = d``: the interval ``(-d, d)`` lies in a component and ``d`` is within ``u`` of the
  nearer end (Theorem 2's omega_0, truncated toward the inside);
* ``not C^k for A < P < B`` (``<=`` for a closed end): a named ``two_sided`` certificate with
  gamma = k proves not-C^k on a piece containing the printed interval (a ``two_sided``
  certificate's proved C^k pieces count as components for the rules above).

Hölder rows (the statement says "Hölder"): ``ours`` is ``exactly E`` (a named ``holder``
certificate states the closed form E, which that kind re-derives; or E rational with a proved
lower bound >= E and upper bound <= E) or ``[A, B]``: A is a proved lower bound of alpha
truncated down (within one unit of it), B a proved upper bound truncated up; lower bounds come
from ``polytope``/``holder`` certificates or from a smoothness certificate's norm
(``alpha >= gamma + min(1, -log2(N_l)/l)``), upper bounds from ``spectral``/``holder``.
"""
from __future__ import annotations

import csv
import io
import json
import re
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

from . import names, parse, tpoly
from .core import FORMAT, load_file
from .result import CertificateFormatError, Reject

MAX_LEDGER_BYTES = 32 * 2 ** 20
NUM = r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?:/\d+)?"
PARAM = r"(?:omega|w|t)"
_CERT = re.compile(r"^certificates/[^#;]+\.json$")


# ---------------------------------------------------------------- numbers
def number(text: str) -> tuple[Fraction, Fraction]:
    """``(value, unit)``: a decimal's exact value and last-digit unit; an integer or p/q is exact (unit 0)."""
    if "/" in text or not re.search(r"[.eE]", text):
        return Fraction(text), Fraction(0)
    d = Decimal(text)
    return Fraction(d), Fraction(10) ** d.as_tuple().exponent


# ---------------------------------------------------------------- what a certificate says
@dataclass
class End:
    """A proved end of a component.  ``closed``: the end point itself is in the set."""

    kind: str           # 'bracket' | 'exact' | 'degenerate' | 'window'
    inner: Fraction     # the last proved point (bracket/window), or t0 (degenerate)
    outer: Fraction     # bracket: t_out; else = inner
    poly: list = field(default_factory=list)   # exact: defining polynomial
    iso: tuple = ()                            # exact: isolating interval


@dataclass
class Facts:
    path: str
    kind: str
    name: str
    gamma: int
    ell: int
    norm: Fraction | None = None
    inside: bool = False          # proves C^gamma somewhere
    t: Fraction | None = None     # point
    components: list = field(default_factory=list)  # [(lower End, upper End)]
    alpha_lo: Fraction | None = None   # Hölder: a proved lower bound of alpha (polytope / holder)
    alpha_hi: Fraction | None = None   # Hölder: a proved upper bound of alpha (spectral / holder)
    alpha_exact: str | None = None     # Hölder: the closed form a holder certificate states (re-derived by its kind)
    bound: Fraction | None = None      # smoothness: the proved N_l <= bound < 1 (when no exact norm is given)
    not_pieces: list = field(default_factory=list)  # two_sided: [(lo, hi, open_lo, open_hi)] proved not C^gamma


def _end(rec, which: str, edge: Fraction) -> End:
    typ = rec.get("type")
    if typ == "degenerate":
        t0 = parse.rational(rec["t0"], which + ".t0")
        return End("degenerate", t0, t0)
    t_in = parse.rational(rec["t_in"], which + ".t_in")
    t_out = parse.rational(rec["t_out"], which + ".t_out")
    if typ == "window" or rec.get("out_reason") == "window":
        return End("window", t_in, t_in)
    ex = rec.get("exact")
    if isinstance(ex, dict):
        poly = [Fraction(parse.rational(str(c), "defining_poly")) for c in ex["defining_poly"]]
        iso = tuple(parse.rlist(ex["isolating"], "isolating", 2))
        return End("exact", t_in, t_out, tpoly.trim(poly), iso)
    return End("bracket", t_in, t_out)


def facts_of(obj: dict, path: str) -> Facts:
    """What a certificate claims (read from its fields; ``--all`` re-proves them)."""
    kind = obj["kind"]
    rec = obj.get("family") or obj.get("scheme")
    given = parse.name(rec, "record")
    if "scheme" in obj:
        nm = names.identify_scheme(given, parse.laurent(rec, "scheme"))
    else:
        nm = names.identify_family(given, rec.get("param", "t"), parse.laurent(rec["a0"], "a0"), parse.laurent(rec["a1"], "a1"))
    if kind in ("holder", "polytope", "spectral"):
        lo = obj["lower"] if kind == "holder" else (obj if kind == "polytope" else None)
        hi = obj["upper"] if kind == "holder" else (obj if kind == "spectral" else None)
        g = parse.integer((lo or hi)["gamma"], "gamma")
        f = Facts(path, kind, nm or "", g, 0)
        f.alpha_lo = parse.rational(lo["lower"], "lower") if lo is not None else None
        f.alpha_hi = parse.rational(hi["upper"], "upper") if hi is not None else None
        f.alpha_exact = obj.get("exact") if kind == "holder" and isinstance(obj.get("exact"), str) else None
        return f
    f = Facts(path, kind, nm or "", parse.integer(obj["gamma"], "gamma"), parse.integer(obj["ell"], "ell"))
    if kind == "two_sided":  # proved C^gamma pieces (components) and proved not-C^gamma pieces
        for c in obj["c_gamma"]:
            a, b = parse.rlist(c["interval"], "c_gamma.interval", 2)
            oa, ob = c["open"]
            f.components.append((End("degenerate", a, a) if oa else End("bracket", a, a),
                                 End("degenerate", b, b) if ob else End("bracket", b, b)))
        for sd in obj.get("sides", []):
            nec = sd.get("necessary") if isinstance(sd, dict) else None
            if isinstance(nec, dict) and "interval" in nec:
                a, b = parse.rlist(nec["interval"], "necessary.interval", 2)
                oa, ob = nec.get("open", [False, False])
                f.not_pieces.append((a, b, bool(oa), bool(ob)))
        f.inside = bool(f.components)
        return f
    if kind in ("norm", "smoothness"):
        if "norm" in obj:
            f.norm = parse.rational(obj["norm"], "norm")
        bound = parse.rational(obj["bound"], "bound") if "bound" in obj else None
        f.bound = bound
        f.inside = kind == "smoothness" and ((f.norm is not None and f.norm < 1) or (bound is not None and bound < 1))
    elif kind == "point":
        f.t = parse.rational(obj["t"], "t")
        f.norm = parse.rational(obj["norm"], "norm")
        f.inside = f.norm < 1 and obj.get("inside", True) is not False
    elif kind == "range":
        for c in obj["components"]:
            cov = c["cover"]
            lo = _end(c["lower"], "lower", parse.rational(cov[0][0], "cover"))
            hi = _end(c["upper"], "upper", parse.rational(cov[-1][1], "cover"))
            f.components.append((lo, hi))
        f.inside = bool(f.components)
    return f


# ---------------------------------------------------------------- interval rule
def _cmp_root(e: End, a: Fraction) -> int:
    """sign(root - a) for an exact end (Sturm on the isolating interval)."""
    lo, hi = e.iso
    if a < lo:
        return 1
    if a > hi:
        return -1
    if tpoly.evaluate(e.poly, a) == 0:
        return 0
    return -1 if tpoly.count_roots(e.poly, lo, a) == 1 else 1


def _end_rule(e: End, a: Fraction, u: Fraction, closed: bool, side: int) -> tuple[bool, bool]:
    """``(inside, maximal)`` for the printed end ``a`` (unit u) of side -1 (lower) / +1 (upper).

    inside: every point the row claims (``a`` itself if ``closed``) is in the proved set;
    maximal: the true end is within ``u`` of ``a`` (``u = 0``: equal), and is not a window cut."""
    s = -side  # +1 for a lower end: the set lies above it
    if e.kind == "window":
        return s * (a - e.inner) >= 0, False
    if e.kind == "bracket":  # the set is closed at t_in; the true end lies between t_out and t_in
        return s * (a - e.inner) >= 0, u > 0 and s * (e.outer - (a - s * u)) > 0
    if e.kind == "degenerate":  # open at t0 exactly
        d = s * (a - e.inner)
        return (d > 0 if closed else d >= 0), (d < u if u > 0 else d == 0)
    c = _cmp_root(e, a) * s  # exact root r, the set is open at r; c = sign of s (r - a)
    return (c < 0 if closed else c <= 0), (_cmp_root(e, a - s * u) * s > 0 if u > 0 else c == 0)


def _why(ok_in: bool, ok_max: bool, e: End) -> str | None:
    if not ok_in:
        return "the printed end is outside the proved set (it must be truncated toward the inside)"
    if not ok_max:
        return ("the end is a cut by the certificate's window, not a maximal end" if e.kind == "window"
                else "the printed end is not within one unit of its last digit of the proved end")
    return None


def _tie_interval(f: Facts, a, b, ca: bool, cb: bool) -> str | None:
    if f.kind not in ("range", "two_sided") or not f.components:
        return f"{f.path} is not a range certificate with a component"
    (av, au), (bv, bu) = a, b
    why = "no component"
    for lo, hi in f.components:
        w1 = _why(*_end_rule(lo, av, au, ca, -1), lo)
        w2 = _why(*_end_rule(hi, bv, bu, cb, +1), hi)
        if w1 is None and w2 is None:
            return None
        why = f"lower: {w1}" if w1 else f"upper: {w2}"
    return f"{f.path}: {why}"


def _tie_half_width(f: Facts, d) -> str | None:
    """``P_0 = d``: ``(-d, d)`` in a component, ``d`` within one unit of the nearer end."""
    dv, du = d
    if f.kind != "range":
        return f"{f.path} is not a range certificate"
    for lo, hi in f.components:
        in1, max1 = _end_rule(lo, -dv, du, False, -1)
        in2, max2 = _end_rule(hi, dv, du, False, +1)
        if in1 and in2:
            return None if (max1 or max2) else f"{f.path}: {dv} is not within one unit of the nearer end"
    return f"{f.path}: (-{dv}, {dv}) is not inside a component"


# ---------------------------------------------------------------- the grammar of `ours`
_TOKENS = [  # (name, regex); tried in this order, each match removed from the clause
    ("notinterval", re.compile(rf"not C\^(?P<k>\d+) for (?P<a>{NUM})\s*(?P<la><=?)\s*{PARAM}\s*(?P<lb><=?)\s*(?P<b>{NUM})")),
    ("interval", re.compile(rf"(?P<a>{NUM})\s*(?P<la><=?)\s*{PARAM}\s*(?P<lb><=?)\s*(?P<b>{NUM})")),
    ("bracket", re.compile(rf"(?P<l>[(\[])\s*(?P<a>{NUM})\s*,\s*(?P<b>{NUM})\s*(?P<r>[)\]])")),
    ("half", re.compile(rf"{PARAM}_0\s*=\s*(?P<d>{NUM})")),
    ("norm", re.compile(rf"N_(?P<l>\d+)(?:\((?:[^()]|\([^()]*\))*\))?\s*=\s*(?P<v>{NUM})(?:\s*(?P<cmp><|>=)\s*1(?![.\d/]))?")),
    ("point", re.compile(rf"\b{PARAM}\s*=\s*(?P<q>-?\d+(?:/\d+)?)(?![.\d])")),
    ("notcert", re.compile(r"C\^(?P<k>\d+)\s+not certified")),
    ("smooth", re.compile(r"(?<!not )C\^(?P<k>\d+)")),
    ("ell", re.compile(r"\bl\s*=\s*(?P<l>\d+)")),
    ("subject", re.compile(r"\b(?P<s>DD|S_(?P<k>L|\d+))(?![\w^])")),
]


def _clauses(text: str) -> list[str]:
    out, depth, cur, i = [], 0, "", 0
    while i < len(text):
        ch = text[i]
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        if depth == 0 and (text.startswith(", ", i) or text.startswith("; ", i) or text.startswith(" and ", i)):
            out.append(cur)
            cur = ""
            i += 5 if text.startswith(" and ", i) else 2
            continue
        cur += ch
        i += 1
    out.append(cur)
    return [c.strip() for c in out if c.strip()]


def _tie_token(f: Facts, name: str, m) -> str | None:
    g = m.groupdict()
    if name == "smooth":
        return None if f.inside and f.gamma >= int(g["k"]) else f"{f.path} does not prove C^{g['k']}"
    if name == "notcert":
        return None if f.gamma == int(g["k"]) and not f.inside else f"{f.path} is not a C^{g['k']} certificate proving nothing inside"
    if name == "subject":  # the clause's subject names the certificate's scheme
        if g["s"] == "DD":
            return None if f.name.startswith("dd:") else f"{f.path} is not a DD scheme"
        want = "clly:" + ("" if g["k"] == "L" else g["k"])
        return None if (f.name.startswith(want) if g["k"] == "L" else f.name == want) else f"{f.path} is not {g['s']}"
    if name == "ell":
        return None if f.ell == int(g["l"]) else f"{f.path} has l = {f.ell}"
    if name in ("norm", "bare"):
        if name == "norm" and f.ell != int(g["l"]):
            return f"{f.path} has l = {f.ell}, not {g['l']}"
        if f.norm is None:
            return f"{f.path} states no exact norm"
        v, u = number(g["v"])
        if abs(v - f.norm) > u / 2:
            return f"{f.path}: the norm is {f.norm}, not {g['v']} (rounded to nearest)"
        if g.get("cmp") and (f.norm < 1) != (g["cmp"] == "<"):
            return f"{f.path}: the norm {f.norm} is not {g['cmp']} 1"
        return None
    if name == "point":
        return None if f.kind == "point" and f.inside and f.t == Fraction(g["q"]) else f"{f.path} is not a point certificate inside at {g['q']}"
    if name == "notinterval":  # the printed interval (with its open/closed ends) lies in a proved not-C^k piece
        if f.kind != "two_sided" or f.gamma != int(g["k"]):
            return f"{f.path} is not a two-sided C^{g['k']} certificate"
        (a, _ua), (b, _ub) = number(g["a"]), number(g["b"])
        ca, cb = g["la"] == "<=", g["lb"] == "<="
        for lo, hi, olo, ohi in f.not_pieces:
            if (lo < a or (lo == a and (not olo or not ca))) and (b < hi or (b == hi and (not ohi or not cb))):
                return None
        return f"{f.path}: [{a}, {b}] is not inside a proved not-C^{g['k']} piece"
    if name == "interval":
        return _tie_interval(f, number(g["a"]), number(g["b"]), g["la"] == "<=", g["lb"] == "<=")
    if name == "bracket":
        return _tie_interval(f, number(g["a"]), number(g["b"]), g["l"] == "[", g["r"] == "]")
    if name == "half":
        return _tie_half_width(f, number(g["d"]))
    raise AssertionError(name)


def tie_clause(clause: str, certs: list[Facts]) -> str | None:
    """None if every statement of the clause is tied to one named certificate and no number is left."""
    found = []
    rest = clause
    if re.fullmatch(NUM, clause):
        found.append(("bare", re.fullmatch(rf"(?P<v>{NUM})", clause)))
        rest = ""
    for name, rx in _TOKENS:
        while True:
            m = rx.search(rest)
            if not m:
                break
            found.append((name, m))
            rest = rest[:m.start()] + " " + rest[m.end():]
    if re.search(r"\d", rest):
        return f"{clause!r}: a number not tied to any certificate (the rule ties only C^k, l = k, N_k = v, ends, points)"
    if not found:
        return None
    whys = []
    for f in certs:
        bad = [w for w in (_tie_token(f, n, m) for n, m in found) if w]
        if not bad:
            return None
        whys.append(bad[0])
    return f"{clause!r}: " + "; ".join(whys)


# ---------------------------------------------------------------- Hölder rows
def _norm_lower_ge(f: Facts, x: Fraction) -> bool:
    """Is ``x <= gamma + min(1, -log2(N_l)/l)``, the norm lower bound of alpha a smoothness
    certificate implies (Rioul 1992 / Dyn-Levin 2002 §4)?  Exact integer comparisons where the
    exponent is short; otherwise ``decimal``'s correctly rounded ``ln`` with its half-unit error
    accounted for (no float)."""
    from decimal import localcontext

    N = f.norm if f.norm is not None else f.bound
    if N is None or f.ell < 1 or not f.inside:
        return False
    if x <= f.gamma:
        return True
    y = x - f.gamma
    if y > 1:
        return False
    if y.denominator <= 64:  # 2^(p l) N^q <= 1, exactly
        p, q = y.numerator, y.denominator
        return (N.numerator ** q) << (p * f.ell) <= N.denominator ** q
    for prec in (40, 80, 160):  # y l ln 2 + ln N <= 0, each ln within half a unit of its last digit
        with localcontext() as ctx:
            ctx.prec = prec
            lhs = Decimal(y.numerator) / Decimal(y.denominator) * f.ell * Decimal(2).ln() + (
                Decimal(N.numerator).ln() - Decimal(N.denominator).ln())
            eps = Decimal(10) ** (lhs.adjusted() - prec + 3) + Decimal(10) ** (-prec + 6)
            if lhs + eps <= 0:
                return True
            if lhs - eps > 0:
                return False
    return False


def _lower_facts(certs):
    return [f for f in certs if f.alpha_lo is not None or (f.kind == "smoothness" and (f.norm is not None or f.bound is not None))]


def _is_below(f: Facts, x: Fraction) -> bool:
    """``x <=`` the lower bound that certificate f proves."""
    return (x <= f.alpha_lo) if f.alpha_lo is not None else _norm_lower_ge(f, x)


def tie_holder_clause(clause: str, certs: list[Facts]) -> str | None:
    """A Hölder row's ``ours``: ``exactly E`` (a holder certificate stating the closed form E, which its
    kind re-derives; or a rational E proved from both sides) or ``[A, B]`` (``A <= alpha <= B`` proved,
    A within one unit below a proved lower bound, B within one unit above a proved upper bound: the
    printed decimals are the bounds truncated toward the outside)."""
    c = clause.strip()
    m = re.fullmatch(r"exactly\s+(?P<e>.+)", c)
    if m:
        e = " ".join(m.group("e").split())
        if any(f.alpha_exact is not None and " ".join(f.alpha_exact.split()) == e for f in certs):
            return None
        if re.fullmatch(r"-?\d+(?:/\d+)?", e):
            v = Fraction(e)
            if any(_is_below(f, v) for f in _lower_facts(certs)) and any(f.alpha_hi is not None and f.alpha_hi <= v for f in certs):
                return None
        return f"{clause!r}: no named certificate proves alpha = {e}"
    m = re.fullmatch(rf"\[\s*(?P<a>{NUM})\s*,\s*(?P<b>{NUM})\s*\]", c)
    if m:
        (a, ua), (b, ub) = number(m.group("a")), number(m.group("b"))
        lo_ok = any(_is_below(f, a) and not _is_below(f, a + ua) if ua else _is_below(f, a) for f in _lower_facts(certs))
        hi_ok = any(f.alpha_hi is not None and f.alpha_hi <= b and (ub == 0 or f.alpha_hi > b - ub) for f in certs)
        if lo_ok and hi_ok:
            return None
        return f"{clause!r}: " + ("the lower end is not a proved lower bound truncated down" if not lo_ok
                                  else "the upper end is not a proved upper bound truncated up")
    if re.search(r"\d", c):
        return f"{clause!r}: a number not tied to any certificate (Hölder rows tie 'exactly E' and '[A, B]')"
    return None


def tie_statement(statement: str, certs: list[Facts]) -> str | None:
    for m in re.finditer(r"\bS_(\d+)\b", statement):
        if not any(f.name == f"clly:{m.group(1)}" for f in certs):
            return f"the statement names S_{m.group(1)}, no named certificate is clly:{m.group(1)}"
    for m in re.finditer(r"C\^(\d+)", statement):
        if not any(f.gamma == int(m.group(1)) for f in certs):
            return f"the statement is about C^{m.group(1)}, no named certificate has gamma = {m.group(1)}"
    return None


# ---------------------------------------------------------------- the ledger
@dataclass
class LedgerReport:
    path: Path
    rows: int = 0
    tied: int = 0
    untied: int = 0             # rows naming no certificate
    contents_only: int = 0      # tied to a certificate that was not re-proved in this run
    failures: list[str] = field(default_factory=list)
    unreadable: str = ""

    def line(self) -> str:
        if self.unreadable:
            return self.unreadable
        s = (f"{self.rows} rows: {self.tied} tied to their certificates, {self.untied} name no certificate (not tied), "
             f"{len(self.failures)} not tied")
        if self.contents_only:
            s += f" ({self.contents_only} tied to certificate contents only: re-prove them with --all)"
        return s

    def summary(self) -> dict:
        return {"path": str(self.path), "rows": self.rows, "tied": self.tied, "untied": self.untied,
                "contents_only": self.contents_only, "failures": list(self.failures), "unreadable": self.unreadable or None}


def _read_rows(path: Path, rep: LedgerReport):
    try:
        if not path.is_file():
            rep.unreadable = f"cannot read {path}: not a regular file"
            return None
        if path.stat().st_size > MAX_LEDGER_BYTES:
            rep.unreadable = f"{path}: larger than {MAX_LEDGER_BYTES} bytes"
            return None
        text = path.read_text("utf-8")
        rows = list(csv.DictReader(io.StringIO(text, newline="")))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        rep.unreadable = f"cannot read {path}: {type(e).__name__}: {e}"
        return None
    if rows and not {"claim_id", "statement", "ours", "certificate"} <= set(rows[0]):
        rep.unreadable = f"{path}: not a claims ledger (needs columns claim_id, statement, ours, certificate)"
        return None
    return rows


def check_ledger(path, reproved=None) -> LedgerReport:
    """Tie every row of the ledger at ``path`` (see the module docstring).

    ``reproved`` maps resolved certificate paths to the run's ``CheckResult`` (``--all``), or
    is None: then the rows are tied to the certificates' contents only."""
    path = Path(path)
    rep = LedgerReport(path)
    rows = _read_rows(path, rep)
    if rows is None:
        return rep
    root = path.parent
    cache: dict[str, Facts | str] = {}
    for i, row in enumerate(rows, 2):
        rep.rows += 1
        refs = [r.split("#")[0].strip() for r in (row.get("certificate") or "").split(";")]
        refs = [r for r in refs if _CERT.match(r)]
        if not refs:
            rep.untied += 1
            continue
        rid = f"row {i} ({row.get('claim_id', '?')})"
        certs, bad = [], None
        contents_only = False
        for r in refs:
            if r not in cache:
                cache[r] = _load_facts(root, r)
            f = cache[r]
            if isinstance(f, str):
                bad = f
                break
            if reproved is not None:
                res = reproved.get((root / r).resolve(), "absent")
                if res == "absent":
                    contents_only = True
                elif res is None or not res.ok:
                    bad = f"{r} is not re-proved in this run"
                    break
            certs.append(f)
        if bad is None:
            bad = tie_statement(row.get("statement") or "", certs)
        if bad is None:
            holder_row = "Hölder" in (row.get("statement") or "")
            for clause in _clauses(row.get("ours") or ""):
                bad = tie_holder_clause(clause, certs) if holder_row else tie_clause(clause, certs)
                if bad:
                    break
        if bad:
            rep.failures.append(f"{rid}: says more than its certificate: {bad}")
        else:
            rep.tied += 1
            rep.contents_only += contents_only or reproved is None
    return rep


def _load_facts(root: Path, rel: str):
    p = root / rel
    try:
        obj = load_file(p)
        if obj.get("format") != FORMAT:
            return f"{rel} is not a certificate (format {obj.get('format')!r})"
        return facts_of(obj, rel)
    except CertificateFormatError as e:
        return f"{rel}: {e}"
    except Reject as e:
        return f"{rel}: {e}"
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as e:
        return f"{rel}: malformed certificate ({type(e).__name__}: {e})"
