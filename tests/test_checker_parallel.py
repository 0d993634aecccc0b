"""``--jobs N``: the parallel runner gives the same output as one process, and leaves no
orphans when its parent is killed (issue 11, target 4)."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from subdivcert.checker import main
from subdivcert.checker.parallel import expected_cost

GENERATED = Path(__file__).resolve().parents[1] / "generated" / "certificates"


def _some(folder, n):
    paths = sorted((GENERATED / folder).glob("*.json"))[:n] if (GENERATED / folder).is_dir() else []
    if len(paths) < n:
        pytest.skip("committed certificates not available")
    return paths


def test_jobs_output_equals_one_process(capsys):
    paths = [str(p) for p in _some("core", 4) + _some("dfh2005", 2)]
    assert main(paths + ["--jobs", "1"]) == 0
    one = capsys.readouterr().out
    assert main(paths + ["--jobs", "3"]) == 0
    many = capsys.readouterr().out
    assert one == many and "6 re-proved" in one


def test_jobs_must_be_positive(capsys):
    assert main([str(_some("core", 1)[0]), "--jobs", "0"]) == 2
    assert "--jobs" in capsys.readouterr().err


def test_expected_cost_orders_range_certificates_first():
    small, big = _some("core", 1)[0], _some("dfh2005", 28)[-1]
    assert expected_cost(big) > expected_cost(small) >= 0


def _children(pid: int) -> list[int]:
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as fh:
                    st = fh.read()
            except OSError:
                continue
            if int(st.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d))
    return out


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _slow_certificate() -> dict:
    """A norm certificate whose exact re-proof takes tens of seconds (N_16 of the 40-tap DFH 2n-point
    scheme, n = 10): a worker busy with it outlives a killed parent unless it watches the parent."""
    from subdivcert import families
    from subdivcert.certificates import FORMAT, scheme_record

    return {"format": FORMAT, "kind": "norm", "claim": "", "hypotheses": [],
            "scheme": scheme_record(families.lookup("dfh2n:10")), "gamma": 7, "ell": 16, "norm": "1/2"}


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc (Linux)")
def test_sigkill_of_the_parent_leaves_no_worker(tmp_path):
    """Kill ``python -m subdivcert.checker --jobs 2`` with SIGKILL while its workers are busy: every
    worker must exit by itself within a few seconds (it polls its parent every 0.2 s; without that
    it would finish its tens-of-seconds task first)."""
    import json

    files = []
    for i in range(2):
        dst = tmp_path / f"slow{i}.json"
        dst.write_text(json.dumps(_slow_certificate()))
        files.append(str(dst))
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1] / "src"))
    proc = subprocess.Popen([sys.executable, "-m", "subdivcert.checker", "--jobs", "2", *files],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    workers: list[int] = []
    try:
        deadline = time.monotonic() + 120  # hang guard (the pool starts in well under a second)
        while len(workers) < 2:
            assert time.monotonic() < deadline, "hang guard: the worker pool did not start within 120 s"
            assert proc.poll() is None, "the checker finished before it could be killed"
            workers = _children(proc.pid)
            time.sleep(0.05)
        time.sleep(1.0)  # the workers are now inside their tasks
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
        deadline = time.monotonic() + 5  # expected ~0.2 s (the poll interval); 5 s is the hang guard
        while any(_alive(w) for w in workers):
            assert time.monotonic() < deadline, (f"hang guard (5 s, 25x the expected 0.2 s): workers "
                                                 f"{[w for w in workers if _alive(w)]} outlived their parent")
            time.sleep(0.05)
    finally:
        if proc.poll() is None:
            proc.kill()
        for w in workers:  # only our own processes, by PID
            if _alive(w):
                try:
                    os.kill(w, signal.SIGKILL)
                except ProcessLookupError:
                    pass
