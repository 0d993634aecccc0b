"""The claims ledger (``generated/claims.csv``) and the errata written from it.

One :class:`Claim` per published claim or value.  ``status`` is one of
``reproduced`` | ``differs`` | ``improved`` | ``unverifiable``.  ``evidence``
is free text used by the errata for ``differs`` rows (e.g. the exact N_13 at
the published endpoint); ``certificate`` names the file (and row) that proves
``ours``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable

from .certificates import csv_text

STATUSES = ("reproduced", "differs", "improved", "unverifiable")
COLUMNS = ["paper", "claim_id", "location", "statement", "published", "ours", "status", "certificate", "evidence"]


@dataclass
class Claim:
    paper: str
    claim_id: str
    location: str
    statement: str
    published: str
    ours: str
    status: str
    certificate: str = ""
    evidence: str = ""

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"bad status {self.status!r}")

    def row(self):
        return [getattr(self, c) for c in COLUMNS]


def ledger_csv(claims: Iterable[Claim]) -> str:
    cl = sorted(claims, key=lambda c: (c.paper, c.claim_id))
    return csv_text(COLUMNS, [c.row() for c in cl])


def _entry(c: Claim) -> list[str]:
    lines = [f"- **{c.claim_id}** ({c.location}): {c.statement}", f"  - published: {c.published}", f"  - ours: {c.ours}"]
    if c.evidence:
        lines.append(f"  - evidence: {c.evidence}")
    if c.certificate:
        lines.append(f"  - certificate: `{c.certificate}`")
    return lines


def errata_md(claims: Iterable[Claim]) -> str:
    cl = sorted(claims, key=lambda c: (c.paper, c.claim_id))
    out = ["# Errata and improvements", "", "Written from `claims.csv` by `subdivcert reproduce`; do not edit.", ""]
    counts = {s: sum(1 for c in cl if c.status == s) for s in STATUSES}
    out.append("Claims by status: " + ", ".join(f"{s} {counts[s]}" for s in STATUSES) + ".")
    out.append("")
    for paper in sorted({c.paper for c in cl}):
        rows = [c for c in cl if c.paper == paper]
        diff = [c for c in rows if c.status == "differs"]
        imp = [c for c in rows if c.status == "improved"]
        unv = [c for c in rows if c.status == "unverifiable"]
        out.append(f"## {paper}")
        out.append("")
        for title, group in (("Differs from the published value", diff), ("Improved beyond the paper", imp)):
            out += [f"### {title}", ""]
            if not group:
                out.append("None.")
            for c in group:
                out += _entry(c)
            out.append("")
        if unv:
            out.append("### Not verifiable here")
            out.append("")
            for c in unv:
                out.append(f"- **{c.claim_id}** ({c.location}): {c.statement} — {c.evidence}")
            out.append("")
    return "\n".join(out).rstrip() + "\n"
