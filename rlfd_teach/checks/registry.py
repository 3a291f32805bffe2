"""Every exercise task, found in the modules of :mod:`rlfd_teach.checks.tasks`.

To add tasks, add a module to ``rlfd_teach/checks/tasks/`` that defines
:class:`~rlfd_teach.checks.task.Task` objects at module level and names its
exercise in ``EXERCISE`` (the stem of ``solutions/<name>.ipynb``); nothing needs to
be registered by hand.  Task names must be unique across modules.
"""

from __future__ import annotations

import difflib
import functools
import html

from .task import Task
from .tasks import (
    c45,
    capstone,
    demo_potential,
    demonstration_length,
    hat,
    mario,
    mdp_q_learning,
    rlfd_shaping,
    shaping,
    tile_coding,
)

#: The modules that define the exercises' tasks, each with its ``EXERCISE`` (a new module is added here).
TASK_MODULES = (mdp_q_learning, tile_coding, shaping, demo_potential, rlfd_shaping, c45, hat, demonstration_length,
                mario, capstone)


class TaskCatalogue(dict):
    """Name → task, shown as a table (exercise, task, what the function returns, its checks), not as a dict.

    ``exercises`` maps each task's name to its exercise.
    """

    def __init__(self, tasks: dict[str, Task], exercises: dict[str, str]):
        super().__init__(tasks)
        self.exercises = dict(exercises)

    def rows(self) -> list[tuple[str, str, str, str]]:
        """(exercise, call, quantity, checks) per task, ordered by exercise, then as the module defines them."""
        order = {name: position for position, name in enumerate(self)}
        names = sorted(self, key=lambda name: (self.exercises.get(name, ""), order[name]))
        return [(self.exercises.get(name, ""), f"check.{name}({', '.join(self[name].parameters)})",
                 self[name].quantity, str(len(self[name].checks))) for name in names]

    def __repr__(self) -> str:
        header = ("exercise", "task", "returns", "checks")
        rows = [header, *self.rows()]
        widths = [max(len(row[column]) for row in rows) for column in range(len(header))]
        lines = ["  ".join(cell.ljust(width) for cell, width in zip(row, widths)).rstrip() for row in rows]
        lines.insert(1, "  ".join("-" * width for width in widths))
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        def row(cells, tag):
            return "<tr>" + "".join(f'<{tag} style="text-align:left">{html.escape(c)}</{tag}>' for c in cells) + "</tr>"

        body = "".join(row(cells, "td") for cells in self.rows())
        return f'<table>{row(("exercise", "task", "returns", "checks"), "th")}{body}</table>'



@functools.cache
def all_tasks() -> TaskCatalogue:
    """Name → task, for every task defined in a module of :data:`TASK_MODULES` (shown as a table)."""
    found: dict[str, Task] = {}
    exercises: dict[str, str] = {}
    for module in sorted(TASK_MODULES, key=lambda module: module.__name__):
        for task in vars(module).values():
            if not isinstance(task, Task):
                continue
            if task.name in found and found[task.name] is not task:
                raise RuntimeError(f"two tasks are named {task.name!r} (the second in {module.__name__}); "
                                   "task names must be unique")
            found[task.name] = task
            exercises.setdefault(task.name, getattr(module, "EXERCISE", ""))
    return TaskCatalogue(found, exercises)


def get_task(name: str) -> Task:
    """The task called ``name``; a ``LookupError`` names close matches when there is none."""
    tasks = all_tasks()
    if name not in tasks:
        close = difflib.get_close_matches(name, tasks, n=3)
        suggestion = f"; did you mean {', '.join(close)}?" if close else f"; known tasks: {', '.join(sorted(tasks))}"
        raise LookupError(f"no exercise task is named {name!r}{suggestion}")
    return tasks[name]
