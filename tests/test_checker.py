"""The independent checker (``subdivcert.checker``): trust boundary, acceptance, rejection.

Reference values and their sources:

* DFH 2005 §3 (eq. (1) scheme): ``N_1(b_2) = 9/8`` and ``N_2(b_2) = 117/128``.
* DFH 2005 §4 (tension family eq. (6)): C^2 for ``0 < w < (sqrt(6) - 1)/80``;
  the upper end is the root of ``1280 w^2 + 32 w - 1`` (from ``80 w + 1 = sqrt 6``).

The hand-built range certificate below (DFH tension, gamma = 2, l = 2) gets its
cover bounds from an independent SymPy computation in this file (class
polynomials of ``b(z) b(z^2)`` in w, Taylor bound at the midpoint), not from the
checker.
"""
from __future__ import annotations

import ast
import copy
import json
import subprocess
import sys
from decimal import ROUND_CEILING, ROUND_FLOOR, Decimal, localcontext
from fractions import Fraction as F
from pathlib import Path

import pytest
import sympy

from subdivcert import families, norms
from subdivcert.certificates import FORMAT, family_record, json_text, scheme_record, write_manifest
from subdivcert.checker import CertificateFormatError, check_certificate, check_file, main, sample
from subdivcert.smoothness import certify

CHECKER_DIR = Path(__file__).resolve().parents[1] / "src" / "subdivcert" / "checker"


# ------------------------------------------------------------------ trust boundary
def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text("utf-8"))
    mods = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            mods.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: stays inside subdivcert.checker
                assert node.level == 1, f"{path.name}: relative import leaves the checker package"
                mods.add("subdivcert.checker" + ("." + node.module if node.module else ""))
            else:
                mods.add(node.module)
        elif isinstance(node, ast.Call) and getattr(node.func, "id", None) == "__import__":
            raise AssertionError(f"{path.name}: dynamic __import__")
    return mods


def test_checker_imports_only_the_standard_library():
    """Every checker module imports only stdlib modules, and nothing of subdivcert outside subdivcert.checker."""
    files = sorted(CHECKER_DIR.glob("*.py"))
    assert {p.name for p in files} >= {"__init__.py", "__main__.py"}
    stdlib = sys.stdlib_module_names
    for p in files:
        for m in _imports(p):
            top = m.split(".")[0]
            if top == "subdivcert":
                assert m == "subdivcert.checker" or m.startswith("subdivcert.checker."), f"{p.name} imports {m}"
            else:
                assert top in stdlib or top == "__future__", f"{p.name} imports non-stdlib {m}"


def test_checker_runs_without_third_party_packages(tmp_path):
    """Run the checker in a fresh interpreter where numpy/flint/sympy/mpmath cannot be imported."""
    cert = tmp_path / "dfh.json"
    cert.write_text(json_text(certify(families.dfh_four_point(), 2).record()))
    code = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in ('numpy', 'flint', 'sympy', 'mpmath'):\n"
        "            raise ImportError('blocked ' + name)\n"
        "sys.meta_path.insert(0, Block())\n"
        "import importlib.util, types\n"
        f"pkg = types.ModuleType('subdivcert'); pkg.__path__ = [{str(CHECKER_DIR.parent)!r}]\n"
        "sys.modules['subdivcert'] = pkg\n"
        "from subdivcert.checker import main\n"
        f"sys.exit(main([{str(cert)!r}]))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "117/128" in r.stdout


# ------------------------------------------------------------------ anchors
def _norm_cert(scheme, gamma, ell, value, kind="norm"):
    return {"format": FORMAT, "kind": kind, "claim": "test", "hypotheses": [], "scheme": scheme_record(scheme),
            "gamma": gamma, "ell": ell, "norm": str(F(value))}


def test_dfh_anchor_norms():
    """DFH 2005 §3: N_1(b_2) = 9/8 and N_2(b_2) = 117/128 for eq. (1)."""
    s = families.dfh_four_point()
    assert check_certificate(_norm_cert(s, 2, 1, F(9, 8))).ok
    r = check_certificate(_norm_cert(s, 2, 2, F(117, 128), "smoothness"))
    assert r.ok and "C^2" in r.claim and any("Dyn 1992" in h for h in r.hypotheses)
    assert not check_certificate(_norm_cert(s, 2, 1, F(9, 8), "smoothness")).ok  # 9/8 >= 1: no C^2 at l = 1
    assert not check_certificate(_norm_cert(s, 2, 2, F(117, 127))).ok


