"""`subdivcert diff`: each real kind of change is classified correctly, identical trees give
exit 0, a tampered tree points at the tampered claim, bad input gives exit 2 in one line;
and the CI recipe (scripts/ci-certificates.sh) runs green on a `--only core` regeneration.

The trees are small copies of files of the committed ``generated/`` (a few certificates,
the ledger, two tables, the manifest), mutated the way real changes happen.
"""
from __future__ import annotations

import csv
import io
import json
import os
import shutil
import subprocess
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from subdivcert.diff import DiffInputError, diff_paths, main
from subdivcert.diff.algebraic import AlgebraicNumber, NotIsolated, difference, same_number

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
FILES = [
    "MANIFEST.json", "claims.csv", "errata.md", "schemes.csv", "clly2006_table4.csv", "dfh2005_c2_range.csv",
    "dfh2005_wstar.json", "certificates/core/dfh_C2.json", "certificates/core/dd_4_C1.json",
    "certificates/dfh2005/tension_C2_l2.json", "certificates/dfh2005/tension_C2_l3.json",
    "certificates/clly2006/S1_C1.json", "certificates/clly2006/S13_C4.json", "certificates/clly2006/S10_C7.json",
]
L2 = "certificates/dfh2005/tension_C2_l2.json"  # DFH tension family, C^2 at l = 2: (0, (sqrt(6) - 1)/80)
S13 = "certificates/clly2006/S13_C4.json"       # cited by the ledger row CLLY2006 T4-L13-C4


