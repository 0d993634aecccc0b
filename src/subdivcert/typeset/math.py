"""Mathematics to LaTeX: numbers, SymPy formulas, and the pseudo-mathematics of ledger prose.

Conventions, fixed once for the whole report (and every generated ``.tex`` table):

* a **rational** number prints as ``p/q`` (inline slash, never ``\\frac``), with a
  true minus sign: :func:`rational`;
* a **formula** (polynomial, rational function, Laurent symbol) is SymPy's
  ``latex()`` of the parsed expression, so a quotient inside a formula is a
  ``\\frac`` (SymPy's ``fold_short_frac`` is not used: it prints ``105/(128 z)``
  as the ambiguous ``105 / 128 z``): :func:`formula`;
* a **decimal** keeps the digits it was given (they are the certified or
  printed digits: nothing is rounded here) and gets a true minus sign;
  scientific notation ``1.2e-08`` becomes ``1.2\\times10^{-8}``: :func:`decimal`;
* ledger **prose** (``"C^2 for every w in (0, 1/48], by l up to 12"``) is set as
  text with its mathematical pieces in math mode: :func:`prose`.  The
  conversion is syntactic and conservative: a piece it does not recognise is
  escaped as text, so nothing is lost and LaTeX always compiles.

Nothing here computes mathematics: these functions only change how a string
that some producer wrote looks.
"""
from __future__ import annotations

import re
from fractions import Fraction
from functools import lru_cache

from ..certificates import latex_escape
from .text import UNICODE_TEX, tex_text

GREEK = {"alpha": r"\alpha", "beta": r"\beta", "gamma": r"\gamma", "delta": r"\delta", "epsilon": r"\varepsilon",
         "theta": r"\theta", "lambda": r"\lambda", "mu": r"\mu", "pi": r"\pi", "rho": r"\rho", "sigma": r"\sigma",
         "tau": r"\tau", "phi": r"\varphi", "omega": r"\omega", "ell": r"\ell", "kappa": r"\kappa", "Delta": r"\Delta"}
FUNCTIONS = {"sqrt", "log2", "log", "max", "min", "floor", "ceil", "exp", "sin", "cos", "Abs", "abs", "det", "sup", "inf"}
FUNC_TEX = {"log": r"\log", "max": r"\max", "min": r"\min", "exp": r"\exp", "sin": r"\sin", "cos": r"\cos",
            "det": r"\det", "sup": r"\sup", "inf": r"\inf"}
SYMBOLS = ("w", "z", "t", "x", "omega", "i", "n", "h", "L", "N")

# ------------------------------------------------------------------ numbers
_NUM = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")
_RAT = re.compile(r"^[+-]?\d+(/\d+)?$")


def is_number(s: str) -> bool:
    return bool(_NUM.match(s.strip())) or bool(_RAT.match(s.strip()))


def minus(s: str) -> str:
    """A leading ``-`` as a math minus (the string is meant for math mode)."""
    return s


def rational(q) -> str:
    """``p/q`` for math mode (``-5/128``, ``3``)."""
    q = Fraction(q)
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def decimal(s: str) -> str:
    """A decimal string for math mode, digits unchanged; ``1.2e-08`` -> ``1.2\\times10^{-8}``."""
    s = s.strip()
    m = re.match(r"^([+-]?)(\d+(?:\.\d*)?|\.\d+)[eE]([+-]?\d+)$", s)
    if m:
        sign, mant, ex = m.groups()
        e = int(ex)
        if mant.strip("0.") == "":
            return "0"
        return rf"{sign}{mant}\times10^{{{e}}}"
    return s


def sci(x: float, digits: int = 3) -> str:
    """``x`` in scientific notation with ``digits`` significant digits, for math mode (an estimate's format)."""
    if x == 0:
        return "0"
    mant, ex = f"{x:.{digits - 1}e}".split("e")
    return rf"{mant}\times10^{{{int(ex)}}}"


def number(s: str) -> str:
    """A rational or decimal string for math mode."""
    s = s.strip()
    if _RAT.match(s):
        return rational(Fraction(s))
    return decimal(s)


