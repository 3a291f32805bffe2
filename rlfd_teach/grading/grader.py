"""Grade a set of submissions: run each safely, compare with the reference here, record, give feedback.

For every submission :mod:`~rlfd_teach.grading.runner` runs the notebook in a
sandboxed kernel and brings back what the student's functions return on the
grading inputs; :meth:`~rlfd_teach.checks.PreparedTask.evaluate` compares that,
in this process, with the library's reference; the task earns its points times
the share of its checks passed.  Each grade is written to the feedback folder and
then to the gradebook before the next one is, so nothing already graded is lost
if the grader is stopped.

One submission never stops the run: whatever goes wrong while loading, running,
evaluating or recording it becomes its row's status (or, if the gradebook itself
cannot be written, is listed in the summary), and the summary counts exactly the
rows recorded.  Without bubblewrap the grader refuses to run student code unless
told ``unsafe_no_sandbox=True``.
"""

from __future__ import annotations

import asyncio
import time
from collections import Counter
from dataclasses import dataclass, field, replace

from . import bwrap
from . import feedback as feedback_files
from .assignment import Assignment, load_assignment
from .gradebook import GRADER_ERROR, Gradebook
from .identity import assign
from .isolation import describe_isolation
from .job import GradingJob
from .kernel import remove_leftovers
from .live import ClassBar
from .pool import KernelPool, warm_imports
from .runner import Limits
from .safe_text import printable
from .submission_grade import RAN, Grade
from .submissions import collect


@dataclass
class Summary:
    """What a grading run did: ``statuses`` counts the rows it recorded."""

    assignment: Assignment
    statuses: Counter = field(default_factory=Counter)
    points: dict = field(default_factory=dict)  # task name -> list of points this run
    skipped: int = 0
    ignored: list = field(default_factory=list)  # files that are not this assignment's submissions
    unrecorded: list = field(default_factory=list)  # (student, why) the gradebook could not take
    seconds: float = 0.0
    isolation: str = ""
    shard: object = None  # the Shard graded, or None for the whole class
    other_shards: int = 0  # submissions left to the other shards
    kernels: int = 0  # kernels started here (warm spares included; none on the Dask path)
    kernel_cpu_s: float | None = None  # their CPU seconds, where a cgroup per kernel lets them be counted

    @property
    def n_graded(self) -> int:
        """The rows recorded."""
        return sum(self.statuses.values())

    @property
    def n_failed(self) -> int:
        """The rows of submissions whose code did not run (any status but those of :data:`RAN`)."""
        return sum(n for status, n in self.statuses.items() if status not in RAN)

    def __str__(self) -> str:
        lines = [f"graded {self.n_graded} submission(s) of {self.assignment.name} in {self.seconds:.1f} s"
                 + (f" ({self.skipped} already in the gradebook, skipped)" if self.skipped else ""),
                 f"ran: {self.n_graded - self.n_failed}, failed: {self.n_failed}   ("
                 + ", ".join(f"{status} {n}" for status, n in sorted(self.statuses.items())) + ")"]
        if self.n_graded:
            lines.append("mean points: " + ", ".join(
                f"{graded.task.name} {sum(self.points[graded.task.name]) / self.n_graded:.2f}/{graded.points:g}"
                for graded in self.assignment.tasks))
        if self.shard is not None:
            lines.append(f"shard {self.shard}: {self.other_shards} submission(s) belong to the other shards")
        if self.ignored:
            lines.append(f"ignored {len(self.ignored)} file(s) of other assignments or of nbgrader's own: "
                         + ", ".join(submission.origin for submission in self.ignored[:5])
                         + (" ..." if len(self.ignored) > 5 else ""))
        for student, why in self.unrecorded:
            lines.append(f"NOT RECORDED: {student}: {why}")
        lines.append(f"isolation: {self.isolation}")
        return "\n".join(printable(line) for line in lines)


