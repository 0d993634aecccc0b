"""CI certificate diffing: regenerating into a fresh directory reproduces the
committed ``generated/`` byte for byte (and so is deterministic).

This runs the whole of ``subdivcert reproduce`` once (the same command as
``make reproduce-tables``).
"""
import filecmp
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
# A hang guard only, not a performance assertion: a full regeneration takes about 2 minutes on
# the 2-core machine (make bench measures it); 5x that on a loaded machine is still no hang.
HANG_GUARD_SECONDS = 3600


def _tree(d: Path):
    return sorted(p.relative_to(d).as_posix() for p in d.rglob("*") if p.is_file() and not p.name.startswith("."))


@pytest.mark.slow
def test_regeneration_matches_committed(tmp_path):
    if not (GEN / "MANIFEST.json").exists():
        pytest.fail("generated/ is missing: run `make reproduce-tables` and commit it")
    out = tmp_path / "gen"
    try:
        r = subprocess.run([sys.executable, "-m", "subdivcert", "reproduce", "--out", str(out), "--jobs", "2"],
                           cwd=ROOT, capture_output=True, text=True, timeout=HANG_GUARD_SECONDS)
    except subprocess.TimeoutExpired:
        pytest.fail(f"hang guard: reproduce did not finish in {HANG_GUARD_SECONDS} s (expected about 2 min); "
                    "its workers end with it (subdivcert.workers)", pytrace=False)
    assert r.returncode == 0, r.stderr[-2000:]
    assert_same_tree(GEN, out)


def assert_same_tree(committed: Path, fresh: Path) -> None:
    """The two trees are equal byte for byte (determinism is a promise); when they are not,
    the failure message is the `subdivcert diff` report: which claims changed, how, by how much."""
    from subdivcert.diff import DiffInputError, diff_paths

    names = _tree(committed)
    same = names == _tree(fresh) and all(filecmp.cmp(committed / f, fresh / f, shallow=False) for f in names)
    if not same:
        try:
            summary = diff_paths(committed, fresh).text()
        except DiffInputError as e:
            summary = f"(subdivcert diff could not compare the trees: {e})"
        pytest.fail(f"regeneration does not reproduce {committed} byte for byte:\n{summary}", pytrace=False)


def test_manifest_hashes_match_files():
    import hashlib
    import json

    man = json.loads((GEN / "MANIFEST.json").read_text())
    for rel, h in man["files"].items():
        assert hashlib.sha256((GEN / rel).read_bytes()).hexdigest() == h, rel
    assert set(man["files"]) == set(_tree(GEN)) - {"MANIFEST.json"}
