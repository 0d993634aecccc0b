"""Walk two ``generated/`` trees (or two certificate files) and classify every difference.

A tree is a directory; its files are compared by relative path (hidden files,
as in ``MANIFEST.json``, are skipped).  Byte-identical files are not read
further.  A differing file is compared by what it is:

* a certificate (JSON with ``"format": "subdivcert-cert/..."``): :mod:`.certs`;
* a CSV table or the claims ledger: :mod:`.tables`;
* ``MANIFEST.json``: its format must agree (else exit 2); its hashes are derived
  from the other files and its tool versions are reported as ``bytes`` (a
  python-flint bump is worth seeing, but is not itself a change of any claim);
* any other JSON: a structural comparison, leaf by leaf, that recognises exact
  algebraic numbers (``isolating`` with ``defining_poly`` or ``minimal_polynomial``)
  and compares them exactly; ``*_decimal``/``*_estimate`` keys and texts are ``bytes``;
* LaTeX tables, Markdown (``errata.md``) and figures are renderings of the CSVs, the
  ledger and the mathematics: ``bytes`` (the byte-for-byte test still catches them).

Each change in a certificate or table is tagged with the ledger claims that cite
the file (the ``certificate`` column of ``claims.csv``).
"""
from __future__ import annotations

import json
import os
from dataclasses import replace
from pathlib import Path

from ..checker import parse
from ..checker.result import CertificateFormatError
from .algebraic import AlgebraicNumber, NotIsolated, difference, same_number
from .certs import compare_certificates, is_certificate, number_text, summary
from .change import Change, DiffInputError, enclosure, signed_rational, sort_key
from .tables import compare_tables, ledger_certificates

MANIFEST = "MANIFEST.json"
MANIFEST_FORMATS = ("subdivcert-manifest/1", "subdivcert-manifest/2")  # /2 adds non_certificates, producers
RENDERINGS = {".tex": "LaTeX rendering of a table", ".md": "Markdown rendering (of the ledger)",
              ".png": "figure (an image; not compared semantically)", ".svg": "figure (an image; not compared semantically)",
              ".pdf": "document (not compared semantically)"}
TEXT_KEYS = frozenset({"claim", "caption", "definition", "source", "note", "statement"})
PROOF_KEYS = frozenset({"theorem", "hypotheses", "method"})
MAX_FILE_BYTES = 256 << 20  # a larger file is refused before it is read


def files_of(root: Path) -> dict[str, Path]:
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        for name in filenames:
            if not name.startswith("."):
                p = Path(dirpath) / name
                out[p.relative_to(root).as_posix()] = p
    return out


def read_bytes(p: Path, label: str) -> bytes:
    try:
        if p.stat().st_size > MAX_FILE_BYTES:
            raise DiffInputError(f"{label}: larger than {MAX_FILE_BYTES >> 20} MiB; refused")
        return p.read_bytes()
    except OSError as e:
        raise DiffInputError(f"{label}: cannot read: {e.strerror or e}") from None


def load_json(data: bytes, label: str):
    try:
        return json.loads(data.decode("utf-8"), parse_float=_no_float)
    except (UnicodeDecodeError, ValueError) as e:
        raise DiffInputError(f"{label}: corrupt JSON: {str(e).splitlines()[0]}") from None


def _no_float(s: str):
    return _Float(s)


class _Float(str):
    """A JSON float kept as its text: compared as text, never as a binary float."""


def read_manifest(root: Path, label: str) -> dict | None:
    """The tree's ``MANIFEST.json`` (optional), as a dict; corrupt -> :class:`DiffInputError`."""
    p = root / MANIFEST
    if not p.exists():
        return None
    m = load_json(read_bytes(p, f"{label}/{MANIFEST}"), f"{label}/{MANIFEST}")
    if not isinstance(m, dict):
        raise DiffInputError(f"{label}/{MANIFEST}: corrupt manifest (not a JSON object)")
    return m


