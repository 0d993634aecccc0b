"""`subdivcert reproduce` / `make reproduce-tables`: regenerate ``generated/``.

Each producer is a function ``produce(ctx) -> list[Claim]`` registered in
:data:`PRODUCERS` under a name (``core``, ``dfh2005``, ``clly2006``,
``figures``, ``regularity``).  It writes files only through :meth:`Context.write_text` /
:meth:`Context.write_bytes` / :meth:`Context.write_json` (atomic; recorded for
the manifest) and runs its independent tasks through ``ctx.executor`` (a
``concurrent.futures.Executor``, or ``None`` for in-process).
"""
from __future__ import annotations

import importlib
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

from .certificates import FORMAT, atomic_write_bytes, atomic_write_text, csv_text, json_text, read_manifest, write_manifest
from .ledger import Claim, errata_md, ledger_csv

# name -> "module:function"; imported lazily so a missing optional piece is a clear error
PRODUCERS: dict[str, str] = {
    "core": "subdivcert.smoothness:produce",
    "dfh2005": "subdivcert.papers.dfh2005:produce",
    "clly2006": "subdivcert.papers.clly2006:produce",
    "figures": "subdivcert.figures:produce",
    "regularity": "subdivcert.regularity.tables:produce",
}


class OutDirError(ValueError):
    """The ``--out`` folder cannot be used (bad input, exit 2): one line."""


