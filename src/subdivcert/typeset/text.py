"""Text to LaTeX: escaping, and the Unicode characters the ledger and the tables use."""
from __future__ import annotations

import re
from pathlib import Path

from ..certificates import latex_escape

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
