"""Where a sweep's cases run: the process pool (spawned workers that end with their parent)
or Dask distributed, and the default backend of the sweeps inside :func:`sweep_backend`."""

from __future__ import annotations

import logging
import os
import sys
import time
import uuid
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import ExitStack, contextmanager
from multiprocessing import get_context
from typing import Any

from studies.sweep.one_case import _error_summary, _execute

BACKENDS = ("process", "dask")
"""Names accepted by ``run_cases(backend=...)``."""

_DEFAULT_BACKEND: dict[str, Any] = {"backend": "process", "scheduler": None}



def _check_backend(backend: str, scheduler: str | None) -> None:
    if backend not in BACKENDS:
        raise ValueError(f"sweep backend: expected one of {', '.join(BACKENDS)}, "
                         f"got {backend!r}")
    if scheduler and backend != "dask":
        raise ValueError(f"sweep backend {backend!r} takes no scheduler address "
                         f"({scheduler!r}); use backend 'dask'")


@contextmanager
def sweep_backend(backend: str = "process", scheduler: str | None = None) -> Iterator[None]:
    """Default backend (and Dask scheduler address) of the ``run_cases`` calls inside.

    Lets a study run on a Dask cluster without changing its code::

        with sweep_backend("dask", "tcp://scheduler:8786"):
            studies.registry.run_study("curving")
    """
    _check_backend(backend, scheduler)
    previous = dict(_DEFAULT_BACKEND)
    _DEFAULT_BACKEND.update(backend=backend, scheduler=scheduler)
    try:
        yield
    finally:
        _DEFAULT_BACKEND.clear()
        _DEFAULT_BACKEND.update(previous)


def _end_with_parent(parent: int) -> None:
    """Initializer of a pool worker: end it when the sweep's process ends, even by SIGKILL
    (issue 14: orphaned workers went on simulating). Linux: the kernel's parent-death
    signal; everywhere: a daemon thread that exits once the parent is gone."""
    if sys.platform.startswith("linux"):
        try:
            import ctypes
            import signal

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass
    import threading

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)

    threading.Thread(target=watch, name="end-with-parent", daemon=True).start()
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


def _run_process_pool(todo, runner, jobs, finished) -> None:
    with ProcessPoolExecutor(max_workers=jobs, mp_context=get_context("spawn"),
                             initializer=_end_with_parent,
                             initargs=(os.getpid(),)) as pool:
        futures = {pool.submit(_execute, runner, c): c for c in todo}
        for fut in as_completed(futures):
            case = futures[fut]
            try:
                result = fut.result()
            except Exception as err:  # a worker that died
                result = (_error_summary(case, err), None, None)
            finished(case, *result)


def _run_dask(todo, runner, jobs, scheduler, finished) -> None:
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
    except ImportError:
        raise ImportError("sweep backend 'dask' needs Dask distributed: "
                          "pip install 'railway-exudyn[distributed]'") from None
    token = uuid.uuid4().hex[:8]
    with ExitStack() as stack:
        if scheduler:
            client = stack.enter_context(Client(scheduler))
        else:  # single-threaded workers: one Exudyn solve per process, as in the process pool
            cluster = stack.enter_context(LocalCluster(
                n_workers=jobs, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.ERROR))
            client = stack.enter_context(Client(cluster))
        futures = {client.submit(_execute, runner, c, key=f"case-{c.case_id}-{token}",
                                 pure=False): c for c in todo}
        for fut in dask_completed(list(futures)):
            case = futures[fut]
            try:
                result = fut.result()
            except Exception as err:  # a worker that died (KilledWorker) or lost
                result = (_error_summary(case, err), None, None)
            finished(case, *result)
            fut.release()
