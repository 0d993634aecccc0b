"""Semantic comparison of two CSV tables: the claims ledger and the paper tables.

Rows are matched by a key, never by position: ``(paper, claim_id)`` for a ledger
(any CSV with those two columns, e.g. ``claims.csv``), else the shortest prefix
of the shared columns that is unique in both tables (``L, gamma`` for CLLY
Table 4, ``name`` for ``schemes.csv``); a table with no unique prefix is matched
by row number.  A changed cell is classed by its column:

* ``status``, ``kind``: ``verdict``;
* ``certificate``, ``evidence``, ``note``, ``cover_intervals``: ``proof`` (which file
  proves it, how, with how many pieces);
* any other column: ``value``.  Two exact rationals give the exact change; two
  decimals give the exact difference of the printed decimals (a rendering may be
  rounded: the exact values are in the certificates).

Rows only in one table are ``added`` / ``removed``; a column only in one table
likewise.  Same rows and cells in another order or quoting: ``bytes``.
"""
from __future__ import annotations

import csv
import io
import re
from decimal import Decimal, InvalidOperation, localcontext
from fractions import Fraction

from .change import Change, DiffInputError, signed_rational

LEDGER_KEY = ("paper", "claim_id")
VERDICT_COLUMNS = frozenset({"status", "kind"})
PROOF_COLUMNS = frozenset({"certificate", "evidence", "note", "cover_intervals"})
_RATIONAL = re.compile(r"^-?[0-9]+(/[0-9]+)?$")
_DECIMAL = re.compile(r"^-?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]{1,4})?$")
MAX_CELL = 100_000  # characters; a longer cell is refused as corrupt


def read_table(data: bytes, file: str) -> tuple[list[str], list[list[str]]]:
    """Header and rows of a CSV file; raises :class:`DiffInputError` (one line) if it is corrupt."""
    try:
        text = data.decode("utf-8")
        rows = list(csv.reader(io.StringIO(text, newline=""), strict=True))
    except (UnicodeDecodeError, csv.Error) as e:
        raise DiffInputError(f"{file}: corrupt CSV: {e}") from None
    if not rows or not rows[0]:
        raise DiffInputError(f"{file}: corrupt CSV: no header row")
    header = rows[0]
    if len(set(header)) != len(header):
        raise DiffInputError(f"{file}: corrupt CSV: repeated column names")
    body = [r for r in rows[1:] if r]
    for i, r in enumerate(body, 2):
        if len(r) != len(header):
            raise DiffInputError(f"{file}: corrupt CSV: row {i} has {len(r)} cells, the header {len(header)}")
        if any(len(c) > MAX_CELL for c in r):
            raise DiffInputError(f"{file}: corrupt CSV: a cell of row {i} is longer than {MAX_CELL} characters")
    return header, body


def is_ledger(header) -> bool:
    return all(k in header for k in LEDGER_KEY)


def ledger_certificates(data: bytes, file: str) -> dict[str, list[str]]:
    """``{certificate file: ["PAPER CLAIM_ID", ...]}`` from a ledger (the ``certificate`` column,
    without its ``#anchor``)."""
    header, body = read_table(data, file)
    if not is_ledger(header) or "certificate" not in header:
        return {}
    ip, ic, icert = header.index("paper"), header.index("claim_id"), header.index("certificate")
    out: dict[str, list[str]] = {}
    for r in body:
        if r[icert]:
            out.setdefault(r[icert].split("#", 1)[0], []).append(f"{r[ip]} {r[ic]}")
    return out


def _key_columns(ho, hn, ro, rn) -> list[str] | None:
    shared = [c for c in ho if c in hn]
    if is_ledger(ho) and is_ledger(hn):
        return list(LEDGER_KEY)
    for k in range(1, len(shared) + 1):
        cols = shared[:k]
        if all(_unique(h, rows, cols) for h, rows in ((ho, ro), (hn, rn))):
            return cols
    return None


def _unique(header, rows, cols) -> bool:
    idx = [header.index(c) for c in cols]
    keys = [tuple(r[i] for i in idx) for r in rows]
    return len(set(keys)) == len(keys)


def _index(header, rows, cols):
    if cols is None:
        return {(f"row {i + 1}",): r for i, r in enumerate(rows)}
    idx = [header.index(c) for c in cols]
    return {tuple(r[i] for i in idx): r for r in rows}


def _key_text(cols, key) -> str:
    if cols is None:
        return key[0]
    if cols == list(LEDGER_KEY):
        return " ".join(key)
    return ", ".join(f"{c}={v}" for c, v in zip(cols, key))


def _row_text(header, row, skip) -> str:
    if "status" in header and "ours" in header:
        return f"{row[header.index('status')]}: {row[header.index('ours')]}"
    s = ", ".join(f"{c}={v}" for c, v in zip(header, row) if c not in skip and v)
    return s if len(s) <= 120 else s[:117] + "..."


def compare_tables(file: str, old: bytes, new: bytes) -> list[Change]:
    ho, ro = read_table(old, file)
    hn, rn = read_table(new, file)
    out: list[Change] = []
    for c in ho:
        if c not in hn:
            out.append(Change("removed", file, "", f"column {c}", detail="a column went"))
    for c in hn:
        if c not in ho:
            out.append(Change("added", file, "", f"column {c}", detail="a new column"))
    cols = _key_columns(ho, hn, ro, rn)
    io_, in_ = _index(ho, ro, cols), _index(hn, rn, cols)
    skip = set(cols or ())
    for key in sorted(set(io_) - set(in_)):
        out.append(Change("removed", file, _key_text(cols, key), "row", _row_text(ho, io_[key], skip), None, "a row went"))
    for key in sorted(set(in_) - set(io_)):
        out.append(Change("added", file, _key_text(cols, key), "row", None, _row_text(hn, in_[key], skip), "a new row"))
    shared = [c for c in ho if c in hn and c not in skip]
    for key in sorted(set(io_) & set(in_)):
        a, b = io_[key], in_[key]
        for c in shared:
            x, y = a[ho.index(c)], b[hn.index(c)]
            if x != y:
                out.append(cell_change(file, _key_text(cols, key), c, x, y))
    if not out and old != new:
        out.append(Change("bytes", file, "", "formatting", detail="same rows and cells (order, quoting or line endings)"))
    return out


def cell_change(file: str, where: str, column: str, old: str, new: str) -> Change:
    if column in VERDICT_COLUMNS:
        return Change("verdict", file, where, column, old or "(empty)", new or "(empty)")
    cls = "proof" if column in PROOF_COLUMNS else "value"
    detail = ""
    if _RATIONAL.match(old) and _RATIONAL.match(new):
        detail = f"changed by {signed_rational(Fraction(new) - Fraction(old))}"
    elif _DECIMAL.match(old) and _DECIMAL.match(new):
        try:
            with localcontext() as ctx:
                ctx.prec = max(len(old), len(new)) + 10  # enough digits: the subtraction is exact
                d = Decimal(new) - Decimal(old)
            detail = f"the printed decimals differ by {'+' if d > 0 else ''}{d.normalize():E}" if d else "same number, other digits"
        except InvalidOperation:
            detail = ""
    return Change(cls, file, where, column, old, new, detail)
