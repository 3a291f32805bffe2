"""The instructor's commands: ``grade`` a class, ``grade-merge`` its shards, see its ``class-progress``."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

SEED_VARIABLE = "RLFD_TEACH_GRADING_SEED"


def register(subparsers) -> None:
    """Add ``grade``, ``grade-merge`` and ``class-progress`` to the ``rlfd-teach`` command line."""
    parser = subparsers.add_parser(
        "grade", help="grade student submissions of an exercise (gradebook CSV + feedback)",
        description="Run each submission in its own sandboxed kernel, compare its functions with the library's "
                    "reference in this process, and write a gradebook and per-student feedback.")
    parser.add_argument("submissions", nargs="+", type=Path, metavar="SUBMISSION",
                        help="notebooks (.ipynb), folders of them, or zip archives of them")
    parser.add_argument("--assignment", required=True,
                        help="the exercise, e.g. 04_demo_potential (solutions/<NAME>.ipynb) or a solution's path")
    parser.add_argument("--solutions", type=Path, default=Path("solutions"), help="folder of solution notebooks")
    parser.add_argument("--out", type=Path, default=Path("gradebook.csv"), help="gradebook CSV (default: %(default)s)")
    parser.add_argument("--feedback", type=Path, default=Path("feedback"),
                        help="folder for <student>.md and .html feedback (default: %(default)s)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="submissions run at once")
    parser.add_argument("--regrade", action="store_true", help="grade again students already in the gradebook")
    parser.add_argument("--seed", type=int, default=None,
                        help=f"secret seed of the grading inputs (default: ${SEED_VARIABLE}, else the public seed "
                             "students' checks use)")
    parser.add_argument("--cell-timeout", type=float, default=30.0, help="seconds per cell (default: %(default)s)")
    parser.add_argument("--timeout", type=float, default=180.0,
                        help="seconds per submission, restarts included (default: %(default)s)")
    parser.add_argument("--memory", type=int, default=2048, help="memory limit per kernel, MB (default: %(default)s)")
    parser.add_argument("--disk", type=int, default=256,
                        help="disk quota per kernel (its tmpfs), MB (default: %(default)s)")
    parser.add_argument("--processes", type=int, default=64,
                        help="processes and threads per kernel (default: %(default)s)")
    parser.add_argument("--unsafe-no-sandbox", action="store_true",
                        help="run submissions WITHOUT bubblewrap (resource limits only: student code can read and "
                             "write what you can, and reach the network); only for code you trust")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--cold-kernels", action="store_true",
                        help="start each submission's kernel only when it is needed, not while the one before runs "
                             "(half as many kernels in memory at once; slower)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run the submissions on a Dask cluster: 'local' (a LocalCluster of --jobs one-thread "
                             "workers) or a scheduler address such as tcp://HOST:8786; this process still writes "
                             "the gradebook and feedback")
    parser.add_argument("--shard", default=None, metavar="I/N",
                        help="grade only shard I of N (0 <= I < N, by a stable hash of the student id), e.g. "
                             "--shard $SLURM_ARRAY_TASK_ID/4 with a gradebook per shard; join them with "
                             "`rlfd-teach grade-merge`")
    parser.set_defaults(func=main)

    merge = subparsers.add_parser(
        "grade-merge", help="merge the gradebooks of shards (grade --shard I/N) into one",
        description="Join the gradebooks written by `rlfd-teach grade --shard I/N` into one gradebook, written "
                    "atomically. Rows of the same student must agree (a grader-error row gives way to a grade); "
                    "any other disagreement is refused, with the students named, and nothing is written. An "
                    "existing --out is kept and merged with the shards.")
    merge.add_argument("gradebooks", nargs="+", type=Path, metavar="GRADEBOOK", help="the shards' gradebooks")
    merge.add_argument("--out", type=Path, required=True, help="the merged gradebook CSV")
    merge.set_defaults(func=grade_merge)

    progress = subparsers.add_parser(
        "class-progress", help="per task, how many students of a gradebook earned all its points; outliers; a figure",
        description="Read a gradebook written by `rlfd-teach grade` and show, for each task of the assignment, "
                    "how many students earned all of its points and the mean points earned; list the students "
                    "whose total is below Tukey's lower fence (Q1 - 1.5 IQR of the totals of the students whose "
                    "code ran); and draw the distribution of each task's points, of the totals and the rows per "
                    "status into a figure.")
    progress.add_argument("gradebook", type=Path, help="the gradebook CSV of `rlfd-teach grade`")
    progress.add_argument("--assignment", required=True,
                          help="the exercise the gradebook grades, e.g. 04_demo_potential, or a solution's path")
    progress.add_argument("--solutions", type=Path, default=Path("solutions"), help="folder of solution notebooks")
    progress.add_argument("--figure", type=Path, default=None,
                          help="the class's figure, .png or .svg (default: the gradebook's name with .png)")
    progress.add_argument("--no-figure", action="store_true", help="write no figure")
    progress.set_defaults(func=class_progress)


def _standing(gradebook: Path, assignment) -> tuple:
    """The class's progress table and its scores (:class:`~rlfd_teach.grading.class_figure.ClassScores`)."""
    from ..checks.progress import gradebook_progress
    from .class_figure import class_scores

    max_points = {graded.task.name: graded.points for graded in assignment.tasks}
    return gradebook_progress(gradebook, max_points), class_scores(gradebook, max_points)