# ------------------------------------------------------------------ SymPy formulas
@lru_cache(maxsize=None)
def _sympy_names():
    import sympy

    class log2(sympy.Function):  # noqa: N801 - the name as written in the data
        """log base 2, kept unevaluated so that it prints as written."""

        def _latex(self, printer):
            return r"\log_2\left(%s\right)" % printer._print(self.args[0])

    names = {s: sympy.Symbol(s) for s in SYMBOLS}
    names["omega"] = sympy.Symbol("omega")
    names.update({"log2": log2, "sqrt": sympy.sqrt, "Abs": sympy.Abs})
    return names


@lru_cache(maxsize=4096)
def formula(s: str) -> str | None:
    """SymPy's ``latex()`` of the expression ``s`` (SymPy syntax: ``*``, ``**``, ``/``), or None when it
    does not parse.  ``|e|`` is read as ``Abs(e)`` (no nesting).  Parsed unevaluated, so the formula keeps
    the form it was written in."""
    import sympy
    from sympy.parsing.sympy_parser import parse_expr

    src = re.sub(r"\|([^|]+)\|", r"Abs(\1)", s.strip())
    if not src or re.search(r"[^\w\s.*/+\-()^]", src):
        return None
    src = src.replace("^", "**")
    names = _sympy_names()
    for word in re.findall(r"[A-Za-z_]\w*", src):
        if word not in names:
            return None
    try:
        # evaluate=False: the formula as the producer wrote it (SymPy would distribute -1 and numbers)
        expr = parse_expr(src, local_dict=dict(names), evaluate=False)
    except Exception:  # SyntaxError, TokenError, TypeError: not a formula; the caller sets it as text
        return None
    if not isinstance(expr, sympy.Basic):
        return None
    # a sum keeps its written order of terms (a Laurent symbol stays in powers of z); a product or
    # quotient is printed in SymPy's order, which puts a numerator's terms by degree
    tex = sympy.latex(expr, order="none" if expr.is_Add else None)
    tex = re.sub(r"(?<![\d.}])1 \\frac\{1\}", r"\\frac{1}", tex)  # unevaluated 1*(1/z)
    return _breakable_fraction(tex)


LONG_FRACTION = 70  # a \frac whose numerator is longer than this (in LaTeX) is written (num)/(den), so it can break


def _breakable_fraction(tex: str) -> str:
    """``\\frac{num}{den}`` (the whole formula, possibly negated) with a long ``num`` becomes
    ``(num)/(den)`` in-line, which TeX can break after each ``+`` / ``-``; a ``\\frac`` cannot break."""
    m = re.match(r"^(- )?\\frac\{", tex)
    if not m:
        return tex
    i = m.end() - 1
    j = _close(tex, i)
    if j is None or tex[j + 1:j + 2] != "{":
        return tex
    k = _close(tex, j + 1)
    if k is None or k != len(tex) - 1:
        return tex
    num, den = tex[i + 1:j], tex[j + 2:k]
    if len(num) <= LONG_FRACTION:
        return tex
    simple = re.fullmatch(r"[\w{}^]+", den) is not None
    return f"{m.group(1) or ''}\\bigl({num}\\bigr) / " + (den if simple else f"\\bigl({den}\\bigr)")


def polynomial(coeffs, var: str = "t") -> str:
    """LaTeX of ``sum_k coeffs[k] var^k`` (integer coefficients, ascending), highest degree first."""
    import sympy

    x = sympy.Symbol({"omega": "omega"}.get(var, var))
    expr = sum(int(c) * x ** k for k, c in enumerate(coeffs))
    return sympy.latex(sympy.Poly(expr, x).as_expr() if expr != 0 else sympy.Integer(0))


# ------------------------------------------------------------------ prose with mathematics in it
_IDENT = re.compile(r"""
    (?P<base>log2|[A-Za-z]+)
    (?P<sub>_(?:\{[^{}]*\}|\([-+]?[A-Za-z0-9]+\)|[-+]?[A-Za-z0-9]+))?
    (?P<sup>\^(?:\{[^{}]*\}|\[[^\]]*\]|\([^()]*\)|[-+]?[A-Za-z0-9]+))?
    (?P<star>\*(?![*\w(]))?
    (?P<prime>'+)?
""", re.X)
_SCI = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)[eE][+-]?\d+")
_PLAIN_NUM = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)")
_ENGLISH_SINGLE = {"a", "A", "I"}
_RELATION = re.compile(r"<=|>=|!=|==|->|<|>|=|\+-")