def _copy(dst: Path) -> Path:
    for rel in FILES:
        (dst / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(GEN / rel, dst / rel)
    return dst


@pytest.fixture(scope="module")
def old(tmp_path_factory) -> Path:
    return _copy(tmp_path_factory.mktemp("old"))


@pytest.fixture
def new(tmp_path, old) -> Path:
    dst = tmp_path / "new"
    shutil.copytree(old, dst)
    return dst


def _load(p: Path):
    return json.loads(p.read_text())


def _dump(p: Path, obj, indent=1) -> None:
    p.write_text(json.dumps(obj, sort_keys=True, indent=indent, ensure_ascii=False) + "\n")


def _edit(tree: Path, rel: str, fn) -> None:
    obj = _load(tree / rel)
    fn(obj)
    _dump(tree / rel, obj)


def _rows(tree: Path, rel: str):
    return list(csv.reader(io.StringIO((tree / rel).read_text(), newline="")))


def _write_rows(tree: Path, rel: str, rows, **kw) -> None:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n", **kw).writerows(rows)
    (tree / rel).write_text(buf.getvalue())


def _times(poly, factor):
    """``poly * factor`` (integer coefficient strings, lowest degree first)."""
    out = [0] * (len(poly) + len(factor) - 1)
    for i, a in enumerate(poly):
        for j, b in enumerate(factor):
            out[i + j] += int(a) * b
    return [str(c) for c in out]


# ------------------------------------------------------------------ mutations
def move_exact_endpoint(t):  # l = 2's upper end replaced by l = 3's: another algebraic number
    up3 = _load(t / "certificates/dfh2005/tension_C2_l3.json")["components"][0]["upper"]
    _edit(t, L2, lambda c: c["components"][0].__setitem__("upper", up3))


def move_point(t):
    _edit(t, "certificates/clly2006/S1_C1.json", lambda c: c.__setitem__("t", "1/3"))


def change_norm(t):
    _edit(t, "certificates/core/dd_4_C1.json", lambda c: c.__setitem__("norm", "5/8"))


def change_window(t):
    _edit(t, L2, lambda c: c.__setitem__("window", ["0", "1/16"]))


def flip_status(t):
    rows = _rows(t, "claims.csv")
    for r in rows:
        if r[1] == "T4-L13-C4":
            r[6] = "reproduced"
    _write_rows(t, "claims.csv", rows)


def flip_kind(t):
    _edit(t, "certificates/clly2006/S1_C1.json", lambda c: c.__setitem__("inside", False))


def coarsen_cover(t):
    def f(c):
        cov = c["components"][0]["cover"]
        cov[0:2] = [[cov[0][0], cov[1][1], max(cov[0][2], cov[1][2], key=F)]]
    _edit(t, L2, f)


def drop_ledger_row(t):
    _write_rows(t, "claims.csv", [r for r in _rows(t, "claims.csv") if r[1] != "T4-L13-C5"])


def drop_table_row(t):
    rows = _rows(t, "clly2006_table4.csv")
    _write_rows(t, "clly2006_table4.csv", [r for r in rows if r[:2] != ["13", "5"]])


def remove_certificate(t):
    (t / "certificates/core/dd_4_C1.json").unlink()


def add_certificate(t):
    shutil.copyfile(GEN / "certificates/core/dd_6_C2.json", t / "certificates/core/dd_6_C2.json")


def reformat_json(t):
    _dump(t / "certificates/core/dfh_C2.json", _load(t / "certificates/core/dfh_C2.json"), indent=4)


def reformat_csv(t):
    _write_rows(t, "schemes.csv", _rows(t, "schemes.csv"), quoting=csv.QUOTE_ALL)


def multiply_defining_poly(t):  # same root, times (2t - 7) and 3: a representation change
    def f(c):
        ex = c["components"][0]["upper"]["exact"]
        ex["defining_poly"] = _times(ex["defining_poly"], [-21, 6])
    _edit(t, L2, f)


def refine_isolating(t):  # same root, isolating interval halved (exact sign test)
    def f(c):
        ex = c["components"][0]["upper"]["exact"]
        a = AlgebraicNumber.from_record([F(x) for x in ex["defining_poly"]], F(ex["isolating"][0]), F(ex["isolating"][1]))
        r = a.refined(1)
        ex["isolating"] = [str(r.lo), str(r.hi)]
    _edit(t, L2, f)


def wstar_polynomial(t):  # generic JSON: w* (DFH §4) with its minimal polynomial doubled
    _edit(t, "dfh2005_wstar.json", lambda c: c.__setitem__("minimal_polynomial", [str(2 * int(x)) for x in c["minimal_polynomial"]]))


def table_value(t):
    rows = _rows(t, "clly2006_table4.csv")
    i = rows[0].index("upper")
    for r in rows:
        if r[:2] == ["13", "4"]:
            r[i] = "0.0000848107118000"
    _write_rows(t, "clly2006_table4.csv", rows)


def bump_tools(t):
    _edit(t, "MANIFEST.json", lambda m: m["tools"].__setitem__("python-flint", "0.99.0"))


# (mutation, class, file, where contains, what)
MUTATIONS = [
    (move_exact_endpoint, "value", L2, "component 1 upper end", "end"),
    (move_point, "value", "certificates/clly2006/S1_C1.json", "", "t"),
    (change_norm, "value", "certificates/core/dd_4_C1.json", "", "norm"),
    (change_window, "value", L2, "", "window"),
    (table_value, "value", "clly2006_table4.csv", "L=13, gamma=4", "upper"),
    (flip_status, "verdict", "claims.csv", "CLLY2006 T4-L13-C4", "status"),
    (flip_kind, "verdict", "certificates/clly2006/S1_C1.json", "", "kind"),
    (drop_ledger_row, "removed", "claims.csv", "CLLY2006 T4-L13-C5", "row"),
    (drop_table_row, "removed", "clly2006_table4.csv", "L=13, gamma=5", "row"),
    (remove_certificate, "removed", "certificates/core/dd_4_C1.json", "", "certificate"),
    (add_certificate, "added", "certificates/core/dd_6_C2.json", "", "certificate"),
    (coarsen_cover, "proof", L2, "component 1", "cover"),
    (multiply_defining_poly, "proof", L2, "component 1 upper end", "end"),
    (refine_isolating, "proof", L2, "component 1 upper end", "end"),
    (wstar_polynomial, "proof", "dfh2005_wstar.json", "", "exact number"),
    (reformat_json, "bytes", "certificates/core/dfh_C2.json", "", "formatting"),
    (reformat_csv, "bytes", "schemes.csv", "", "formatting"),
    (bump_tools, "bytes", "MANIFEST.json", "tools", "python-flint"),
]


@pytest.mark.parametrize("mutate,cls,file,where,what", MUTATIONS, ids=[m[0].__name__ for m in MUTATIONS])
def test_mutation_is_classified(old, new, mutate, cls, file, where, what):
    mutate(new)
    rep = diff_paths(old, new)
    assert [(c.cls, c.file, c.what) for c in rep.changes] == [(cls, file, what)], rep.text()
    assert where in rep.changes[0].where
    assert rep.semantic == (cls in ("verdict", "value", "added", "removed"))
    assert main([str(old), str(new)]) == (1 if rep.semantic else 0)


def test_moved_endpoint_says_by_how_much(old, new):
    """The l = 2 and l = 3 upper ends of DFH's tension family (dfh2005_c2_range.csv: 0.018118621784789726227
    and 0.018691081981649707477, 20 digits truncated): the move is a proved enclosure around their difference."""
    move_exact_endpoint(new)
    (c,) = diff_paths(old, new).changes
    d_lo, d_hi = (F(x) for x in c.exact["move"])
    ref = F("0.018691081981649707477") - F("0.018118621784789726227")
    assert d_lo - F(1, 10 ** 20) <= ref <= d_hi + F(1, 10 ** 20) and 0 < d_lo and d_hi - d_lo <= d_lo / 1000
    assert c.detail.startswith("moved up by +[0.000572")


def test_exact_moves_are_exact(old, new):
    move_point(new)
    change_norm(new)
    details = {c.what: c.detail for c in diff_paths(old, new).changes}
    assert details == {"t": "changed by +1/12", "norm": "changed by -1/8"}  # 1/4 -> 1/3; 3/4 -> 5/8 (DD 4-point N_1(b_1))


def test_identical_trees_exit_0(old, new, capsys):
    assert main([str(old), str(new)]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[-1] == f"no semantic change ({len(FILES)} files compared, byte-identical)"


def test_cli_command(old, new, capsys):
    from subdivcert.cli import main as cli_main

    flip_status(new)
    assert cli_main(["diff", str(old), str(new)]) == 1
    assert "[verdict] claims.csv CLLY2006 T4-L13-C4: status: differs -> reproduced" in capsys.readouterr().out
    assert cli_main(["diff", str(old), str(old)]) == 0


def test_tampered_tree_points_at_the_claim(old, new, capsys):
    """A changed number in the claim of S_13's C^4 certificate (its lower end's polynomial) is a
    semantic change of that file, cited by its ledger row."""
    def f(c):
        ex = c["components"][0]["lower"]["exact"]
        ex["defining_poly"][0] = str(int(ex["defining_poly"][0]) + 1)
    _edit(new, S13, f)
    rep = diff_paths(old, new)
    assert [(c.cls, c.file, c.where) for c in rep.changes] == [("value", S13, "component 1 lower end")]
    assert rep.changes[0].claims == ("CLLY2006 T4-L13-C4",)
    assert main([str(old), str(new)]) == 1
    out = capsys.readouterr().out
    assert f"[value] {S13} component 1 lower end" in out and "cited by: CLLY2006 T4-L13-C4" in out


def test_json_and_markdown(old, new, capsys):
    flip_status(new)
    coarsen_cover(new)
    assert main(["--json", str(old), str(new)]) == 1
    obj = json.loads(capsys.readouterr().out)
    assert obj["schema"] == "subdivcert-diff/1" and obj["semantic"] is True
    assert set(obj) == {"schema", "old", "new", "files_compared", "semantic", "counts", "changes"}  # docs/ci.md
    assert {k for c in obj["changes"] for k in c} <= {"class", "file", "where", "what", "old", "new", "detail", "claims", "exact"}
    assert obj["counts"] == {"verdict": 1, "value": 0, "added": 0, "removed": 0, "proof": 1, "bytes": 0}
    assert [c["class"] for c in obj["changes"]] == ["verdict", "proof"]
    assert main(["--markdown", str(old), str(new)]) == 1
    md = capsys.readouterr().out
    assert md.startswith("### subdivcert diff: 1 semantic change (1 verdict)")
    assert "| `claims.csv` | CLLY2006 T4-L13-C4 | status | differs | reproduced |" in md
    assert "|  (cited by" not in md
    assert "<details><summary>proof only (1)</summary>" in md


def test_strict_fails_on_bytes_only(old, new):
    reformat_json(new)
    assert main([str(old), str(new)]) == 0
    assert main(["--strict", str(old), str(new)]) == 1


def test_two_certificate_files(old, new, capsys):
    move_exact_endpoint(new)
    assert main([str(old / L2), str(new / L2)]) == 1
    assert "[value] tension_C2_l2.json component 1 upper end: end" in capsys.readouterr().out
    assert main([str(old / L2), str(old / L2)]) == 0


def test_regeneration_failure_message_is_the_diff(old, new):
    """tests/test_generated.py fails with the diff report, not a list of files."""
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        from test_generated import assert_same_tree
    finally:
        sys.path.pop(0)
    assert_same_tree(old, new)  # identical: passes
    flip_status(new)
    with pytest.raises(pytest.fail.Exception) as e:
        assert_same_tree(old, new)
    assert "[verdict] claims.csv CLLY2006 T4-L13-C4: status: differs -> reproduced" in str(e.value)
    assert "1 semantic change (1 verdict)" in str(e.value)


# ------------------------------------------------------------------ bad input
def _corrupt_json(t):
    (t / S13).write_text((t / S13).read_text()[:500])


def _other_schema(t):
    _edit(t, S13, lambda c: c.__setitem__("format", "subdivcert-cert/2"))


def _other_manifest(t):
    _edit(t, "MANIFEST.json", lambda m: m.__setitem__("format", "subdivcert-manifest/1"))  # the committed tree is /2


def _float_rational(t):
    _edit(t, L2, lambda c: c["components"][0]["upper"].__setitem__("t_in", 0.0181))


def _corrupt_csv(t):
    (t / "claims.csv").write_text((t / "claims.csv").read_text() + "CLLY2006,extra\n")


def _unknown_manifest(t):
    (t / "MANIFEST.json").write_text('["not", "a", "manifest"]\n')


BAD = [
    (_corrupt_json, "corrupt JSON"),
    (_other_schema, "two different schema versions"),
    (_other_manifest, "two different schema versions"),
    (_unknown_manifest, "corrupt manifest"),
    (_float_rational, "expected an exact rational"),
    (_corrupt_csv, "corrupt CSV"),
]


@pytest.mark.parametrize("mutate,message", BAD, ids=[b[0].__name__.strip("_") for b in BAD])
def test_bad_input_exit_2_one_line(old, new, capsys, mutate, message):
    mutate(new)
    assert main([str(old), str(new)]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and message in err and "Traceback" not in err, err


@pytest.mark.parametrize("argv,message", [
    (["{old}", "{tmp}/missing"], "no such file or directory"),
    (["{old}", "{old}/claims.csv"], "two trees (directories) or two files"),
    (["{old}"], "required"),
    (["--json", "--markdown", "{old}", "{old}"], "not allowed with"),
])
def test_bad_arguments_exit_2_one_line(old, tmp_path, capsys, argv, message):
    argv = [a.format(old=old, tmp=tmp_path) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and message in err, err


def test_library_raises_diff_input_error(old, tmp_path):
    with pytest.raises(DiffInputError, match="no such file"):
        diff_paths(old, tmp_path / "nope")


# ------------------------------------------------------- exact algebraic numbers
def test_not_isolated_is_refused():
    with pytest.raises(NotIsolated):
        AlgebraicNumber.from_record([F(-2), F(0), F(1)], F(-2), F(2))  # t^2 - 2 has two roots in [-2, 2]
    with pytest.raises(NotIsolated):
        AlgebraicNumber.from_record([F(-2), F(0), F(1)], F(2), F(3))   # and none in [2, 3]


_rats = st.fractions(min_value=-10, max_value=10, max_denominator=50)
_widths = st.fractions(min_value=F(1, 1000), max_value=1, max_denominator=1000)


@settings(derandomize=True)
@given(_rats, _rats, _widths, _widths, st.integers(1, 5))
def test_same_number_and_difference_rational_roots(a, b, w1, w2, k):
    """Law: for p = k (t - a)(t^2 + 1) and q = (t - b)(t^2 + 2) (their only real roots are a and b),
    same_number decides a == b, and difference() encloses b - a without containing 0."""
    p = [k * c for c in (-a, F(1), -a, F(1))]          # (t - a)(t^2 + 1)
    q = [-2 * b, F(2), -b, F(1)]                          # (t - b)(t^2 + 2)
    x = AlgebraicNumber.from_record(p, a - w1, a + w2)
    y = AlgebraicNumber.from_record(q, b - w2, b + w1)
    assert same_number(x, y) == (a == b)
    if a != b:
        lo, hi = difference(x, y)
        assert lo <= b - a <= hi and (lo > 0 or hi < 0)


@settings(derandomize=True)
@given(st.integers(2, 400).filter(lambda n: int(n ** 0.5) ** 2 != n), st.integers(-20, 20))
def test_same_irrational_root_other_polynomial(n, c):
    """sqrt(n) as a root of t^2 - n and of (t^2 - n)(t - c) (c outside its interval): the same number;
    -sqrt(n) is not; and sqrt(n) vs sqrt(n + 1) differ by an enclosure of the true gap."""
    r = int(n ** 0.5)
    lo, hi = F(r), F(r + 1)
    x = AlgebraicNumber.from_record([F(-n), F(0), F(1)], lo, hi)
    if lo <= c <= hi:
        c = r + 2
    y = AlgebraicNumber.from_record([F(n * c), F(-n), F(-c), F(1)], lo, hi)
    assert same_number(x, y)
    z = AlgebraicNumber.from_record([F(-n), F(0), F(1)], -hi, -lo)
    assert not same_number(x, z)
    w = AlgebraicNumber.from_record([F(-n - 1), F(0), F(1)], lo, hi + 1)
    d_lo, d_hi = difference(x, w)
    # d = sqrt(n+1) - sqrt(n) > 0 is the positive root of d^2 + 2 d sqrt(n) = 1, increasing in d: so
    # d_lo <= d iff 4 n d_lo^2 <= (1 - d_lo^2)^2 (when d_lo^2 < 1), and d <= d_hi iff the reverse holds
    assert 0 < d_lo < 1 and 4 * n * d_lo ** 2 <= (1 - d_lo ** 2) ** 2
    assert d_hi ** 2 >= 1 or 4 * n * d_hi ** 2 >= (1 - d_hi ** 2) ** 2


# ------------------------------------------------------------------ the CI recipe
SCRIPT = ROOT / "scripts" / "ci-certificates.sh"
HANG_GUARD = 300  # seconds; a --only core run takes about 7 s on an idle machine. A hang guard, not a timing test.


def _script(*args, env=None):
    return subprocess.run(["bash", str(SCRIPT), "--python", sys.executable, *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=HANG_GUARD, env={**os.environ, **(env or {}), "GITHUB_STEP_SUMMARY": ""})


def _core_copy(dst: Path) -> Path:
    """The part of generated/ that `reproduce --only core` writes, with a manifest of its own (so that
    `check --all` accounts for exactly these files; the full ledger would name absent certificates)."""
    from subdivcert.certificates import write_manifest

    shutil.copytree(GEN / "certificates/core", dst / "certificates/core")
    for f in ("schemes.csv", "schemes.tex"):
        shutil.copyfile(GEN / f, dst / f)
    write_manifest(dst)
    return dst


def test_ci_recipe_green_on_only_core(tmp_path):
    """The recipe against the committed tree: regenerate `--only core`, re-prove, diff: green."""
    md = tmp_path / "summary.md"
    r = _script("--committed", str(GEN), "--only", "core", "--markdown", str(md))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "29 re-proved, 0 not re-proved" in r.stderr
    assert md.read_text().startswith("### subdivcert diff: no semantic change")


REGEN_COPY = 'cp -R "{src}/." "$1"'  # a user's own producer: here, a copy of the committed core tree


def test_ci_recipe_fails_with_the_markdown_summary(tmp_path):
    committed = _core_copy(tmp_path / "committed")
    _edit(committed, "certificates/core/dfh_C2.json", lambda c: c.__setitem__("norm", "59/64"))
    r = _script("--committed", str(committed), "--regenerate", REGEN_COPY.format(src=_core_copy(tmp_path / "src")))
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.startswith("### subdivcert diff: 1 semantic change (1 value)")
    assert "| `certificates/core/dfh_C2.json` |  | norm | 59/64 | 117/128 | changed by -1/128 |" in r.stdout


def test_ci_recipe_fails_when_a_certificate_does_not_reprove(tmp_path):
    src = _core_copy(tmp_path / "src")
    _edit(src, "certificates/core/dfh_C2.json", lambda c: c.__setitem__("norm", "59/64"))  # N_2(b_2) is 117/128 (DFH §3)
    r = _script("--committed", str(_core_copy(tmp_path / "committed")), "--regenerate", REGEN_COPY.format(src=src))
    assert r.returncode == 1, r.stdout + r.stderr
    assert r.stdout.startswith("### subdivcert CI: a regenerated certificate does not re-prove")
    assert "dfh_C2.json" in r.stdout


@pytest.mark.parametrize("args,message", [(["--committed", "/nonexistent-tree"], "not a directory"),
                                          (["--jobs", "x"], "positive integer"), (["--bogus"], "unknown argument")])
def test_ci_recipe_bad_input(args, message):
    r = _script(*args)
    assert r.returncode == 2 and message in r.stderr and len(r.stderr.splitlines()) == 1, r.stderr


def test_example_workflow_calls_the_tested_script():
    """docs/github-actions-certificates.yml cannot run here: it must call the script with options it accepts."""
    wf = (ROOT / "docs" / "github-actions-certificates.yml").read_text()
    runs = [line.split("run:", 1)[1].strip() for line in wf.splitlines() if line.strip().startswith("run: scripts/ci-certificates.sh")]
    assert runs, "the workflow does not run scripts/ci-certificates.sh"
    helptext = _script("--help").stdout
    for opt in (w for w in runs[0].split() if w.startswith("--")):
        assert f"  {opt}" in helptext, opt
