"""Build the human-readable verification report ``proofs/report.tex`` into a PDF.

``python -m subdivcert.report build/report.pdf [--generated DIR] [--proofs DIR]``
(what ``make report`` runs):

1. writes the LaTeX that comes from data into the build directory (never into
   ``proofs/`` or ``generated/``):

   * ``claims.tex``: one macro per ledger row of ``generated/claims.csv``
     (so ``\\claim{dfh2005}{N2}{...}{...}`` in the prose prints the published
     value, ours, the status and the evidence) and one ``longtable`` per paper
     with every claim and its status;
   * ``tables_<paper>.tex``: an ``\\input`` of every ``generated/<paper>_*.tex``
     (found by name, so each generated table is compiled; ``make test``
     therefore shows every generated ``.tex`` compiles);
   * ``figures.tex``: ``\\includegraphics`` of every ``generated/figures/*.png``
     with the caption from ``figures/figures.json`` when present;
2. runs ``pdflatex -interaction=nonstopmode -halt-on-error`` twice in the
   build directory with ``\\gendir`` and ``\\builddir`` defined, and
3. exits 0, or non-zero with the first LaTeX error line (``! ...``) on stderr.

Nothing here is mathematics: the report only typesets what the producers and
the ledger already state.
"""
from __future__ import annotations

import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from .certificates import atomic_write_text, latex_escape
from .ledger import COLUMNS, STATUSES

# Unicode that appears in statements (Greek, relations, super/subscripts) -> LaTeX.
# The same map declares the characters in the preamble (for generated tables we do not escape).
UNICODE_TEX = {
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\varepsilon", "θ": r"\theta",
    "λ": r"\lambda", "μ": r"\mu", "π": r"\pi", "ρ": r"\rho", "σ": r"\sigma", "τ": r"\tau", "φ": r"\varphi",
    "ω": r"\omega", "Ω": r"\Omega", "Π": r"\Pi", "Σ": r"\Sigma", "Δ": r"\Delta", "ℓ": r"\ell",
    "≤": r"\le", "≥": r"\ge", "≠": r"\ne", "≈": r"\approx", "±": r"\pm", "×": r"\times", "·": r"\cdot",
    "−": "-", "∞": r"\infty", "→": r"\to", "←": r"\leftarrow", "↦": r"\mapsto", "∈": r"\in", "∉": r"\notin",
    "⊂": r"\subset", "⊆": r"\subseteq", "∪": r"\cup", "∩": r"\cap", "√": r"\surd", "∑": r"\sum",
    "∏": r"\prod", "‖": r"\|", "∣": r"\mid", "⌊": r"\lfloor", "⌋": r"\rfloor", "⌈": r"\lceil", "⌉": r"\rceil",
    "⁰": r"^{0}", "¹": r"^{1}", "²": r"^{2}", "³": r"^{3}", "⁴": r"^{4}", "⁵": r"^{5}", "⁶": r"^{6}",
    "⁷": r"^{7}", "⁸": r"^{8}", "⁹": r"^{9}", "⁻": r"^{-}", "⁺": r"^{+}", "⁽": r"^{(}", "⁾": r"^{)}",
    "₀": r"_{0}", "₁": r"_{1}", "₂": r"_{2}", "₃": r"_{3}", "ₙ": r"_{n}", "∀": r"\forall", "∃": r"\exists",
    "⇒": r"\Rightarrow", "⇔": r"\Leftrightarrow", "∘": r"\circ", "…": r"\ldots", "∼": r"\sim", "≡": r"\equiv",
}
TEXT_UNICODE = {"–": "--", "—": "---", "‘": "`", "’": "'", "“": "``", "”": "''", "§": r"\S{}", "ö": r"\"o", "é": r"\'e",
                "ü": r"\"u", "ä": r"\"a", "è": r"\`e", "á": r"\'a", "í": r"\'i", "ó": r"\'o", "ß": r"\ss{}", " ": "~"}


