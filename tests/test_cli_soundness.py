"""Limits before work, reproduce's out folder, honest exit codes (issue 14 findings 7, 8, 9, 10).

Commands that used to allocate gigabytes run in a subprocess under an address-space limit
(3 GiB), so that a regression fails instead of exhausting the shared machine; their timeouts
are hang guards (>= 20x the expected ~1 s).
"""
from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import time
from fractions import Fraction as F
from pathlib import Path

import pytest

from subdivcert.cli import main

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"


def _limited():
    resource.setrlimit(resource.RLIMIT_AS, (3 * 2 ** 30, 3 * 2 ** 30))


def _run(args, env=None, timeout=120):
    e = dict(os.environ)
    e.pop("SUBDIVCERT_DEBUG", None)
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "subdivcert", *args], capture_output=True, text=True, timeout=timeout,
                          preexec_fn=_limited, env=e, cwd=ROOT)


# ---------------------------------------------------------------- finding 8: limits before work
@pytest.mark.parametrize("args,msg", [
    (["norm", "dfh", "--gamma", "2", "--ell", "1000000000"], "refused: --ell 1000000000"),
    (["range", "dgl", "--gamma", "1", "--ell", "30"], "refused: range at l = 30"),  # was 5.2 GB, then MemoryError
    (["analyze", "dfh", "--ell-max", "30"], "use --ell-max 26 or less"),          # was 3.4 GB for 34 s
    (["analyze", "dd:100000"], "beyond the limit"),
    (["analyze", "clly:100000", "--param", "0"], "beyond the limit"),
    (["analyze", "bspline:100000"], "beyond the limit"),
    (["analyze", ",".join(["0"] * 50000)], "more than 4096 coefficients"),  # 10^5 did not fit one argv string
])
def test_refused_before_work(args, msg):
    r = _run(args)
    assert r.returncode == 2, r.stderr
    assert msg in r.stderr and r.stderr.count("\n") == 1 and "Traceback" not in r.stderr


def test_refused_midway_prints_what_was_proved(monkeypatch, capsys):
    """A refusal after some gamma were certified prints them first (then the one-line refusal, exit 2)."""
    from subdivcert import norms, smoothness

    real = smoothness.certify

    def certify(s, gamma, ell_max):
        if gamma == 2:
            raise norms.NormTooLarge("N_17 needs about 9 GiB")
        return real(s, gamma, ell_max)

    monkeypatch.setattr(smoothness, "certify", certify)
    assert main(["analyze", "dfh"]) == 2
    cap = capsys.readouterr()
    assert "gamma = 0" in cap.out and "gamma = 1" in cap.out and "C^1" in cap.out
    assert "refused: N_17" in cap.err


def test_long_exact_results_are_printed():
    """A norm with a 5000-digit denominator (DGL at w = 10^-2500): was "Exceeds the limit (4300 digits)", exit 2."""
    w = "1/1" + "0" * 2500
    r = _run(["norm", "dgl", "--param", w, "--gamma", "0", "--ell", "2", "--exact", "--json"])
    assert r.returncode == 0, r.stderr
    assert len(json.loads(r.stdout)["norm"]) > 4300


def test_checker_reads_a_5000_digit_rational():
    """The checker's own cap is 20000 characters; a 5000-digit rational was a "checker error ValueError"."""
    from subdivcert import norms
    from subdivcert.certificates import FORMAT, scheme_record
    from subdivcert.checker import check_certificate
    from subdivcert.families import dgl_four_point

    prev = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)  # the test builds the certificate text; the checker must cope by itself
    try:
        s = dgl_four_point().at(F(1, 10 ** 2500))
        rec = {"format": FORMAT, "kind": "norm", "claim": "", "hypotheses": [], "scheme": scheme_record(s),
               "gamma": 0, "ell": 2, "norm": str(norms.norm_exact(s.difference(0), 2))}
    finally:
        sys.set_int_max_str_digits(prev)
    assert len(rec["norm"]) > 5000
    res = check_certificate(rec)
    assert res.ok, res.reasons