NAMED = ["chaikin", "bspline:3", "dd:4", "dd:6", "dfh", "dfh2n:3", "dgl"]


@pytest.mark.parametrize("name", [n for n in NAMED if n != "dgl"])
def test_accepts_what_the_toolkit_writes(name):
    s = families.lookup(name)
    for gamma in range(s.factor_order()):
        c = certify(s, gamma, 10)
        if c is None:
            break
        r = check_certificate(c.record())
        assert r.ok, (name, gamma, r.reasons)
        assert r.checked and r.hypotheses


# ------------------------------------------------------------------ single-number changes
def _dfh_record():
    return certify(families.dfh_four_point(), 2).record()  # N_2(b_2) = 117/128 (DFH §3)


def test_reject_changed_norm():
    rec = _dfh_record()
    rec["norm"] = "117/129"
    r = check_certificate(rec)
    assert not r.ok and "117/128" in r.reasons[0]


@pytest.mark.parametrize("i", range(8))
def test_reject_changed_mask_coefficient(i):
    rec = _dfh_record()
    rec["scheme"]["mask"][i] = str(F(rec["scheme"]["mask"][i]) + F(1, 1024))
    assert not check_certificate(rec).ok


def test_reject_changed_ell_and_gamma():
    rec = _dfh_record()
    rec["ell"] = 3  # N_3(b_2) != 117/128
    assert not check_certificate(rec).ok
    rec = _dfh_record()
    rec["gamma"] = 3  # (1+z)^4 divides (factor order 5) but N_2(b_3) = 81/64
    assert not check_certificate(rec).ok
    rec["gamma"] = 5  # (1+z)^6 does not divide the DFH symbol (factor order 5)
    r = check_certificate(rec)
    assert not r.ok and "divide" in r.reasons[0]
    rec = _dfh_record()
    rec["gamma"] = 1
    assert not check_certificate(rec).ok


def test_offset_change_of_a_scheme_keeps_the_claim_true():
    """N_l is invariant under b -> z^k b, so a shifted mask is a shifted scheme with the same
    norm: the checker accepts it (the claim stays true) when it is not called by a registry
    name; under the name ``dfh`` it is rejected, since the name binds the mask with its offset
    (issue 14 finding 1).  In a family, shifting one part changes the family and is rejected
    (see test_range_reject_family_offset)."""
    rec = _dfh_record()
    rec["scheme"]["offset"] += 1
    res = check_certificate(rec)
    assert not res.ok and "does not match the mask" in res.reasons[0]
    rec["scheme"]["name"] = "user"
    res = check_certificate(rec)
    assert res.ok and res.claim.startswith("the mask [-5/128, -7/128, 35/128") and "dfh" not in res.claim


def test_reject_edited_mask_file(tmp_path):
    rec = _dfh_record()
    rec["scheme"]["mask"][3] = "9/16"  # was 105/128
    p = tmp_path / "edited.json"
    p.write_text(json_text(rec))
    assert not check_file(p).ok
    assert main([str(p)]) == 1


def test_reject_sum_rule():
    """a(1) != 2 (e.g. the mask halved): the norm is smaller but the theorem does not apply."""
    rec = _dfh_record()
    rec["scheme"]["name"] = "user"  # the halved mask is not dfh (the name binds the mask)
    rec["scheme"]["mask"] = [str(F(c) / 2) for c in rec["scheme"]["mask"]]
    b = families.dfh_four_point().difference(2) * F(1, 2)
    rec["norm"] = str(norms.norm_exact(b, 2))
    r = check_certificate(rec)
    assert not r.ok and "a(1)" in r.reasons[0]


def test_smoothness_bound_variant():
    rec = _dfh_record()
    del rec["norm"]
    rec["bound"] = "15/16"  # 117/128 <= 15/16 < 1
    assert check_certificate(rec).ok
    rec["bound"] = "116/128"
    assert not check_certificate(rec).ok
    rec["bound"] = "1"
    assert not check_certificate(rec).ok


# ------------------------------------------------------------------ files and CLI
@pytest.mark.parametrize("content,msg", [(b"", "empty"), (b"{not json", "corrupt"), (b"[1, 2]", "not a JSON object"),
                                         (b'{"format": "other"}', "format"), (b"\xff\xfe", "UTF-8")])
