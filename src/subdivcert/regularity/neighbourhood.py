"""Polytope neighbourhoods: an invariant polytope at one parameter ``t0`` proves C^gamma on a whole interval around it.

*The theorem.*  For ``a_t = a0 + t a1`` with ``(1+z)^(gamma+1) | a_t`` for every ``t``, the transition
matrices of ``b_gamma(t) = b0 + t b1`` (window of ``[0, 1]`` of the support of ``b_gamma(t0)``, which must
contain the support of ``b1``) are affine: ``T_e(t) = T_e(t0) + (t - t0) T_e(b1)``.  Let ``P = absconv(V)``
be an invariant polytope at ``t0`` with ``||T_e(t0)||_P <= rho`` (a ``polytope`` certificate, :mod:`.polytope`,
for the scheme ``a_t0`` with ``k = gamma + 1``), and let ``M >= ||T_e(b1) v_i||_P`` for every vertex and
letter (*derivative witnesses* ``T_e(b1) v_i = sum_j c_j v_j + r`` with ``sum |c_j| + K ||r||_1 <= M``, the
same residual bound as the polytope's witnesses).  The gauge's operator norm is a maximum over the
vertices, so for ``|t - t0| <= delta``:

    ``||T_e(t)||_P <= rho + delta M``,  hence  ``JSR{T_e(t)} <= rho + delta M``,

and ``rho + delta M < 1`` gives C^gamma at every such ``t`` (:data:`.polytope.THEOREM_LOWER` with
``m = 0``).  (A support bound larger than the support of ``b_gamma(t)`` is allowed: the window identity
only needs the coefficients outside it to vanish.)

*The chain* (:func:`extend`).  From a proved end ``f`` of the ``N_l`` cover towards the necessary end
``t*``: a polytope at ``t0`` beyond ``f``, with ``rho`` a rational a quarter of the way from the float
radius estimate to 1, covers ``[t0 - delta, t0 + delta]``; it is kept when it reaches back to ``f``, and
the next one starts from ``t0 + delta``.  Near ``t*`` the slack ``1 - JSR`` shrinks linearly, so the
steps shrink geometrically.  A deterministic budget counts the polytopes tried.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

import flint
import numpy as np

from ..certificates import fmt_rational
from ..laurent import to_fmpq, to_fraction
from ..schemes import Family
from . import lp
from .polytope import PolytopeCertificate, _col, _inv_norm1, _short, _witness_value, find_polytope, reduced_system
from .spectral import search_words
from .transitions import transitions_on

MAX_VERTICES = 1200  # per polytope of the chain (CLLY S_8, C^1 needs 518 near its end)
MAX_STEPS = 400  # polytopes tried per chain
MAX_WORD = 6  # candidate words of a chain's polytopes (a speed-up: a wrong candidate costs vertices, never soundness)


@dataclass
class Neighbourhood:
    """``JSR{T_e(t)} <= rho + |t - t0| M < 1`` for ``|t - t0| <= delta``: C^gamma there."""

    t0: Fraction
    delta: Fraction
    M: Fraction
    cert: PolytopeCertificate
    derivative: tuple  # ((i, e, ((j, c), ...)), ...)

    @property
    def lo(self) -> Fraction:
        return self.t0 - self.delta

    @property
    def hi(self) -> Fraction:
        return self.t0 + self.delta

    def record(self) -> dict:
        body = {k: v for k, v in self.cert.record().items() if k not in ("format", "kind", "claim", "hypotheses")}
        return {"t0": fmt_rational(self.t0), "delta": fmt_rational(self.delta), "bound": fmt_rational(self.M), "polytope": body,
                "derivative_witnesses": [{"v": i, "e": e, "c": [[j, fmt_rational(c)] for j, c in cs]} for i, e, cs in self.derivative]}


def _short_rational(x: float, bits: int = 48) -> Fraction:
    return Fraction(round(x * 2 ** bits), 2 ** bits)


def neighbourhood(family: Family, gamma: int, t0: Fraction, max_vertices: int = MAX_VERTICES) -> Optional[Neighbourhood]:
    """The polytope neighbourhood at ``t0`` (module docstring), or None (polytope not closed, ``rho >= 1``, or the
    support of ``b_gamma(t0)`` does not hold that of ``b1``)."""
    b0, b1 = family.difference(gamma)
    s = family.at(t0)
    bt = s.difference(gamma)
    if bt.is_zero() or (not b1.is_zero() and not (bt.support[0] <= b1.support[0] and b1.support[1] <= bt.support[1])):
        return None
    k = gamma + 1
    rs = reduced_system(s, k)
    if rs.dim == 0:
        return None
    est = search_words(rs.T, MAX_WORD, top=1)
    if not est or not 0 < est[0][0] < 1:
        return None
    r0 = est[0][0]
    relax = (1 / r0 - 1) / 4
    res = find_polytope(s, k=k, max_vertices=max_vertices, relax=relax, max_word=MAX_WORD)
    if res.status != "closed" or not res.certificate.rho < 1:
        return None
    cert = res.certificate
    V = [_col(v) for v in cert.vertices]
    K = _inv_norm1([V[j] for j in cert.basis])
    T1 = transitions_on(b1, bt.support[0], bt.support[1], 1)
    Vf = np.array([[float(x) for x in v] for v in cert.vertices]).T
    Vt = np.ascontiguousarray(Vf.T)
    start = lp.independent_rows(Vt)
    one = flint.fmpq(1)
    pairs = [(i, e) for i in range(len(V)) for e in range(len(T1))]
    ys = [T1[e] * V[i] for i, e in pairs]
    Y = np.array([[float(x) for x in y.entries()] for y in ys])  # floats guide the witness search only
    found = lp.solve_batch(Vt, Y, [start] * len(pairs)) if len(start) == Vt.shape[1] else [None] * len(pairs)
    wits, M = [], flint.fmpq(0)
    for (i, e), y, res in zip(pairs, ys, found):
        cs = [] if res is None else [(j, _short(float(c), one)) for j, c in zip(res.basis, res.c) if c != 0]
        val = _witness_value(y, V, cs, K)[0]
        wits.append((i, e, tuple((j, to_fraction(c)) for j, c in cs)))
        M = max(M, val)
    Mq = to_fraction(M)
    rho = cert.rho
    if Mq == 0:
        return None
    delta = _short_rational(float((1 - rho) / Mq) * (1 - 2 ** -10), 60)
    while delta > 0 and not rho + delta * Mq < 1:
        delta /= 2
    if delta <= 0:
        return None
    return Neighbourhood(t0, delta, Mq, cert, tuple(wits))


def extend(family: Family, gamma: int, f: Fraction, target: Fraction, direction: int, stop: Fraction,
           max_steps: int = MAX_STEPS) -> tuple[list, Fraction, str]:
    """A chain of neighbourhoods from the proved point ``f`` towards ``target`` (``direction`` +-1) until it is
    within ``stop`` of ``target``; returns ``(neighbourhoods, new frontier, reason)`` (reason "ok" or "budget")."""
    out: list = []
    step = abs(target - f) / 8
    kappa = None  # delta / |target - t0| of the last kept neighbourhood (a speed-up: it only places the next t0)
    tried = 0
    while abs(target - f) > stop:
        if tried >= max_steps:
            return out, f, "budget"
        tried += 1
        room = abs(target - f)
        if kappa is not None:
            # delta(t) ~ kappa |target - t| (the slack 1 - JSR is about linear near target): the t0 whose
            # neighbourhood just reaches back to f, with a 10 % margin
            k = 0.9 * kappa
            step = min(step, Fraction(room) * Fraction(k) / (1 + Fraction(k)) / Fraction(9, 10))
            kappa = None
        step = min(step, room / 2)
        t0 = f + direction * _short_rational(float(step) * 0.9, 60)
        if direction * (t0 - f) <= 0 or direction * (target - t0) <= 0:
            return out, f, "step below the rational grid"
        nb = neighbourhood(family, gamma, t0)
        if nb is None:
            step = step / 4
            continue
        reach = nb.lo if direction > 0 else nb.hi
        if direction * (reach - f) > 0:  # does not reach back to f
            step = min(step / 2, nb.delta * Fraction(9, 10))
            continue
        out.append(nb)
        f = nb.hi if direction > 0 else nb.lo
        step = nb.delta * Fraction(3, 2)
        if abs(target - t0) > 0:
            kappa = float(nb.delta / abs(target - t0))
    return out, f, "ok"
