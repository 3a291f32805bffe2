"""``rlfd-teach grade``: the instructor's one command; ``rlfd-teach class-progress``: where the class stands."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

SEED_VARIABLE = "RLFD_TEACH_GRADING_SEED"


def register(subparsers) -> None:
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
    parser.set_defaults(func=main)

    progress = subparsers.add_parser(
        "class-progress", help="per task, how many students of a gradebook earned all its points",
        description="Read a gradebook written by `rlfd-teach grade` and show, for each task of the assignment, "
                    "how many students earned all of its points and the mean points earned.")
    progress.add_argument("gradebook", type=Path, help="the gradebook CSV of `rlfd-teach grade`")
    progress.add_argument("--assignment", required=True,
                          help="the exercise the gradebook grades, e.g. 04_demo_potential, or a solution's path")
    progress.add_argument("--solutions", type=Path, default=Path("solutions"), help="folder of solution notebooks")
    progress.set_defaults(func=class_progress)


def _class_progress_table(gradebook: Path, assignment):
    from ..checks.progress import gradebook_progress

    return gradebook_progress(gradebook, {graded.task.name: graded.points for graded in assignment.tasks})


def class_progress(args: argparse.Namespace) -> int:
    """``rlfd-teach class-progress GRADEBOOK --assignment NAME``: print the class's progress table."""
    from .assignment import load_assignment

    if not args.gradebook.is_file():
        raise FileNotFoundError(f"gradebook {args.gradebook} does not exist; write it with `rlfd-teach grade "
                                f"SUBMISSIONS --assignment {args.assignment} --out {args.gradebook}`")
    print(_class_progress_table(args.gradebook, load_assignment(args.assignment, args.solutions)).text())
    return 0


def main(args: argparse.Namespace) -> int:
    from ..validation import check_int, check_positive
    from .assignment import load_assignment
    from .bwrap import SandboxUnavailable
    from .gradebook import GRADER_ERROR
    from .grader import grade
    from .runner import Limits

    check_int("--jobs", args.jobs, 1)
    limits = Limits(cell_timeout=check_positive("--cell-timeout", args.cell_timeout),
                    total_timeout=check_positive("--timeout", args.timeout),
                    memory_mb=check_int("--memory", args.memory, 256), disk_mb=check_int("--disk", args.disk, 1),
                    processes=check_int("--processes", args.processes, 16))
    seed = args.seed if args.seed is not None else os.environ.get(SEED_VARIABLE)
    assignment = load_assignment(args.assignment, args.solutions)
    try:
        summary = grade(args.submissions, assignment, out=args.out,
                        feedback=args.feedback, jobs=args.jobs, regrade=args.regrade,
                        seed=None if seed is None else int(seed), limits=limits, progress=not args.no_progress,
                        unsafe_no_sandbox=args.unsafe_no_sandbox)
    except SandboxUnavailable as error:
        print(f"rlfd-teach grade: {error}", file=sys.stderr)
        return 2
    print(summary)
    if args.out.is_file():
        print(_class_progress_table(args.out, assignment).text())
    print(f"gradebook: {args.out}   feedback: {args.feedback}/")
    if summary.statuses.get(GRADER_ERROR) or summary.unrecorded:
        print(f"{summary.statuses.get(GRADER_ERROR, 0)} submission(s) hit a grader error and "
              f"{len(summary.unrecorded)} could not be recorded; run the command again to retry them")
        return 1
    return 0
