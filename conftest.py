"""Set-up shared by every pytest run from the repository (unit tests, nbval, grading).

Each ``check.<task>(...)`` records its result for ``check.progress()`` in the user's data folder;
tests and nbval kernels (which inherit this environment) must not write there.

The kernel ``rlfd-perturbed`` (``tests/numeric_perturbation.py``), in which ``make test`` runs nbval, is
written to a temporary folder once per run (xdist workers inherit it from the controller) and removed at
the end of the run that wrote it.
"""

import os
import shutil
import sys
import tempfile
from pathlib import Path

os.environ.setdefault("RLFD_TEACH_PROGRESS", os.path.join(tempfile.mkdtemp(prefix="rlfd-teach-progress-"),
                                                          "progress.json"))

# Tools that nbgrader starts by name (alembic) live beside this interpreter: find them also when pytest is run
# as `.venv/bin/python -m pytest` without activating the venv.
_bin = os.path.dirname(sys.executable)
if _bin not in os.environ.get("PATH", "").split(os.pathsep):
    os.environ["PATH"] = _bin + os.pathsep + os.environ.get("PATH", "")

# The tests' helper modules, importable here as pytest imports them for the test modules (by their own name).
_tests = str(Path(__file__).resolve().parent / "tests")
if _tests not in sys.path:
    sys.path.insert(0, _tests)
import numeric_perturbation  # noqa: E402

_written_kernel = None
if numeric_perturbation.FOLDER_VARIABLE not in os.environ:
    _written_kernel = Path(tempfile.mkdtemp(prefix="rlfd-teach-kernels-"))
    numeric_perturbation.install(_written_kernel)


def pytest_unconfigure(config):
    """Remove the perturbed kernel's folder (its spec and its cache) in the process that wrote it."""
    if _written_kernel is not None:
        shutil.rmtree(_written_kernel, ignore_errors=True)
