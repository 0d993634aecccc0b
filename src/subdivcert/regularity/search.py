"""The float search of the invariant polytope algorithm (Guglielmi–Protasov 2013, §3): a speed-up, never the proof.

Start from the leading eigenvectors of the candidate products; for every vertex ``v`` and
letter ``e`` decide whether ``y = T_e v / rho`` is inside ``absconv(V)`` (its gauge is
``<= 1 + ACCEPT``): if not, ``y`` becomes a vertex.  Breadth first, in a fixed order, so the
search is deterministic.  Everything here is an ESTIMATE: :mod:`.polytope` re-proves every
inclusion that it certifies in exact rationals, and turns an image whose exact proof fails into
a vertex (:meth:`Search.force`), after which the search goes on from there.

How an image is decided, cheapest first (each a speed-up only):

1. *Facets.*  Every LP solved gives a dual vector ``pi`` with ``|pi.v_k| <= 1`` on the vertices
   of that moment (a facet functional).  Kept with ``F_max = max_k |pi.v_k|`` over all vertices
   (updated when a vertex is added), ``pi.y / F_max`` is a lower bound of the gauge: above
   ``1 + ACCEPT`` means outside, with no LP.
2. *Stored bases.*  The optimal basis ``B`` of each LP gives ``y = B (B^-1 y)``, so
   ``||B^-1 y||_1`` is an upper bound of the gauge; the bases of the facets that are largest on
   ``y`` are tried: ``<= 1 + ACCEPT`` means inside, with that representation as the witness.
3. Otherwise the revised simplex (:mod:`.lp`), warm-started from the best of those bases.

*Symmetry* (``mirror=True``; the caller checks ``T_1 = J T_0 J`` exactly, ``J`` the reversal).
Every vertex is added with its mirror ``J v`` (so ``J P = P``), and only ``T_0`` images are
decided: ``T_1 v = J T_0 (J v)``, so the witness of ``(v, 1)`` is the mirror of the witness of
``(J v, 0)`` (:func:`mirror_witness`).  This halves the LPs.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from . import lp

ACCEPT = 1e-9  # float gauge <= 1 + ACCEPT counts as inside (re-proved exactly)
GROWTH = 1e6  # a vertex this large: a product grows faster than rho
TOP_BASES = 4  # stored bases tried on an image before an LP


class Search:
    """Resumable float GP search (module docstring).  ``parents[j]`` is ``("start", s)``, ``(i, e)`` (the image
    ``T_e v_i / rho``) or ``("mirror", j0)`` (``J v_j0``); ``wit[(i, e)]`` is ``("vertex", j)`` or
    ``("comb", basis, c)`` (``y ~ sum_t c_t v_(basis_t)``).  ``mirror_of[j]`` is the index of ``J v_j``."""

    def __init__(self, Tf: list, rho: float, max_vertices: int, mirror: bool = False):
        self.Tf = [np.ascontiguousarray(T) for T in Tf]
        self.rho = float(rho)
        self.d = Tf[0].shape[0]
        self.max_vertices = max_vertices
        self.mirror = mirror
        self.letters = (0,) if mirror else tuple(range(len(Tf)))
        self._Vt = np.zeros((64, self.d))
        self.m = 0
        self.parents: list = []
        self.mirror_of: list = []
        self.wit: dict = {}
        self.next = 0  # BFS position
        self.reason: Optional[str] = None
        self.start_basis: Optional[list] = None
        # facet store
        self._F = np.zeros((64, self.d))
        self._Fmax = np.zeros(64)
        self._Fbasis: list = []
        self._Fbinv: list = []
        self._fkeys: set = set()
        self.stats = {"lp": 0, "pivots": 0, "facet_out": 0, "basis_in": 0}

    # ------------------------------------------------------------------ storage
    @property
    def V(self) -> np.ndarray:
        """The float vertices as rows (``m x d``)."""
        return self._Vt[:self.m]

    def _push(self, y: np.ndarray, parent) -> int:
        if self.m == len(self._Vt):
            self._Vt = np.vstack([self._Vt, np.zeros_like(self._Vt)])
        j = self.m
        self._Vt[j] = y
        self.m += 1
        self.parents.append(parent)
        self.mirror_of.append(j)
        nf = len(self._Fbasis)
        if nf:
            np.maximum(self._Fmax[:nf], np.abs(self._F[:nf] @ y), out=self._Fmax[:nf])
        return j

    def add_vertex(self, y: np.ndarray, parent) -> int:
        """Add ``y`` (and its mirror in mirror mode); returns the index of ``y``.  Sets ``reason`` on growth/budget."""
        j = self._push(y, parent)
        if self.mirror:
            k = self._push(y[::-1].copy(), ("mirror", j))
            self.mirror_of[j], self.mirror_of[k] = k, j
        if float(np.abs(y).max()) > GROWTH:
            self.reason = "candidate not dominant"
        elif self.m > self.max_vertices:
            self.reason = "budget"
        if self.start_basis is None and self.m >= self.d:
            b = lp.independent_rows(self.V)
            self.start_basis = b if len(b) == self.d else None
        return j

    def _add_facet(self, res: lp.LPResult) -> None:
        key = tuple(sorted(res.basis))
        if key in self._fkeys:
            return
        pis = [(res.pi, list(res.basis), res.Binv)]
        if self.mirror:
            pis.append((res.pi[::-1].copy(), [self.mirror_of[j] for j in res.basis], res.Binv[:, ::-1].copy()))
        for pi, basis, Binv in pis:
            k = tuple(sorted(basis))
            if k in self._fkeys:
                continue
            self._fkeys.add(k)
            nf = len(self._Fbasis)
            if nf == len(self._F):
                self._F = np.vstack([self._F, np.zeros_like(self._F)])
                self._Fmax = np.concatenate([self._Fmax, np.zeros_like(self._Fmax)])
            self._F[nf] = pi
            self._Fmax[nf] = max(float(np.abs(self.V @ pi).max()), 1e-300)
            self._Fbasis.append(basis)
            self._Fbinv.append(Binv)

    # ------------------------------------------------------------------ deciding one image
    def decide(self, y: np.ndarray):
        """``("in", basis, c)`` or ``("out",)`` for the image ``y`` (floats; module docstring)."""
        if self.start_basis is None:
            return ("out",)
        nf = len(self._Fbasis)
        starts = []
        if nf:
            vals = (self._F[:nf] @ y) / self._Fmax[:nf]
            top = int(np.argmax(vals))
            if vals[top] > 1 + ACCEPT:
                self.stats["facet_out"] += 1
                return ("out",)
            k = min(TOP_BASES, nf)
            idx = np.argpartition(-vals, k - 1)[:k] if nf > k else np.arange(nf)
            idx = sorted(int(t) for t in idx)
            best = None
            for t in idx:
                c = self._Fbinv[t] @ y
                g = float(np.abs(c).sum())
                if best is None or g < best[0]:
                    best = (g, t, c)
            if best[0] <= 1 + ACCEPT:
                self.stats["basis_in"] += 1
                return ("in", list(self._Fbasis[best[1]]), best[2])
            starts.append(self._Fbasis[best[1]])
        starts.append(self.start_basis)
        res = None
        for b in starts:
            res = lp.solve_gauge(self.V, y, b, threshold=1 + ACCEPT)
            if res is not None:
                break
        self.stats["lp"] += 1
        if res is None:
            self.stats["lp_failed"] = self.stats.get("lp_failed", 0) + 1
            return ("out",)
        self.stats["pivots"] += res.pivots
        self._add_facet(res)
        if res.decided == "in" or (res.decided is None and res.value <= 1 + ACCEPT):
            return ("in", list(res.basis), res.c)
        return ("out",)

    # ------------------------------------------------------------------ the loop
    def image(self, i: int, e: int) -> np.ndarray:
        return self.Tf[e] @ self._Vt[i] / self.rho

    def run(self) -> Optional[str]:
        """Process the vertices not yet processed; returns None (closed) or the reason it stopped."""
        while self.next < self.m and self.reason is None:
            i = self.next
            for e in self.letters:
                if (i, e) in self.wit:
                    continue
                y = self.image(i, e)
                dec = self.decide(y)
                if dec[0] == "in":
                    self.wit[(i, e)] = ("comb", dec[1], dec[2])
                else:
                    j = self.add_vertex(y, (i, e))
                    self.wit[(i, e)] = ("vertex", j)
                    if self.reason is not None:
                        return self.reason
            self.next += 1
        return self.reason

    def force(self, i: int, e: int) -> int:
        """Make the image ``T_e v_i / rho`` a vertex (its exact proof failed); the search must then :meth:`run` again."""
        j = self.add_vertex(self.image(i, e), (i, e))
        self.wit[(i, e)] = ("vertex", j)
        return j

    def add_start(self, v: np.ndarray, s: int) -> None:
        """A start vector: added unless it is already inside (then it is not needed)."""
        if self.m and self.start_basis is not None and self.decide(v)[0] == "in":
            return
        if self.m and np.min(np.minimum(np.abs(self.V - v).max(axis=1), np.abs(self.V + v).max(axis=1))) < 1e-14:
            return
        self.add_vertex(v, ("start", s))


def mirror_witness(w, mirror_of: list):
    """The witness of ``(i, 1)`` from the witness ``w`` of ``(J i, 0)`` (module docstring): indices mapped by ``J``."""
    if w[0] == "vertex":
        return ("vertex", mirror_of[w[1]])
    return ("comb", [mirror_of[j] for j in w[1]], w[2])