def _math_word(m: re.Match, text: str) -> bool:
    """Is this identifier mathematics?  (``C^2``, ``N_13``, ``omega``, ``x``, ``phi'``, ``T(w)``; not ``a``, ``DD``, ``the``.)"""
    base = m.group("base")
    after = text[m.end():m.end() + 1]
    decorated = bool(m.group("sub") or m.group("sup") or m.group("prime") or m.group("star"))
    if base in GREEK or base == "l":
        return True
    if base in FUNCTIONS:
        return after in "({" and after != "" or (base == "sqrt" and after == " ")
    if base == "mod":
        return True
    if len(base) == 1:
        return decorated or after == "(" or base not in _ENGLISH_SINGLE
    return decorated and base[0].isupper() and len(base) <= 2  # e.g. S_L, N_13 handled above; 'DD' alone is text


def _ident_tex(m: re.Match) -> str:
    base, sub, sup, star, prime = (m.group(k) or "" for k in ("base", "sub", "sup", "star", "prime"))
    if base == "l":
        out = r"\ell"
    elif base in GREEK:
        out = GREEK[base]
    elif base in FUNC_TEX:
        out = FUNC_TEX[base]
    elif base == "log2":
        out = r"\log_2"
    elif base in ("floor", "ceil", "sqrt", "abs", "Abs"):
        out = r"\operatorname{" + base + "}"
    else:
        out = base if len(base) == 1 else r"\mathrm{" + base + "}"
    if sub:
        s = sub[1:].strip("{}")
        if s.startswith("(") and s.endswith(")"):
            s = s[1:-1]
        out += "_{" + _inner(s) + "}"
    if sup:
        s = sup[1:]
        if s[0] in "{(":
            s = s[1:-1]
        out += "^{" + _inner(s) + "}"
    if star:
        out += "^*"
    out += prime
    return out


def _inner(s: str) -> str:
    """Math inside a sub/superscript or a bracket: identifiers, numbers and operators."""
    return _math_run(s)


def _math_run(s: str) -> str:
    """Rule-based conversion of a piece that is mathematics (already cut out of the prose)."""
    out = []
    i = 0
    while i < len(s):
        ch = s[i]
        rel = _RELATION.match(s, i)
        if rel:
            out.append({"<=": r"\le ", ">=": r"\ge ", "!=": r"\ne ", "==": "=", "->": r"\to ", "<": "<", ">": ">",
                        "=": "=", "+-": r"\pm "}[rel.group()])
            i = rel.end()
            continue
        if s.startswith("||", i):
            out.append(r"\|")
            i += 2
            continue
        if s.startswith("..", i):
            out.append(r"\ldots ")
            i += 2
            while i < len(s) and s[i] == ".":
                i += 1
            continue
        m = _SCI.match(s, i)
        if m and (i == 0 or not s[i - 1].isalnum()):
            out.append(decimal(m.group()))
            i = m.end()
            continue
        m = _PLAIN_NUM.match(s, i)
        if m and (i == 0 or not (s[i - 1].isalpha() or s[i - 1] == "_")):
            out.append(breakable_digits(m.group()))
            i = m.end()
            continue
        m = _IDENT.match(s, i)
        if m and ch.isascii() and ch.isalpha():
            word = m.group("base")
            if word == "sqrt" and s[m.end():m.end() + 1] == "(":
                j = _close(s, m.end())
                if j is not None:
                    out.append(r"\sqrt{" + _math_run(s[m.end() + 1:j]) + "}")
                    i = j + 1
                    continue
            if word == "sqrt" and re.match(r" \d+", s[m.end():]):
                d = re.match(r" (\d+)", s[m.end():])
                out.append(r"\sqrt{" + d.group(1) + "}")
                i = m.end() + d.end()
                continue
            if word in ("floor", "ceil") and s[m.end():m.end() + 1] == "(":
                j = _close(s, m.end())
                if j is not None:
                    l, r = (r"\lfloor ", r"\rfloor ") if word == "floor" else (r"\lceil ", r"\rceil ")
                    out.append(l + _math_run(s[m.end() + 1:j]) + r)
                    i = j + 1
                    continue
            if word == "mod":
                out.append(r"\bmod ")
                i = m.end()
                continue
            if len(word) > 1 and word not in GREEK and word not in FUNCTIONS and word != "mod":
                out.append(r"\text{" + latex_escape(m.group()) + "}")
            else:
                out.append(_ident_tex(m))
            i = m.end()
            continue
        if ch == "^":
            sup, i = _superscript(s, i + 1)
            out.append("^{" + sup + "}")
            continue
        if ch == "/" and len(re.match(r"[\d.]*", s[i + 1:]).group()) >= 8:
            out.append(r"/\allowbreak ")  # a long rational p/q may break after the slash
            i += 1
            continue
        if ch == "*":
            # 7*w -> 7w (implicit product after a number); otherwise a centred dot
            prev, nxt = s[i - 1:i], s[i + 1:i + 2]
            out.append("" if (prev.isdigit() and nxt.isalpha()) else r"\cdot ")
        elif ch == ",":
            out.append(r",\allowbreak ")  # a list in math may break after each comma
        elif ch in "{}":
            out.append("\\" + ch)
        elif ch in "#$%&~":
            out.append(latex_escape(ch).replace("$", r"\$"))
        elif ch == "_":
            out.append(r"\_")
        elif ch == "\\":
            out.append(r"\backslash ")
        elif ch == " ":
            before = s[:i].rstrip()[-1:]
            after = s[i:].lstrip()[:1]
            if before and after and (before.isalnum() or before in ")]}'") and (after.isalnum() or after in "(["):
                out.append(r"\ \allowbreak ")  # two atoms side by side ("-7/128 105/128"): apart, breakable
            else:
                out.append(" ")
        elif ord(ch) > 127:
            out.append(_unicode_math(ch))
        else:
            out.append(ch)
        i += 1
    return "".join(out).strip()


