"""Key numba's on-disk cache by the source of the whole package.

``@njit(cache=True)`` only notices edits to the file that holds the compiled
function, not to the functions it calls in other modules: after an update of
``priors`` the Cart Pole kernel would silently keep the old prior code.  We
therefore point numba's cache at a folder named after a hash of every module of
``rlfd_teach``, so any edit anywhere starts a fresh cache.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent


@functools.lru_cache(maxsize=None)
def source_digest(package_dir: Path = PACKAGE_DIR) -> str:
    """A short SHA-256 of all ``.py`` files of the package (paths and contents), computed once per process."""
    digest = hashlib.sha256()
    for path in sorted(package_dir.rglob("*.py")):
        digest.update(path.relative_to(package_dir).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def cache_root() -> Path:
    """``$RLFD_TEACH_CACHE`` or ``~/.cache/rlfd-teach`` (also used for experiment results)."""
    configured = os.environ.get("RLFD_TEACH_CACHE")
    return Path(configured) if configured else Path.home() / ".cache" / "rlfd-teach"


def configure() -> None:
    """Point numba's cache at :func:`cache_root`'s folder for this source, without importing numba.

    numba reads ``NUMBA_CACHE_DIR`` when it is first imported, so importing
    ``rlfd_teach`` costs no numba start-up (about half a second) until a
    compiled kernel is needed; if numba is loaded already, its live setting is
    changed too.
    """
    folder = str(cache_root() / "numba" / source_digest())
    os.environ["NUMBA_CACHE_DIR"] = folder
    numba = sys.modules.get("numba")
    if numba is not None:
        numba.config.CACHE_DIR = folder
