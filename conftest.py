"""Set-up shared by every pytest run from the repository (unit tests, nbval, grading).

Each ``check.<task>(...)`` records its result for ``check.progress()`` in the user's data folder;
tests and nbval kernels (which inherit this environment) must not write there.
"""

import os
import tempfile

os.environ.setdefault("RLFD_TEACH_PROGRESS", os.path.join(tempfile.mkdtemp(prefix="rlfd-teach-progress-"),
                                                          "progress.json"))