def tex_text(s) -> str:
    """Escape arbitrary ledger text for LaTeX text mode (also ``\\``, ``$`` and Unicode)."""
    s = str(s).replace("\\", "\x00")
    s = latex_escape(s).replace("$", r"\$").replace("\x00", r"\textbackslash{}")
    out = []
    for ch in s:
        if ord(ch) < 128:
            out.append(ch)
        elif ch in UNICODE_TEX:
            out.append(r"\ensuremath{" + UNICODE_TEX[ch] + "}")
        elif ch in TEXT_UNICODE:
            out.append(TEXT_UNICODE[ch])
        else:
            out.append(f"[U+{ord(ch):04X}]")
    s = "".join(out)
    # let long tokens (rationals, lists) break in narrow columns
    return re.sub(r"([/,;=])", r"\1\\allowbreak{}", s)


def unicode_preamble(unknown=()) -> str:
    """``\\DeclareUnicodeCharacter`` lines for the characters of :data:`UNICODE_TEX`,
    and a visible marker ``[U+XXXX]`` for each character in ``unknown``."""
    lines = []
    for ch, tex in sorted(UNICODE_TEX.items()):
        if tex in ("-",):
            continue
        lines.append(r"\DeclareUnicodeCharacter{%04X}{\ensuremath{%s}}" % (ord(ch), tex))
    for ch in sorted(set(unknown)):
        lines.append(r"\DeclareUnicodeCharacter{%04X}{\textbf{[U+%04X]}}" % (ord(ch), ord(ch)))
    return "\n".join(lines) + "\n"


# non-ASCII characters that utf8 inputenc with T1 fonts already typesets
_INPUTENC_KNOWN = set(TEXT_UNICODE) | set("àâäçèéêëîïôöùûüÿñÀÂÄÇÈÉÊËÎÏÔÖÙÛÜŸÑß§°«»¡¿£")


def unknown_characters(files) -> list[str]:
    """Characters in ``files`` that neither inputenc nor :data:`UNICODE_TEX` knows."""
    out = set()
    for f in files:
        for ch in Path(f).read_text(encoding="utf-8", errors="replace"):
            if ord(ch) > 127 and ch not in UNICODE_TEX and ch not in _INPUTENC_KNOWN:
                out.add(ch)
    return sorted(out)


# ------------------------------------------------------------------ ledger
def read_ledger(path: Path) -> list[dict]:
    if not path.exists():
        return []
    with open(path, newline="", encoding="utf-8") as fh:
        return [dict(r) for r in csv.DictReader(fh)]


def paper_key(paper: str) -> str:
    """``DFH2005`` -> ``dfh2005`` (the prefix of the generated files)."""
    return re.sub(r"[^a-z0-9]", "", paper.lower())


PAPER_SECTIONS = ("dfh2005", "clly2006")  # the papers report.tex has a section for (by paper_key)
_SAFE_ID = re.compile(r"^[A-Za-z0-9_=:./+\-]+$")