def breakable_digits(num: str, every: int = 10, longer_than: int = 24) -> str:
    """A long digit string with a (math-mode) break point after every ``every`` digits."""
    if len(num) <= longer_than:
        return num
    return re.sub(r"(\d{%d})(?=\d)" % every, r"\1\\allowbreak ", num)


def _superscript(s: str, i: int) -> tuple[str, int]:
    """The LaTeX of the exponent starting at ``s[i]`` (after a ``^``) and the index after it."""
    if i < len(s) and s[i] in "([{":
        j = _close(s, i)
        if j is not None:
            inner = s[i + 1:j]
            return (("[" + _math_run(inner) + "]") if s[i] == "[" else _math_run(inner)), j + 1
    m = re.match(r"[-+]?(?:[A-Za-z]+\d*|\d+)", s[i:])
    if not m:
        return "", i
    j = i + m.end()
    if m.group().lstrip("+-") in FUNCTIONS | {"floor", "ceil"} and j < len(s) and s[j] == "(":
        k = _close(s, j)
        if k is not None:
            return _math_run(s[i:k + 1]), k + 1
    return _math_run(m.group()), j


def tex_text_plain(s) -> str:
    """Plain text, escaped (no math detection)."""
    return tex_text(s)


def _unicode_math(ch: str) -> str:
    return UNICODE_TEX.get(ch, r"\text{" + ch + "}")


def _close(s: str, i: int):
    """Index of the bracket closing the one at ``s[i]`` (any of ()[]{}), or None."""
    depth = 0
    for j in range(i, len(s)):
        if s[j] in "([{":
            depth += 1
        elif s[j] in ")]}":
            depth -= 1
            if depth == 0:
                return j
    return None


# characters a math piece of the prose may contain (words are checked one by one)
_MATHCHARS = set("0123456789.+-*/^_=<>!|()[]{}' ,")


