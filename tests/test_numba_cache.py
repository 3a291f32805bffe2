"""numba's cache folder is keyed by the package's source, and importing ``rlfd_teach`` does not load numba: a grading
kernel or a notebook that never compiles a kernel does not pay numba's start-up (about half a second)."""

import subprocess
import sys

from rlfd_teach import _numba_cache

LATER = """
import sys
import rlfd_teach
assert "numba" not in sys.modules, "importing rlfd_teach loaded numba"
from rlfd_teach.tiles import TileCoder  # a module with compiled kernels: numba loads now
import numba
print(numba.config.CACHE_DIR)
"""
BEFORE = """
import numba
import rlfd_teach
print(numba.config.CACHE_DIR)
"""


def _cache_dir(code: str, tmp_path) -> str:
    env = {"RLFD_TEACH_CACHE": str(tmp_path), "PATH": "/usr/bin:/bin", "NUMBA_CACHE_DIR": str(tmp_path / "ignored")}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_numba_loads_only_when_a_compiled_kernel_is_needed_and_then_uses_the_source_keyed_folder(tmp_path):
    expected = str(tmp_path / "numba" / _numba_cache.source_digest())
    assert _cache_dir(LATER, tmp_path) == expected


def test_a_numba_loaded_before_rlfd_teach_gets_the_source_keyed_folder_too(tmp_path):
    expected = str(tmp_path / "numba" / _numba_cache.source_digest())
    assert _cache_dir(BEFORE, tmp_path) == expected
