"""The grading benchmark: a synthetic class of the stage-04 exercise, graded here and on a LocalCluster, timed.

``bench_grading()`` writes a class of submissions made from the released
exercise (most correct, some with the textbook mistakes, some broken: a cell
that raises, an unfinished notebook, an infinite loop, a corrupt file), grades
them with the default limits in the sandbox, here and on a Dask LocalCluster,
then times a class of thousands of notebooks without code (no kernel starts:
what a large class costs besides its kernels) both ways.  Every timing comes
with the load average before and after it (the machine may be shared: say so
when quoting the number).  ``rlfd-teach bench --suite grading`` runs it.
"""

from __future__ import annotations

import copy
import os
import shutil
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


def write_noop_class(folder: Path, n_submissions: int) -> None:
    """``n_submissions`` notebooks with no code: graded ``empty`` without a kernel (the cluster bench's class)."""
    notebook = nbformat.writes(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("no code")]))
    for number in range(n_submissions):
        (folder / f"student{number:05d}.ipynb").write_text(notebook)


def _timed(folder: Path, solution: Path, name: str, **options) -> tuple[float, object, float, float]:
    """Grade ``folder/class`` into ``folder/<name>.csv``: (wall s, summary, load average before, after)."""
    from .grader import grade

    load_before, start = os.getloadavg()[0], time.perf_counter()
    summary = grade([folder / "class"], solution, out=folder / f"{name}.csv", feedback=folder / f"feedback-{name}",
                    progress=False, workdir=folder / "work", **options)
    return time.perf_counter() - start, summary, load_before, os.getloadavg()[0]


def bench_grading(n_submissions: int = 200, jobs: int = 2, solutions: Path = Path("solutions"),
                  assignment: str = "04_demo_potential", seed: int = 0, cluster: bool = True,
                  class_size: int = 2000) -> dict:
    """Grade a synthetic class here and on a LocalCluster; time a large kernel-less class both ways.

    1. ``n_submissions`` synthetic stage-04 submissions (:func:`write_class`), each in its
       sandbox, ``jobs`` kernels at a time, with the default limits (so each infinite loop
       costs a 30 s cell timeout);
    2. with ``cluster``, the same class on a Dask LocalCluster of ``jobs`` one-thread
       workers (``grade(scheduler="local")``; its wall time includes starting the cluster,
       measured apart as ``grading_localcluster_start_s``), and whether its gradebook is
       byte for byte the local one;
    3. with ``cluster``, a class of ``class_size`` notebooks *without code*
       (:func:`write_noop_class`): each is graded ``empty`` without starting a kernel, so
       this measures what a class of thousands costs besides its kernels -- reading,
       dispatching to the workers and back, and recording each row and its feedback --
       locally and on the LocalCluster.

    Run from the course's root (or pass ``solutions``).  The machine may be shared: every
    timing comes with the 1-minute load average before and after it.

    Returns
    -------
    dict
        Measurements by name (seconds, counts, load averages, statuses).
    """
    from ..experiments.backends import trial_backend

    solution = Path(solutions) / f"{assignment}.ipynb"
    measured = {}
    with tempfile.TemporaryDirectory(prefix="rlfd-bench-grading-") as folder:
        folder = Path(folder)
        (folder / "class").mkdir()
        kinds = write_class(folder / "class", solution, n_submissions, seed)
        wall, summary, before, after = _timed(folder, solution, "local", jobs=jobs)
        measured.update({
            "grading_wall_s": wall, "grading_submissions": n_submissions, "grading_jobs": jobs,
            "grading_s_per_submission_per_job": wall * jobs / n_submissions,
            "grading_load_average_1min_before": before, "grading_load_average_1min_after": after,
            "grading_isolation": summary.isolation,
            **{f"grading_kind_{kind}": n for kind, n in sorted(kinds.items())},
            **{f"grading_status_{status}": n for status, n in sorted(summary.statuses.items())}})
        if not cluster:
            return measured
        start = time.perf_counter()
        with trial_backend("local", n_jobs=jobs):
            measured["grading_localcluster_start_s"] = time.perf_counter() - start
        wall, summary, before, after = _timed(folder, solution, "cluster", jobs=jobs, scheduler="local")
        measured.update({
            "grading_cluster_wall_s": wall, "grading_cluster_s_per_submission_per_job": wall * jobs / n_submissions,
            "grading_cluster_load_average_1min_before": before, "grading_cluster_load_average_1min_after": after,
            "grading_cluster_same_gradebook":
                (folder / "cluster.csv").read_bytes() == (folder / "local.csv").read_bytes()})
        shutil.rmtree(folder / "class")
        (folder / "class").mkdir()
        write_noop_class(folder / "class", class_size)
        measured["grading_noop_class_submissions"] = class_size
        for name, options in (("noop_local", {}), ("noop_cluster", {"scheduler": "local"})):
            wall, summary, before, after = _timed(folder, solution, name, jobs=jobs, **options)
            measured.update({f"grading_{name}_wall_s": wall, f"grading_{name}_ms_per_submission":
                             1000 * wall / class_size, f"grading_{name}_load_average_1min_before": before,
                             f"grading_{name}_load_average_1min_after": after,
                             f"grading_{name}_rows": summary.n_graded})
    return measured
