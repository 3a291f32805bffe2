"""Grading one submission: run it in its sandboxed kernel, evaluate the replies, and say what happened.

:func:`grade_one` is the one function every path uses — the grader's own process and each Dask worker
(:mod:`~rlfd_teach.grading.job`) — and :class:`Grade` is what it returns: a status, each task's
report and points, and the incidents on the way.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass

from ..checks import TaskReport
from . import copying
from .assignment import Assignment, GradedTask
from .gradebook import GRADER_ERROR
from .identity import DUPLICATE, Entry
from .runner import FLAGGED, GradingCall, Limits, SubmissionRun, well_formed
from .submissions import SubmissionProblem

#: Statuses of submissions whose code ran (cells may have raised); the others "failed".
RAN = ("graded", "error", FLAGGED)


@dataclass(frozen=True)
class Grade:
    """One student's result: a status, each task's report and points, and what happened on the way."""

    assignment: str
    student: str
    origin: str
    status: str
    tasks: tuple[GradedTask, ...]
    reports: tuple[TaskReport, ...]
    incidents: tuple[str, ...] = ()

    @property
    def points(self) -> tuple[float, ...]:
        """Each task's points times the share of its checks passed (rounded to 0.01)."""
        return tuple(round(graded.points * report.fraction, 2) for graded, report in zip(self.tasks, self.reports))

    @property
    def total(self) -> float:
        """The points of all tasks (rounded to 0.01)."""
        return round(sum(self.points), 2)

    @property
    def max_points(self) -> float:
        """The points the assignment is worth."""
        return sum(graded.points for graded in self.tasks)

    def row(self) -> dict:
        """The gradebook row: status, points per task, total, detail (at most 300 characters) and file."""
        detail = " ".join("; ".join(self.incidents).split())
        return {"student": self.student, "status": self.status, "total": f"{self.total:g}",
                "detail": detail if len(detail) <= 300 else detail[:297] + "...", "file": self.origin,
                **{graded.task.name: f"{points:g}" for graded, points in zip(self.tasks, self.points)}}


def _grade_of(entry: Entry, assignment: Assignment, status: str, reports, incidents) -> Grade:
    return Grade(assignment.name, entry.student, entry.submission.origin, status, assignment.tasks,
                 tuple(reports), tuple(entry.notes) + tuple(incidents))


def _evaluate(task, response) -> TaskReport:
    """The task's report from a reply, which the submission may have forged: never raises."""
    try:
        return task.evaluate(response) if well_formed(response) else task.not_evaluated(
            "the reply on the grader's result channel was malformed")
    except Exception as error:  # noqa: BLE001 -- a reply of the right shape but odd content
        return task.not_evaluated(f"the reply could not be evaluated ({type(error).__name__})")


async def _flags(notebook, assignment: Assignment, given_sources) -> list[str]:
    tasks = [graded.task for graded in assignment.tasks]
    return [f"{f'cell {position}' if position else 'the notebook'}: reaches for the library's reference or the "
            f"grader's channel ({', '.join(found)}); the instructor should read it"
            for position, _, found in await copying.reaching_cells(notebook.cells, given_sources, tasks)]


async def grade_one(entry: Entry, assignment: Assignment, prepared: list, limits: Limits,
                    given_sources=frozenset(), **run_options) -> Grade:
    """Run and grade one submission; never raises (a failure of the grader itself is status ``grader-error``)."""
    def grade(status, reports, incidents):
        return _grade_of(entry, assignment, status, reports, incidents)

    if entry.status == DUPLICATE:
        return grade(DUPLICATE, [task.not_evaluated("the submission's id is taken") for task in prepared], [])
    try:
        notebook = entry.submission.notebook()
    except SubmissionProblem as problem:
        return grade(problem.status, [task.not_evaluated(problem.detail) for task in prepared], [problem.detail])
    try:
        reading = asyncio.ensure_future(_flags(notebook, assignment, given_sources))  # beside the kernel
        calls = [GradingCall(task.task.name, task.task.function_name, task.encoded_cases) for task in prepared]
        try:
            run = await SubmissionRun(notebook, calls, limits, skip_cell=assignment.is_check_cell,
                                      **run_options).run()
        finally:
            flags = list(entry.flags) + await reading
        reports = [_evaluate(task, run.responses[task.task.name]) if task.task.name in run.responses
                   else task.not_evaluated(run.missing.get(task.task.name, "it was not graded"))
                   for task in prepared]
        status = FLAGGED if flags and run.status == "graded" else run.status
        return grade(status, reports, [str(incident) for incident in run.incidents] + flags)
    except Exception as error:  # noqa: BLE001 -- a bug or an OS failure must cost one row, not the run
        reason = f"the grader failed on this submission ({type(error).__name__}: {error}); it is retried next run"
        return failed_grade(entry, assignment, prepared, reason)


def failed_grade(entry: Entry, assignment: Assignment, prepared: list, reason: str) -> Grade:
    """The ``grader-error`` grade of a submission the grader could not grade (retried on the next run)."""
    return _grade_of(entry, assignment, GRADER_ERROR, [task.not_evaluated(reason) for task in prepared], [reason])