@dataclass
class Context:
    out_dir: Path
    executor: object = None
    progress: Callable[[str], None] = lambda msg: None
    written: list = field(default_factory=list)
    bars: Optional[Callable] = None  # (total, desc) -> a progress bar (subdivcert.progress.bar); None: text lines
    producer: str = ""                                     # the producer now running (owner of what it writes)
    owners: dict = field(default_factory=dict)             # rel -> producer
    non_certificates: set = field(default_factory=set)     # JSON files written that are not certificates

    def path(self, rel: str) -> Path:
        return self.out_dir / rel

    def _record(self, rel: str) -> None:
        self.written.append(rel)
        self.owners[rel] = self.producer
        if rel.endswith(".json"):
            self.non_certificates.add(rel)

    def write_text(self, rel: str, text: str) -> Path:
        p = self.path(rel)
        atomic_write_text(p, text)
        self._record(rel)
        return p

    def write_bytes(self, rel: str, data: bytes) -> Path:
        p = self.path(rel)
        atomic_write_bytes(p, data)
        self._record(rel)
        return p

    def write_json(self, rel: str, obj) -> Path:
        """Write a JSON document; it is recorded as a certificate iff its ``format`` is the certificate format."""
        p = self.write_text(rel, json_text(obj))
        if isinstance(obj, dict) and obj.get("format") == FORMAT:
            self.non_certificates.discard(rel)
        return p

    def write_table(self, stem: str, header, rows) -> Path:
        """Write ``<stem>.csv`` and its LaTeX twin(s) ``<stem>.tex`` (:mod:`subdivcert.typeset.specs`):
        the twin is a function of the CSV text alone, so the two always agree."""
        from .typeset.specs import twin_files

        text = csv_text(header, rows)
        p = self.write_text(f"{stem}.csv", text)
        for name, tex in twin_files(stem, text).items():
            self.write_text(name, tex)
        return p

    def map(self, fn, items, label: Optional[str] = None):
        """Run ``fn`` over ``items`` (results in order) through the executor.

        Long sweeps (20 items or more) show a progress bar (``bars``) or report
        about every 10% on the progress callback (stderr); neither touches the outputs.
        """
        items = list(items)
        n = len(items)
        it = (fn(x) for x in items) if self.executor is None else self.executor.map(fn, items)
        label = label or getattr(fn, "__name__", "tasks").strip("_")
        if self.bars is not None and n > 1:
            out = []
            with self.bars(n, label) as b:
                for r in it:
                    out.append(r)
                    b.update()
            return out
        if n < 20:
            return list(it)
        step = max(1, n // 10)
        out = []
        for k, r in enumerate(it, 1):
            out.append(r)
            if k % step == 0 or k == n:
                self.progress(f"    {label}: {k}/{n}")
        return out


def available_producers() -> list[str]:
    out = []
    for name, target in PRODUCERS.items():
        mod, _, fn = target.partition(":")
        try:
            m = importlib.import_module(mod)
        except ImportError:
            continue
        if hasattr(m, fn):
            out.append(name)
    return out


def prepare_out_dir(out_dir) -> tuple[Path, Optional[dict]]:
    """Check (before any work) that ``out_dir`` is a folder this command may own; returns it and
    its previous manifest (None for a new or empty folder).

    Refused (:class:`OutDirError`, exit 2): an empty path, a path that is not a directory, a
    folder that cannot be created or written, and a non-empty folder without a ``MANIFEST.json``
    (a folder ``reproduce`` does not manage: it never deletes files there)."""
    if out_dir is None or str(out_dir).strip() == "":
        raise OutDirError("--out is empty: give an output folder (default generated)")
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise OutDirError(f"--out {out}: not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutDirError(f"--out {out}: cannot create the folder ({e.strerror or type(e).__name__})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise OutDirError(f"--out {out}: the folder is not writable (permission denied)")
    try:
        old = read_manifest(out)
    except ValueError:  # our manifest's name, but torn or edited: still a folder this command manages
        old = {"format": "unreadable", "files": {}}
    if old is None and any(out.iterdir()):
        raise OutDirError(f"--out {out}: a non-empty folder without MANIFEST.json is not managed by `subdivcert reproduce`; "
                          "give a new or empty folder (or one it wrote before)")
    return out, old


def run(out_dir, only: Optional[list[str]] = None, executor=None, progress=None, bars=None) -> list[Claim]:
    """Regenerate everything (or ``only`` some producers) into ``out_dir``.

    ``progress(msg)`` gets one line per stage; ``bars(total, desc)`` (optional)
    makes a progress bar for each long sweep.  Both are display only.

    The claims ledger is rewritten from all claims of this run merged with the
    rows already in the ledger for papers that were not re-run.  The folder is owned by this
    command (:func:`prepare_out_dir`): stale files are removed (inside it only), then the
    manifest is written last, atomically (``MANIFEST.json``, format ``subdivcert-manifest/2``,
    ``docs/certificates.md``).
    """
    if only is not None and not only:
        raise ValueError("--only names no producer; choose from " + ", ".join(PRODUCERS))
    names = only or available_producers()
    for name in names:
        if name not in PRODUCERS:
            raise ValueError(f"unknown producer {name!r}; choose from {', '.join(PRODUCERS)}")
    out_dir, old = prepare_out_dir(out_dir)
    progress = progress or (lambda msg: print(msg, file=sys.stderr, flush=True))
    ctx = Context(out_dir, executor, progress, bars=bars)
    claims: list[Claim] = []
    for name in names:
        mod, _, fn = PRODUCERS[name].partition(":")
        progress(f"[{name}] start")
        ctx.producer = name
        produced = getattr(importlib.import_module(mod), fn)(ctx) or []
        claims.extend(produced)
        progress(f"[{name}] done: {len(produced)} claims")
    ctx.producer = "ledger"
    if only:
        claims = _merge_with_existing(out_dir / "claims.csv", claims, {c.paper for c in claims})
    ctx.write_text("claims.csv", ledger_csv(claims))
    ctx.write_text("errata.md", errata_md(claims))
    owners, nonc = _keep_from_old(old, ctx, set(names), full=not only)
    for rel in remove_stale(out_dir, set(owners)):
        progress(f"removed stale file {rel}")
    producers: dict[str, list[str]] = {}
    for rel, who in sorted(owners.items()):
        producers.setdefault(who, []).append(rel)
    write_manifest(out_dir, non_certificates=sorted(nonc & set(owners)), producers=producers)
    return claims


def _keep_from_old(old: Optional[dict], ctx: Context, rerun: set, full: bool) -> tuple[dict, set]:
    """The files the new manifest lists: those written now, plus (partial run) the previous
    manifest's files of producers that were not re-run.  Returns ``(owners, non_certificates)``."""
    owners = dict(ctx.owners)
    nonc = set(ctx.non_certificates)
    if old is None or full:
        return owners, nonc
    prev_owner = {rel: who for who, rels in old.get("producers", {}).items() for rel in rels}
    prev_nonc = set(old.get("non_certificates", []))
    for rel in old["files"]:
        if rel in owners:
            continue
        who = prev_owner.get(rel)
        if who in rerun:
            continue  # written by a re-run producer last time, not now: stale
        if who is None and old.get("format") != "subdivcert-manifest/1":
            continue
        if (ctx.out_dir / rel).is_file():
            owners[rel] = who or "unknown"
            if rel in prev_nonc or (old.get("format") == "subdivcert-manifest/1" and rel.endswith(".json")
                                    and not _is_certificate(ctx.out_dir / rel)):
                nonc.add(rel)
    return owners, nonc


def _is_certificate(path: Path) -> bool:
    import json

    try:
        obj = json.loads(path.read_text("utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(obj, dict) and obj.get("format") == FORMAT


def remove_stale(out_dir: Path, keep: set) -> list[str]:
    """Delete every file under ``out_dir`` (never outside: no symlink is followed) that is not in
    ``keep`` (relative POSIX paths) and is not the manifest; then the directories left empty.
    Returns the removed paths, sorted."""
    out_dir = Path(out_dir)
    removed = []
    for dirpath, dirnames, filenames in os.walk(out_dir, topdown=False, followlinks=False):
        d = Path(dirpath)
        for name in filenames:
            p = d / name
            rel = p.relative_to(out_dir).as_posix()
            if rel == "MANIFEST.json" or rel in keep:
                continue
            os.unlink(p)
            removed.append(rel)
        if d != out_dir and not any(d.iterdir()):
            d.rmdir()
    return sorted(removed)


def _merge_with_existing(path: Path, claims, papers) -> list[Claim]:
    import csv

    if not path.exists():
        return claims
    from .ledger import COLUMNS

    keep = []
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            if row["paper"] not in papers:
                keep.append(Claim(**{c: row.get(c, "") for c in COLUMNS}))
    return keep + list(claims)
