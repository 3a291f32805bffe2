"""Where trials run: joblib processes on this machine, or a Dask cluster.

A sweep of the sensitivity study is thousands of Figure-1-sized trials, more than one
machine does in a day, so trials can be sent to a Dask distributed cluster:

* ``scheduler=None`` -- joblib worker processes on this machine (``n_jobs`` of them);
* ``scheduler="local"`` -- a ``distributed.LocalCluster`` of ``n_jobs`` one-thread worker processes;
* ``scheduler="tcp://HOST:8786"`` -- an existing cluster (``dask scheduler`` and ``dask worker``
  processes, or dask-jobqueue on SLURM/PBS).

Every backend returns the outcomes in the order of the jobs, and a trial's numbers depend only on
its own seed, so every backend gives bit-identical results.  Dask reschedules the trials of a worker
that dies; each finished trial is also stored in the trial cache (``$RLFD_TEACH_CACHE``, which the
workers must share, e.g. on a network file system), so an interrupted sweep resumes where it stopped.

Examples
--------
>>> with trial_backend(None, n_jobs=1) as backend:
...     backend.map(pow, [(2, 3), (3, 2)], bar=None)
[8, 9]
"""

from __future__ import annotations

import contextlib
import contextvars
from collections.abc import Callable, Iterator, Sequence

from joblib import Parallel, delayed

from ..validation import check_n_jobs

LOCAL = "local"

_CURRENT: contextvars.ContextVar = contextvars.ContextVar("rlfd_teach_trial_backend", default=None)


class JoblibBackend:
    """``n_jobs`` joblib worker processes on this machine (``n_jobs=1``: in this process)."""

    def __init__(self, n_jobs: int):
        self.n_jobs = n_jobs

    def map(self, function: Callable, jobs: Sequence[tuple], bar) -> list:
        """``[function(*job) for job in jobs]``, counting each finished job on ``bar`` (or None)."""
        if self.n_jobs == 1:
            outcomes = (function(*job) for job in jobs)
        else:
            outcomes = Parallel(n_jobs=self.n_jobs, return_as="generator")(delayed(function)(*job) for job in jobs)
        return [_counted(outcome, bar) for outcome in outcomes]

    def __repr__(self) -> str:
        return f"JoblibBackend(n_jobs={self.n_jobs})"


class DaskBackend:
    """The workers of a ``distributed.Client``: jobs are submitted at once and collected as they finish."""

    def __init__(self, client):
        self.client = client

    def map(self, function: Callable, jobs: Sequence[tuple], bar) -> list:
        """``[function(*job) for job in jobs]`` on the cluster, in job order; counts each finished job on ``bar``."""
        from distributed import as_completed

        if not jobs:
            return []
        # pure=False: a trial is never deduplicated with another by Dask; its cache does that, by content.
        futures = self.client.map(function, *zip(*jobs), pure=False)
        position = {future.key: i for i, future in enumerate(futures)}
        outcomes = [None] * len(futures)
        for future in as_completed(futures):
            outcomes[position[future.key]] = _counted(future.result(), bar)
            future.release()
        return outcomes

    def __repr__(self) -> str:
        return f"DaskBackend({self.client.scheduler.address})"


def _counted(outcome, bar):
    if bar is not None:
        bar.update()
    return outcome


def check_scheduler(scheduler: str | None) -> str | None:
    """``None``, ``"local"`` or a scheduler address like ``tcp://HOST:8786``; a clear error otherwise."""
    if scheduler is None or scheduler == LOCAL:
        return scheduler
    if not isinstance(scheduler, str) or "://" not in scheduler:
        raise ValueError(f"scheduler must be None (joblib on this machine), 'local' (a Dask LocalCluster) or a "
                         f"Dask scheduler address such as 'tcp://HOST:8786' (got {scheduler!r})")
    return scheduler


@contextlib.contextmanager
def trial_backend(scheduler: str | None = None, n_jobs: int = 1) -> Iterator[JoblibBackend | DaskBackend]:
    """The backend for ``scheduler`` (see the module docstring), open for the ``with`` block.

    Parameters
    ----------
    scheduler : None, "local" or str
        Where trials run.
    n_jobs : int
        Worker processes for joblib and for a LocalCluster (``-1``: all cores); unused with an address.
    """
    scheduler = check_scheduler(scheduler)
    n_jobs = check_n_jobs(n_jobs)
    if scheduler is None:
        yield JoblibBackend(n_jobs)
        return
    try:
        from distributed import Client, LocalCluster
    except ImportError as error:  # pragma: no cover - depends on the installation
        raise ImportError("scheduler= needs Dask distributed: pip install 'distributed>=2024.1'") from error
    if scheduler == LOCAL:
        workers = None if n_jobs == -1 else n_jobs
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            yield DaskBackend(client)
    else:
        with Client(scheduler, timeout="30s") as client:
            yield DaskBackend(client)


@contextlib.contextmanager
def using(backend) -> Iterator:
    """Send every :func:`~rlfd_teach.experiments.run_trials` in the ``with`` block to ``backend``.

    This is how ``rlfd-teach reproduce NAME --scheduler ...`` reaches every reproduction without
    changing their functions.
    """
    token = _CURRENT.set(backend)
    try:
        yield backend
    finally:
        _CURRENT.reset(token)


def current_backend():
    """The backend set by :func:`using`, or None."""
    return _CURRENT.get()
