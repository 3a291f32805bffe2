"""Grading a large class: shards and their merge, the class's figure and outliers, a real Dask cluster.

The cluster test starts a ``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1
(test_distributed's fixture), grades four tiny submissions on them with one worker killed while it
runs a submission, and must write the gradebook and feedback the local path writes.
"""

from __future__ import annotations

import csv
import os
import pickle
import shutil
import threading
import time
from collections import Counter
from pathlib import Path

import nbformat
import pytest

from rlfd_teach.cli import main
from rlfd_teach.grading.assignment import load_assignment
from rlfd_teach.grading.class_figure import MIN_STUDENTS, class_scores, write_class_figure
from rlfd_teach.grading.cluster import grade_on_worker, shipped
from rlfd_teach.grading.gradebook import GRADER_ERROR, Gradebook, GradebookBusy
from rlfd_teach.grading.grader import grade
from rlfd_teach.grading.identity import assign
from rlfd_teach.grading.job import GradingJob
from rlfd_teach.grading.kernel import remove_leftovers
from rlfd_teach.grading.live import ClassBar
from rlfd_teach.grading.merge import merge_gradebooks
from rlfd_teach.grading.runner import Limits
from rlfd_teach.grading.shards import Shard, shard_of
from rlfd_teach.grading.submissions import collect

pytestmark = pytest.mark.xdist_group("grading-kernels")

ROOT = Path(__file__).resolve().parents[1]
SOLUTION = ROOT / "solutions" / "04_demo_potential.ipynb"
FIXTURES = ROOT / "tests" / "fixtures" / "grading"
ASSIGNMENT = "04_demo_potential"
TASKS = ["gaussian_similarity", "demo_potential", "shaping_reward"]
MAX_POINTS = {"gaussian_similarity": 2.0, "demo_potential": 3.0, "shaping_reward": 2.0}


def hand_in(folder: Path, student: str, content: bytes) -> None:
    """``folder/<student>/04_demo_potential.ipynb``: the id is the folder the instructor collected it in."""
    (folder / student).mkdir(parents=True, exist_ok=True)
    (folder / student / f"{ASSIGNMENT}.ipynb").write_bytes(content)


def write_book(path: Path, rows: list[dict]) -> Path:
    book = Gradebook(path, TASKS)
    for row in rows:
        book.record(row)
    return path


def row(student, status="graded", total="7", file=None, **points):
    return {"student": student, "status": status, "total": total, "detail": "", "file": file or f"{student}.ipynb",
            **{task: points.get(task, "0") for task in TASKS}}


# --- shards -----------------------------------------------------------------------------------------------------


def test_the_shard_of_an_id_is_a_fixed_function_of_it_and_the_shards_partition_a_class():
    assert [shard_of(student, 4) for student in ("alice", "bob", "carol", "dave")] == [3, 2, 2, 3]  # SHA-256, pinned
    ids = [f"s{number:05d}" for number in range(10_000)]
    counts = Counter(shard_of(student, 4) for student in ids)
    assert sorted(counts) == [0, 1, 2, 3] and all(2_300 < n < 2_700 for n in counts.values())
    assert [sum(Shard(i, 4).holds(student) for i in range(4)) for student in ids[:500]] == [1] * 500
    assert shard_of("alice#2", 7) == shard_of("alice", 7)  # a duplicate claim is decided where its owner is


@pytest.mark.parametrize("text, message", [
    ("4/4", "0 ≤ I < N"), ("1/0", "0 ≤ I < N"), ("-1/3", "must be I/N"), ("a/b", "must be I/N"), ("2", "I/N")])
def test_a_bad_shard_is_a_clear_error(text, message):
    with pytest.raises(ValueError, match=message):
        Shard.parse(text)
    assert Shard.parse(" 2 / 8 ") == Shard(2, 8) and str(Shard(2, 8)) == "2/8"


