"""Which notebook a check runs in, and what the tasks of an exercise are worth.

A check records its result for ``check.progress()`` only when it runs in its own exercise, or where the
notebook cannot be told (a script, a console, a notebook executed headless): lecture 00, which shows a
check at work, never marks exercise 04's task as done.  JupyterLab, Jupyter Notebook 7 and VS Code tell
the kernel which notebook it runs (``JPY_SESSION_NAME``, ``__session__``, ``__vsc_ipynb_file__``).

A task's points are those of its test cell in the exercise notebook (nbgrader's ``points``), read from
the released exercises when they can be found: next to the running notebook, in the working folder or
its ``exercises/`` sibling, or in the course's clone.
"""

from __future__ import annotations

import json
import os
import re
import sys
from collections.abc import Iterable
from pathlib import Path

_CLONE_EXERCISES = Path(__file__).resolve().parents[2] / "exercises"
_CHECK_CALL = re.compile(r"check\.(\w+)\(")


def current_notebook() -> Path | None:
    """The notebook this kernel runs, when the front end says which; else ``None``."""
    candidates = [os.environ.get("JPY_SESSION_NAME")]
    if "IPython" in sys.modules:
        from IPython import get_ipython

        shell = get_ipython()
        if shell is not None:
            candidates += [shell.user_ns.get(name) for name in ("__session__", "__vsc_ipynb_file__")]
    for candidate in candidates:
        if isinstance(candidate, str) and candidate.endswith(".ipynb"):
            return Path(candidate)
    return None


def runs_in_exercise(exercise: str, notebook: Path | None) -> bool:
    """Whether a check of ``exercise`` (a notebook stem) run in ``notebook`` counts for the student's progress.

    It does in the exercise itself or a copy of it ("04_demo_potential-Copy1.ipynb"), and where the notebook is
    unknown (``None``); it does not in any other notebook, a lecture for instance.
    """
    return notebook is None or not exercise or notebook.stem.startswith(exercise)


def exercise_folders(notebook: Path | None = None) -> list[Path]:
    """Where released exercise notebooks may be, most specific first."""
    here = Path.cwd()
    folders = [notebook.parent] if notebook is not None and notebook.is_absolute() else []
    return folders + [here, here / "exercises", here.parent / "exercises", _CLONE_EXERCISES]


def graded_cell_points(path: Path) -> dict[str, float]:
    """Task name → points of the test cells (nbgrader ``grade: true``) of one notebook; empty if unreadable."""
    try:
        cells = json.loads(path.read_text(encoding="utf-8")).get("cells", [])
    except (OSError, ValueError, AttributeError):
        return {}
    points = {}
    for cell in cells if isinstance(cells, list) else []:
        info = cell.get("metadata", {}).get("nbgrader", {}) if isinstance(cell, dict) else {}
        source = cell.get("source", "") if isinstance(cell, dict) else ""
        source = "".join(source) if isinstance(source, list) else str(source)
        if info.get("grade") and isinstance(info.get("points"), (int, float)):
            for name in _CHECK_CALL.findall(source):
                points.setdefault(name, float(info["points"]))
    return points


def task_points(exercises: Iterable[str], folders: Iterable[Path]) -> dict[str, float]:
    """Task name → points, from the first notebook ``<exercise>.ipynb`` found in ``folders`` for each exercise."""
    folders = list(folders)
    points: dict[str, float] = {}
    for exercise in exercises:
        found = next((folder / f"{exercise}.ipynb" for folder in folders if (folder / f"{exercise}.ipynb").is_file()),
                     None)
        if found is not None:
            points.update(graded_cell_points(found))
    return points