def _split_pieces(text: str) -> list[tuple[bool, str]]:
    """Cut ``text`` into ``(is_math, piece)`` runs."""
    pieces: list[tuple[bool, str]] = []
    i = 0
    n = len(text)
    buf = ""

    def flush_text():
        nonlocal buf
        if buf:
            pieces.append((False, buf))
            buf = ""

    while i < n:
        j = _scan_math(text, i)
        if j > i:
            raw = text[i:j]
            lead = len(raw) - len(raw.lstrip())
            core = raw.strip()
            buf += raw[:lead]
            flush_text()
            pieces.append((True, core))
            buf += raw[lead + len(core):]
            i = j
        else:
            m = re.match(r"[A-Za-z]+|\S|\s+", text[i:])
            buf += m.group()
            i += m.end()
    flush_text()
    return pieces


def _scan_math(text: str, i: int) -> int:
    """End of the longest mathematical piece starting at ``i`` (``i`` itself if there is none)."""
    if i > 0 and (text[i - 1].isalnum() or text[i - 1] in "_^"):
        return i
    j = i
    last_good = i
    depth = 0
    signal = False
    n = len(text)
    while j < n:
        ch = text[j]
        if ch.isascii() and ch.isalpha():
            m = _IDENT.match(text, j)
            if not _math_word(m, text):
                break
            j = m.end()
            signal = True
        elif ch in _MATHCHARS:
            if ch in "([{":
                depth += 1
            elif ch in ")]}":
                if depth == 0:
                    break
                depth -= 1
            elif ch == "," and depth == 0:
                break  # a list of values: each item is its own piece
            elif ch in "=<>^_|*" or (ch in "+-" and j + 1 < n and (text[j + 1].isdigit() or text[j + 1] == ".")):
                signal = signal or ch in "=<>^_|*" or ch == "-"
            j += 1
        else:
            break
        if depth == 0:
            k = j
            while k > i and text[k - 1] in " ,=+-*/<>(" and not (text[k - 1] == "*" and text[k - 2:k - 1].isalpha()):
                k -= 1
            if k > i:
                last_good = k
    piece = text[i:last_good]
    if not piece.strip():
        return i
    core = piece.strip()
    if _SCI.fullmatch(core) or re.fullmatch(r"[+-]?\d+/\d+", core):
        signal = True
    if not signal:
        return i
    return last_good


def prose(text) -> str:
    """LaTeX for a ledger string: text escaped, mathematical pieces in ``$...$``.

    SymPy pieces (with ``*`` or ``**``) go through :func:`formula`; other pieces through
    rule-based conversion (``C^2`` -> ``$C^{2}$``, ``l <= 16`` -> ``$\\ell \\le 16$``,
    ``N_ell`` -> ``$N_{\\ell}$``, ``omega_0`` -> ``$\\omega_{0}$``, ``1e-13`` -> ``$10^{-13}$``).
    """
    out = []
    for is_math, piece in _split_pieces(str(text)):
        if not is_math:
            out.append(tex_text(piece))
            continue
        out.append("$" + math_piece(piece) + "$")
    return "".join(out)


_NUMBER_LIST = re.compile(r"^[-+]?[\d./]+(?:\s+(?:\|\s+)?[-+]?[\d./]+)+$")


def number_list(piece: str) -> str:
    """``"-7/128 105/128 | -5/128 35/128"`` (numbers separated by blanks, groups by ``|``) as a list."""
    groups = [g.split() for g in piece.split("|")]
    return r"\ \mid\ ".join(r",\allowbreak\ ".join(number(x) for x in g) for g in groups)


def math_piece(piece: str) -> str:
    """Math-mode LaTeX of a piece of pseudo-mathematics (relations split, SymPy sides via :func:`formula`)."""
    if _NUMBER_LIST.match(piece.strip()):
        return number_list(piece.strip())
    parts = re.split(r"(->|<=|>=|!=|==|<|>|=)", piece)
    out = []
    for k, part in enumerate(parts):
        if k % 2:
            out.append({"->": r"\mapsto", "<=": r"\le", ">=": r"\ge", "!=": r"\ne", "==": "=", "<": "<", ">": ">", "=": "="}[part])
            continue
        p = part.strip()
        f = formula(p) if ("*" in p and not p.endswith("*")) else None
        if f is not None:  # in running text: plain delimiters, so TeX may break inside them
            f = f.replace(r"\left(", "(").replace(r"\right)", ")").replace(r"\left|", "|").replace(r"\right|", "|")
        out.append(f if f is not None else _math_run(p))
    return " ".join(x for x in out if x != "")
