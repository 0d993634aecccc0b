"""Signed fixed-width fields packed into one Python integer (standard library only).

A *packing* ``(n, w)`` represents ``n`` signed integers ``g_0 .. g_{n-1}`` by the
single integer ``P = sum_i g_i X^i`` with ``X = 2^(8w)`` (``w`` bytes per field).
The identity is plain integer arithmetic, so sums, integer multiples and
products with another packed polynomial (Kronecker substitution) act on all
fields at once.  Reading the fields back is unique as long as every
``|g_i| < 2^(8w - 1)``: then ``P + H`` (``H`` = ``2^(8w-1)`` in every field) has
the digits ``g_i + 2^(8w-1)`` in ``[0, X)``.  *Proof.*  If
``sum d_i X^i = sum e_i X^i`` with ``|d_i - e_i| < X`` for all i, the lowest
non-zero difference would be divisible by ``X``.  ∎

Every operation below states that precondition (``|g_i| < 2^(8w-1)``, "in
range"); the callers guarantee it by an a-priori bound or by
:meth:`Packing.bounded`, which is itself exact under the precondition.  No
operation loops over fields in Python; only :meth:`Packing.fields` and
:meth:`Packing.fold` touch individual fields (the latter only ``M`` class sums).

The bit tricks (SWAR, "SIMD within a register"), each exact for in-range fields:

* ``floor(g_i / 2^s)`` in every field: ``((P + H) >> s) & F - (H >> s)`` with
  ``F`` the low ``8w - s`` bits of every field (the shift moves the low bits of
  field ``i+1`` into the top of field ``i``; the mask removes them, and
  ``floor((g + H) / 2^s) - H/2^s = floor(g / 2^s)``);
* ``|g_i|``: with ``B = P + H``, the fields with ``g_i < 0`` are those whose
  top bit is clear; ``m`` = all ones in those fields, ``o`` = one in their
  lowest bit; ``(B xor m) - H + o`` has digits ``g_i`` or ``H - (g_i + H) = -g_i``
  (all in ``[0, X)``, so no borrow crosses a field);
* ``all -2^h <= g_i < 2^h`` (so ``|g_i| <= 2^h``): ``(P + 2^h ones) & K == 0`` with ``K`` the
  bits ``h+1 .. 8w-1`` of every field (the digits are then ``g_i + 2^h``);
* class sums ``sum_{i = r mod M} g_i`` of non-negative fields: add the
  integers formed by consecutive blocks of ``M`` fields (exact when the sums
  fit in a field).
"""
from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=256)
def packing(n: int, w: int) -> "Packing":
    """A shared :class:`Packing` (its per-field constants are cached on it)."""
    return Packing(n, w)


@lru_cache(maxsize=64)
def ones(n: int, w: int) -> int:
    """``sum_{i<n} X^i``: a one in the lowest bit of each of ``n`` fields of ``w`` bytes."""
    return int.from_bytes((b"\x01" + b"\x00" * (w - 1)) * n, "little") if n > 0 else 0


