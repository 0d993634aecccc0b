"""``b^[l]`` coefficients by Kronecker substitution into Python integers.

Standard library only.  A polynomial whose coefficients are themselves
polynomials in ``s`` of degree ``< L1`` is packed into one integer with ``W``
bits per digit: the coefficient ``d_{n,k}`` of ``z^n s^k`` is digit
``n*L1 + k``, i.e. ``P = sum d_{n,k} X^(n*L1 + k)`` with ``X = 2^W``.  The
identity holds for signed digits; the digits are recovered uniquely at the end
because ``W`` is chosen with ``2^(W-1) > max |d_{n,k}|``: a bias ``2^(W-1)`` is
added to every digit, the integer is written out with ``int.to_bytes`` and
cut into ``W/8``-byte slices.

Multiplying by a factor ``f(z^(2^i), s) = sum_k sum_d f_{k,d} z^(k 2^i) s^d``
is a sum of shifted small-integer multiples of ``P``: ``O(taps * size)`` per
step, with no Python loop over digits.  The digit bound: with
``A_k = sum_d |f_{k,d}|``, ``sum_d |digit_{n,d}|`` is at most the coefficient of
``z^n`` in ``A^[l]``, and ``A^[l]_n = sum_{k = n mod 2} A_k A^[l-1]_{(n-k)/2}``
gives ``max_n A^[l]_n <= (max(sum_{k even} A_k, sum_{k odd} A_k))^l``.
"""
from __future__ import annotations


def digit_bytes(bound: int) -> int:
    """Bytes per digit so that ``|digit| <= bound`` is recovered with a bias."""
    return (bound.bit_length() + 2 + 7) // 8


def unpack(P: int, count: int, w: int) -> list[int]:
    """The ``count`` signed digits (``w`` bytes each) of ``P``, lowest first."""
    bias = 1 << (8 * w - 1)
    B = int.from_bytes(bias.to_bytes(w, "little") * count, "little")
    buf = (P + B).to_bytes(count * w, "little")
    fb = int.from_bytes
    return [fb(buf[i:i + w], "little") - bias for i in range(0, count * w, w)]


def iterated_length(ntaps: int, ell: int) -> int:
    """Number of z-coefficients of ``f^[l]`` for ``f`` with ``ntaps`` taps."""
    return (ntaps - 1) * ((1 << ell) - 1) + 1


def iterate(taps: list[list[int]], ell: int) -> tuple[list[int], int]:
    """Digits of ``prod_{i<l} f(z^(2^i), s)`` where ``f = sum_k sum_d taps[k][d] z^k s^d``.

    Returns ``(digits, L1)``: ``digits[n*L1 + k]`` is the coefficient of
    ``z^n s^k`` (``n`` counted from the lowest exponent), ``L1 = l*deg_s + 1``.
    Exact.  ``deg_s = 0`` gives the plain integer product ``B^[l]``.
    """
    assert ell >= 0 and taps
    deg = max(len(t) for t in taps) - 1
    L1 = deg * ell + 1
    A = [sum(abs(c) for c in t) for t in taps]
    S = max(sum(A[0::2]), sum(A[1::2]))
    w = digit_bytes(S ** ell)
    W = 8 * w
    P = 1
    for i in range(ell):
        zstep = (L1 * W) << i
        Q = 0
        for k, t in enumerate(taps):
            base = k * zstep
            for d, c in enumerate(t):
                if c:
                    Q += (P * c) << (base + d * W)
        P = Q
    count = iterated_length(len(taps), ell) * L1
    return unpack(P, count, w), L1


def estimate_bytes(ntaps: int, ell: int, bits_per_tap: int, deg: int) -> int:
    """Rough size of the packed integer (for refusing absurd certificates)."""
    L1 = deg * ell + 1
    bits = ell * (bits_per_tap + ntaps.bit_length() + 2) + 16
    return iterated_length(ntaps, ell) * L1 * bits // 8