def diff_trees(old: Path, new: Path) -> tuple[list[Change], int]:
    """All changes (sorted) and the number of files compared."""
    mo, mn = read_manifest(old, str(old)), read_manifest(new, str(new))
    if mo is not None and mn is not None and mo.get("format") != mn.get("format"):
        raise DiffInputError(f"{MANIFEST}: two different schema versions ({mo.get('format')} in {old}, "
                             f"{mn.get('format')} in {new}); compare trees of one format")
    for m, label in ((mo, old), (mn, new)):
        if m is not None and m.get("format") not in MANIFEST_FORMATS:
            raise DiffInputError(f"{label}/{MANIFEST}: unknown manifest format {m.get('format')!r} "
                                 f"(this diff reads {', '.join(MANIFEST_FORMATS)})")
    fo, fn = files_of(old), files_of(new)
    out: list[Change] = []
    cited = _cited(fo, fn)
    for rel in sorted(set(fo) | set(fn)):
        if rel == MANIFEST:
            continue
        if rel not in fn:
            out.append(_presence("removed", rel, fo[rel], str(old)))
        elif rel not in fo:
            out.append(_presence("added", rel, fn[rel], str(new)))
        else:
            a, b = read_bytes(fo[rel], f"{old}/{rel}"), read_bytes(fn[rel], f"{new}/{rel}")
            if a != b:
                out += diff_file(rel, a, b)
    if mo is not None and mn is not None and mo.get("tools") != mn.get("tools"):
        to, tn = mo.get("tools") or {}, mn.get("tools") or {}
        for k in sorted(set(to) | set(tn)):
            if to.get(k) != tn.get(k):
                out.append(Change("bytes", MANIFEST, "tools", k, str(to.get(k)), str(tn.get(k)), "tool version (environment)"))
    out = [replace(c, claims=tuple(cited.get(c.file, ()))) if c.file in cited else c for c in out]
    return sorted(out, key=sort_key), len(set(fo) | set(fn))


def _cited(fo: dict, fn: dict) -> dict[str, list[str]]:
    cited: dict[str, list[str]] = {}
    for files in (fo, fn):
        for rel, p in files.items():
            if Path(rel).name == "claims.csv":
                for cert, claims in ledger_certificates(read_bytes(p, rel), rel).items():
                    cited.setdefault(cert, [])
                    cited[cert] += [c for c in claims if c not in cited[cert]]
    return cited


def _presence(cls: str, rel: str, p: Path, label: str) -> Change:
    what, text = "file", None
    if rel.endswith(".json"):
        obj = load_json(read_bytes(p, f"{label}/{rel}"), f"{label}/{rel}")
        if is_certificate(obj):
            what = "certificate"
            try:
                text = summary(obj)
            except (CertificateFormatError, KeyError, TypeError, AttributeError, IndexError) as e:
                raise DiffInputError(f"{label}/{rel}: corrupt certificate: {e}") from None
    return Change(cls, rel, "", what, text if cls == "removed" else None, text if cls == "added" else None,
                  f"a {what} {'went' if cls == 'removed' else 'appeared'}")


def diff_file(rel: str, a: bytes, b: bytes) -> list[Change]:
    """The changes between two versions ``a``, ``b`` of the file ``rel`` (bytes differ)."""
    suffix = Path(rel).suffix.lower()
    if suffix == ".json":
        oa, ob = load_json(a, f"old {rel}"), load_json(b, f"new {rel}")
        if oa == ob:
            return [Change("bytes", rel, "", "formatting", detail="same JSON content")]
        if is_certificate(oa) or is_certificate(ob):
            if not (is_certificate(oa) and is_certificate(ob)):
                raise DiffInputError(f"{rel}: a certificate in one tree and another JSON file in the other")
            out = compare_certificates(rel, oa, ob)
        else:
            out = compare_json(rel, oa, ob)
        return out or [Change("bytes", rel, "", "formatting", detail="no field this diff compares changed")]
    if suffix == ".csv":
        return compare_tables(rel, a, b)
    why = RENDERINGS.get(suffix, "a file of no known format (compared as bytes)")
    cls = "bytes" if suffix in RENDERINGS else "value"
    return [Change(cls, rel, "", "content", detail=why)]