class Packing:
    """``n`` signed fields of ``w`` bytes (see the module docstring)."""

    __slots__ = ("n", "w", "W", "one", "H", "_c")

    def __init__(self, n: int, w: int):
        if n < 1 or w < 2:
            raise ValueError("a packing needs n >= 1 fields of w >= 2 bytes")
        self.n, self.w, self.W = n, w, 8 * w
        self.one = ones(n, w)
        self.H = self.one << (self.W - 1)
        self._c: dict = {}  # cached per-field constants

    def _const(self, key, make):
        v = self._c.get(key)
        if v is None:
            v = self._c[key] = make()
        return v

    # -------------------------------------------------------------- conversion
    def pack(self, values) -> int:
        """``sum_i values[i] X^i``; precondition ``len(values) <= n`` and each in range."""
        if len(values) > self.n:
            raise ValueError("too many fields")
        h = 1 << (self.W - 1)
        buf = b"".join((v + h).to_bytes(self.w, "little") for v in values)
        return int.from_bytes(buf, "little") - (self.H if len(values) == self.n else ones(len(values), self.w) << (self.W - 1))

    def fields(self, P: int) -> list[int]:
        """All ``n`` fields of ``P`` (a Python loop: for tests and small packings only)."""
        buf = (P + self.H).to_bytes(self.n * self.w, "little")
        h, w = 1 << (self.W - 1), self.w
        return [int.from_bytes(buf[i:i + w], "little") - h for i in range(0, len(buf), w)]

    def biased_bytes(self, P: int) -> bytes:
        """The digits ``g_i + 2^(8w-1)`` as ``n * w`` little-endian bytes (in range)."""
        return (P + self.H).to_bytes(self.n * self.w, "little")

    def from_biased(self, buf) -> int:
        """Inverse of :meth:`biased_bytes` (``len(buf) == n * w``)."""
        return int.from_bytes(buf, "little") - self.H

    # --------------------------------------------------------------- bit tricks
    def floor_shift(self, P: int, s: int, nearest: bool = True) -> int:
        """``floor(g_i / 2^s)`` (or ``floor((g_i + 2^(s-1)) / 2^s)`` if nearest) in every field.

        Precondition: ``1 <= s <= 8w - 2`` and every ``|g_i| + 2^(s-1) < 2^(8w-1)``.
        """
        if s <= 0:
            raise ValueError("floor_shift needs s >= 1")
        bias = self._const(("bias", s, nearest), lambda: self.H + ((self.one << (s - 1)) if nearest else 0))
        mask = self._const(("mask", s), lambda: self.one * ((1 << (self.W - s)) - 1))
        return (((P + bias) >> s) & mask) - self._const(("hs", s), lambda: self.H >> s)

    def absolute(self, P: int) -> int:
        """``|g_i|`` in every field (precondition: in range)."""
        B = P + self.H
        neg = (B & self.H) ^ self.H  # top bit set exactly in the fields with g_i < 0
        o = neg >> (self.W - 1)
        m = (o << self.W) - o
        return (B ^ m) - self.H + o

    def bounded(self, P: int, h: int) -> bool:
        """True iff every ``-2^h <= g_i < 2^h`` (hence ``|g_i| <= 2^h``; precondition: in range,
        ``0 <= h <= 8w - 3``)."""
        if not 0 <= h <= self.W - 3:
            raise ValueError("bounded: h out of range")
        K = self._const(("hi", h), lambda: self.one * (((1 << self.W) - 1) ^ ((1 << (h + 1)) - 1)))
        return ((P + self._const(("oh", h), lambda: self.one << h)) & K) == 0

    def fold(self, P: int, M: int) -> list[int]:
        """``[sum_{i = r mod M} g_i for r < M]`` for NON-NEGATIVE fields whose class sums are
        ``< 2^(8w)`` (precondition; then no carry crosses a field)."""
        w = self.w
        nb = -(-self.n // M)
        buf = P.to_bytes(nb * M * w, "little")
        blk = M * w
        fb = int.from_bytes
        tot = 0
        for i in range(0, len(buf), blk):
            tot += fb(buf[i:i + blk], "little")
        out = tot.to_bytes(blk, "little")
        return [fb(out[i:i + w], "little") for i in range(0, blk, w)]


def _words(buf, w):
    """A memoryview of ``buf`` in 4-byte words when ``w`` allows it, and the field width in its units."""
    mv = memoryview(buf)
    return (mv.cast("I"), w // 4) if w % 4 == 0 else (mv, w)


def interleave(even: bytes, odd: bytes, w: int, w_out: int | None = None) -> bytes:
    """Fields ``e_0, o_0, e_1, o_1, ...`` from two byte strings of ``w``-byte fields
    (``len(even) // w`` is ``len(odd) // w`` or one more), written as ``w_out``-byte fields
    (the low ``min(w, w_out)`` bytes of each field, zero-extended)."""
    w_out = w if w_out is None else w_out
    ne, no = len(even) // w, len(odd) // w
    if not (ne == no or ne == no + 1):
        raise ValueError("interleave: lengths differ by more than one field")
    out = bytearray((ne + no) * w_out)
    if w % 4 == 0 and w_out % 4 == 0:
        (mo, co), (me, ci), (md, _) = _words(out, w_out), _words(even, w), _words(odd, w)
    else:
        mo, co, me, ci, md = memoryview(out), w_out, memoryview(even), w, memoryview(odd)
    for b in range(min(ci, co)):
        mo[b::2 * co] = me[b::ci]
        mo[co + b::2 * co] = md[b::ci]
    return out


def relayout(buf: bytes, w: int, w_out: int) -> bytes:
    """The same fields as ``w_out``-byte fields (the low ``min(w, w_out)`` bytes, zero-extended)."""
    if w == w_out:
        return bytes(buf)
    n = len(buf) // w
    out = bytearray(n * w_out)
    if w % 4 == 0 and w_out % 4 == 0:
        (mo, co), (mi, ci) = _words(out, w_out), _words(buf, w)
    else:
        mo, co, mi, ci = memoryview(out), w_out, memoryview(buf), w
    for b in range(min(ci, co)):
        mo[b::co] = mi[b::ci]
    return out


def rewidth(P: int, n: int, w: int, w_out: int, h: int) -> int:
    """The packed integer of the same ``n`` fields at width ``w_out``.  Precondition: every
    ``|g_i| <= 2^h`` with ``h <= 8 min(w, w_out) - 2`` (the fields are biased by
    ``2^(8 min(w, w_out) - 1)``, moved, and unbiased)."""
    if w == w_out:
        return P
    wm = min(w, w_out)
    if h > 8 * wm - 2:
        raise ValueError("rewidth: fields too large for the narrower width")
    c = 1 << (8 * wm - 1)
    buf = (P + ones(n, w) * c).to_bytes(n * w, "little")
    return int.from_bytes(relayout(buf, w, w_out), "little") - ones(n, w_out) * c
