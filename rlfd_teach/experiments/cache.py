"""An on-disk cache of trial results, keyed by everything that determines them.

A result's key is the SHA-256 of its full configuration (for a trial:
:meth:`rlfd_teach.experiments.trial.Trial.describe`), of the source of the code on its
computational path (:mod:`rlfd_teach.provenance`) and of the numeric environment
(:func:`numeric_environment`), so a result is never reused after the code that produced
it changed, nor on a machine whose
compiler or maths library may round differently (a cache shared over a network
file system by a cluster of mixed machines keeps each kind's results apart).
Files are written by the package's one atomic writer (:mod:`rlfd_teach.atomic`), so an
interrupted run never leaves half a file; a file that does not load is recomputed, not trusted.
"""

from __future__ import annotations

import functools
import hashlib
import json
import platform
import sys
from pathlib import Path

import numpy as np

from .._numba_cache import cache_root
from ..atomic import writing


@functools.lru_cache(maxsize=None)
def numeric_environment() -> dict[str, str]:
    """What besides our source decides a trial's floating-point results.

    The instruction set and the C library (``exp``, ``log`` of the compiled kernels), Python's
    minor version (``sum`` of floats is compensated from 3.12), the versions of NumPy (random
    streams), numba and llvmlite (the kernels' code), and the SIMD targets NumPy dispatches to on
    this CPU (its vectorised ``exp``/``log`` differ in the last bit between them).  Not the CPU
    model otherwise: the kernels are compiled without fast-math, so no CPU reorders their arithmetic.
    """
    import llvmlite
    import numba
    import numpy

    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
        simd = ",".join(target for target in __cpu_dispatch__ if __cpu_features__.get(target))
    except ImportError:  # a NumPy without this (private) table: its version alone has to do
        simd = "unknown"
    return {"machine": platform.machine(), "libc": "-".join(filter(None, platform.libc_ver())) or sys.platform,
            "python": "%d.%d" % sys.version_info[:2], "numpy": numpy.__version__, "numpy simd": simd,
            "numba": numba.__version__, "llvmlite": llvmlite.__version__}


def config_key(config: dict, code: str) -> str:
    """SHA-256 of a JSON-serialisable configuration, a digest of the code that computes it, and the numeric environment.

    ``code`` is :func:`rlfd_teach.provenance.code_digest` of the modules on the result's path.
    """
    payload = (json.dumps(config, sort_keys=True, default=str) + code
               + json.dumps(numeric_environment(), sort_keys=True))
    return hashlib.sha256(payload.encode()).hexdigest()


def results_dir() -> Path:
    """Where trial results are kept: ``results/`` under the package's cache root (``$RLFD_TEACH_CACHE``)."""
    return cache_root() / "results"


def load(key: str, expected: dict[str, tuple]) -> dict[str, np.ndarray] | None:
    """The arrays stored under ``key``, or None when absent, unreadable or of the wrong shapes."""
    path = results_dir() / f"{key}.npz"
    try:
        with np.load(path, allow_pickle=False) as stored:
            arrays = {name: stored[name] for name in expected}
    except (OSError, ValueError, KeyError, EOFError):
        return None
    if any(arrays[name].shape != shape for name, shape in expected.items()):
        return None
    return arrays


def store(key: str, arrays: dict[str, np.ndarray]) -> None:
    """Keep ``arrays`` under ``key`` (a compressed ``.npz``, written atomically by :mod:`rlfd_teach.atomic`)."""
    with writing(results_dir() / f"{key}.npz") as file:
        np.savez_compressed(file, **arrays)