def claims_tex(rows: list[dict]) -> str:
    """Macros ``\\claim@<paper>@<id>@<field>`` and a longtable per paper."""
    out = ["% generated by subdivcert.report from generated/claims.csv; do not edit", r"\makeatletter"]
    for r in rows:
        if not (_SAFE_ID.match(r.get("paper", "")) and _SAFE_ID.match(r.get("claim_id", ""))):
            continue  # still listed in the ledger table below
        key = paper_key(r["paper"])
        for f in COLUMNS:
            if f in ("paper", "claim_id"):
                continue
            out.append(r"\expandafter\def\csname claim@%s@%s@%s\endcsname{%s}"
                       % (key, r["claim_id"], f, tex_text(r.get(f, "") or "")))
        out.append(r"\expandafter\def\csname claim@%s@%s@known\endcsname{1}" % (key, r["claim_id"]))
    out.append(r"\makeatother")
    papers = sorted({r["paper"] for r in rows})
    # summary table
    out += [r"\newcommand{\claimsummary}{%", r"\begin{tabular}{l" + "r" * (len(STATUSES) + 1) + "}", r"\toprule",
            "paper & " + " & ".join(STATUSES) + r" & total \\", r"\midrule"]
    for p in papers:
        rs = [r for r in rows if r["paper"] == p]
        out.append(tex_text(p) + " & " + " & ".join(str(sum(1 for r in rs if r["status"] == s)) for s in STATUSES)
                   + f" & {len(rs)} " + r"\\")
    out.append(r"all & " + " & ".join(str(sum(1 for r in rows if r["status"] == s)) for s in STATUSES) + f" & {len(rows)} " + r"\\")
    out += [r"\bottomrule", r"\end{tabular}}"]
    # per-paper ledgers
    out.append(r"\newcommand{\claimledger}[1]{\csname claimledger@#1\endcsname}")
    for p in papers:
        rs = sorted((r for r in rows if r["paper"] == p), key=lambda r: r["claim_id"])
        col = r">{\raggedright\arraybackslash}p{%s\textwidth}"
        body = [r"\begingroup\footnotesize\sloppy",
                r"\begin{longtable}{@{}" + "".join(col % w for w in ("0.15", "0.27", "0.19", "0.19", "0.09")) + "@{}}",
                r"\toprule claim (location) & statement & published & ours & status \\ \midrule \endhead",
                r"\bottomrule \endfoot"]
        for r in rs:
            body.append(r"\texttt{%s} (%s) & %s & %s & %s & \status{%s} \\"
                        % (tex_text(r["claim_id"]), tex_text(r["location"]), tex_text(r["statement"]),
                           tex_text(r["published"]), tex_text(r["ours"]), tex_text(r["status"])))
        body.append(r"\end{longtable}\endgroup")
        out.append(r"\expandafter\def\csname claimledger@%s\endcsname{%%" % paper_key(p))
        out += body
        out.append("}")
    # ledgers of papers the prose of report.tex does not have a section for
    others = [p for p in papers if paper_key(p) not in PAPER_SECTIONS]
    out.append(r"\newcommand{\otherledgers}{%")
    if others:
        out.append(r"\FloatBarrier\section{Other ledger rows}")
    for p in others:
        out.append(r"\subsection{Ledger: %s}\ledger{%s}" % (tex_text(p), paper_key(p)))
    out.append("}")
    return "\n".join(out) + "\n"


def tables_tex(gen: Path, prefix: str) -> str:
    """``\\input`` every ``gen/<prefix>*.tex`` (sorted), each after a heading naming the file."""
    files = sorted(gen.glob(prefix + "*.tex"))
    out = [f"% generated by subdivcert.report: every {prefix}*.tex in generated/"]
    if not files:
        out.append(r"\emph{No generated tables \texttt{%s} in this build.}" % tex_text(prefix + "*.tex"))
    for f in files:
        out.append(r"\par\medskip\noindent\textbf{\texttt{generated/%s}}\par\nopagebreak" % tex_text(f.name))
        out.append(r"\begingroup\small\gentables\input{\gendir/%s}\endgroup" % f.name)
        out.append(r"\FloatBarrier")
    return "\n".join(out) + "\n"


def figures_tex(gen: Path) -> str:
    import json

    figdir = gen / "figures"
    pngs = sorted(figdir.glob("*.png")) if figdir.is_dir() else []
    captions = {}
    idx = figdir / "figures.json"
    if idx.exists():
        try:
            captions = {k: v.get("caption", "") for k, v in json.loads(idx.read_text()).items()}
        except (ValueError, AttributeError):
            captions = {}
    out = ["% generated by subdivcert.report: every generated/figures/*.png"]
    if not pngs:
        out.append(r"\emph{No figures in this build (\texttt{generated/figures/} is empty or absent).}")
    for p in pngs:
        cap = captions.get(p.stem, "") or p.stem
        out += [r"\begin{figure}[htbp]\centering",
                r"\IfFileExists{\gendir/figures/%s}{\includegraphics[width=0.8\textwidth,height=0.4\textheight,keepaspectratio]{\gendir/figures/%s}}{\fbox{missing %s}}"
                % (p.name, p.name, tex_text(p.name)),
                r"\caption{%s (\texttt{generated/figures/%s}; estimate-level plot)}" % (tex_text(cap), tex_text(p.name)),
                r"\end{figure}", r"\FloatBarrier"]
    return "\n".join(out) + "\n"


