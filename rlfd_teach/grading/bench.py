"""The grading benchmark: a synthetic class of the stage-04 exercise, graded here and on a LocalCluster, timed.

``bench_grading()`` writes a class of submissions made from the released
exercise (most correct, some with the textbook mistakes, some broken: a cell
that raises, an unfinished notebook, an infinite loop, a corrupt file), grades
them with the default limits in the sandbox here, with kernels started when
needed and then with warm ones (:mod:`rlfd_teach.grading.pool`), and a larger
such class on a Dask LocalCluster, then times a class of thousands of notebooks
without code (no kernel starts: what a large class costs besides its kernels)
both ways.  Each run reports wall time and CPU-seconds per submission (this
process's, and the kernels' where a cgroup counts them), and the load average
before and after it (the machine may be shared: say so when quoting the
number).  ``rlfd-teach bench --suite grading`` runs it.
"""

from __future__ import annotations

import copy
import os
import resource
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


def write_class(folder: Path, solution_path: Path, n_submissions: int, seed: int = 0) -> list[str]:
    """Write ``n_submissions`` synthetic submissions into ``folder``; return the kind of each, in file-name order."""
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
    return kinds.tolist()


def write_noop_class(folder: Path, n_submissions: int) -> None:
    """``n_submissions`` notebooks with no code: graded ``empty`` without a kernel (the cluster bench's class)."""
    notebook = nbformat.writes(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("no code")]))
    for number in range(n_submissions):
        (folder / f"student{number:05d}.ipynb").write_text(notebook)


def _timed(folder: Path, solution: Path, name: str, n_submissions: int, jobs: int, **options) -> tuple[dict, object]:
    """Grade ``folder/class`` into ``folder/<name>.csv``: the measurements named ``grading_<name>_...`` and the summary.

    Wall seconds; CPU seconds of this process and of the children it reaped (the
    copying check's readers) and, where a cgroup per kernel lets them be counted,
    of the kernels (their own processes, read before they die); each per
    submission (``..._per_submission``; wall also times ``jobs``, the time one
    slot spends on a submission); the kernels started; the 1-minute load average
    before and after (the machine may be shared).
    """
    from .grader import grade

    load_before, start = os.getloadavg()[0], time.perf_counter()
    cpu_before = _own_cpu_s()
    summary = grade([folder / "class"], solution, out=folder / f"{name}.csv", feedback=folder / f"feedback-{name}",
                    progress=False, workdir=folder / "work", jobs=jobs, **options)
    wall, grader_cpu = time.perf_counter() - start, _own_cpu_s() - cpu_before
    measured = {"wall_s": wall, "s_per_submission_per_job": wall * jobs / n_submissions,
                "grader_cpu_s_per_submission": grader_cpu / n_submissions, "kernels": summary.kernels,
                "load_average_1min_before": load_before, "load_average_1min_after": os.getloadavg()[0]}
    if summary.kernel_cpu_s is not None and summary.kernels:
        measured.update({"kernel_cpu_s_per_submission": summary.kernel_cpu_s / n_submissions,
                         "cpu_s_per_submission": (summary.kernel_cpu_s + grader_cpu) / n_submissions})
    return {f"grading_{name}_{key}": value for key, value in measured.items()}, summary


def _own_cpu_s() -> float:
    """CPU seconds of this process and of its reaped children so far."""
    return sum(usage.ru_utime + usage.ru_stime for usage in (resource.getrusage(resource.RUSAGE_SELF),
                                                             resource.getrusage(resource.RUSAGE_CHILDREN)))


def bench_grading(n_submissions: int = 200, jobs: int = 2, solutions: Path = Path("solutions"),
                  assignment: str = "04_demo_potential", seed: int = 0, cluster: bool = True,
                  cluster_submissions: int = 2000, class_size: int = 2000) -> dict:
    """Grade a synthetic class here (cold and warm kernels) and on a LocalCluster; time a kernel-less class both ways.

    1. ``n_submissions`` synthetic stage-04 submissions (:func:`write_class`), each in its
       sandbox, ``jobs`` kernels at a time, with the default limits (so each infinite loop
       costs a 30 s cell timeout), twice: ``cold``, each kernel started when its submission
       needs it (``grade(warm=False)``, the grader before the kernel pool), then ``warm``,
       each slot's next kernel started while the current one runs (:mod:`.pool`): wall and
       CPU per submission, before and after;
    2. with ``cluster``, a synthetic class of ``cluster_submissions`` (of which the local
       class is the first ``n_submissions``) on a Dask LocalCluster of ``jobs`` one-thread
       workers (``grade(scheduler="local")``; its wall time includes starting the cluster,
       measured apart as ``grading_localcluster_start_s``), and whether its rows of the local
       class's students are byte for byte the local ones;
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
        Measurements by name (seconds, CPU-seconds, counts, load averages, statuses).
    """
    from ..experiments.backends import trial_backend

    solution = Path(solutions) / f"{assignment}.ipynb"
    measured = {"grading_submissions": n_submissions, "grading_jobs": jobs}
    with tempfile.TemporaryDirectory(prefix="rlfd-bench-grading-") as folder:
        folder = Path(folder)
        (folder / "all").mkdir()
        kinds = write_class(folder / "all", solution, max(n_submissions, cluster_submissions if cluster else 0), seed)
        (folder / "class").mkdir()
        for path in sorted((folder / "all").iterdir())[:n_submissions]:
            path.rename(folder / "class" / path.name)
        local_kinds = Counter(kinds[:n_submissions])
        measured.update({f"grading_kind_{kind}": n for kind, n in sorted(local_kinds.items())})
        for name, warm in (("cold", False), ("warm", True)):
            timings, summary = _timed(folder, solution, name, n_submissions, jobs, warm=warm)
            measured.update(timings)
        measured.update({"grading_isolation": summary.isolation,
                         **{f"grading_status_{status}": n for status, n in sorted(summary.statuses.items())},
                         "grading_warm_same_gradebook":
                             (folder / "warm.csv").read_bytes() == (folder / "cold.csv").read_bytes()})
        if not cluster:
            return measured
        start = time.perf_counter()
        with trial_backend("local", n_jobs=jobs):
            measured["grading_localcluster_start_s"] = time.perf_counter() - start
        for path in (folder / "all").iterdir():
            path.rename(folder / "class" / path.name)
        timings, summary = _timed(folder, solution, "cluster", cluster_submissions, jobs, scheduler="local")
        measured.update({**timings, "grading_cluster_submissions": cluster_submissions,
                         "grading_cluster_same_gradebook": _rows(folder / "cluster.csv", folder / "warm.csv")})
        shutil.rmtree(folder / "class")
        (folder / "class").mkdir()
        write_noop_class(folder / "class", class_size)
        measured["grading_noop_class_submissions"] = class_size
        for name, options in (("noop_local", {}), ("noop_cluster", {"scheduler": "local"})):
            timings, summary = _timed(folder, solution, name, class_size, jobs, **options)
            measured.update({**timings, f"grading_{name}_ms_per_submission": 1000 * timings[f"grading_{name}_wall_s"]
                             / class_size, f"grading_{name}_rows": summary.n_graded})
    return measured


def _rows(big: Path, small: Path) -> bool:
    """Whether every row of the gradebook ``small`` is, byte for byte, a row of ``big`` (with the same header)."""
    big_lines, small_lines = big.read_text().splitlines(), small.read_text().splitlines()
    return big_lines[:1] == small_lines[:1] and set(small_lines) <= set(big_lines)
