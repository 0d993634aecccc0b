"""Kind ``holder``: the Hölder exponent pinned from both sides (standard library only).

``{"lower": <polytope body>, "upper": <spectral body>}`` for the same scheme; both
are re-proved (:mod:`.polytope`, :mod:`.spectral`), then the two real numbers
behind them are compared exactly: ``alpha`` is exact when

* the upper bound is a boundary case ``alpha <= gamma + 1`` and the lower bound is the
  integer ``gamma + 1`` (``JSR_gamma <= 1/2``): ``alpha = gamma + 1``; or
* the eigenvalue is rational (``defining_poly`` linear) and
  ``rho^|w| == 2^((k-1-gamma)|w|) |lambda|``: ``alpha = gamma - log2|lambda|/|w|``
  (the lower bound ``k - 1 - log2 rho`` is the same real number).

Otherwise the certificate claims the bracket ``[lower, upper]`` only.
"""
from __future__ import annotations

from fractions import Fraction

from . import parse
from .polytope import check_polytope
from .result import CertificateFormatError, CheckResult, Reject
from .spectral import check_spectral


def check_holder(obj, out) -> None:
    lo_obj, up_obj = parse.field(obj, "lower"), parse.field(obj, "upper")
    if not isinstance(lo_obj, dict) or not isinstance(up_obj, dict):
        raise CertificateFormatError("lower/upper: expected objects (polytope and spectral bodies)")
    if parse.field(lo_obj, "scheme") != parse.field(obj, "scheme") or parse.field(up_obj, "scheme") != parse.field(obj, "scheme"):
        raise Reject("the lower and upper parts are not about this scheme")
    lo, up = CheckResult(False, ""), CheckResult(False, "")
    check_polytope(lo_obj, lo)
    check_spectral(up_obj, up)
    out.name = lo.name
    out.checked += ["lower: " + x for x in lo.checked] + ["upper: " + x for x in up.checked]
    lower = parse.rational(lo_obj["lower"], "lower.lower")
    upper = parse.rational(up_obj["upper"], "upper.upper")
    if lower > upper:
        raise Reject(f"lower {lower} > upper {upper}: a theorem's hypotheses must be wrong")
    k, rho = lo_obj["k"], parse.rational(lo_obj["rho"], "lower.rho")
    g, m = up_obj["gamma"], len(up_obj["word"])
    exact = None
    if "boundary" in up_obj:
        if lower == g + 1:
            exact = str(g + 1)
    else:
        q = parse.rlist(up_obj["eigenvalue"]["defining_poly"], "upper.eigenvalue.defining_poly")
        while q and q[-1] == 0:
            q.pop()
        if len(q) == 2:
            lam = abs(-q[0] / q[1])
            sigma = rho / 2 ** (k - 1 - g)
            if sigma ** m == lam and Fraction(1, 2) < sigma < 1:
                exact = f"{g} - log2({lam})" + (f"/{m}" if m > 1 else "")
    claimed = obj.get("exact")
    if claimed is not None and claimed != exact:
        raise Reject(f"claimed exact value {claimed!r} not proved (the checker derives {exact!r})")
    out.hypotheses[:] = list(dict.fromkeys(lo.hypotheses + up.hypotheses))
    out.claim = (f"{out.name}: alpha = {exact} exactly (lower {lower} <= alpha <= upper {upper})" if exact else
                 f"{out.name}: {lower} <= alpha <= {upper}")
