"""The float search of the invariant polytope algorithm (Guglielmi–Protasov 2013, §3): a speed-up, never the proof.

Start from the leading eigenvectors of the candidate products; for every vertex ``v`` and
letter ``e`` decide whether ``y = T_e v / rho`` is inside ``absconv(V)`` (its gauge is
``<= 1 + ACCEPT``): if not, ``y`` becomes a vertex.  Breadth first, in a fixed order and in
batches of :data:`BATCH` vertices (the images of a batch are decided together, against the
vertices present when the batch starts), so the search is deterministic.  Everything here is an
ESTIMATE: :mod:`.polytope` re-proves every inclusion that it certifies in exact rationals, and
turns an image whose exact proof fails into a vertex (:meth:`Search.force`), after which the
search goes on from there.  (An image wrongly called outside only costs a vertex.)

How an image is decided, cheapest first (each a speed-up only):

1. *Facets.*  Every LP gives a dual vector ``pi``; kept with ``F_max = max_k |pi.v_k|`` over
   all vertices (updated when a vertex is added), ``pi.y / F_max`` is a lower bound of the gauge:
   above ``1 + ACCEPT`` means outside, with no LP.
2. *Stored bases.*  The final basis ``B`` of each LP gives ``y = B (B^-1 y)``, so
   ``||B^-1 y||_1`` is an upper bound of the gauge; the bases of the :data:`TOP_BASES` facets that
   are largest on ``y`` are tried: ``<= 1 + ACCEPT`` means inside, with that representation as the
   witness.
3. Otherwise the batched revised simplex (:mod:`.lp`), each LP warm-started from the best of those
   bases, stopping as soon as the answer is decided.

*Symmetry* (``mirror=True``; the caller checks ``T_1 = J T_0 J`` exactly, ``J`` the reversal).
Every vertex is added with its mirror ``J v`` (so ``J P = P``), and only ``T_0`` images are
decided: ``T_1 v = J T_0 (J v)``, so the witness of ``(v, 1)`` is the mirror of the witness of
``(J v, 0)``.  This halves the LPs.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from . import lp

ACCEPT = 1e-9  # float gauge <= 1 + ACCEPT counts as inside (re-proved exactly)
GROWTH = 1e6  # a vertex this large: a product grows faster than rho
TOP_BASES = 4  # stored bases tried on an image before an LP
BATCH = 32  # vertices whose images are decided together (more: fewer interpreter rounds, more redundant vertices)
WHITEN_GROWTH = 2  # re-whiten the working coordinates when the vertex count has grown by this factor


class Search:
    """Resumable float GP search (module docstring).  ``parents[j]`` is ``("start", s)``, ``(i, e)`` (the image
    ``T_e v_i / rho``) or ``("mirror", j0)`` (``J v_j0``); ``wit[(i, e)]`` is ``("vertex", j)`` or
    ``("comb", basis, c)`` (``y ~ sum_t c_t v_(basis_t)``).  ``mirror_of[j]`` is the index of ``J v_j``."""

    def __init__(self, Tf: list, rho: float, max_vertices: int, mirror: bool = False):
        self.Tf0 = [np.array(T, dtype=float) for T in Tf]  # the original coordinates
        self.Tf = [np.ascontiguousarray(T) for T in self.Tf0]  # the working coordinates (see _whiten)
        self.rho = float(rho)
        self.d = d = Tf[0].shape[0]
        self.max_vertices = max_vertices
        self.mirror = mirror
        self.letters = (0,) if mirror else tuple(range(len(Tf)))
        self._Vt = np.zeros((64, d))
        self.m = 0
        self.parents: list = []
        self.mirror_of: list = []
        self.wit: dict = {}
        self.next = 0  # BFS position
        self.reason: Optional[str] = None
        self.start_basis: Optional[list] = None
        # facet store (parallel arrays, nf used)
        self.nf = 0
        self._F = np.zeros((64, d))
        self._Fmax = np.zeros(64)
        self._Fbasis = np.zeros((64, d), dtype=np.int64)
        self._Fbinv = np.zeros((64, d, d))
        self._fkeys: set = set()
        self.stats = {"lp": 0, "pivots": 0, "facet_out": 0, "basis_in": 0, "lp_failed": 0}
        self.M = np.eye(d)  # working = M @ original
        self.Minv = np.eye(d)
        self._next_whiten = 2 * d

    # ------------------------------------------------------------------ storage
    @property
    def V(self) -> np.ndarray:
        """The float vertices as rows (``m x d``)."""
        return self._Vt[:self.m]

    def original(self) -> np.ndarray:
        """The float vertices in the original coordinates (rows)."""
        return self.V @ self.Minv.T

    def _push(self, y: np.ndarray, parent) -> int:
        if self.m == len(self._Vt):
            self._Vt = np.vstack([self._Vt, np.zeros_like(self._Vt)])
        j = self.m
        self._Vt[j] = y
        self.m += 1
        self.parents.append(parent)
        self.mirror_of.append(j)
        if self.nf:
            np.maximum(self._Fmax[:self.nf], np.abs(self._F[:self.nf] @ y), out=self._Fmax[:self.nf])
        return j

    def add_vertex(self, y: np.ndarray, parent) -> int:
        """Add ``y`` (and its mirror in mirror mode); returns the index of ``y``.  Sets ``reason`` on growth/budget."""
        j = self._push(y, parent)
        if self.mirror:
            k = self._push(y[::-1].copy(), ("mirror", j))
            self.mirror_of[j], self.mirror_of[k] = k, j
        if float(np.abs(self.Minv @ y).max()) > GROWTH:
            self.reason = "candidate not dominant"
        elif self.m > self.max_vertices:
            self.reason = "budget"
        if self.start_basis is None and self.m >= self.d:
            b = lp.independent_rows(self.V)
            self.start_basis = b if len(b) == self.d else None
        return j

    def _add_facets(self, results: list) -> None:
        """Store the dual vectors and bases of finished LPs (with their mirrors), without duplicates."""
        new = []
        for res in results:
            cands = [(res.pi, list(res.basis), res.Binv)]
            if self.mirror:
                cands.append((res.pi[::-1].copy(), [self.mirror_of[j] for j in res.basis], res.Binv[:, ::-1].copy()))
            for pi, basis, Binv in cands:
                key = tuple(sorted(basis))
                if key in self._fkeys:
                    continue
                self._fkeys.add(key)
                new.append((pi, basis, Binv))
        if not new:
            return
        while self.nf + len(new) > len(self._F):
            self._F = np.vstack([self._F, np.zeros_like(self._F)])
            self._Fmax = np.concatenate([self._Fmax, np.zeros_like(self._Fmax)])
            self._Fbasis = np.vstack([self._Fbasis, np.zeros_like(self._Fbasis)])
            self._Fbinv = np.concatenate([self._Fbinv, np.zeros_like(self._Fbinv)])
        a, b = self.nf, self.nf + len(new)
        self._F[a:b] = np.array([t[0] for t in new])
        self._Fbasis[a:b] = np.array([t[1] for t in new])
        self._Fbinv[a:b] = np.array([t[2] for t in new])
        self._Fmax[a:b] = np.maximum(np.abs(self.V @ self._F[a:b].T).max(axis=0), 1e-300)
        self.nf = b

    # ------------------------------------------------------------------ deciding images
    def decide(self, Y: np.ndarray) -> list:
        """One decision per row of ``Y``: ``("in", basis, c)`` or ``("out",)`` (floats; module docstring)."""
        n = len(Y)
        if self.start_basis is None or n == 0:
            return [("out",)] * n
        thr = 1 + ACCEPT
        out: list = [None] * n
        starts: list = [list(self.start_basis)] * n
        nf = self.nf
        if nf:
            vals = (Y @ self._F[:nf].T) / self._Fmax[:nf]  # (n, nf) lower bounds of the gauge
            lbmax = vals.max(axis=1)
            k = min(TOP_BASES, nf)
            top = np.argpartition(-vals, k - 1, axis=1)[:, :k] if nf > k else np.tile(np.arange(nf), (n, 1))
            top = np.sort(top, axis=1)
            C = np.einsum("btij,bj->bti", self._Fbinv[top], Y)  # (n, k, d): representations on the stored bases
            ub = np.abs(C).sum(axis=2)
            best = ub.argmin(axis=1)
            for b in range(n):
                if lbmax[b] > thr:
                    out[b] = ("out",)
                    self.stats["facet_out"] += 1
                elif ub[b, best[b]] <= thr:
                    t = top[b, best[b]]
                    out[b] = ("in", [int(q) for q in self._Fbasis[t]], C[b, best[b]])
                    self.stats["basis_in"] += 1
                else:
                    starts[b] = [int(q) for q in self._Fbasis[top[b, best[b]]]]
        todo = [b for b in range(n) if out[b] is None]
        if todo:
            results = lp.solve_batch(self.V, Y[todo], [starts[b] for b in todo], threshold=thr)
            self.stats["lp"] += len(todo)
            done = []
            for b, res in zip(todo, results):
                if res is None:
                    self.stats["lp_failed"] += 1
                    out[b] = ("out",)
                    continue
                self.stats["pivots"] += res.pivots
                done.append(res)
                if res.decided == "in" or (res.decided is None and res.value <= thr):
                    out[b] = ("in", list(res.basis), res.c)
                else:
                    out[b] = ("out",)
            self._add_facets(done)
        return out

    # ------------------------------------------------------------------ the loop
    def image(self, i: int, e: int) -> np.ndarray:
        return self.Tf[e] @ self._Vt[i] / self.rho

    def _whiten(self) -> None:
        """Change the working coordinates so that the vertex set is round (a speed-up only: the gauge, the
        witnesses' coefficients and every decision are invariant under a linear change of coordinates).

        The polytope of these families is very flat (singular values of the vertex matrix spread over
        seven orders for DFH n = 10), which makes the LP bases ill-conditioned.  ``W = (V^T V)^(-1/2)``
        (symmetric; it commutes with ``J`` when ``V`` is ``J``-closed, so the mirror stays the reversal)."""
        C = self.V.T @ self.V
        w, U = np.linalg.eigh(C)
        if w.min() <= w.max() * 1e-24:
            return
        W = (U / np.sqrt(w)) @ U.T
        if self.mirror:
            W = (W + W[::-1, ::-1]) / 2
        Winv = np.linalg.inv(W)
        self._Vt[:self.m] = self._Vt[:self.m] @ W.T
        self.M = W @ self.M
        self.Minv = self.Minv @ Winv
        self.Tf = [np.ascontiguousarray(self.M @ T @ self.Minv) for T in self.Tf0]
        nf = self.nf
        if nf:
            self._F[:nf] = self._F[:nf] @ Winv  # pi' = W^-T pi: rows pi^T W^-1
            self._Fbinv[:nf] = self._Fbinv[:nf] @ Winv  # c = B^-1 y = (B^-1 W^-1) y'
        self.stats["whiten"] = self.stats.get("whiten", 0) + 1

    def run(self) -> Optional[str]:
        """Process the vertices not yet processed; returns None (closed) or the reason it stopped."""
        while self.next < self.m and self.reason is None:
            if self.m >= self._next_whiten:
                self._whiten()
                self._next_whiten = WHITEN_GROWTH * self.m
            hi = min(self.m, self.next + BATCH)
            pairs = [(i, e) for i in range(self.next, hi) for e in self.letters if (i, e) not in self.wit]
            if pairs:
                Y = np.array([self.image(i, e) for i, e in pairs])
                for (i, e), y, dec in zip(pairs, Y, self.decide(Y)):
                    if dec[0] == "in":
                        self.wit[(i, e)] = ("comb", dec[1], dec[2])
                    else:
                        j = self.add_vertex(y, (i, e))
                        self.wit[(i, e)] = ("vertex", j)
                        if self.reason is not None:
                            return self.reason
            self.next = hi
        return self.reason

    def force(self, i: int, e: int) -> int:
        """Make the image ``T_e v_i / rho`` a vertex (its exact proof failed); the search must then :meth:`run` again."""
        j = self.add_vertex(self.image(i, e), (i, e))
        self.wit[(i, e)] = ("vertex", j)
        return j

    def add_start(self, v: np.ndarray, s: int) -> None:
        """A start vector (original coordinates): added unless it is already inside (then it is not needed)."""
        v = self.M @ v
        if self.m and self.decide(v[None, :])[0][0] == "in":
            return
        if self.m and np.min(np.minimum(np.abs(self.V - v).max(axis=1), np.abs(self.V + v).max(axis=1))) < 1e-14:
            return
        self.add_vertex(v, ("start", s))
