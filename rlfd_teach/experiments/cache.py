"""An on-disk cache of trial results, keyed by everything that determines them.

A trial's key is the SHA-256 of its full configuration (domain, method,
parameters, episodes, seed, the demonstration's content) and of the library's
source, so a result is never reused after the code that produced it changed.
Files are written by the package's one atomic writer (:mod:`rlfd_teach.atomic`), so an
interrupted run never leaves half a file; a file that does not load is recomputed, not trusted.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from .._numba_cache import cache_root, source_digest
from ..atomic import writing


def config_key(config: dict) -> str:
    """SHA-256 of a JSON-serialisable configuration and the package source."""
    payload = json.dumps(config, sort_keys=True, default=str) + source_digest()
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
