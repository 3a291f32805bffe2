"""Where a student stands: which tasks of which exercise pass, as a table and a bar.

Every ``check.<task>(function)`` a student runs in the task's exercise records its result (the task, its
status, the checks passed and the share of the task's points) in a small JSON file under the user's data
folder, ``$XDG_DATA_HOME/rlfd-teach/progress.json`` (``~/.local/share/rlfd-teach/progress.json``; set
``RLFD_TEACH_PROGRESS`` to another file, e.g. one next to the notebooks).  The last run of a task counts;
a check run in another notebook (a lecture showing a check at work) is not recorded
(:func:`~rlfd_teach.checks.exercises.runs_in_exercise`).  The file is written atomically
(:mod:`rlfd_teach.atomic`); when it cannot be written (a read-only home), the check still shows its
result and the progress is simply not kept.

``check.progress()`` shows that file, with each task's points where the exercise notebooks can be
found; :func:`gradebook_progress` shows the same view for an instructor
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
from .exercises import current_notebook, exercise_folders, runs_in_exercise, task_points
from .report import NOT_IMPLEMENTED, PASSED, TaskReport
from .task import REPORT_LISTENERS

BAR_WIDTH = 20
_FORMAT_VERSION = 1
_PARTIAL, _NOT_RUN = "partial", "not run"
_MARKS = {PASSED: "✓", _PARTIAL: "◐", "failed": "✗", NOT_IMPLEMENTED: "○", _NOT_RUN: "·"}
LEGEND = "✓ passes, ◐ passes some of its checks, ✗ passes none, ○ not implemented yet, · not run yet"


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


def record(report: TaskReport, path: Path | None = None, notebook: Path | None = None) -> bool:
    """Keep ``report`` as the task's last result; return whether it was kept.

    It is not kept when the check ran in another notebook than the task's exercise (``notebook``, by
    default the one this kernel runs), or when the file could not be written.
    """
    notebook = current_notebook() if notebook is None else Path(notebook)
    if not runs_in_exercise(_catalogue().exercises.get(report.task, ""), notebook):
        return False
    path = progress_path() if path is None else Path(path)
    results = load_results(path)
    results[report.task] = {"status": report.status, "passed_checks": report.n_passed, "checks": len(report.checks),
                            "fraction": round(report.fraction, 6)}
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
        """The share ``passed / total`` as a bar of ``width`` blocks."""
        filled = round(width * self.passed / self.total) if self.total else 0
        return "█" * filled + "░" * (width - filled)


@dataclass(frozen=True)
class ProgressTable:
    """Rows with a bar each; shown as text (``repr``) and as HTML in notebooks."""

    title: str
    header: tuple[str, str, str]
    rows: tuple[Row, ...]

    def text(self) -> str:
        """The table as plain text: the title, the header and one line per row."""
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


REPORT_LISTENERS.append(record)  # every student check is recorded (see checks.task.REPORT_LISTENERS)


def _state(result: dict | None) -> str:
    """What a recorded result means for the student: passed, partial, failed, not implemented or not run."""
    if result is None:
        return _NOT_RUN
    status = result.get("status")
    if status in (PASSED, NOT_IMPLEMENTED):
        return status
    return _PARTIAL if _number(result.get("passed_checks")) > 0 else "failed"


def _number(value) -> float:
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else 0.0


def _earned_share(result: dict | None) -> float:
    """The share of the task's points its last run earned (the passed checks' weights; k/n in old files)."""
    if _state(result) in (_NOT_RUN, NOT_IMPLEMENTED):
        return 0.0
    if "fraction" in result:
        return min(max(_number(result["fraction"]), 0.0), 1.0)
    checks = _number(result.get("checks"))
    return _number(result.get("passed_checks")) / checks if checks else 0.0


def _task_text(name: str, result: dict | None, points: float | None) -> str:
    """'◐ demo_potential 4/5 checks, 2.4 of 3 points': the mark, the checks passed, the points earned."""
    state = _state(result)
    parts = [f"{_MARKS[state]} {name}"]
    if state in (PASSED, _PARTIAL, "failed"):
        parts.append(f" {int(_number(result.get('passed_checks')))}/{int(_number(result.get('checks')))} checks")
    if points is not None and len(parts) > 1:
        parts.append(f", {_earned_share(result) * points:.3g} of {_points_text(points)}")
    elif points is not None:
        parts.append(f" ({_points_text(points)})")
    return "".join(parts)


def _points_text(points: float) -> str:
    return f"{points:g} point{'' if points == 1 else 's'}"


def exercise_label(exercise: str) -> str:
    """'Exercise 04' for the exercise ``04_demo_potential`` (what a student calls it, not its file's name)."""
    number = exercise.split("_", 1)[0]
    return f"Exercise {number}" if number.isdigit() else "Other tasks"


def progress(path: Path | None = None, exercises: Path | None = None) -> ProgressTable:
    """Which tasks of which exercise pass, from the checks you ran in the exercises, with their points.

    ``exercises`` is the folder of the exercise notebooks, whose test cells hold the points; by default
    they are looked for next to the running notebook, in the working folder and in the course's clone.
    """
    results, catalogue = load_results(path), _catalogue()
    by_exercise: dict[str, list[str]] = {}
    for name in catalogue:
        by_exercise.setdefault(catalogue.exercises.get(name, ""), []).append(name)
    folders = [Path(exercises)] if exercises is not None else exercise_folders(current_notebook())
    points = task_points(by_exercise, folders)
    rows = []
    for exercise in sorted(by_exercise):
        names = by_exercise[exercise]
        passed = sum(_state(results.get(name)) == PASSED for name in names)
        tasks = "  ".join(_task_text(name, results.get(name), points.get(name)) for name in names)
        rows.append(Row(exercise_label(exercise), passed, len(names), tasks))
    done = sum(row.passed for row in rows)
    some = sum(_state(results.get(name)) == _PARTIAL for name in catalogue)
    title = f"Your progress: {done} of {len(catalogue)} tasks pass"
    if some:
        title += f", {some} more pass{'es' * (some == 1)} some of {'its' if some == 1 else 'their'} checks"
    if points:
        earned = sum(_earned_share(results.get(name)) * value for name, value in points.items())
        title += f"; {earned:.3g} of {_points_text(sum(points.values()))}"
    return ProgressTable(f"{title} ({LEGEND})", ("exercise", "tasks passed", "tasks: checks passed, points"),
                         tuple(rows))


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


def _catalogue():
    """Every task (:func:`rlfd_teach.checks.registry.all_tasks`), imported when first needed.

    The task modules cost seconds to import, and a grading kernel imports this package without running a check.
    """
    from .registry import all_tasks

    return all_tasks()
