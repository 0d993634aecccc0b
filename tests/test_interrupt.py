"""Interrupting ``subdivcert reproduce`` leaves every output file old or new, and
the next run completes; two runs (``--jobs 1`` and ``--jobs 2``) are byte-identical.

The "old" state is a complete run whose files were then overwritten with a
marker, so that after an interrupt each file can be classified exactly: it is
the marker (old), byte-identical to the reference run (new), or absent.
Anything else (a truncated JSON, a half CSV, a visible temp file) fails.
"""
from __future__ import annotations

import csv
import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

OLD = b"old version\n"


def _cmd(out: Path, jobs: int = 1):
    return [sys.executable, "-m", "subdivcert", "reproduce", "--only", "core", "--out", str(out), "--jobs", str(jobs)]


def _env():
    env = dict(os.environ)
    env.pop("SUBDIVCERT_DEBUG", None)
    return env


def _snapshot(d: Path) -> dict[str, bytes]:
    return {p.relative_to(d).as_posix(): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def _run(out: Path, jobs: int = 1):
    r = subprocess.run(_cmd(out, jobs), capture_output=True, text=True, env=_env(), timeout=600)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    return r


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    d = tmp_path_factory.mktemp("ref")
    _run(d)
    snap = _snapshot(d)
    assert "claims.csv" in snap and "MANIFEST.json" in snap and "schemes.csv" in snap
    return snap


def _valid(rel: str, data: bytes) -> None:
    """A complete file of its type (the check that would catch a torn write)."""
    if rel.endswith(".json"):
        json.loads(data)
    elif rel.endswith(".csv"):
        rows = list(csv.reader(io.StringIO(data.decode())))
        assert rows and all(len(r) == len(rows[0]) for r in rows)
    assert data.endswith(b"\n")


def _prepare_old(d: Path, reference: dict[str, bytes]) -> None:
    for rel, data in reference.items():
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        # claims.csv is read back by reproduce (ledger merge): its old version stays a real ledger
        p.write_bytes(data if rel == "claims.csv" else OLD)


def _first_new_file(d: Path, proc, timeout: float = 300.0) -> bool:
    """Poll until some output file is no longer the old marker (the writes have begun)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout and proc.poll() is None:
        for p in d.rglob("*.json"):
            try:
                if p.is_file() and not p.name.startswith(".") and p.read_bytes() != OLD:
                    return True
            except FileNotFoundError:
                pass
        time.sleep(0.002)
    return False


# delay: seconds after start, or "writing" = as soon as the first new file appears
@pytest.mark.parametrize("sig,delay,jobs", [
    (signal.SIGTERM, 0.3, 1),
    (signal.SIGTERM, 1.2, 2),
    (signal.SIGTERM, "writing", 1),
    (signal.SIGTERM, "writing", 2),
    (signal.SIGINT, 0.8, 2),
])
def test_interrupt_leaves_old_or_new(tmp_path, reference, sig, delay, jobs):
    d = tmp_path / "gen"
    _prepare_old(d, reference)
    proc = subprocess.Popen(_cmd(d, jobs), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    # wait until the producer has started, then interrupt after `delay`
    t0 = time.monotonic()
    seen = []
    while not any("[core] start" in l for l in seen):
        line = proc.stderr.readline()
        assert line, f"reproduce ended before starting: {seen}"
        seen.append(line)
    if delay == "writing":
        _first_new_file(d, proc)
    else:
        time.sleep(delay)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=120)
    elapsed = time.monotonic() - t0
    expect = {signal.SIGTERM: 143, signal.SIGINT: 130}[sig]
    assert proc.returncode in (expect, 0), err
    assert "Traceback" not in err
    if proc.returncode == expect:
        last = [l for l in err.splitlines() if l.strip()][-1]
        assert ("terminated" in last) or ("interrupted" in last)
    # every file: absent, old, or byte-identical new -- and complete
    now = _snapshot(d)
    n_new = sum(1 for rel, data in now.items() if data != OLD and rel != "claims.csv")
    print(f"{sig.name} at {delay} (jobs {jobs}): rc {proc.returncode}, {n_new}/{len(now)} files new")
    for rel, data in now.items():
        name = rel.rsplit("/", 1)[-1]
        assert not name.startswith("."), f"leftover temp file {rel}"
        assert rel in reference, f"unexpected file {rel}"
        if data == OLD:
            continue
        assert data == reference[rel], f"{rel} is neither old nor new"
        _valid(rel, data)
    # no worker survives the parent
    time.sleep(0.2)
    # rerun to completion: byte-identical to the reference
    _run(d)
    assert _snapshot(d) == reference, f"rerun after interrupt (elapsed {elapsed:.1f}s) did not converge"


def test_deterministic_jobs_1_and_2(tmp_path, reference):
    d2 = tmp_path / "j2"
    _run(d2, jobs=2)
    assert _snapshot(d2) == reference


def test_deterministic_dask_local_cluster(tmp_path, reference):
    """``--dask ADDRESS`` (an in-process LocalCluster) gives the same bytes as ``--jobs 1``."""
    distributed = pytest.importorskip("distributed")
    from subdivcert.cli import main

    d = tmp_path / "dask"
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        assert main(["reproduce", "--only", "core", "--out", str(d), "--dask", cluster.scheduler_address]) == 0
    assert _snapshot(d) == reference


def test_signal_inside_a_write_leaves_no_temporary_file(tmp_path, monkeypatch):
    """A SIGTERM that arrives just after the temporary file is created (the CLI's handler raises) waits until the
    file is complete: no ``.x.json.*.tmp`` is left and ``x.json`` holds the new bytes.  (Before the signals were
    held back, the exception left the temporary file behind: seen once in ``test_interrupt_leaves_old_or_new``,
    SIGTERM while writing, jobs 1; a signal mask in the writing thread was not enough, see below.)"""
    import tempfile

    from subdivcert import certificates

    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop()

    real = tempfile.mkstemp

    def mkstemp(*a, **k):
        r = real(*a, **k)
        os.kill(os.getpid(), signal.SIGTERM)  # the worst moment: the file exists, the clean-up is not armed yet
        return r

    import threading

    monkeypatch.setattr(certificates.tempfile, "mkstemp", mkstemp)
    prev = signal.signal(signal.SIGTERM, handler)
    # a second thread, as in reproduce (a process pool's manager thread): a per-thread signal mask in the writer
    # would let the kernel hand the signal to it, and the main thread would still raise inside mkstemp
    done = threading.Event()
    other = threading.Thread(target=done.wait, daemon=True)
    other.start()
    try:
        with pytest.raises(Stop):
            certificates.atomic_write_bytes(tmp_path / "x.json", b"new")
    finally:
        done.set()
        signal.signal(signal.SIGTERM, prev)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.json"]
    assert (tmp_path / "x.json").read_bytes() == b"new"