# ------------------------------------------------------------ other JSON
def compare_json(file: str, old, new, path: str = "") -> list[Change]:
    if old == new:
        return []
    if isinstance(old, dict) and isinstance(new, dict):
        num = _algebraic_pair(file, path, old, new)
        if num is not None:
            return num
        out = []
        for k in sorted(set(old) | set(new), key=str):
            p = f"{path}.{k}" if path else str(k)
            if k not in new:
                out.append(Change("removed", file, p, "key", _short(old[k]), None, "a field went"))
            elif k not in old:
                out.append(Change("added", file, p, "key", None, _short(new[k]), "a new field"))
            else:
                out += compare_json(file, old[k], new[k], p)
        return out
    if isinstance(old, list) and isinstance(new, list) and len(old) == len(new):
        out = []
        for i, (x, y) in enumerate(zip(old, new)):
            out += compare_json(file, x, y, f"{path}[{i}]")
        return out
    key = path.rsplit(".", 1)[-1].split("[", 1)[0]
    if key.endswith(("_decimal", "_estimate", "_ball")) or "decimal" in key or "estimate" in key or key in TEXT_KEYS:
        return [Change("bytes", file, path, "rendering", _short(old), _short(new), "a decimal, estimate or text")]
    if key in PROOF_KEYS:
        return [Change("proof", file, path, key, _short(old), _short(new), "how it is proved")]
    detail = ""
    if isinstance(old, str) and isinstance(new, str) and not isinstance(old, _Float) and not isinstance(new, _Float):
        try:
            d = parse.rational(new, path) - parse.rational(old, path)
            detail = f"changed by {signed_rational(d)}"
        except CertificateFormatError:
            pass
    return [Change("value", file, path, "value", _short(old), _short(new), detail)]


def _algebraic_pair(file, path, old: dict, new: dict) -> list[Change] | None:
    """Two records of an exact algebraic number: compared as numbers (``None`` if they are not)."""
    def num(d):
        poly = d.get("defining_poly", d.get("minimal_polynomial"))
        iso = d.get("isolating")
        if poly is None or iso is None:
            return None
        try:
            return AlgebraicNumber.from_record(parse.rlist(poly, "poly"), *parse.rlist(iso, "isolating", 2))
        except CertificateFormatError as e:
            raise DiffInputError(f"{file}: {path or 'record'}: {e}") from None
        except NotIsolated as e:
            return e

    a, b = num(old), num(new)
    if a is None or b is None:
        return None
    where = path or "(top level)"
    if isinstance(a, NotIsolated) or isinstance(b, NotIsolated):
        return [Change("value", file, where, "exact number", None, None, f"unknown: {a if isinstance(a, NotIsolated) else b}")]
    rest = compare_json(file, {k: v for k, v in old.items() if k not in _NUM_KEYS},
                        {k: v for k, v in new.items() if k not in _NUM_KEYS}, path)
    if same_number(a, b):
        return rest + [Change("proof", file, where, "exact number", number_text(a), number_text(b),
                              "same number; defining polynomial or isolating interval changed (representation)")]
    d_lo, d_hi = difference(a, b)
    return rest + [Change("value", file, where, "exact number", number_text(a), number_text(b),
                          f"moved {'up' if d_lo > 0 else 'down'} by {enclosure(d_lo, d_hi)}",
                          exact={"move": [str(d_lo), str(d_hi)]})]


_NUM_KEYS = frozenset({"defining_poly", "minimal_polynomial", "isolating"})


def _short(x) -> str:
    s = x if isinstance(x, str) else json.dumps(x, sort_keys=True)
    return s if len(s) <= 80 else s[:77] + "..."
