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
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

from .certificates import atomic_write_bytes, atomic_write_text, csv_text, json_text, write_manifest
from .ledger import Claim, errata_md, ledger_csv

# name -> "module:function"; imported lazily so a missing optional piece is a clear error
PRODUCERS: dict[str, str] = {
    "core": "subdivcert.smoothness:produce",
    "dfh2005": "subdivcert.papers.dfh2005:produce",
    "clly2006": "subdivcert.papers.clly2006:produce",
    "figures": "subdivcert.figures:produce",
    "regularity": "subdivcert.regularity.tables:produce",
}


@dataclass
class Context:
    out_dir: Path
    executor: object = None
    progress: Callable[[str], None] = lambda msg: None
    written: list = field(default_factory=list)
    bars: Optional[Callable] = None  # (total, desc) -> a progress bar (subdivcert.progress.bar); None: text lines

    def path(self, rel: str) -> Path:
        return self.out_dir / rel

    def write_text(self, rel: str, text: str) -> Path:
        p = self.path(rel)
        atomic_write_text(p, text)
        self.written.append(rel)
        return p

    def write_bytes(self, rel: str, data: bytes) -> Path:
        p = self.path(rel)
        atomic_write_bytes(p, data)
        self.written.append(rel)
        return p

    def write_json(self, rel: str, obj) -> Path:
        return self.write_text(rel, json_text(obj))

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


def run(out_dir, only: Optional[list[str]] = None, executor=None, progress=None, bars=None) -> list[Claim]:
    """Regenerate everything (or ``only`` some producers) into ``out_dir``.

    ``progress(msg)`` gets one line per stage; ``bars(total, desc)`` (optional)
    makes a progress bar for each long sweep.  Both are display only.

    The claims ledger is rewritten from all claims of this run merged with the
    rows already in the ledger for papers that were not re-run.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    progress = progress or (lambda msg: print(msg, file=sys.stderr, flush=True))
    ctx = Context(out_dir, executor, progress, bars=bars)
    names = only or available_producers()
    claims: list[Claim] = []
    for name in names:
        if name not in PRODUCERS:
            raise ValueError(f"unknown producer {name!r}; choose from {', '.join(PRODUCERS)}")
        mod, _, fn = PRODUCERS[name].partition(":")
        progress(f"[{name}] start")
        produced = getattr(importlib.import_module(mod), fn)(ctx) or []
        claims.extend(produced)
        progress(f"[{name}] done: {len(produced)} claims")
    if only:
        claims = _merge_with_existing(out_dir / "claims.csv", claims, {c.paper for c in claims})
    ctx.write_text("claims.csv", ledger_csv(claims))
    ctx.write_text("errata.md", errata_md(claims))
    write_manifest(out_dir)
    return claims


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
