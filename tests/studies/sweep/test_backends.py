"""Tests of studies/sweep/backends.py: Dask (a LocalCluster, a scheduler address) gives the
process pool's files; an unknown backend is refused; pool workers end with their parent."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from studies.sweep import run_cases, sweep_backend
from tests.studies.sweep.runners import ROOT, fake_cases, sweep_files, timed_runner, tiny_cases


def test_dask_local_cluster_gives_the_process_pool_files(serial_tiny, tmp_path):
    """Requirement: the same cases submitted to Dask distributed (a LocalCluster of two
    single-threaded worker processes) give byte-identical case files and the same summaries
    as the process pool; the sweep_backend context selects Dask without touching the call."""
    pytest.importorskip("distributed")
    out1, summaries1 = serial_tiny
    out = tmp_path / "dask"
    summaries = run_cases(tiny_cases(), out, jobs=2, progress=False, backend="dask")
    assert summaries == summaries1
    assert sweep_files(out) == sweep_files(out1)
    assert summaries.timing["backend"] == "dask" and summaries.timing["cases_run"] == 3
    with sweep_backend("dask"):  # all finished: resolves the backend, starts no cluster
        again = run_cases(tiny_cases(), out, jobs=2, progress=False)
    assert again.timing["backend"] == "dask" and again.timing["cases_run"] == 0
    assert run_cases(tiny_cases(), out, progress=False).timing["backend"] == "process"


def test_unknown_backend_raises(tmp_path):
    with pytest.raises(ValueError, match="backend"):
        run_cases(tiny_cases(), tmp_path, backend="spark")
    with pytest.raises(ValueError, match="backend"):
        with sweep_backend("spark"):
            pass
    with pytest.raises(ValueError, match="scheduler"):
        run_cases(tiny_cases(), tmp_path, backend="process", scheduler="tcp://localhost:8786")


def test_dask_scheduler_address(tmp_path):
    """Requirement: with a scheduler address the sweep submits to that existing cluster (here
    a LocalCluster started by the test) and writes the same files as the process pool; the
    cluster's own workers are used and it stays up afterwards."""
    distributed = pytest.importorskip("distributed")
    log = tmp_path / "calls.log"
    cases = fake_cases(log, ids=("v040", "v080", "v120"))
    reference = run_cases(cases, tmp_path / "pool", jobs=2, progress=False, runner=timed_runner)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster:
        out = tmp_path / "cluster"
        summaries = run_cases(cases, out, progress=False, runner=timed_runner,
                              scheduler=cluster.scheduler_address)
        assert summaries.timing["backend"] == "dask"
        assert summaries.timing["scheduler"] == cluster.scheduler_address
        with distributed.Client(cluster.scheduler_address) as client:
            assert len(client.scheduler_info()["workers"]) == 2  # still there
    assert summaries == reference
    assert sweep_files(out) == sweep_files(tmp_path / "pool")


def _children(pid: int) -> list[int]:
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_end_with_a_killed_parent(tmp_path):
    """Requirement (issue 14, item 11): after SIGKILL of the sweep's process, its worker
    processes end too (they kept simulating as orphans): before their cases end (600 s),
    without logging a finished case."""
    code = ("import sys; from tests.studies.sweep.runners import orphan_main; "
            "orphan_main(sys.argv[1], sys.argv[2])")
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT)
    proc = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "out"),
                             str(tmp_path / "log")], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120.0  # safety net
        workers: list[int] = []
        while len(workers) < 2:  # the pool's two workers (and the resource tracker)
            assert proc.poll() is None and time.monotonic() < deadline, "no workers started"
            workers = [p for p in _children(proc.pid)
                       if b"spawn_main" in Path(f"/proc/{p}/cmdline").read_bytes()]
            time.sleep(0.05)
        time.sleep(1.0)  # the workers run their initializer and start their 600 s cases
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=120)
        deadline = time.monotonic() + 120.0  # safety net, far below the cases' 600 s
        while any(_alive(p) for p in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(p) for p in workers), "workers outlived their parent"
        log = tmp_path / "log"
        assert not log.exists() or log.read_text(encoding="utf-8") == "", \
            "a case finished: the workers were not ended by their parent's death"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever is left of the group we started
        except ProcessLookupError:
            pass
        proc.wait(timeout=120)
