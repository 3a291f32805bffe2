"""Where a student stands: which tasks of which exercise pass, as a table and a bar.

Every ``check.<task>(function)`` a student runs records its result (the task, its status, the checks
passed) in a small JSON file under the user's data folder, ``$XDG_DATA_HOME/rlfd-teach/progress.json``
(``~/.local/share/rlfd-teach/progress.json``; set ``RLFD_TEACH_PROGRESS`` to another file, e.g. one next
to the notebooks).  The last run of a task counts.  The file is written atomically
(:mod:`rlfd_teach.atomic`); when it cannot be written (a read-only home), the check still shows its
result and the progress is simply not kept.

``check.progress()`` shows that file; :func:`gradebook_progress` shows the same view for an instructor
over a gradebook CSV of ``rlfd-teach grade`` (one row per student, one column of points per task).
"""

from __future__ import annotations

import csv
import html
import json
import os
from dataclasses import dataclass
from pathlib import Path

from ..atomic import write_text
from .registry import all_tasks
from .report import PASSED, TaskReport

BAR_WIDTH = 20
_FORMAT_VERSION = 1


def progress_path() -> Path:
    """The progress file: ``$RLFD_TEACH_PROGRESS``, else ``rlfd-teach/progress.json`` in the user's data folder."""
    if os.environ.get("RLFD_TEACH_PROGRESS"):
        return Path(os.environ["RLFD_TEACH_PROGRESS"]).expanduser()
    data = os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share"
    return Path(data) / "rlfd-teach" / "progress.json"


def load_results(path: Path | None = None) -> dict[str, dict]:
    """Task name → its last recorded result; empty when nothing was recorded (or the file is unreadable)."""
    path = progress_path() if path is None else Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    tasks = data.get("tasks") if isinstance(data, dict) else None
    return {name: result for name, result in tasks.items() if isinstance(result, dict)} if isinstance(tasks, dict) \
        else {}


def record(report: TaskReport, path: Path | None = None) -> bool:
    """Keep ``report`` as the task's last result; return False when the file could not be written."""
    path = progress_path() if path is None else Path(path)
    results = load_results(path)
    results[report.task] = {"status": report.status, "passed_checks": report.n_passed, "checks": len(report.checks)}
    text = json.dumps({"version": _FORMAT_VERSION, "tasks": dict(sorted(results.items()))}, indent=1,
                      ensure_ascii=False)
    try:
        write_text(path, text + "\n")
    except OSError:
        return False
    return True


@dataclass(frozen=True)
class Row:
    """One exercise (a student's view) or one task (an instructor's view): a label, what passed of how many."""

    label: str
    passed: int
    total: int
    detail: str

    def bar(self, width: int = BAR_WIDTH) -> str:
        filled = round(width * self.passed / self.total) if self.total else 0
        return "█" * filled + "░" * (width - filled)


@dataclass(frozen=True)
class ProgressTable:
    """Rows with a bar each; shown as text (``repr``) and as HTML in notebooks."""

    title: str
    header: tuple[str, str, str]
    rows: tuple[Row, ...]

    def text(self) -> str:
        width = max([len(self.header[0]), *(len(row.label) for row in self.rows)])
        lines = [self.title, f"{self.header[0].ljust(width)}  {self.header[1].ljust(BAR_WIDTH + 7)}  {self.header[2]}"]
        lines += [f"{row.label.ljust(width)}  {row.bar()} {row.passed:>2}/{row.total:<3}  {row.detail}"
                  for row in self.rows]
        return "\n".join(lines)

    def __repr__(self) -> str:
        return self.text()

    def _repr_html_(self) -> str:
        def cell(text, tag="td"):
            return f'<{tag} style="text-align:left">{html.escape(text)}</{tag}>'

        body = "".join(f"<tr>{cell(row.label)}{cell(f'{row.bar()} {row.passed}/{row.total}')}{cell(row.detail)}</tr>"
                       for row in self.rows)
        head = "".join(cell(text, "th") for text in self.header)
        return f"<div><b>{html.escape(self.title)}</b><table><tr>{head}</tr>{body}</table></div>"


def _mark(result: dict | None) -> str:
    if result is None:
        return "·"
    return "✓" if result.get("status") == PASSED else "✗"


def progress(path: Path | None = None) -> ProgressTable:
    """Which tasks of which exercise pass, from the checks you ran (✓ passed, ✗ failed, · not run yet)."""
    results, catalogue = load_results(path), all_tasks()
    exercises: dict[str, list[str]] = {}
    for name in catalogue:
        exercises.setdefault(catalogue.exercises.get(name, ""), []).append(name)
    rows = []
    for exercise in sorted(exercises):
        names = exercises[exercise]
        passed = sum(results.get(name, {}).get("status") == PASSED for name in names)
        rows.append(Row(exercise, passed, len(names), "  ".join(f"{_mark(results.get(name))} {name}"
                                                                 for name in names)))
    done = sum(row.passed for row in rows)
    return ProgressTable(f"Your progress: {done} of {sum(row.total for row in rows)} tasks pass "
                         f"(✓ passed, ✗ failed, · not run yet; from {progress_path() if path is None else path})",
                         ("exercise", "tasks passed", "tasks"), tuple(rows))


def gradebook_progress(gradebook, max_points: dict[str, float]) -> ProgressTable:
    """The class's progress over a gradebook CSV: per task, how many students earned all its points.

    Parameters
    ----------
    gradebook : str or os.PathLike
        A gradebook written by ``rlfd-teach grade`` (columns ``student, status, <task>..., total, detail``).
    max_points : dict
        Task name → its points, e.g. ``{graded.task.name: graded.points for graded in assignment.tasks}``.

    Raises
    ------
    ValueError
        When the gradebook lacks a column of ``max_points`` (naming the file, the column and the columns it has).
    """
    path = Path(gradebook)
    with open(path, newline="", encoding="utf-8") as file:
        reader = csv.DictReader(file)
        columns = reader.fieldnames or []
        missing = [name for name in max_points if name not in columns]
        if missing:
            raise ValueError(f"{path} has no column {', '.join(missing)} (its columns are {', '.join(columns)}); "
                             "pass the points of this gradebook's assignment")
        students = list(reader)
    rows = []
    for name, points in max_points.items():
        earned = [_points(student.get(name)) for student in students]
        full = sum(value >= points for value in earned)
        mean = sum(earned) / len(earned) if earned else 0.0
        rows.append(Row(name, full, len(students), f"mean {mean:.2f} of {points:g} points"))
    return ProgressTable(f"{path.name}: {len(students)} students; bar = students with all of a task's points",
                         ("task", "students", "points"), tuple(rows))


def _points(text) -> float:
    try:
        return float(text)
    except (TypeError, ValueError):
        return 0.0  # an empty cell: the submission was not graded (timeout, not a notebook, ...)
