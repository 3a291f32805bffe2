"""Set-up shared by every pytest run from the repository (unit tests, nbval, grading).

Each ``check.<task>(...)`` records its result for ``check.progress()`` in the user's data folder;
tests and nbval kernels (which inherit this environment) must not write there.
"""

import os
import sys
import tempfile

os.environ.setdefault("RLFD_TEACH_PROGRESS", os.path.join(tempfile.mkdtemp(prefix="rlfd-teach-progress-"),
                                                          "progress.json"))

# Tools that nbgrader starts by name (alembic) live beside this interpreter: find them also when pytest is run
# as `.venv/bin/python -m pytest` without activating the venv.
_bin = os.path.dirname(sys.executable)
if _bin not in os.environ.get("PATH", "").split(os.pathsep):
    os.environ["PATH"] = _bin + os.pathsep + os.environ.get("PATH", "")
