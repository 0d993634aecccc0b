"""No orphans (issue 11 target 4): when the parent of a process pool is killed by SIGKILL, its
workers end within a few seconds (subdivcert.workers.watch_parent / PR_SET_PDEATHSIG)."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

HANG_GUARD = 120  # seconds; a hang guard only (the workers normally appear in ~2 s and end in < 1 s)


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(d.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_end_when_the_parent_is_killed(tmp_path):
    cmd = [sys.executable, "-m", "subdivcert", "reproduce", "--only", "clly2006", "--jobs", "2", "--out", str(tmp_path / "out")]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    workers = []
    try:
        t0 = time.monotonic()
        while len(workers) < 2:
            assert time.monotonic() - t0 < HANG_GUARD, "hang guard: the pool's workers never appeared"
            assert proc.poll() is None, "reproduce ended before its workers were seen"
            workers = [p for p in _children(proc.pid) if _alive(p)]
            time.sleep(0.2)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        t1 = time.monotonic()
        while any(_alive(p) for p in workers):
            assert time.monotonic() - t1 < HANG_GUARD, f"hang guard: workers {workers} outlived their killed parent"
            time.sleep(0.1)
    finally:
        if proc.poll() is None:
            proc.kill()
        for p in workers + _children(proc.pid):
            if _alive(p):  # only a worker this test started that is still running (the test failed)
                try:
                    os.kill(p, signal.SIGKILL)
                except OSError:
                    pass
