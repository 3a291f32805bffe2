"""An assignment as the grader sees it: the tasks of a solution notebook and their points.

The instructor's solution notebook is the only source of truth: each of its
test cells (nbgrader ``grade: true, solution: false``) calls one check,
``check.<task>(<function>)``, and carries the task's ``points``.  Nothing is read
from the students' copies but their code, so a submission cannot change what a
task is worth.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import nbformat

from .. import nbgrader_cells as nbgrader
from ..checks import Task, get_task


@dataclass(frozen=True)
class GradedTask:
    """One test cell of the solution notebook: its grade_id, the task it checks, its points."""

    grade_id: str
    task: Task
    points: float


@dataclass(frozen=True)
class Assignment:
    """An assignment: its name, its solution notebook, and the tasks its test cells grade."""

    name: str
    source: Path
    tasks: tuple[GradedTask, ...]

    @property
    def max_points(self) -> float:
        """The points of all its tasks."""
        return sum(graded.points for graded in self.tasks)

    @property
    def task_names(self) -> list[str]:
        """Its tasks' names, in the solution's order."""
        return [graded.task.name for graded in self.tasks]

    def is_check_cell(self, cell) -> bool:
        """A submission's cell that is one of this assignment's test cells (the grader skips those)."""
        return nbgrader.is_test_cell(cell) and nbgrader.metadata(cell).get("grade_id") in {
            graded.grade_id for graded in self.tasks}


def checks_called(source: str) -> list[str]:
    """The task names of the ``check.<task>(...)`` calls in a cell's code, in order."""
    try:
        tree = ast.parse(source)
    except SyntaxError as error:
        raise ValueError(f"the test cell is not valid Python ({error})") from None
    return [node.func.attr for node in ast.walk(tree)
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and isinstance(node.func.value, ast.Name) and node.func.value.id == "check"]


def load_assignment(name: str | Path, solutions: Path = Path("solutions")) -> Assignment:
    """The assignment ``name``: ``solutions/<name>.ipynb``, or ``name`` itself when it is a notebook's path.

    Raises
    ------
    FileNotFoundError
        When there is no such solution notebook.
    ValueError
        When a test cell calls no check, checks more than one task, or has no points.
    """
    path = Path(name)
    if not (path.suffix == ".ipynb" and path.is_file()):
        path = Path(solutions) / f"{name}.ipynb"
    if not path.is_file():
        available = ", ".join(sorted(p.stem for p in Path(solutions).glob("*.ipynb"))) or "none"
        raise FileNotFoundError(f"no solution notebook {path} for assignment {name!r} "
                                f"(assignments in {solutions}/: {available})")
    notebook = nbformat.read(path, as_version=4)
    graded = []
    for number, cell in enumerate(notebook.cells, start=1):
        if not nbgrader.is_test_cell(cell):
            continue
        info = nbgrader.metadata(cell)
        names = set(checks_called(nbgrader.source_text(cell)))
        where = f"{path}, cell {number} ({info.get('grade_id')!r})"
        if len(names) != 1:
            raise ValueError(f"{where}: a test cell must call exactly one check.<task>(...) (found "
                             f"{sorted(names) or 'none'}); the grader grades checks only")
        if "points" not in info:
            raise ValueError(f"{where}: the test cell has no points in its nbgrader metadata")
        try:
            graded.append(GradedTask(info["grade_id"], get_task(names.pop()), float(info["points"])))
        except LookupError as error:
            raise ValueError(f"{where}: {error}") from None
    if not graded:
        raise ValueError(f"{path} has no test cells (nbgrader grade: true, solution: false) to grade")
    return Assignment(path.stem, path, tuple(graded))