def test_unreadable_input(tmp_path, content, msg, capsys):
    p = tmp_path / "bad.json"
    p.write_bytes(content)
    with pytest.raises(CertificateFormatError, match=msg):
        check_file(p)
    assert main([str(p)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err


def test_malformed_fields_are_format_errors():
    rec = _dfh_record()
    rec["norm"] = 0.9140625  # a float, not an exact rational
    with pytest.raises(CertificateFormatError):
        check_certificate(rec)
    rec = _dfh_record()
    del rec["scheme"]["mask"]
    with pytest.raises(CertificateFormatError):
        check_certificate(rec)
    rec = _dfh_record()
    rec["kind"] = "proof"
    with pytest.raises(CertificateFormatError):
        check_certificate(rec)


def test_missing_file(tmp_path):
    with pytest.raises(CertificateFormatError, match="cannot read"):
        check_file(tmp_path / "nope.json")
    assert main([str(tmp_path / "nope.json")]) == 2


def test_absurd_ell_is_refused_quickly():
    rec = _dfh_record()
    rec["ell"] = 10 ** 6
    r = check_certificate(rec)
    assert not r.ok and "limit" in r.reasons[0]


def test_main_prints_claims_and_hypotheses(tmp_path, capsys):
    d = tmp_path / "gen" / "certificates"
    d.mkdir(parents=True)
    (d / "dfh.json").write_text(json_text(_dfh_record()))
    (d / "chaikin.json").write_text(json_text(certify(families.chaikin(), 1).record()))
    (tmp_path / "gen" / "table.json").write_text(json.dumps({"rows": []}))  # not a certificate: listed as such
    write_manifest(tmp_path / "gen", non_certificates=["table.json"])
    assert main(["--all", str(tmp_path / "gen")]) == 0
    out = capsys.readouterr().out
    assert "dfh is C^2: N_2(b_2) = 117/128 < 1" in out and "relies on: [1] [2]" in out
    assert out.count("Dyn 1992 Thm 3.4") == 1  # the shared hypotheses once per run (issue 12 item 5)
    assert "2 re-proved, 0 not re-proved, 0 unreadable, 0 tree problem(s)" in out
    bad = _dfh_record()
    bad["norm"] = "1/2"
    (d / "zz_bad.json").write_text(json_text(bad))
    assert main(["--all", str(tmp_path / "gen")]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out and "zz_bad.json" in out


def test_module_entry_point(tmp_path):
    p = tmp_path / "dfh.json"
    p.write_text(json_text(_dfh_record()))
    r = subprocess.run([sys.executable, "-m", "subdivcert.checker", str(p)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "re-proved" in r.stdout
    r = subprocess.run([sys.executable, "-m", "subdivcert.checker", "--sample", "x"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_sample_is_exactly_n_deterministic_and_spread(tmp_path):
    """``--sample N`` checks exactly N files (issue 11): deterministic, spread over folders and kinds."""
    paths = []
    kinds = {"a": ["range"] * 9 + ["empty"] * 3, "b": ["smoothness"] * 5, "c": ["norm", "range"]}
    for folder, ks in kinds.items():
        (tmp_path / folder).mkdir()
        for i, kind in enumerate(ks):
            p = tmp_path / folder / f"{i:02d}.json"
            p.write_text(json.dumps({"format": FORMAT, "kind": kind, "family": {"name": f"x{i}"}}))
            paths.append(p)
    for n in (1, 3, 5, 7, 19, 40):
        a = sample(paths, n)
        assert len(a) == min(n, len(paths)) and len(set(a)) == len(a)
        assert a == sample(list(reversed(paths)), n)
    groups = {(p.parent.name, json.loads(p.read_text())["kind"]) for p in sample(paths, 5)}
    assert len(groups) == 5  # one of each (folder, kind) before any second one


# ------------------------------------------------------------------ a hand-built range certificate
W = sympy.Symbol("w")
ROOT_POLY = [-1, 32, 1280]  # 1280 w^2 + 32 w - 1: DFH §4 upper end (sqrt(6) - 1)/80


def _class_polys(fam, gamma, ell):
    """Independent (SymPy) class polynomials of b_gamma(w)^[ell]: {class: [(exponent, Poly in w)]}."""
    z = sympy.Symbol("z")
    b0, b1 = fam.difference(gamma)
    b = sympy.expand(b0.to_sympy(z) + W * b1.to_sympy(z))
    prod = sympy.Integer(1)
    for i in range(ell):
        prod *= b.subs(z, z ** (2 ** i))
    prod = sympy.expand(prod * z ** (10 ** 4))  # make every exponent non-negative
    P = sympy.Poly(prod, z)
    out = {}
    for (e,), c in P.terms():
        e -= 10 ** 4
        out.setdefault(e % 2 ** ell, []).append((e, sympy.Poly(c, W)))
    return {j: sorted(v, key=lambda t: t[0]) for j, v in out.items()}


def _shifted_abs(cp, lo, hi):
    """Per class, per coefficient: ``{k: |d_k|}`` of the Taylor expansion at the midpoint, and r."""
    m, r = (lo + hi) / 2, (hi - lo) / 2
    out = {}
    for j, items in cp.items():
        out[j] = []
        for _, p in items:
            q = sympy.Poly(p.as_expr().subs(W, sympy.Rational(m.numerator, m.denominator) + W), W)
            out[j].append({k: abs(F(int(c.p), int(c.q))) for (k,), c in q.terms()})
    return out, r


def _taylor_bound(cp, lo, hi):
    """max_j sum_n sum_k |d_{n,k}| r^k: the contract's upper bound of N on [lo, hi]."""
    d, r = _shifted_abs(cp, lo, hi)
    return max(sum((v * r ** k for row in rows for k, v in row.items()), F(0)) for rows in d.values())


def _taylor_lower(cp, lo, hi):
    """max_j sum_n max(0, |d_{n,0}| - sum_{k>=1} |d_{n,k}| r^k): a lower bound of N on [lo, hi]."""
    d, r = _shifted_abs(cp, lo, hi)
    return max(sum((max(F(0), row.get(0, F(0)) - sum(v * r ** k for k, v in row.items() if k)) for row in rows), F(0))
               for rows in d.values())


def _dec_bound(x):
    """A short rational >= x (rounded up to 10, 20 or 30 significant digits), still < 1 if x < 1."""
    for digits in (10, 20, 30):
        with localcontext() as ctx:
            ctx.prec = digits
            ctx.rounding = ROUND_CEILING
            y = F(Decimal(x.numerator) / Decimal(x.denominator))
        if y < 1 or x >= 1:
            return y
    return x


@pytest.fixture(scope="module")
def dfh_range():
    return build_dfh_range()


def build_dfh_range():
    """DFH tension, gamma = 2, l = 2, window [0, 1/32]: degenerate lower end at w = 0 (Chaikin,
    N = 1), a cover, and the exact upper end (sqrt(6) - 1)/80 (DFH §4)."""
    fam = families.dfh_tension()
    cp = _class_polys(fam, 2, 2)
    with localcontext() as ctx:
        ctx.prec = 50
        x = (Decimal(6).sqrt() - 1) / 80
        ctx.prec = 20
        ctx.rounding = ROUND_FLOOR
        dec = +x
    t_in = F(int(x * 10 ** 15), 10 ** 15)
    t_out = t_in + F(1, 10 ** 15)
    r0 = F(1, 1024)
    # cover [r0, t_in]: geometric towards t_in
    pts, hi = [t_in], t_in
    h = (t_in - r0) / 4
    while hi > r0:
        lo = max(r0, hi - h)
        while _taylor_bound(cp, lo, hi) >= 1:
            h /= 2
            lo = max(r0, hi - h)
        pts.append(lo)
        hi, h = lo, h * 2
    pts.reverse()
    cover = [[str(a), str(b), str(_dec_bound(_taylor_bound(cp, a, b)))] for a, b in zip(pts, pts[1:])]
    # the deciding class at the upper end: the one whose value reaches 1 at t_out
    vals = {j: sum(abs(F(str(p.as_expr().subs(W, sympy.Rational(t_out.numerator, t_out.denominator))))) for _, p in items)
            for j, items in cp.items()}
    classes = sorted(j for j, v in vals.items() if v >= 1)
    signs, poly = {}, None
    for j in classes:
        sg = [int(sympy.sign(p.as_expr().subs(W, sympy.Rational(t_in.numerator, t_in.denominator)))) for _, p in cp[j]]
        signs[str(j)] = sg
        Pj = sum((s * p.as_expr() for s, (_, p) in zip(sg, cp[j])), sympy.Integer(0)) - 1
        coeffs = [F(str(c)) for c in reversed(sympy.Poly(Pj, W).all_coeffs())]
        assert poly is None or poly == coeffs
        poly = coeffs
    rec = {
        "format": FORMAT, "kind": "range", "claim": "dfh-tension C^2 on (0, (sqrt(6)-1)/80)", "hypotheses": [],
        "family": family_record(fam), "gamma": 2, "ell": 2, "window": ["0", "1/32"],
        "components": [{
            "cover": cover,
            "lower": {"type": "degenerate", "t0": "0", "r": str(r0), "side": "right"},
            "upper": {"type": "bracket", "t_in": str(t_in), "t_out": str(t_out), "out_reason": "norm",
                      "exact": {"classes": classes, "signs": signs, "poly": [str(c) for c in poly],
                                "defining_poly": [str(c) for c in ROOT_POLY], "isolating": [str(t_in), str(t_out)],
                                "decimal": str(dec), "class": classes[0]}},
        }],
        "outside": [],
    }
    lo, hi = F(1, 50), F(1, 32)  # outside pieces, split until the independent lower bound is >= 1
    todo = [(lo, hi)]
    while todo:
        a, b = todo.pop(0)
        if _taylor_lower(cp, a, b) >= 1:
            rec["outside"].append([str(a), str(b), "1"])
        else:
            todo[:0] = [(a, (a + b) / 2), ((a + b) / 2, b)]
    rec["outside"].sort(key=lambda e: F(e[0]))
    return rec


def test_hand_built_range_is_accepted(dfh_range):
    r = check_certificate(dfh_range)
    assert r.ok, r.reasons
    assert any("degenerate" in c for c in r.checked) and any("Sturm" in c for c in r.checked)
    assert any("Sturm" in h for h in r.hypotheses)
    assert "0.018118621784789726" in r.claim  # (sqrt(6) - 1)/80, DFH §4


def test_range_reject_tampered_cover_bound(dfh_range):
    rec = copy.deepcopy(dfh_range)
    lo, hi, b = rec["components"][0]["cover"][-1]
    rec["components"][0]["cover"][-1][2] = str(F(b) - F(1, 10 ** 6))
    r = check_certificate(rec)
    assert not r.ok and "Taylor bound" in r.reasons[0]


def test_range_reject_tampered_cover_interval(dfh_range):
    rec = copy.deepcopy(dfh_range)
    rec["components"][0]["cover"][1][0] = str(F(rec["components"][0]["cover"][1][0]) + F(1, 10 ** 9))
    assert not check_certificate(rec).ok  # no longer consecutive


@pytest.mark.parametrize("field,delta", [("t_out", -F(9, 10 ** 16)),  # t_out moved inside the root: N(t_out) < 1
                                         ("t_out", F(2, 10 ** 12)),  # bracket wider than 1e-12 max(1, |t|)
                                         ("t_in", F(1, 10 ** 16)), ("t_in", -F(1, 10 ** 16))])  # t_in != last cover point
def test_range_reject_tampered_endpoint(dfh_range, field, delta):
    rec = copy.deepcopy(dfh_range)
    up = rec["components"][0]["upper"]
    up[field] = str(F(up[field]) + delta)
    assert not check_certificate(rec).ok


def test_range_endpoint_moved_outward_keeps_claim_true(dfh_range):
    """t_out moved further out (still N >= 1, still within 1e-12): a true claim, accepted."""
    rec = copy.deepcopy(dfh_range)
    up = rec["components"][0]["upper"]
    up["t_out"] = str(F(up["t_out"]) + F(1, 10 ** 16))
    up["exact"]["isolating"][1] = up["t_out"]
    assert check_certificate(rec).ok


@pytest.mark.parametrize("key,value", [("decimal", "0.018118621784789727227"), ("decimal", "0.018118621784789725"),
                                       ("defining_poly", ["-1", "32", "1281"]), ("isolating", ["0", "1/32"]),
                                       ("class", 0), ("poly", ["-5", "160", "6400"])])
def test_range_reject_tampered_exact_endpoint(dfh_range, key, value):
    rec = copy.deepcopy(dfh_range)
    ex = rec["components"][0]["upper"]["exact"]
    if key == "class" and value in ex["classes"]:
        value = (max(ex["classes"]) + 1) % 4
    ex[key] = value
    assert not check_certificate(rec).ok


def test_range_reject_tampered_degenerate_end(dfh_range):
    rec = copy.deepcopy(dfh_range)
    rec["components"][0]["lower"]["t0"] = str(F(1, 10 ** 6))
    assert not check_certificate(rec).ok
    rec = copy.deepcopy(dfh_range)
    rec["components"][0]["lower"]["side"] = "left"
    assert not check_certificate(rec).ok


def test_range_reject_tampered_outside(dfh_range):
    rec = copy.deepcopy(dfh_range)
    rec["outside"] = [[str(F(1, 100)), "1/50", "1"]]  # N < 1 there
    assert not check_certificate(rec).ok


def test_range_reject_family_offset(dfh_range):
    rec = copy.deepcopy(dfh_range)
    rec["family"]["a1"]["offset"] += 2
    assert not check_certificate(rec).ok


# ------------------------------------------------------------------ point / empty kinds
def _point_rec(L, gamma, t, ell, norm, inside):
    return {"format": FORMAT, "kind": "point", "claim": "", "hypotheses": [], "family": family_record(families.clly(L)),
            "gamma": gamma, "ell": ell, "t": str(t), "norm": str(norm), "inside": inside}


def test_point_certificate():
    """CLLY L = 1 C^1 needs (1+z)^2 | a, which holds only at omega = 1/4 (issue 4; CLLY §2)."""
    fam = families.clly(1)
    assert fam.divisibility_points(1) == [F(1, 4)]
    b = fam.at(F(1, 4)).difference(1)
    ell = next(l for l in range(1, 12) if norms.norm_exact(b, l) < 1)
    v = norms.norm_exact(b, ell)
    assert check_certificate(_point_rec(1, 1, F(1, 4), ell, v, True)).ok
    assert not check_certificate(_point_rec(1, 1, F(1, 5), ell, v, True)).ok
    assert not check_certificate(_point_rec(1, 1, F(1, 4), ell, v + F(1, 10 ** 9), True)).ok
    assert not check_certificate(_point_rec(1, 1, F(1, 4), ell, v, False)).ok


def test_empty_divisibility_certificate():
    rec = {"format": FORMAT, "kind": "empty", "claim": "", "hypotheses": [], "family": family_record(families.clly(1)),
           "gamma": 2, "ell": 13, "outside": [], "reason": "divisibility"}
    fam = families.clly(1)
    if fam.divisibility_points(2) == []:
        assert check_certificate(rec).ok
    rec["gamma"] = 1  # divisible at omega = 1/4
    assert not check_certificate(rec).ok


# ------------------------------------------------------------------ the tension engine's output
def _tension():
    try:
        from subdivcert import tension as t
    except ImportError:
        pytest.skip("subdivcert.tension is not available yet")
    if not hasattr(t, "certify_range"):
        pytest.skip("subdivcert.tension.certify_range is not available yet")
    return t


@pytest.mark.parametrize("name,gamma,ell,window", [("dfh-tension", 2, 2, None), ("dgl", 1, 6, ("0", "1/4")),
                                                   ("clly:1", 0, 6, None), ("clly:2", 1, 6, None)])
def test_checker_reproves_tension_output_small(name, gamma, ell, window):
    t = _tension()
    rec = t.certify_range(families.lookup(name), gamma, ell, window).record()
    r = check_certificate(json.loads(json_text(rec)))
    assert r.ok, r.reasons
    if rec["kind"] == "range":
        # tamper with the first cover bound and with the last endpoint: both rejected
        bad = copy.deepcopy(rec)
        c0 = bad["components"][0]["cover"][0]
        c0[2] = str(F(c0[2]) / 2)
        assert not check_certificate(bad).ok
        bad = copy.deepcopy(rec)
        up = bad["components"][-1]["upper"]
        if up["type"] == "bracket" and up.get("out_reason") == "norm":
            up["t_out"], up["t_in"] = up["t_in"], up["t_out"]
            assert not check_certificate(bad).ok


@pytest.mark.slow
@pytest.mark.parametrize("L,gamma", [(1, 0), (2, 1), (3, 2)])  # L = 4 rows: the committed certificates (below)
def test_checker_reproves_tension_output_clly_ell13(L, gamma):
    t = _tension()
    rec = t.certify_range(families.clly(L), gamma, 13).record()
    r = check_certificate(json.loads(json_text(rec)))
    assert r.ok, r.reasons


# ------------------------------------------------------------------ the speed-ups keep the verdicts
def _dfam(L, gamma, ell):
    from subdivcert.checker.expansion import DifferenceFamily

    b0, b1 = families.clly(L).difference(gamma)
    return DifferenceFamily((b0.offset, b0.coeffs()), (b1.offset, b1.coeffs()), ell)


@pytest.mark.parametrize("L,gamma,ell", [(3, 1, 5), (4, 2, 6), (6, 3, 4)])
def test_one_class_equals_the_full_product(L, gamma, ell):
    from subdivcert.checker.expansion import class_rows

    fam = _dfam(L, gamma, ell)
    c, r = F(1, 37), F(1, 1000)
    E = fam.expand(c, r)
    for j in range(fam.M):
        rows, scale = class_rows(fam, j, c, r)
        assert scale == E.scale
        ref = {fam.lowest + i: E.coeff(i) for i in E.indices_of_class(j)}
        assert {n: v for n, v in ref.items() if any(v)} == {n: v for n, v in rows.items() if any(v)}
    # and the full product at a point agrees with the core's exact class sums
    t = F(3, 100)
    assert fam.class_sums_at(t) == norms.class_sums_exact(families.clly(L).at(t).difference(gamma), ell)


from hypothesis import given, strategies as st  # noqa: E402


@given(st.integers(-60, 60), st.integers(1, 40), st.integers(0, 40), st.integers(0, 40))
def test_taylor_bounds_are_monotone_under_inclusion(a, w, p, q):
    """The lemma of subdivcert.checker.cover: for I' inside I, T_j(I') <= T_j(I) and L_j(I') >= L_j(I)."""
    from subdivcert.checker.expansion import class_lower, class_upper

    fam = _dfam(3, 1, 4)
    lo, hi = F(a, 100), F(a + w, 100)
    lo2 = lo + (hi - lo) * F(min(p, q), 40)
    hi2 = lo + (hi - lo) * F(max(p, q), 40)
    for j in range(fam.M):
        assert class_upper(fam, j, lo2, hi2) <= class_upper(fam, j, lo, hi)
        assert class_lower(fam, j, lo2, hi2) >= class_lower(fam, j, lo, hi)


# ------------------------------------------------------------------ the committed certificates
GENERATED = Path(__file__).resolve().parents[1] / "generated" / "certificates"


def _committed_small():
    """Committed certificates re-proved in every run: core, dfh2005, and clly2006 S_1..S_4."""
    if not GENERATED.is_dir():
        return []
    out = sorted((GENERATED / "core").glob("*.json")) + sorted((GENERATED / "dfh2005").glob("*.json"))
    out += [p for p in sorted((GENERATED / "clly2006").glob("S*_C*.json")) if p.name.split("_")[0] in ("S1", "S2", "S3", "S4")]
    return out


@pytest.mark.parametrize("folder", ["core", "dfh2005", "clly2006"])
def test_committed_certificates_reprove(folder):
    """Every committed certificate under generated/certificates/core and dfh2005, and the clly2006
    S_1..S_4 rows, is re-proved by the checker (old-style certificates stay valid under contract v1.1)."""
    paths = [p for p in _committed_small() if p.parent.name == folder]
    if not paths:
        pytest.skip("no such committed certificates yet")
    for p in paths:
        r = check_file(p)
        assert r.ok, (p.name, r.reasons)


@pytest.mark.slow
def test_generated_sample_reproves():
    """A deterministic sample (python -m subdivcert.checker --all generated --sample 12) re-proves."""
    if not GENERATED.is_dir() or not any(GENERATED.rglob("*.json")):
        pytest.skip("no committed certificates")
    assert main(["--all", str(GENERATED.parent), "--sample", "12"]) == 0


def test_sample_without_paths_defaults_to_generated(tmp_path, monkeypatch, capsys):
    """``--sample N`` alone samples ./generated; without that directory: one line, exit 2."""
    monkeypatch.chdir(tmp_path)
    assert main(["--sample", "3"]) == 2
    assert "needs ./generated" in capsys.readouterr().err
    d = tmp_path / "generated" / "certificates"
    d.mkdir(parents=True)
    src = GENERATED / "core"
    for f in sorted(src.glob("*.json"))[:2]:
        (d / f.name).write_text(f.read_text())
    assert main(["--sample", "3"]) == 0
