"""Table-driven tests of the ``subdivcert`` command line: good and bad arguments
for every command, exit codes, one-line stderr, never a traceback.

Reference values: DFH 2005 §3 prints ``||S_b^[2]|| = 117/128`` for eq. (1),
so ``norm dfh --gamma 2 --ell 2 --exact`` must print 117/128.
"""
from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from subdivcert.cli import main

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent


def run_main(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def assert_one_line_error(err: str):
    lines = [l for l in err.splitlines() if l.strip()]
    assert len(lines) == 1, f"expected one line on stderr, got: {err!r}"
    assert "Traceback" not in err


def has(mod: str) -> bool:
    try:
        return importlib.util.find_spec(mod) is not None
    except ModuleNotFoundError:
        return False


def _has_attr(mod, attr):
    if not has(mod):
        return False
    m = importlib.import_module(mod)
    return hasattr(m, attr)


# ------------------------------------------------------------------ good input
GOOD = [
    (["list"], "dfh-tension"),
    (["list", "--json"], "subdivcert-list/1"),
    (["analyze", "dfh", "--ell-max", "4"], "C^2"),
    (["analyze", "chaikin", "--ell-max", "3", "--json"], '"factor_order": 3'),
    (["analyze", "dfh-tension", "--param", "1/128", "--ell-max", "3"], "117/128"),
    (["analyze", "clly:4", "--param", "1/32", "--ell-max", "6"], "certified"),
    (["analyze", "-1/16,0,9/16,1,9/16,0,-1/16", "--offset", "-3", "--ell-max", "4"], "C^1"),
    (["analyze", "0.25,0.75,0.75,0.25", "--offset", "-2", "--ell-max", "2"], "C^1"),
    (["norm", "dfh", "--gamma", "2", "--ell", "2", "--exact"], "117/128"),  # DFH §3
    (["norm", "dfh", "--gamma", "2", "--ell", "1", "--exact"], "9/8"),  # DFH §3
    (["norm", "dfh", "--gamma", "2", "--ell", "2"], "certified enclosure"),
    (["norm", "clly:4", "--param", "1/32", "--gamma", "2", "--ell", "5", "--json"], '"method": "enclosure"'),
    (["analyze", "--help"], "example"),
    (["norm", "--help"], "example"),
    (["range", "--help"], "example"),
    (["holder", "--help"], "example"),
    (["reproduce", "--help"], "example"),
    (["check", "--help"], "example"),
    (["list", "--help"], "example"),
    (["--version"], "subdivcert"),
]


@pytest.mark.parametrize("argv,expect", GOOD, ids=[" ".join(a) for a, _ in GOOD])
def test_good(capsys, argv, expect):
    rc, out, err = run_main(capsys, argv)
    assert rc == 0, err
    assert expect in out
    assert "Traceback" not in err


# ------------------------------------------------------------------- bad input
BAD = [
    (["analyze", "nosuch"], "unknown scheme"),
    (["analyze", "clly:0"], "unknown scheme"),
    (["analyze", "1,2,x"], "malformed"),
    (["analyze", "1/2,1/0,1/2"], "zero denominator"),
    (["analyze", ","], "empty mask"),
    (["analyze", "1e999999999,1"], "exponent"),  # refused before building a huge integer
    (["analyze", "1,,1"], "malformed"),
    (["analyze", "1,1,1"], "not a convergent"),  # a(1) = 3
    (["analyze", "3/2,1/2"], "a(-1) = 1"),  # a(1) = 2 but a(-1) = 1
    (["analyze", "clly:4"], "--param"),
    (["analyze", "clly:4", "--param", "abc"], "malformed"),
    (["analyze", "dfh", "--param", "1/2"], "single scheme"),
    (["analyze", "1/2,1,1/2", "--param", "1/2"], "raw mask"),
    (["analyze", "dfh", "--ell-max", "0"], ">= 1"),
    (["analyze", "dfh", "--ell-max", "x"], "invalid int"),
    (["norm", "dfh", "--gamma", "5", "--ell", "2"], "does not divide"),
    (["norm", "dfh", "--gamma", "-1", "--ell", "2"], "gamma"),
    (["norm", "dfh", "--gamma", "2", "--ell", "0"], ">= 1"),
    (["norm", "dfh", "--gamma", "2", "--ell", "40"], "GiB"),  # refused with the estimate
    (["norm", "dfh", "--gamma", "2", "--ell", "30", "--exact"], "GiB"),
    (["norm", "dfh", "--ell", "2"], "required"),
    (["range", "dfh", "--gamma", "1"], "not a family"),
    (["range", "--gamma", "1"], "--a0"),
    (["range", "dgl", "--a0", "1", "--a1", "1", "--gamma", "1"], "not both"),
    (["range", "dgl", "--gamma", "1", "--window", "1/2"], "window"),
    (["range", "dgl", "--gamma", "1", "--window", "1,0"], "window"),
    (["range", "dgl", "--gamma", "1", "--window", "a,b"], "malformed"),
    (["range", "dgl", "--gamma", "1", "--ell", "0"], ">= 1"),
    (["range", "nosuch", "--gamma", "1"], "unknown"),
    (["reproduce", "--only", "nosuch"], "unknown producer"),
    (["reproduce", "--jobs", "0", "--only", "core"], "--jobs"),
    (["check", "--sample", "0"], "sample"),
    (["bogus"], "invalid choice"),
    ([], "required"),
]


@pytest.mark.parametrize("argv,expect", BAD, ids=[" ".join(a) or "<empty>" for a, _ in BAD])
def test_bad(capsys, argv, expect):
    if argv[:1] == ["check"] and not _has_attr("subdivcert.checker", "main"):
        pytest.skip("subdivcert.checker.main not available yet")
    rc, out, err = run_main(capsys, argv)
    assert rc == 2, (out, err)
    assert_one_line_error(err)
    assert expect in err


def test_internal_error_is_one_line_exit_1(capsys, monkeypatch):
    import subdivcert.cli as cli

    def boom(args):
        raise RuntimeError("synthetic failure\nsecond line")

    monkeypatch.setitem(cli.COMMANDS, "list", boom)
    rc, out, err = run_main(capsys, ["list"])
    assert rc == 1
    assert_one_line_error(err)
    assert "SUBDIVCERT_DEBUG" in err


def test_debug_shows_traceback(monkeypatch):
    import subdivcert.cli as cli

    def boom(args):
        raise RuntimeError("synthetic failure")

    monkeypatch.setitem(cli.COMMANDS, "list", boom)
    monkeypatch.setenv("SUBDIVCERT_DEBUG", "1")
    with pytest.raises(RuntimeError):
        main(["list"])


def test_analyze_json_agrees_with_core(capsys):
    """The CLI adds no mathematics: its numbers are the core's."""
    from subdivcert import smoothness
    from subdivcert.families import lookup

    rc, out, _ = run_main(capsys, ["analyze", "dfh", "--ell-max", "4", "--json"])
    d = json.loads(out)
    cert = smoothness.certify(lookup("dfh"), 2, 4)
    assert d["smoothness"]["gamma"] == 2 and d["smoothness"]["ell"] == cert.ell
    assert d["norm"] == str(cert.norm) == "117/128"  # DFH §3


def test_norm_enclosure_contains_exact(capsys):
    from fractions import Fraction

    rc, out, _ = run_main(capsys, ["norm", "dfh", "--gamma", "2", "--ell", "4", "--json"])
    enc = json.loads(out)["enclosure"]
    rc, out2, _ = run_main(capsys, ["norm", "dfh", "--gamma", "2", "--ell", "4", "--json", "--exact"])
    v = Fraction(json.loads(out2)["norm"])
    assert Fraction(enc[0]) <= v <= Fraction(enc[1])


# ----------------------------------------------- commands backed by other modules
@pytest.mark.skipif(not has("subdivcert.tension"), reason="subdivcert.tension not available yet")
def test_range_empty_window_exit_2(capsys):
    # DGL: C^1 needs w in (0, 1/8) at most (Dyn-Gregory-Levin 1987); w in [3, 4] is far outside
    rc, out, err = run_main(capsys, ["range", "dgl", "--gamma", "1", "--ell", "4", "--window", "3,4"])
    assert rc == 2
    assert_one_line_error(err)


@pytest.mark.skipif(not has("subdivcert.tension"), reason="subdivcert.tension not available yet")
def test_range_point_family_window_without_point(capsys):
    # CLLY L = 1: C^1 needs (1+z)^2 | a, which holds only at omega = 1/4 (CLLY Table 4 / issue 4)
    rc, out, err = run_main(capsys, ["range", "clly:1", "--gamma", "1", "--ell", "3", "--window", "1,2"])
    assert rc == 2
    assert_one_line_error(err)
    assert "admissible" in err


@pytest.mark.skipif(not has("subdivcert.tension"), reason="subdivcert.tension not available yet")
def test_range_dgl_c1_json(capsys):
    rc, out, err = run_main(capsys, ["range", "dgl", "--gamma", "1", "--ell", "4", "--window", "1/100,1/10", "--json"])
    assert rc == 0, err
    d = json.loads(out)
    assert d["kind"] in ("interval", "point")


@pytest.mark.skipif(not _has_attr("subdivcert.holder", "holder_bounds"), reason="subdivcert.holder not available yet")
def test_holder_dfh(capsys):
    rc, out, err = run_main(capsys, ["holder", "dfh", "--json"])
    assert rc == 0, err
    d = json.loads(out)
    assert d["schema"] == "subdivcert-holder/1"


# ------------------------------------------------------------------- check
def _checker_ready():
    return _has_attr("subdivcert.checker", "main")


def _dfh_cert(tmp_path: Path) -> Path:
    from subdivcert import smoothness
    from subdivcert.certificates import json_text
    from subdivcert.families import lookup

    cert = smoothness.certify(lookup("dfh"), 2, 4)
    p = tmp_path / "dfh_C2.json"
    p.write_text(json_text(cert.record()))
    return p


@pytest.mark.skipif(not _checker_ready(), reason="subdivcert.checker not available yet")
def test_check_good_certificate(tmp_path):
    p = _dfh_cert(tmp_path)
    assert main(["check", str(p)]) == 0


@pytest.mark.skipif(not _checker_ready(), reason="subdivcert.checker not available yet")
@pytest.mark.parametrize("content,code", [
    ("", 2),  # empty file
    ("{not json", 2),  # corrupt
    ('{"format": "subdivcert-cert/1"}', 2),  # missing fields
])
def test_check_unreadable(tmp_path, capsys, content, code):
    p = tmp_path / "bad.json"
    p.write_text(content)
    rc = main(["check", str(p)])
    out, err = capsys.readouterr()
    assert rc == code
    assert "Traceback" not in out + err


@pytest.mark.skipif(not _checker_ready(), reason="subdivcert.checker not available yet")
def test_check_edited_mask_fails(tmp_path, capsys):
    p = _dfh_cert(tmp_path)
    d = json.loads(p.read_text())
    d["scheme"]["mask"][3] = "106/128"  # one coefficient changed: the norm no longer matches
    p.write_text(json.dumps(d))
    rc = main(["check", str(p)])
    out, err = capsys.readouterr()
    assert rc == 1  # readable but not re-proved
    assert "FAIL" in out + err and "Traceback" not in out + err


def test_check_missing_file(capsys, tmp_path):
    if not _checker_ready():
        pytest.skip("subdivcert.checker not available yet")
    rc = main(["check", str(tmp_path / "nope.json")])
    _, err = capsys.readouterr()
    assert rc == 2
    assert "Traceback" not in err


# ---------------------------------------------------------- real processes
def _env():
    env = dict(os.environ)
    env.pop("SUBDIVCERT_DEBUG", None)
    return env


@pytest.mark.parametrize("cmd", [
    [str(VENV_BIN / "subdivcert")],
    [sys.executable, "-m", "subdivcert"],
], ids=["console-script", "python-m"])
def test_subprocess_good_and_bad(cmd):
    if not Path(cmd[0]).exists():
        pytest.skip(f"{cmd[0]} not installed")
    r = subprocess.run(cmd + ["norm", "dfh", "--gamma", "2", "--ell", "2", "--exact"], capture_output=True, text=True, env=_env(), timeout=120)
    assert r.returncode == 0 and "117/128" in r.stdout  # DFH §3
    r = subprocess.run(cmd + ["analyze", "1,2,x"], capture_output=True, text=True, env=_env(), timeout=120)
    assert r.returncode == 2
    assert_one_line_error(r.stderr)
    r = subprocess.run(cmd + ["nosuch-command"], capture_output=True, text=True, env=_env(), timeout=120)
    assert r.returncode == 2
    assert_one_line_error(r.stderr)


# ------------------------------------------------------------ property tests
from fractions import Fraction  # noqa: E402

from hypothesis import HealthCheck, given, settings, strategies as st  # noqa: E402

from subdivcert.cli import UsageError, parse_rational  # noqa: E402


@given(st.fractions())
def test_parse_rational_roundtrip(q):
    """Law: the CLI reads back exactly what str(Fraction) writes."""
    assert parse_rational(str(q)) == q


@given(st.text(max_size=12))
def test_parse_rational_total(text):
    """Any text is either an exact rational or a UsageError (never another exception)."""
    try:
        parse_rational(text)
    except UsageError:
        pass


@settings(suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])  # capsys is read per call
@given(st.lists(st.fractions(min_value=-2, max_value=2, max_denominator=64), min_size=1, max_size=7),
       st.integers(-4, 4))
def test_norm_on_random_masks(capsys, coeffs, offset):
    """Random masks: exit 0 with the core's exact value, or exit 2 with one line; never a traceback."""
    from subdivcert import norms
    from subdivcert.schemes import Scheme

    mask = ",".join(str(c) for c in coeffs)
    rc, out, err = run_main(capsys, ["norm", mask, "--offset", str(offset), "--gamma", "0", "--ell", "2", "--exact", "--json"])
    assert rc in (0, 2), err
    if rc == 2:
        assert_one_line_error(err)
        return
    s = Scheme.from_mask(coeffs, offset)
    assert Fraction(json.loads(out)["norm"]) == norms.norm_exact(s.difference(0), 2)