def grade(submissions, assignment, out="gradebook.csv", feedback="feedback", jobs: int = 2, regrade: bool = False,
          seed: int | None = None, limits: Limits = Limits(), progress: bool = True,
          unsafe_no_sandbox: bool = False, workdir=None, scheduler: str | None = None, shard=None,
          warm: bool = True) -> Summary:
    """Grade every submission in ``submissions`` (files, folders, zips) and write the gradebook and feedback.

    Parameters
    ----------
    submissions : iterable of path
    assignment : str, path or Assignment
        An assignment name (``solutions/<name>.ipynb``), a solution notebook's path, or an :class:`Assignment`.
    out : path
        The gradebook CSV; students already in it are skipped unless ``regrade``.
    feedback : path or None
        Folder for ``<student>.md`` and ``<student>.html``; ``None`` writes none.
    jobs : int
        Submissions run at the same time (one kernel each); with ``scheduler="local"``, the LocalCluster's workers.
    seed : int, optional
        Seed of the grading inputs; pass a secret one so the inputs are not those students saw.
    limits : Limits
        Time, memory, process, disk and output limits per submission.
    progress : bool
        Show a tqdm progress bar.
    unsafe_no_sandbox : bool
        Run the kernels without bubblewrap (resource limits only).  Without it, a
        machine without a working bubblewrap raises :class:`~rlfd_teach.grading.bwrap.SandboxUnavailable`.
    workdir : path, optional
        Where the kernels' host folders go (default: the system's temporary folder).
    scheduler : str, optional
        ``"local"`` (a Dask LocalCluster of ``jobs`` one-thread workers) or a Dask scheduler's address
        (``tcp://HOST:8786``): the submissions run on its workers, each in its own sandbox
        (:mod:`~rlfd_teach.grading.cluster`), and this process alone writes the gradebook and feedback.
    shard : Shard, optional
        Grade only the students of this shard (:mod:`~rlfd_teach.grading.shards`).
    warm : bool
        Start each slot's next kernel while its current one runs (:mod:`~rlfd_teach.grading.pool`);
        ``False`` starts each kernel when it is needed (fewer kernels at once: less memory).

    Returns
    -------
    Summary
    """
    started = time.monotonic()
    if not unsafe_no_sandbox and scheduler is None and (reason := bwrap.unavailable_reason()):
        raise bwrap.SandboxUnavailable(f"no sandbox for the submissions: {reason}. Install it, or pass "
                                       "--unsafe-no-sandbox to run student code with your own user's rights")
    if not isinstance(assignment, Assignment):
        assignment = load_assignment(assignment)
    remove_leftovers(workdir)
    given = _given_sources(assignment)
    job = GradingJob.of(assignment, frozenset(given), seed, limits, not unsafe_no_sandbox, workdir)
    gradebook = Gradebook(out, assignment.task_names)
    entries, ignored = assign(collect(submissions), assignment.name, gradebook.files())
    for entry in entries:  # a contested id keeps no earlier row: its claimants are refused alike
        gradebook.remove(entry.voids)
    elsewhere = len(entries)
    entries = [entry for entry in entries if shard is None or shard.holds(entry.student)]
    todo = [entry for entry in entries if regrade or not gradebook.is_graded(entry.student, entry.submission.origin)]
    summary = Summary(assignment, skipped=len(entries) - len(todo), ignored=ignored, shard=shard,
                      other_shards=elsewhere - len(entries),
                      isolation=describe_isolation(not unsafe_no_sandbox, limits),
                      points={name: [] for name in assignment.task_names})

    def with_feedback(result: Grade) -> Grade:
        if feedback is not None:
            try:
                feedback_files.write(feedback, result)
            except Exception as error:  # noqa: BLE001 -- the grade stands; the row says what is missing
                return replace(result, status=GRADER_ERROR, incidents=result.incidents + (
                    f"the feedback could not be written ({type(error).__name__}: {error}); it is retried next run",))
        return result

    def record(results: list[Grade]) -> list[Grade]:
        """Write each result's feedback, then all their rows in one rewrite of the gradebook; return them."""
        results = [with_feedback(result) for result in results]
        try:
            gradebook.record_all([result.row() for result in results])
        except Exception as error:  # noqa: BLE001 -- keep grading the others; the summary lists these
            summary.unrecorded += [(result.student, f"{type(error).__name__}: {error}") for result in results]
            return results
        for result in results:
            summary.statuses[result.status] += 1
            for graded, points in zip(result.tasks, result.points):
                summary.points[graded.task.name].append(points)
        return results

    async def grade_all(finished) -> None:
        slots: asyncio.Queue = asyncio.Queue()
        for slot in range(max(1, int(jobs))):
            slots.put_nowait(slot)
        pool = KernelPool(limits, workdir, not unsafe_no_sandbox, warm_imports(given), warm, needed=len(todo))

        async def one(entry):
            slot = await slots.get()
            try:
                result = await job.grade(entry, slot, pool)
            finally:
                slots.put_nowait(slot)
            finished([result])

        async with pool:  # on the way out, also on an error or Ctrl-C, every spare kernel is stopped
            await asyncio.gather(*(one(entry) for entry in todo))
        summary.kernels, summary.kernel_cpu_s = pool.started, pool.cpu_s

    with gradebook.lock(), ClassBar(f"grading {assignment.name}", len(todo), assignment.max_points, summary.skipped,
                                    progress) as bar:
        def finished(results: list[Grade]) -> None:
            for result in record(results):
                bar.count(result)

        if todo and scheduler is not None:
            from .cluster import grade_on_cluster

            summary.isolation = grade_on_cluster(scheduler, jobs, job, todo, finished)
        elif todo:
            asyncio.run(grade_all(finished))
    summary.seconds = time.monotonic() - started
    return summary


def _given_sources(assignment: Assignment) -> tuple[str, ...]:
    """The sources of the released exercise's cells, in order: what the student was given, not wrote."""
    import nbformat

    from ..release import release_notebook

    released = release_notebook(nbformat.read(assignment.source, as_version=4), name=str(assignment.source))
    return tuple(cell.source for cell in released.cells)