def class_progress(args: argparse.Namespace) -> int:
    """``rlfd-teach class-progress GRADEBOOK --assignment NAME``: the progress table, outliers and the figure."""
    from .assignment import load_assignment
    from .class_figure import write_class_figure

    if not args.gradebook.is_file():
        raise FileNotFoundError(f"gradebook {args.gradebook} does not exist; write it with `rlfd-teach grade "
                                f"SUBMISSIONS --assignment {args.assignment} --out {args.gradebook}`")
    assignment = load_assignment(args.assignment, args.solutions)
    table, scores = _standing(args.gradebook, assignment)
    print(table.text())
    print(scores.outlier_text())
    if not args.no_figure:
        figure = args.figure or args.gradebook.with_suffix(".png")
        print(f"figure: {write_class_figure(scores, figure, f'{assignment.name}, {args.gradebook.name}')}")
    return 0


def grade_merge(args: argparse.Namespace) -> int:
    """``rlfd-teach grade-merge GRADEBOOK... --out MERGED``: join the shards' gradebooks."""
    from .gradebook import GradebookBusy
    from .merge import merge_gradebooks

    try:
        print(merge_gradebooks(args.gradebooks, args.out))
    except GradebookBusy as error:
        print(f"rlfd-teach grade-merge: {error}", file=sys.stderr)
        return 2
    return 0


def main(args: argparse.Namespace) -> int:
    """``rlfd-teach grade SUBMISSION... --assignment NAME``: grade, print the summary and the class's standing."""
    from ..validation import check_int, check_positive
    from .assignment import load_assignment
    from .bwrap import SandboxUnavailable
    from .cluster import ClusterUnavailable
    from .gradebook import GRADER_ERROR
    from .grader import grade
    from .runner import Limits
    from .shards import Shard

    check_int("--jobs", args.jobs, 1)
    limits = Limits(cell_timeout=check_positive("--cell-timeout", args.cell_timeout),
                    total_timeout=check_positive("--timeout", args.timeout),
                    memory_mb=check_int("--memory", args.memory, 256), disk_mb=check_int("--disk", args.disk, 1),
                    processes=check_int("--processes", args.processes, 16))
    shard = None if args.shard is None else Shard.parse(args.shard)
    seed = args.seed if args.seed is not None else os.environ.get(SEED_VARIABLE)
    assignment = load_assignment(args.assignment, args.solutions)
    try:
        summary = grade(args.submissions, assignment, out=args.out,
                        feedback=args.feedback, jobs=args.jobs, regrade=args.regrade,
                        seed=None if seed is None else int(seed), limits=limits, progress=not args.no_progress,
                        unsafe_no_sandbox=args.unsafe_no_sandbox, scheduler=args.scheduler, shard=shard,
                        warm=not args.cold_kernels)
    except (SandboxUnavailable, ClusterUnavailable) as error:
        print(f"rlfd-teach grade: {error}", file=sys.stderr)
        return 2
    print(summary)
    if args.out.is_file():
        table, scores = _standing(args.out, assignment)
        print(table.text())
        print(scores.outlier_text())
    print(f"gradebook: {args.out}   feedback: {args.feedback}/")
    if summary.statuses.get(GRADER_ERROR) or summary.unrecorded:
        print(f"{summary.statuses.get(GRADER_ERROR, 0)} submission(s) hit a grader error and "
              f"{len(summary.unrecorded)} could not be recorded; run the command again to retry them")
        return 1
    return 0
