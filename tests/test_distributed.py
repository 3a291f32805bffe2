"""The Dask engine against a real cluster: a ``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1.

A reduced sensitivity sweep through ``--scheduler tcp://127.0.0.1:PORT`` must give files identical
to the joblib path's (computed independently, in another cache), keep going when a worker is killed
in the middle (Dask reschedules its trials; nothing is lost), and a rerun must take every trial from
the trial cache the workers share (``$RLFD_TEACH_CACHE``).
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import numba
import pytest

distributed = pytest.importorskip("distributed", reason="the Dask engine needs `pip install distributed`")

from rlfd_teach.cli import main  # noqa: E402
from rlfd_teach.experiments import backends, runner  # noqa: E402
from rlfd_teach.experiments.backends import trial_backend  # noqa: E402

# --n-jobs is recorded in summary.json (as part of the scale), so every run states the same value.
SWEEP = ["reproduce", "cartpole-sensitivity", "--trials", "2", "--episodes", "10", "--n-jobs", "1", "--no-progress"]
RESULT_FILES = ["curves.npz", "trials.csv", "summary.json", "summary.md", "package_data.npz", "sensitivity.svg"]
DASK = str(Path(sys.executable).with_name("dask"))


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def worker_cache(cache: Path) -> None:
    """Give the workers this process's compiled kernels, so they load them instead of compiling again."""
    compiled = Path(numba.config.CACHE_DIR)
    shutil.copytree(compiled, cache / "numba" / compiled.name, dirs_exist_ok=True)


def start(arguments: list[str], env: dict, log: Path) -> subprocess.Popen:
    return subprocess.Popen([DASK, *arguments], env=env, stdout=log.open("wb"), stderr=subprocess.STDOUT,
                            start_new_session=True)


def stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=30)


def n_stored(cache: Path) -> int:
    return len(list((cache / "results").glob("*.npz")))


@pytest.fixture
def cluster(tmp_path):
    """(address, worker processes, the workers' shared trial cache) of a fresh two-worker cluster."""
    cache = tmp_path / "cluster-cache"
    env = {**os.environ, "RLFD_TEACH_CACHE": str(cache), "PYTHONUNBUFFERED": "1"}
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    processes = [start(["scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], env,
                       tmp_path / "scheduler.log")]
    try:
        workers = [start(["worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", name,
                          "--host", "127.0.0.1"], env, tmp_path / f"{name}.log") for name in ("w1", "w2")]
        processes += workers
        with distributed.Client(address, timeout="60s") as client:
            client.wait_for_workers(2, timeout=120)
        yield address, workers, cache
    finally:
        for process in reversed(processes):
            stop(process)


def test_a_sweep_on_a_real_cluster_equals_joblib_survives_a_killed_worker_and_reruns_from_cache(
        cluster, tmp_path, monkeypatch):
    address, workers, cluster_cache = cluster
    # The joblib path, computed in this process with a cache of its own (nothing shared with the cluster).
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path / "joblib-cache"))
    assert main([*SWEEP, "--out", str(tmp_path / "joblib")]) == 0
    total = n_stored(tmp_path / "joblib-cache")
    assert total > 50  # the reduced sweep is many trials

    worker_cache(cluster_cache)
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(cluster_cache))
    exit_codes = []
    sweep = threading.Thread(target=lambda: exit_codes.append(
        main([*SWEEP, "--scheduler", address, "--out", str(tmp_path / "dask")])))
    sweep.start()
    deadline = time.monotonic() + 300
    while n_stored(cluster_cache) < total // 4 and time.monotonic() < deadline and sweep.is_alive():
        time.sleep(0.05)
    done_when_killed = n_stored(cluster_cache)
    stop(workers[0])  # SIGKILL, no nanny to restart it: its running trial is lost and must be redone
    sweep.join(timeout=600)
    assert not sweep.is_alive() and exit_codes == [0]
    assert 0 < done_when_killed < total, "the worker must be killed in the middle of the sweep"
    assert workers[1].poll() is None
    for name in RESULT_FILES:
        assert (tmp_path / "dask" / name).read_bytes() == (tmp_path / "joblib" / name).read_bytes(), name
    assert n_stored(cluster_cache) == total  # every trial finished and stored, none lost

    # A rerun takes every trial from the shared cache: no trial is computed, no worker is needed.
    def no_trial(*args):
        raise AssertionError("a finished trial was computed again")

    monkeypatch.setattr(runner, "run_trial", no_trial)
    assert main([*SWEEP, "--out", str(tmp_path / "rerun")]) == 0
    for name in RESULT_FILES:
        assert (tmp_path / "rerun" / name).read_bytes() == (tmp_path / "joblib" / name).read_bytes(), name


def test_one_progress_bar_counts_every_trial_of_the_cluster(cluster):
    address, _, _ = cluster
    with trial_backend(address) as backend:
        counted = []

        class Bar:
            def update(self, n=1):
                counted.append(n)

        assert backend.map(pow, [(2, k) for k in range(10)], Bar()) == [2**k for k in range(10)]
    assert sum(counted) == 10


@pytest.mark.parametrize("scheduler", ["8786", "localhost:8786", 8786])
def test_a_bad_scheduler_is_a_clear_error(scheduler):
    with pytest.raises(ValueError, match="scheduler must be None .*'local'.*tcp://HOST:8786"):
        with backends.trial_backend(scheduler):
            pass


def test_n_jobs_zero_is_a_clear_error():
    with pytest.raises(ValueError, match="n_jobs must be a positive number"):
        with backends.trial_backend(None, n_jobs=0):
            pass


def test_a_local_cluster_gives_the_numbers_of_joblib_bit_for_bit():
    from rlfd_teach.experiments import run_trials
    from rlfd_teach.experiments.backends import using
    from rlfd_teach.methods import rl

    def trials():
        return run_trials("cartpole", rl(), n_trials=3, n_episodes=10, seed=7, cache=False, progress=False)

    with trial_backend("local", n_jobs=1) as backend, using(backend):
        assert isinstance(backend, backends.DaskBackend)
        on_dask = trials()
    on_joblib = trials()
    for kind in ("curves", "final", "final_explore"):
        assert getattr(on_dask, kind).tobytes() == getattr(on_joblib, kind).tobytes()