def write_inputs(gen: Path, build: Path) -> list[str]:
    """Write the data-driven LaTeX into ``build``; returns the file names."""
    build.mkdir(parents=True, exist_ok=True)
    rows = read_ledger(gen / "claims.csv")
    files = {
        "claims.tex": claims_tex(rows),
        "tables_dfh2005.tex": tables_tex(gen, "dfh2005_"),
        "tables_clly2006.tex": tables_tex(gen, "clly2006_"),
        "tables_core.tex": tables_tex(gen, "schemes"),
        "figures.tex": figures_tex(gen),
    }
    unknown = unknown_characters(sorted(gen.glob("*.tex")))
    if unknown:
        print("subdivcert.report: warning: generated tables use characters LaTeX does not know, shown as [U+XXXX]: "
              + " ".join(f"U+{ord(c):04X}" for c in unknown), file=sys.stderr)
    files["unicode.tex"] = unicode_preamble(unknown)
    for name, text in files.items():
        atomic_write_text(build / name, text)
    return sorted(files)


# ------------------------------------------------------------------ pdflatex
class ReportError(RuntimeError):
    """LaTeX failed; the message is the first error line of the log."""


def first_error(log: str) -> str:
    lines = log.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("!"):
            where = next((l.strip() for l in lines[i + 1:i + 12] if re.match(r"^l\.\d+", l)), "")
            return (line + (" at " + where if where else "")).strip()
    m = re.search(r"^.*(Fatal error|Emergency stop).*$", log, re.M)
    return m.group(0) if m else "pdflatex failed (no error line in the log)"


def _tex_path(p: Path) -> str:
    s = p.resolve().as_posix()
    if re.search(r"[\s%#{}\\$&~^]", s):
        raise ReportError(f"path {s!r} contains characters LaTeX cannot read; build from a simpler path")
    return s


def build(pdf: Path, gen: Path, proofs: Path, runs: int = 2, pdflatex: str = "pdflatex") -> Path:
    """Compile ``proofs/report.tex`` to ``pdf``.  Raises ReportError with the first LaTeX error."""
    exe = shutil.which(pdflatex)
    if exe is None:
        raise ReportError("pdflatex not found: install texlive-latex-recommended texlive-latex-extra "
                          "texlive-fonts-recommended lmodern (see .ci/run)")
    src = proofs / "report.tex"
    if not src.exists():
        raise ReportError(f"{src} not found")
    pdf = Path(pdf)
    if pdf.suffix != ".pdf":
        raise ReportError(f"output must end in .pdf (got {pdf})")
    bdir = pdf.parent
    write_inputs(gen, bdir)
    job = pdf.stem
    gd = _tex_path(gen) if gen.exists() else _tex_path(bdir / "__no_generated__")
    cmdline = (r"\def\gendir{%s}\def\builddir{%s}\def\proofsdir{%s}\input{%s}"
               % (gd, _tex_path(bdir), _tex_path(proofs), _tex_path(src)))
    env = dict(os.environ)
    env["TEXINPUTS"] = os.pathsep.join([str(proofs.resolve()), str(bdir.resolve()), ""])
    for _ in range(runs):
        r = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                            f"-jobname={job}", f"-output-directory={bdir.resolve()}", cmdline],
                           cwd=bdir, env=env, capture_output=True, text=True, errors="replace", timeout=600)
        if r.returncode != 0:
            log_path = bdir / f"{job}.log"
            log = log_path.read_text(errors="replace") if log_path.exists() else r.stdout
            raise ReportError(first_error(log) + f" (log: {log_path})")
    return pdf


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m subdivcert.report",
                                description="Build the verification report (proofs/report.tex) into a PDF.",
                                epilog="example:\n  python -m subdivcert.report build/report.pdf   # make report",
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("pdf", nargs="?", default="build/report.pdf")
    p.add_argument("--generated", default="generated", help="the generated/ directory (default: ./generated)")
    p.add_argument("--proofs", default="proofs", help="the directory holding report.tex (default: ./proofs)")
    p.add_argument("--runs", type=int, default=2, help="pdflatex passes (default 2, for references)")
    try:
        args = p.parse_args(argv)
    except SystemExit as e:
        return int(e.code or 0)
    try:
        out = build(Path(args.pdf), Path(args.generated), Path(args.proofs), args.runs)
    except (ReportError, OSError, subprocess.TimeoutExpired) as e:
        print(f"subdivcert.report: {str(e).splitlines()[0] if str(e) else type(e).__name__}", file=sys.stderr)
        return 1
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
