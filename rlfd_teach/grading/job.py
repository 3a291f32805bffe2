"""What grading one submission needs, as plain data that can travel to another machine.

A :class:`GradingJob` holds the assignment as data (its name, its solution's
path, and each test cell's grade_id, task name and points), the sources of the
released exercise's cells (what the student was given, not wrote), the grading
seed, the limits, the sandbox setting and the host folder for the kernels.  It
pickles in a few kilobytes, so that a Dask worker
(:mod:`~rlfd_teach.grading.cluster`) receives the same job as the grader's own
process.  Wherever it is used it rebuilds the assignment from the check
registry and prepares each task once per process (the grading inputs and the
reference's answers, :meth:`~rlfd_teach.checks.Task.prepare`), then grades a
submission with :func:`~rlfd_teach.grading.submission_grade.grade_one`: every path, local
or distributed, grades a submission with that one function.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from ..checks import get_task
from .assignment import Assignment, GradedTask
from .kernel import Limits
from .submission_grade import failed_grade, grade_one


@functools.lru_cache(maxsize=8)
def _prepared(name: str, source: str, tasks: tuple, seed: int | None) -> tuple[Assignment, list]:
    """The assignment rebuilt from the registry and its prepared tasks, once per process and job."""
    assignment = Assignment(name, Path(source), tuple(GradedTask(grade_id, get_task(task), points)
                                                      for grade_id, task, points in tasks))
    return assignment, [graded.task.prepare(seed) for graded in assignment.tasks]


@dataclass(frozen=True)
class GradingJob:
    """Everything but the submission that grading one submission needs.

    Parameters
    ----------
    name : str
        The assignment's name, e.g. ``04_demo_potential``.
    source : str
        The solution notebook's path (a label on a worker: only the grader's machine reads it).
    tasks : tuple of (str, str, float)
        Each test cell's grade_id, task name and points.
    given_sources : frozenset of str
        The sources of the released exercise's cells (not the student's work, so never flagged).
    seed : int or None
        Seed of the grading inputs (None: the public seed).
    limits : Limits
        Per-submission limits.
    sandboxed : bool
        Run the kernels in bubblewrap.
    workdir : str or None
        Where the kernels' host folders go on the machine that runs them (None: its temporary folder).
    """

    name: str
    source: str
    tasks: tuple[tuple[str, str, float], ...]
    given_sources: frozenset = frozenset()
    seed: int | None = None
    limits: Limits = Limits()
    sandboxed: bool = True
    workdir: str | None = None

    @classmethod
    def of(cls, assignment: Assignment, given_sources=frozenset(), seed: int | None = None,
           limits: Limits = Limits(), sandboxed: bool = True, workdir=None) -> GradingJob:
        """The job of grading ``assignment``'s submissions with these settings."""
        return cls(assignment.name, str(assignment.source),
                   tuple((graded.grade_id, graded.task.name, float(graded.points)) for graded in assignment.tasks),
                   frozenset(given_sources), seed, limits, sandboxed, None if workdir is None else str(workdir))

    @property
    def assignment(self) -> Assignment:
        """The assignment, rebuilt from the check registry (the same tasks as the solution's)."""
        return _prepared(self.name, self.source, self.tasks, self.seed)[0]

    @property
    def prepared(self) -> list:
        """Each task prepared with the job's seed (computed once per process)."""
        return _prepared(self.name, self.source, self.tasks, self.seed)[1]

    async def grade(self, entry, slot: int = 0, pool=None):
        """Run and grade one submission in kernel slot ``slot`` (:func:`.submission_grade.grade_one`).

        Parameters
        ----------
        entry : Entry
            The submission and the id it is recorded under.
        slot : int
            The kernel slot, unique among the kernels running at once on this machine.
        pool : KernelPool, optional
            Where the kernels come from (:mod:`~rlfd_teach.grading.pool`, started with this job's limits);
            None: each is started when needed.

        Returns
        -------
        Grade
        """
        return await grade_one(entry, self.assignment, self.prepared, self.limits, self.given_sources,
                               workdir=self.workdir, sandboxed=self.sandboxed, slot=slot, pool=pool)

    def failed(self, entry, reason: str):
        """The ``grader-error`` grade of a submission the grader could not grade, for ``reason``."""
        return failed_grade(entry, self.assignment, self.prepared, reason)
