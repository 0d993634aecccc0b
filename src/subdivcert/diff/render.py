"""The three renderings of a diff report: text (terminal), JSON (``subdivcert-diff/1``), Markdown.

Every number in them is the exact text of a change (:mod:`.change`): exact
rationals, or proved enclosures printed with outward rounding.  Long cells are
cut for the terminal and the pull-request comment (marked ``[cut]``); the JSON
keeps everything.
"""
from __future__ import annotations

import json

from .change import CLASSES, SEMANTIC, TITLES

SCHEMA = "subdivcert-diff/1"
MD_ROWS_PER_CLASS = 40  # a pull-request comment stays short (GitHub caps comments at 65536 characters)


def counts(changes) -> dict[str, int]:
    return {c: sum(1 for x in changes if x.cls == c) for c in CLASSES}


def headline(report) -> str:
    n = counts(report.changes)
    sem = sum(n[c] for c in SEMANTIC)
    rest = [f"{n[c]} {TITLES[c]}" for c in ("proof", "bytes") if n[c]]
    if sem == 0:
        tail = f"{report.files} file{'s' * (report.files != 1)} compared" + ("; " + ", ".join(rest) if rest else ", byte-identical" if not report.changes else "")
        return f"no semantic change ({tail})"
    parts = ", ".join(f"{n[c]} {TITLES[c]}" for c in CLASSES[:4] if n[c])
    return f"{sem} semantic change{'s' * (sem != 1)} ({parts})" + ("; " + ", ".join(rest) if rest else "") + f"; {report.files} file{'s' * (report.files != 1)} compared"


def _cut(s, n: int) -> str:
    if s is None:
        return ""
    s = str(s).replace("\n", " ")
    return s if len(s) <= n else s[: n - 6] + " [cut]"


def _pair(old, new, n: int) -> tuple[str, str]:
    """Old and new cut to ``n`` characters; two long texts that share a long beginning are shown
    from a little before their first difference (``...`` marks what is left out)."""
    if old is None or new is None:
        return _cut(old, n), _cut(new, n)
    a, b = str(old).replace("\n", " "), str(new).replace("\n", " ")
    k = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    if max(len(a), len(b)) > n and k > 24:
        a, b = "..." + a[k - 16:], "..." + b[k - 16:]
    return _cut(a, n), _cut(b, n)


def text(report) -> str:
    lines = [f"subdivcert diff {report.old} {report.new}"]
    for c in report.changes:
        loc = " ".join(x for x in (c.file, c.where) if x)
        head = f"[{TITLES[c.cls]}] {loc}: {c.what}" if c.what else f"[{TITLES[c.cls]}] {loc}"
        if c.old is not None or c.new is not None:
            o, n = _pair(c.old, c.new, 70)
            one = f"{head}: {o or '-'} -> {n or '-'}"
            if len(one) <= 150:
                lines.append(one)
            else:
                o, n = _pair(c.old, c.new, 300)
                lines += [head, f"    old: {o or '-'}", f"    new: {n or '-'}"]
        else:
            lines.append(head)
        if c.detail:
            lines.append(f"    {c.detail}")
        if c.claims and c.cls != "bytes":
            lines.append(f"    cited by: {', '.join(c.claims[:8])}" + (f" and {len(c.claims) - 8} more" if len(c.claims) > 8 else ""))
    lines.append(headline(report))
    return "\n".join(lines) + "\n"


def as_json(report) -> str:
    obj = {"schema": SCHEMA, "old": str(report.old), "new": str(report.new), "files_compared": report.files,
           "semantic": report.semantic, "counts": counts(report.changes), "changes": [c.record() for c in report.changes]}
    return json.dumps(obj, sort_keys=True, indent=1, ensure_ascii=False) + "\n"


def _md(s, n: int = 120) -> str:
    return _cut(s, n).replace("|", "\\|").replace("`", "'")


def markdown(report) -> str:
    n = counts(report.changes)
    out = [f"### subdivcert diff: {headline(report)}", "",
           f"`{report.old}` → `{report.new}`", ""]
    if report.changes:
        out += ["| class | changes |", "| --- | ---: |"] + [f"| {TITLES[c]} | {n[c]} |" for c in CLASSES if n[c]] + [""]
    for cls in CLASSES:
        rows = [c for c in report.changes if c.cls == cls]
        if not rows:
            continue
        table = ["| file | where | what | old | new | detail |", "| --- | --- | --- | --- | --- | --- |"]
        for c in rows[:MD_ROWS_PER_CLASS]:
            o, n_ = _pair(c.old, c.new, 120)
            where = (c.where + (f" (cited by {', '.join(c.claims[:3])}{' …' if len(c.claims) > 3 else ''})" if c.claims and cls != "bytes" else "")).strip()
            table.append(f"| `{_md(c.file, 80)}` | {_md(where)} | {_md(c.what, 40)} | {_md(o)} | {_md(n_)} | {_md(c.detail, 160)} |")
        if len(rows) > MD_ROWS_PER_CLASS:
            table.append(f"| … | {len(rows) - MD_ROWS_PER_CLASS} more: run `subdivcert diff` locally | | | | |")
        if cls in SEMANTIC:
            out += [f"#### {TITLES[cls]} ({len(rows)})", ""] + table + [""]
        else:
            out += [f"<details><summary>{TITLES[cls]} ({len(rows)})</summary>", ""] + table + ["", "</details>", ""]
    return "\n".join(out).rstrip() + "\n"
