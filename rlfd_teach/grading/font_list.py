"""Matplotlib's font list, built once by the grader and handed to every kernel.

Each kernel starts with an empty home, so Matplotlib would scan the system's
fonts and write its font list (``fontlist-v*.json`` in ``MPLCONFIGDIR``) again in
every kernel: about a quarter of a CPU second per submission, a sixth of what a
kernel costs.  The grader builds the list once, in a subprocess with an empty
configuration folder of its own (so nothing of the instructor's Matplotlib
settings enters), and each sandbox copies it into its home before the kernel
starts (:func:`rlfd_teach.grading.sandbox.enter`).  The list holds only font
file paths and properties, and the kernel sees the same files at the same paths
(bubblewrap binds them read-only), so it is the list the kernel would build.
"""

from __future__ import annotations

import functools
import subprocess
import sys
import tempfile
from pathlib import Path

#: How long building the list may take (a first scan of a machine's fonts takes a few seconds).
BUILD_TIMEOUT_S = 120.0


@functools.cache
def font_list() -> tuple[str, bytes] | None:
    """``(file name, contents)`` of Matplotlib's font list for the kernels' Python; None when it cannot be built."""
    with tempfile.TemporaryDirectory(prefix="rlfd-fonts-") as folder:
        environment = {"MPLCONFIGDIR": folder, "HOME": folder, "MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"}
        try:
            subprocess.run([sys.executable, "-I", "-c", "import matplotlib.font_manager"], env=environment,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=BUILD_TIMEOUT_S, check=True)
        except (OSError, subprocess.SubprocessError):
            return None  # the kernels build their own, as before
        built = sorted(Path(folder).glob("fontlist-v*.json"))
        return (built[-1].name, built[-1].read_bytes()) if built else None