def test_shards_graded_apart_and_merged_equal_the_class_graded_at_once(tmp_path, capsys):
    submissions = tmp_path / "class"
    for number in range(30):  # no kernel runs: empty notebooks and files that are not notebooks
        hand_in(submissions, f"student{number:02d}", b"" if number % 3 else b"not json")
    whole = grade([submissions], SOLUTION, out=tmp_path / "whole.csv", feedback=tmp_path / "feedback", jobs=1,
                  progress=False, unsafe_no_sandbox=True)
    assert whole.n_graded == 30
    books = []
    for index in range(3):
        books.append(tmp_path / f"shard-{index}.csv")
        summary = grade([submissions], SOLUTION, out=books[-1], feedback=tmp_path / "feedback-shards", jobs=1,
                        progress=False, unsafe_no_sandbox=True, shard=Shard(index, 3))
        assert summary.n_graded + summary.other_shards == 30 and summary.n_graded > 0
        assert f"shard {index}/3: {summary.other_shards} submission(s) belong to the other shards" in str(summary)
    assert main(["grade-merge", *map(str, books), "--out", str(tmp_path / "merged.csv")]) == 0
    assert "merged 3 gradebook(s)" in capsys.readouterr().out
    assert (tmp_path / "merged.csv").read_bytes() == (tmp_path / "whole.csv").read_bytes()
    assert sorted(p.name for p in (tmp_path / "feedback-shards").iterdir()) == \
        sorted(p.name for p in (tmp_path / "feedback").iterdir())
    assert main(["grade", str(submissions), "--assignment", ASSIGNMENT, "--shard", "3/3"]) == 2
    assert "0 ≤ I < N" in capsys.readouterr().err


def test_merge_refuses_conflicting_rows_and_writes_nothing(tmp_path):
    first = write_book(tmp_path / "a.csv", [row("ann"), row("ben", total="3"), row("cem", GRADER_ERROR, "0")])
    second = write_book(tmp_path / "b.csv", [row("ben", total="3"), row("cem", total="5"), row("dia", total="1")])
    merged = merge_gradebooks([first, second], tmp_path / "out.csv")
    assert merged.rows == 4 and merged.superseded == ["cem"]  # a grader-error row gives way to a grade
    book = Gradebook(tmp_path / "out.csv", TASKS).rows
    assert sorted(book) == ["ann", "ben", "cem", "dia"] and book["cem"]["total"] == "5"

    third = write_book(tmp_path / "c.csv", [row("ann", "timeout", "0", file="other/ann.ipynb"), row("eli")])
    before = (tmp_path / "out.csv").read_bytes()
    with pytest.raises(ValueError, match=r"disagree on 1 student\(s\); nothing was written:\n  ann: .*a.csv has "
                                         r"graded 7 from ann.ipynb, .*c.csv has timeout 0 from other/ann.ipynb"):
        merge_gradebooks([first, third], tmp_path / "out.csv")
    assert (tmp_path / "out.csv").read_bytes() == before
    merge_gradebooks([second], tmp_path / "out.csv")  # an existing out is one more input: its rows stay
    assert sorted(Gradebook(tmp_path / "out.csv", TASKS).rows) == ["ann", "ben", "cem", "dia"]
    with Gradebook(tmp_path / "out.csv", TASKS).lock(), pytest.raises(GradebookBusy, match="another grader"):
        merge_gradebooks([second], tmp_path / "out.csv")


def test_merge_refuses_gradebooks_of_other_assignments(tmp_path):
    first = write_book(tmp_path / "a.csv", [row("ann")])
    other = tmp_path / "other.csv"
    other.write_text("student,status,q_update,total,detail,file\nann,graded,1,1,,x\n")
    with pytest.raises(ValueError, match="columns"):
        merge_gradebooks([first, other], tmp_path / "out.csv")
    (tmp_path / "notes.csv").write_text("name,mark\nann,3\n")
    with pytest.raises(ValueError, match="not a gradebook of `rlfd-teach grade`"):
        merge_gradebooks([tmp_path / "notes.csv"], tmp_path / "out.csv")
    assert not (tmp_path / "out.csv").exists()


# --- what the instructor looks at ---------------------------------------------------------------------------------


def test_outliers_are_below_tukeys_lower_fence_of_the_students_whose_code_ran(tmp_path):
    totals = {"a": 7, "b": 7, "c": 7, "d": 6, "e": 6, "f": 5, "g": 1}
    rows = [row(student, total=str(total), gaussian_similarity="2") for student, total in totals.items()]
    rows.append(row("h", "timeout", "0"))  # its code did not run to the end: not in the distribution
    scores = class_scores(write_book(tmp_path / "book.csv", rows), MAX_POINTS)
    # sorted totals 1 5 6 6 7 7 7: Q1 = 5.5, Q3 = 7 (linear interpolation), fence = 5.5 - 1.5 * 1.5 = 3.25
    assert scores.fence == pytest.approx(3.25) and scores.outliers() == [("g", 1.0)]
    assert scores.statuses == Counter(graded=7, timeout=1) and list(scores.points["gaussian_similarity"]) == [2.0] * 7
    assert "total < Q1 - 1.5 IQR = 3.25, over the 7 students whose code ran): 1: g (1)" in scores.outlier_text()
    few = class_scores(write_book(tmp_path / "few.csv", rows[:MIN_STUDENTS - 1]), MAX_POINTS)
    assert few.fence is None and few.outliers() == [] and "none flagged" in few.outlier_text()


