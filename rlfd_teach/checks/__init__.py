"""Checks for the course's exercises: ``check.<task>(your_function)``.

In an exercise notebook::

    from rlfd_teach import checks as check

    def gaussian_similarity(s, s_d, sigma):
        ...

    check.gaussian_similarity(gaussian_similarity)

compares your function with the library's reference on seeded random inputs and
edge cases, and shows a green pass or, for the first input where it differs,
the input, the expected and the received value, and a hint.  ``check.progress()``
shows which tasks of which exercise pass so far; ``check.all_tasks()`` lists them all.

Every task defined in a module of :mod:`rlfd_teach.checks.tasks` is available as
an attribute of this package.  To write a task, see :class:`Task`.
"""

from __future__ import annotations

import importlib

from .compare import Tolerance
from .progress import gradebook_progress, progress
from .report import TaskReport
from .task import PUBLIC_SEED, Check, Mistake, PreparedTask, Symptom, Task

__all__ = ["Check", "Mistake", "PUBLIC_SEED", "PreparedTask", "Symptom", "Task", "TaskReport", "Tolerance",
           "all_tasks", "get_task", "gradebook_progress", "progress"]


def _registry():
    """The task registry, imported on first use.

    Its task modules import SciPy, matplotlib and the reproductions (over 2 CPU-s); a grading kernel,
    which imports this package (its agent uses :mod:`.wire`) but never runs a check, does not pay for them.
    """
    return importlib.import_module(f"{__name__}.registry")


def __getattr__(name: str):
    if name.startswith("_"):
        raise AttributeError(name)
    registry = _registry()
    if name in ("all_tasks", "get_task"):
        return getattr(registry, name)
    try:
        return registry.get_task(name)
    except LookupError as error:
        raise AttributeError(str(error)) from None


def __dir__() -> list[str]:
    return sorted(set(__all__) | set(_registry().all_tasks()))
