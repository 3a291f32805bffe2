"""The grading benchmark: N synthetic submissions of the stage-04 exercise, graded, timed.

``bench_grading()`` writes a class of submissions made from the released
exercise (most correct, some with the textbook mistakes, some broken: a cell
that raises, an unfinished notebook, an infinite loop, a corrupt file), grades
them with the default limits in the sandbox, and returns the wall time and the
load average before and after (the machine may be shared: say so when quoting
the number).  ``rlfd-teach bench --suite grading`` runs it.
"""

from __future__ import annotations

import copy
import os
import tempfile
import time
from collections import Counter
from pathlib import Path

import nbformat
import numpy as np

from ..release import release_notebook

#: Answers to the stage-04 tasks: the correct ones and the classic mistakes.
ANSWERS = {
    "gaussian_similarity": '''def gaussian_similarity(s, s_d, sigma):
    return float(np.exp(-np.sum((s - s_d) ** 2) / (2 * sigma)))''',
    "demo_potential": '''def demo_potential(s, a, demo_states, demo_actions, sigma):
    same = demo_states[demo_actions == a]
    return max((gaussian_similarity(s, s_d, sigma) for s_d in same), default=0.0)''',
    "shaping_reward": '''def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    return (0.0 if next_is_terminal else gamma * next_potential) - potential''',
}
MISTAKES = {
    "sigma_as_std": {"gaussian_similarity": '''def gaussian_similarity(s, s_d, sigma):
    return float(np.exp(-np.sum((s - s_d) ** 2) / (2 * sigma ** 2)))'''},
    "ignores_action": {"demo_potential": '''def demo_potential(s, a, demo_states, demo_actions, sigma):
    return max(gaussian_similarity(s, s_d, sigma) for s_d in demo_states)'''},
    "terminal_ignored": {"shaping_reward": '''def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    return gamma * next_potential - potential'''},
}
BROKEN_CELLS = {"raises": "raise RuntimeError('unfinished experiment')", "infinite_loop": "while True:\n    pass"}
#: The mix of a synthetic class, as shares that sum to 1.
MIX = {"correct": 0.55, "sigma_as_std": 0.1, "ignores_action": 0.1, "terminal_ignored": 0.1, "raises": 0.06,
       "unfinished": 0.05, "corrupt": 0.02, "infinite_loop": 0.02}


def synthetic_submission(solution: nbformat.NotebookNode, answers: dict | None = None,
                         extra_cell: str | None = None) -> nbformat.NotebookNode:
    """The released exercise with every answer cell filled (``ANSWERS``, overridden by ``answers``).

    ``answers=None`` leaves the stubs (an unfinished notebook); ``extra_cell`` is
    inserted after the imports.
    """
    notebook = copy.deepcopy(release_notebook(solution))
    if answers is not None:
        for cell in notebook.cells:
            info = cell.metadata.get("nbgrader", {})
            if info.get("solution"):
                cell.source = answers.get(info["grade_id"], ANSWERS[info["grade_id"]])
    if extra_cell is not None:
        after = next((i for i, cell in enumerate(notebook.cells) if cell.get("id") == "imports"), None)
        if after is None:
            raise ValueError("extra_cell: the solution has no cell with id 'imports' to insert it after; "
                             "give the solution's import cell that id")
        notebook.cells.insert(after + 1, nbformat.v4.new_code_cell(extra_cell, id="extra"))
    return notebook


def write_class(folder: Path, solution_path: Path, n_submissions: int, seed: int = 0) -> Counter:
    """Write ``n_submissions`` synthetic submissions into ``folder``; return how many of each kind."""
    solution = nbformat.read(solution_path, as_version=4)
    kinds = np.repeat(list(MIX), [round(share * n_submissions) for share in MIX.values()])[:n_submissions]
    kinds = np.concatenate([kinds, ["correct"] * (n_submissions - len(kinds))])
    kinds = np.random.default_rng(seed).permutation(kinds)
    for number, kind in enumerate(kinds):
        path = folder / f"student{number:04d}.ipynb"
        if kind == "corrupt":
            path.write_text('{"cells": [{"cell_type": "code", "source": "trunc')
            continue
        answers = None if kind == "unfinished" else MISTAKES.get(kind, {})
        nbformat.write(synthetic_submission(solution, answers, BROKEN_CELLS.get(kind)), path)
    return Counter(kinds.tolist())


def bench_grading(n_submissions: int = 200, jobs: int = 2, solutions: Path = Path("solutions"),
                  assignment: str = "04_demo_potential", seed: int = 0) -> dict:
    """Grade ``n_submissions`` synthetic submissions with ``jobs`` kernels at a time; return the timings.

    Run from the course's root (or pass ``solutions``).  Uses the default limits
    (so each infinite loop costs a 30 s cell timeout).
    """
    from .grader import grade

    with tempfile.TemporaryDirectory(prefix="rlfd-bench-grading-") as folder:
        folder = Path(folder)
        (folder / "class").mkdir()
        kinds = write_class(folder / "class", Path(solutions) / f"{assignment}.ipynb", n_submissions, seed)
        load_before, start = os.getloadavg()[0], time.perf_counter()
        summary = grade([folder / "class"], Path(solutions) / f"{assignment}.ipynb", out=folder / "gradebook.csv",
                        feedback=folder / "feedback", jobs=jobs, progress=False, workdir=folder / "work")
        wall = time.perf_counter() - start
    return {"grading_wall_s": wall, "grading_submissions": n_submissions, "grading_jobs": jobs,
            "grading_s_per_submission_per_job": wall * jobs / n_submissions,
            "grading_load_average_1min_before": load_before, "grading_load_average_1min_after": os.getloadavg()[0],
            "grading_isolation": summary.isolation,
            **{f"grading_kind_{kind}": n for kind, n in sorted(kinds.items())},
            **{f"grading_status_{status}": n for status, n in sorted(summary.statuses.items())}}