def test_class_progress_writes_the_figure_and_flags_outliers(tmp_path, capsys):
    rows = [row(f"s{k}", total=str(total)) for k, total in enumerate([7, 7, 7, 6, 6, 5, 0])]
    book = write_book(tmp_path / "book.csv", rows + [row("x", "corrupt", "0")])
    argv = ["class-progress", str(book), "--assignment", ASSIGNMENT, "--solutions", str(ROOT / "solutions")]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "outliers (total < Q1 - 1.5 IQR" in out and ": s6 (0)" in out and f"figure: {tmp_path / 'book.png'}" in out
    png = (tmp_path / "book.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 10_000
    assert main([*argv, "--figure", str(tmp_path / "again.png")]) == 0
    assert (tmp_path / "again.png").read_bytes() == png  # no date, no random id: the same bytes
    assert main([*argv, "--figure", str(tmp_path / "class.pdf")]) == 2
    assert "--figure must end in .png or .svg" in capsys.readouterr().err
    scores = class_scores(book, MAX_POINTS)
    assert write_class_figure(scores, tmp_path / "f.svg").read_text().startswith("<?xml")


def test_the_live_bar_shows_the_class_so_far(capsys):
    class Graded:
        def __init__(self, status, total):
            self.status, self.total = status, total

    with ClassBar("grading x", 3, 7, skipped=2) as bar:
        for status, total in [("graded", 7), ("timeout", 0), ("graded", 5)]:
            bar.count(Graded(status, total))
        assert bar.postfix() == "mean 4.0/7 | graded 2, timeout 1"
    shown = capsys.readouterr().err
    assert "grading x (2 already graded)" in shown and "3/3" in shown and "mean 4.0/7 | graded 2, timeout 1" in shown


def test_a_worker_grades_the_bytes_the_client_read_not_the_clients_files(tmp_path):
    hand_in(tmp_path / "class", "ann", b"")
    hand_in(tmp_path / "class", "ben", b"{not json")
    entries, _ = assign(collect([tmp_path / "class"]), ASSIGNMENT, {})
    sent = [pickle.loads(pickle.dumps(shipped(entry))) for entry in entries]  # as Dask sends them
    shutil.rmtree(tmp_path / "class")  # the worker's machine does not have the submissions
    job = pickle.loads(pickle.dumps(GradingJob.of(load_assignment(SOLUTION), sandboxed=False)))
    assert job.assignment.tasks == load_assignment(SOLUTION).tasks  # rebuilt from the registry, not pickled
    grades = [grade_on_worker(entry, job) for entry in sent]
    assert [(g.student, g.status, g.tasks) for g in grades] == [("ann", "empty", ()), ("ben", "corrupt", ())]
    assert grade_on_worker(entries[0], job).status == "not-a-notebook"  # unread, the file is gone


# --- a real cluster ------------------------------------------------------------------------------------------------

distributed = pytest.importorskip("distributed", reason="the Dask path needs `pip install distributed`")
from test_distributed import cluster, stop  # noqa: E402,F401 -- the fixture: a scheduler and two workers

SLOW = "slow"
LIMITS = Limits(cell_timeout=30, total_timeout=120, memory_mb=1024, disk_mb=64)


def executing(address: str) -> dict:
    """Worker name -> the keys it is executing right now."""
    with distributed.Client(address, timeout="30s") as client:
        names = {worker: info["name"] for worker, info in client.scheduler_info()["workers"].items()}
        running = client.run(lambda dask_worker: [str(ts.key) for ts in dask_worker.state.executing])
    return {names[worker]: keys for worker, keys in running.items()}


def read_rows(path: Path) -> list[dict]:
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def test_a_class_graded_on_a_real_cluster_with_a_killed_worker_equals_the_local_path(cluster, tmp_path):  # noqa: F811
    address, workers, _ = cluster
    submissions = tmp_path / "class"
    for name in ("correct", "partial", "raises"):
        hand_in(submissions, name, (FIXTURES / f"{name}.ipynb").read_bytes())
    slow = nbformat.read(FIXTURES / "correct.ipynb", as_version=4)
    slow.cells.insert(2, nbformat.v4.new_code_cell("import time\ntime.sleep(8)"))
    hand_in(submissions, SLOW, nbformat.writes(slow).encode())
    options = dict(seed=4711, limits=LIMITS, progress=False, jobs=2)

    local = grade([submissions], SOLUTION, out=tmp_path / "local.csv", feedback=tmp_path / "local-fb",
                  workdir=tmp_path / "work", **options)
    assert local.n_graded == 4 and not local.unrecorded

    outcome = []
    run = threading.Thread(daemon=True, target=lambda: outcome.append(grade(
        [submissions], SOLUTION, out=tmp_path / "cluster.csv", feedback=tmp_path / "cluster-fb",
        scheduler=address, **options)))
    run.start()
    deadline, victim = time.monotonic() + 300, None
    while victim is None and time.monotonic() < deadline and run.is_alive():
        victim = next((name for name, keys in executing(address).items()
                       if any(key.startswith(f"rlfd-grade-{SLOW}-") for key in keys)), None)
        time.sleep(0.2)
    assert victim is not None, "the slow submission never ran on a worker"
    time.sleep(2.0)  # its kernel is starting or sleeping: the worker dies in the middle of the submission
    graded_when_killed = {r["student"] for r in read_rows(tmp_path / "cluster.csv")} if \
        (tmp_path / "cluster.csv").exists() else set()
    stop(workers[["w1", "w2"].index(victim)])  # SIGKILL, no nanny: Dask must run it again on the other worker
    run.join(timeout=300)
    assert not run.is_alive(), "grading on the cluster did not finish"
    assert SLOW not in graded_when_killed
    summary = outcome[0]
    assert summary.n_graded == 4 and not summary.unrecorded and "Dask worker" in summary.isolation
    assert workers[1 - ["w1", "w2"].index(victim)].poll() is None
    assert (tmp_path / "cluster.csv").read_bytes() == (tmp_path / "local.csv").read_bytes()
    assert {row["student"]: row["status"] for row in read_rows(tmp_path / "local.csv")} == {
        "correct": "graded", "partial": "graded", "raises": "error", SLOW: "graded"}
    for feedback in (tmp_path / "local-fb").iterdir():
        assert (tmp_path / "cluster-fb" / feedback.name).read_bytes() == feedback.read_bytes(), feedback.name
    assert {row["student"]: row["total"] for row in read_rows(tmp_path / "cluster.csv")}[SLOW] == "10"
    remove_leftovers()  # the killed worker's sandbox folders (the next grader would remove them too)


def test_a_cluster_without_workers_stops_the_run_with_a_clear_error(tmp_path):
    from test_distributed import free_port, start

    from rlfd_teach.grading.cluster import ClusterUnavailable, grade_on_cluster

    port = free_port()
    scheduler = start(["scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], dict(os.environ),
                      tmp_path / "scheduler.log")
    try:
        hand_in(tmp_path / "class", "ann", b"")
        entries, _ = assign(collect([tmp_path / "class"]), ASSIGNMENT, {})
        recorded = []
        began = time.monotonic()
        with pytest.raises(ClusterUnavailable, match=r"no Dask worker has been connected .* for 2 s; 1 "
                                                     r"submission\(s\) were not graded"):
            grade_on_cluster(f"tcp://127.0.0.1:{port}", 1, GradingJob.of(load_assignment(SOLUTION), sandboxed=False),
                             entries, recorded.append, idle_limit=2)
        assert recorded == [] and time.monotonic() - began < 120
    finally:
        stop(scheduler)


def test_every_status_the_grader_can_write_is_in_the_readmes_table_with_its_threat():
    from rlfd_teach.grading import runner, submissions
    from rlfd_teach.grading.identity import DUPLICATE

    statuses = {"graded", *runner.SEVERITY, submissions.NOT_A_NOTEBOOK, submissions.EMPTY, submissions.CORRUPT,
                submissions.REJECTED, DUPLICATE, GRADER_ERROR}
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    table = {line.split("|")[1].strip().strip("`"): line for line in readme.splitlines() if line.startswith("| `")}
    assert statuses <= set(table), f"statuses missing from the README's table: {sorted(statuses - set(table))}"
    assert all(len(table[status].split("|")) == 5 for status in statuses)  # status, what happened, what it stops
