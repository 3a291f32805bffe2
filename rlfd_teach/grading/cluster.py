"""Grading on a Dask cluster: ``rlfd-teach grade --scheduler tcp://HOST:8786`` (or ``--scheduler local``).

A class of thousands is more than one machine grades in an afternoon, so the
submissions can run on the workers of a `Dask distributed
<https://distributed.dask.org>`_ cluster.  What travels is one task per
submission: its :class:`~rlfd_teach.grading.identity.Entry` (the id and the
file's bytes, read here just before it is sent, :func:`shipped`, so the workers
need no access to the submissions) and the :class:`~rlfd_teach.grading.job.GradingJob`.
The worker runs :func:`grade_on_worker`, which grades the submission exactly as
the local path does (:meth:`GradingJob.grade
<rlfd_teach.grading.job.GradingJob.grade>`, a sandboxed kernel of its own,
evaluation against the reference in the worker's process) and sends back the
:class:`~rlfd_teach.grading.submission_grade.Grade`.

This process stays the only writer of the gradebook and the feedback: the
grades that arrive within :data:`RECORD_EVERY_S` are recorded here together
(their feedback, then one atomic rewrite of the gradebook for all their rows:
a class of thousands costs a rewrite a second, not one per row), so a rerun
resumes as it does locally, having lost at most that second's grades to a
kill.  A worker that dies costs a retry: Dask runs its submissions again on
another worker (a worker killed mid-submission loses nothing, since the
worker writes nothing), and a submission whose workers keep dying (Dask's
``allowed-failures``, default 3) is recorded as ``grader-error`` and retried by
the next run.  At most :data:`IN_FLIGHT_PER_THREAD` submissions per worker
thread are sent ahead, so neither this process nor the scheduler holds a whole
class of notebooks at once.  A run left with no worker for ``idle_limit``
seconds stops with :class:`ClusterUnavailable`; what was graded is kept.

Before the first submission every connected worker is asked for its
``rlfd_teach`` version and whether bubblewrap works there; a mismatch or a
worker without a sandbox stops the run with a message naming the worker (a
worker that joins later and has no sandbox records ``grader-error`` rows that
say so).  Each kernel on a worker gets a kernel slot unique on its machine
(:func:`worker_slot`), from which :func:`~rlfd_teach.grading.bwrap.sandbox_uid`
draws its uid when the worker runs as root.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import itertools
import os
import socket
import threading
import time
import uuid
from collections import deque
from collections.abc import Callable
from dataclasses import replace

from . import bwrap
from .isolation import describe_isolation
from .job import GradingJob
from .kernel import remove_leftovers

#: Submissions sent ahead per worker thread (one running, one waiting).
IN_FLIGHT_PER_THREAD = 2
#: A worker process's kernel slots: ``pid * SLOTS_PER_PROCESS + k`` for ``0 ≤ k < SLOTS_PER_PROCESS``.
SLOTS_PER_PROCESS = 256
#: Seconds without any connected worker after which a run stops (the workers may be starting meanwhile).
IDLE_LIMIT_S = 600.0
#: How often the client looks at the cluster while it waits for results.
POLL_S = 1.0
#: The grades that arrive within this many seconds are recorded together: one rewrite of the gradebook.
RECORD_EVERY_S = 1.0

_slot_lock = threading.Lock()
_busy_slots: set[int] = set()


class ClusterUnavailable(RuntimeError):
    """The Dask cluster cannot grade: no scheduler, no workers, or workers with another ``rlfd_teach``."""


@contextlib.contextmanager
def worker_slot():
    """A kernel slot no other kernel on this machine uses meanwhile: ``with worker_slot() as slot: ...``.

    Slots of a worker process are ``pid * SLOTS_PER_PROCESS + k``, ``k`` the
    lowest free one among the process's threads, so two worker processes on one
    machine never share a slot, and none equals a local grader's slots ``0 ... jobs - 1``.
    """
    with _slot_lock:
        k = next(k for k in itertools.count() if k not in _busy_slots)
        if k >= SLOTS_PER_PROCESS:
            raise RuntimeError(f"a worker process runs at most {SLOTS_PER_PROCESS} kernels at once; start the "
                               "Dask workers with fewer threads (--nthreads 1 is best: one kernel per process)")
        _busy_slots.add(k)
    try:
        yield os.getpid() * SLOTS_PER_PROCESS + k
    finally:
        with _slot_lock:
            _busy_slots.discard(k)


@functools.cache
def _remove_leftovers_once(workdir: str | None) -> None:
    """Delete the sandbox folders that dead graders (e.g. a killed worker) left on this machine, once a process."""
    remove_leftovers(workdir)


def grade_on_worker(entry, job: GradingJob):
    """Grade one submission on this (worker's) machine: the task each submission is on the cluster.

    Parameters
    ----------
    entry : Entry
        The submission and its id.
    job : GradingJob
        What to grade it against, and how.

    Returns
    -------
    Grade
        With ``tasks=()`` (the client puts its own back): tasks hold functions that need not pickle.
    """
    if job.sandboxed and (reason := bwrap.unavailable_reason()):
        grade = job.failed(entry, f"the Dask worker on {socket.gethostname()} has no sandbox ({reason}); it is "
                                  "retried next run")
    else:
        _remove_leftovers_once(job.workdir)
        with worker_slot() as slot:
            grade = asyncio.run(job.grade(entry, slot))
    return replace(grade, tasks=())


def worker_state(sandboxed: bool, limits) -> dict:
    """What the client checks of each worker: its ``rlfd_teach`` version, its sandbox, the isolation it gives."""
    import rlfd_teach

    reason = bwrap.unavailable_reason() if sandboxed else None
    return {"version": rlfd_teach.__version__, "sandbox": reason,
            "isolation": None if reason else describe_isolation(sandboxed, limits)}


def check_workers(client, job: GradingJob) -> str:
    """Refuse a cluster whose workers cannot grade; return what isolation the workers give, in a few words.

    Raises
    ------
    ClusterUnavailable
        When a worker has another version of ``rlfd_teach``.
    ~rlfd_teach.grading.bwrap.SandboxUnavailable
        When a worker has no working bubblewrap (and the job is sandboxed).
    """
    import rlfd_teach

    states = client.run(worker_state, job.sandboxed, job.limits)
    for address, state in sorted(states.items()):
        if state["version"] != rlfd_teach.__version__:
            raise ClusterUnavailable(f"the Dask worker {address} has rlfd_teach {state['version']}, this grader "
                                     f"{rlfd_teach.__version__}: install the same version on every worker")
        if state["sandbox"]:
            raise bwrap.SandboxUnavailable(
                f"the Dask worker {address} has no sandbox for the submissions: {state['sandbox']}. Install "
                "bubblewrap (≥ 0.8) there and allow it unprivileged user namespaces (or run the worker as root, "
                "or in a privileged pod), or pass --unsafe-no-sandbox to run student code unconfined")
    kinds = sorted({state["isolation"] for state in states.values()})
    return f"on {len(states)} Dask worker(s) at start: " + " | ".join(kinds) if kinds else "on Dask workers"


@contextlib.contextmanager
def dask_client(scheduler: str, n_workers: int):
    """A ``distributed.Client`` of ``scheduler`` (``"local"``: a LocalCluster of ``n_workers`` processes)."""
    from ..experiments.backends import trial_backend

    try:
        with trial_backend(scheduler, n_jobs=n_workers) as backend:
            yield backend.client
    except OSError as error:  # distributed's connection failures and timeouts are OSErrors
        raise ClusterUnavailable(f"cannot reach the Dask scheduler at {scheduler} ({type(error).__name__}: "
                                 f"{error}); start one with `dask scheduler` and workers with `dask worker "
                                 f"{scheduler} --nthreads 1`") from None


def shipped(entry):
    """``entry`` with its file's bytes read here: a worker need not see this machine's files."""
    return replace(entry, submission=entry.submission.loaded())


def grade_on_cluster(scheduler: str, n_workers: int, job: GradingJob, entries, finished: Callable,
                     idle_limit: float = IDLE_LIMIT_S) -> str:
    """Grade ``entries`` on the cluster, calling ``finished(grades)`` here for those that arrive together.

    Parameters
    ----------
    scheduler : str
        ``"local"`` or a scheduler address such as ``tcp://HOST:8786``.
    n_workers : int
        Worker processes of a LocalCluster (unused with an address).
    job : GradingJob
        What every submission is graded against.
    entries : list of Entry
        The submissions to grade.
    finished : callable
        Records a list of :class:`~rlfd_teach.grading.submission_grade.Grade` (those that arrived together, in
        one rewrite of the gradebook: this process is the only writer).
    idle_limit : float
        Seconds without any worker after which the run stops.

    Returns
    -------
    str
        The isolation the workers reported.

    Raises
    ------
    ClusterUnavailable
        No scheduler, a worker of another version, or no worker for ``idle_limit`` seconds.
    """
    from distributed import wait

    with dask_client(scheduler, n_workers) as client:
        isolation = check_workers(client, job)
        waiting, running, pending = deque(entries), {}, []
        idle_since, threads, counted, recorded = None, 0, -POLL_S, time.monotonic()
        try:
            while waiting or running:
                if time.monotonic() - counted >= POLL_S:  # the cluster's size, once a POLL_S: a round trip
                    threads, counted = sum(client.nthreads().values()), time.monotonic()
                while waiting and len(running) < max(IN_FLIGHT_PER_THREAD, IN_FLIGHT_PER_THREAD * threads):
                    entry = shipped(waiting.popleft())
                    future = client.submit(grade_on_worker, entry, job, pure=False,
                                           key=f"rlfd-grade-{entry.student}-{uuid.uuid4().hex[:12]}")
                    running[future] = entry
                try:
                    done = wait(list(running), timeout=POLL_S, return_when="FIRST_COMPLETED").done
                except (TimeoutError, asyncio.TimeoutError):
                    done = set()
                pending += _grades(client, done, running, job)
                if pending and time.monotonic() - recorded >= RECORD_EVERY_S:
                    finished(pending)
                    pending, recorded = [], time.monotonic()
                if done or threads:
                    idle_since = None
                elif idle_since is None:
                    idle_since = time.monotonic()
                elif time.monotonic() - idle_since > idle_limit:
                    raise ClusterUnavailable(
                        f"no Dask worker has been connected to {scheduler} for {idle_limit:g} s; "
                        f"{len(waiting) + len(running)} submission(s) were not graded (the gradebook keeps the "
                        "others: run the command again once workers are up)")
        finally:  # the last grades, and those that arrived before a stop (no worker left, Ctrl-C)
            if pending:
                finished(pending)
    return isolation


def _grades(client, done, running: dict, job: GradingJob) -> list:
    """The grades of the finished futures ``done`` (taken out of ``running``), fetched in one round trip.

    A future whose task failed (KilledWorker, a lost connection, ...) gives a ``grader-error`` grade, retried
    by the next run.
    """
    done = list(done)
    succeeded = [future for future in done if future.status == "finished"]
    try:
        values = dict(zip((future.key for future in succeeded), client.gather(succeeded)))
    except Exception:  # noqa: BLE001 -- a result lost meanwhile: each future is asked on its own below
        values = {}
    grades = []
    for future in done:
        entry = running.pop(future)
        try:
            grades.append(replace(values[future.key] if future.key in values else future.result(),
                                  tasks=job.assignment.tasks))
        except Exception as error:  # noqa: BLE001 -- one row, retried next run
            grades.append(job.failed(entry, f"the Dask task grading it failed ({type(error).__name__}: {error}); "
                                            "it is retried next run"))
        finally:
            future.release()
    return grades