# ---------------------------------------------------------------- finding 9: reproduce owns its out folder
@pytest.mark.parametrize("case,msg", [
    ("only-empty", "--only names no producer"),     # ran every producer
    ("only-commas", "--only names no producer"),
    ("out-empty", "--out is empty"),                # wrote into the current directory
    ("out-proc", "cannot create the folder"),       # internal error FileExistsError/PermissionError, exit 1
    ("out-file", "not a directory"),
    ("out-foreign", "not managed by `subdivcert reproduce`"),
])
def test_reproduce_refuses_bad_out(case, msg, tmp_path, monkeypatch, capsys):
    """Every case runs in tmp_path (a regression writes there, never into the checkout)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "foreign").mkdir()
    (tmp_path / "foreign" / "mine.txt").write_text("keep me")
    out = str(tmp_path / "new")
    argv = {"only-empty": ["--only", "", "--out", out], "only-commas": ["--only", " , ", "--out", out],
            "out-empty": ["--only", "core", "--out", ""], "out-proc": ["--only", "core", "--out", "/proc/nonexistent/x"],
            "out-file": ["--only", "core", "--out", str(tmp_path / "a_file")],
            "out-foreign": ["--only", "core", "--out", str(tmp_path / "foreign")]}[case]
    rc = main(["reproduce"] + argv)
    err = capsys.readouterr().err
    assert rc == 2 and msg in err and err.count("\n") == 1, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "foreign"]  # nothing written
    assert [p.name for p in (tmp_path / "foreign").iterdir()] == ["mine.txt"]


def test_reproduce_removes_stale_files_inside_only(tmp_path, capsys):
    out = tmp_path / "gen"
    assert main(["reproduce", "--only", "core", "--out", str(out)]) == 0
    stale = out / "certificates" / "core" / "old_C9.json"
    stale.write_bytes((out / "certificates" / "core" / "dfh_C2.json").read_bytes())
    (out / "extra").mkdir()
    (out / "extra" / "x.txt").write_text("x")
    outside = tmp_path / "outside.json"
    outside.write_text("{}")
    (out / "link.json").symlink_to(outside)
    assert main(["reproduce", "--only", "core", "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert not stale.exists() and not (out / "extra").exists() and not (out / "link.json").is_symlink()
    assert outside.exists()  # never outside the folder
    assert "removed stale file certificates/core/old_C9.json" in err
    man = json.loads((out / "MANIFEST.json").read_text())
    assert man["format"] == "subdivcert-manifest/2"
    files = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file() and p.name != "MANIFEST.json")
    assert sorted(man["files"]) == files and "certificates/core/old_C9.json" not in man["files"]
    assert "core" in man["producers"] and man["non_certificates"] == []
    assert main(["check", str(out), "--quiet"]) == 0  # the manifest is consistent with the tree


# ---------------------------------------------------------------- finding 10: honest exit codes and messages
def test_window_with_huge_ends_works(capsys):
    """``--window -1e400,1e400`` is a valid window: was a float-overflow error."""
    rc = main(["range", "dgl", "--gamma", "1", "--ell", "3", "--window", "-1e400,1e400"])
    cap = capsys.readouterr()
    assert rc == 0, cap.err
    assert "window clipped to" in cap.err and "component 1" in cap.out


def test_encoding_error_is_an_environment_error():
    r = _run(["holder", "dfh"], env={"PYTHONIOENCODING": "ascii"})
    assert r.returncode == 1, (r.returncode, r.stderr)
    assert "environment error" in r.stderr and "PYTHONIOENCODING" in r.stderr and "bad input" not in r.stderr
    assert r.stderr.strip().count("\n") == 0


def test_check_sigterm_does_not_claim_it_wrote_files():
    cert = GEN / "certificates" / "clly2006" / "S3_C1.json"  # takes seconds to re-prove
    p = subprocess.Popen([sys.executable, "-m", "subdivcert", "check", str(cert)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, cwd=ROOT, preexec_fn=_limited)
    time.sleep(1.5)
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=120)
    if p.returncode == 0:
        pytest.skip("the check finished before the signal")
    assert p.returncode == 143, err
    assert "files already written" not in err and "nothing was written" in err


# ---------------------------------------------------------------- finding 7 (the lead's): floats in the checker
def test_huge_outside_bound_is_not_accepted():
    """Issue 14 finding 7: for an ``empty`` certificate of DGL (gamma 1, l 2) on [10^160, 10^160 + 1]
    ``float_dn`` overflows to +inf, so an outside lower bound 10^400 is "re-proved" although the true
    class sums there are about 10^321."""
    from subdivcert.certificates import FORMAT, family_record
    from subdivcert.checker import check_certificate
    from subdivcert.families import dgl_four_point

    lo = 10 ** 160
    rec = {"format": FORMAT, "kind": "empty", "claim": "", "hypotheses": [], "family": family_record(dgl_four_point()),
           "gamma": 1, "ell": 2, "window": [str(lo), str(lo + 1)], "reason": "norm",
           "outside": [[str(lo), str(lo + 1), str(10 ** 400)]]}
    assert not check_certificate(rec).ok
