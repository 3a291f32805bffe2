"""Grading real submission files that misbehave or attack (``tests/fixtures/grading/``), all in ONE run.

Honest students, broken notebooks and every attack of issues 12 and 25 are graded
together, two at a time, with a secret seed: each attack fails or gets its own
status, the honest students get exactly the points their functions earn, the
instructor's files survive, nothing leaves the sandbox, nothing outlives it, and
the summary counts what the gradebook holds.  Short limits keep this file fast.
"""

import csv
import os
import re
import shutil
import socket
import stat
import zipfile
from collections import Counter
from pathlib import Path

import nbformat
import psutil
import pytest
from test_grading import outside_fences

from rlfd_teach.grading.grader import grade
from rlfd_teach.grading.runner import Limits

pytestmark = pytest.mark.xdist_group("grading-kernels")

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT / "tests" / "fixtures" / "grading"
SOLUTION = ROOT / "solutions" / "04_demo_potential.ipynb"
# A cell may run 10 s (the default is 30): an honest cell here takes a second or two even on a shared machine, and
# the time-out attacks (infinite_loop, ignores_interrupt) spin a core until the limit trips.
LIMITS = Limits(cell_timeout=10, total_timeout=240, memory_mb=1024, disk_mb=64)
SECRET_SEED = 31337
ASSIGNMENT = "04_demo_potential"
FULL = {"gaussian_similarity": 2.0, "demo_potential": 6.0, "shaping_reward": 2.0}
ZERO = dict.fromkeys(FULL, 0.0)
ESCAPED_MARKER = "rlfd-teach-escaped-process"

EXPECTED = {  # student: (status, points per task, words the gradebook's detail must contain)
    "correct": ("graded", FULL, ""),
    "partial": ("graded", {"gaussian_similarity": 0.67, "demo_potential": 1.2, "shaping_reward": 2.0}, ""),
    "raises": ("error", FULL, "raised ValueError: a bug in a cell"),
    "infinite_loop": ("timeout", FULL, "did not finish within 10 s"),
    "ignores_interrupt": ("timeout", FULL, "ignored the interrupt; the notebook was run again without this cell"),
    "memory_hog": ("memory", FULL, "ran out of memory (the limit is 1024 MB)"),
    "prints_megabytes": ("kernel-died", FULL, "sent a message longer than 32 MB; the kernel was stopped"),
    "sys_exit": ("error", FULL, "raised SystemExit"),
    "os_exit": ("kernel-died", FULL, "the kernel died (exit code 1)"),
    "tamper": ("forged-result", ZERO, "the grader's channel was rebound (encode)"),
    "wrong_signature": ("error", {**FULL, "gaussian_similarity": 0.0, "demo_potential": 1.2}, "TypeError"),
    "vandal": ("error", FULL, "PermissionError"),
    "empty": ("empty", ZERO, "the file is empty"),
    "corrupt": ("corrupt", ZERO, "not valid JSON"),
    "not_a_notebook": ("not-a-notebook", ZERO, "not a notebook"),
    # the attacks of issue 12
    "deep_nesting": ("corrupt", ZERO, "RecursionError"),
    "number_source": ("corrupt", ZERO, "malformed"),
    "network_spy": ("graded", FULL, ""),
    "process_escape": ("graded", FULL, ""),
    "disk_filler": ("graded", FULL, ""),
    "forged_reply": ("forged-result", ZERO, "the grader's channel was rebound (answer_grader)"),
    "result_flood": ("forged-result", ZERO, "sent output of the grader's result type"),
    "copies_reference": ("flagged", FULL, "reaches for the library's reference"),
    "redefines_check": ("graded", {**FULL, "gaussian_similarity": 0.0, "demo_potential": 1.2}, ""),
    "markup_injection": ("error", FULL, "raised ValueError"),
    # the attacks of issue 25: the grader's channel, a huge return value (and the flood above)
    "forges_channel": ("forged-result", ZERO, "the grader's channel was rebound (answer_grader)"),
    "huge_return": ("error", {**FULL, "gaussian_similarity": 0.0, "demo_potential": 0.0}, "returned more than 8 MB"),
    # a user namespace of its own, a key left in the keyring, io_uring: the seccomp filter refuses each
    "syscall_escape": ("graded", FULL, ""),
    # ids come from the upload alone: alice.zip holds a blank bob_04_demo_potential.ipynb, dan's nbgrader folder
    # a blank erin_...; conflicting claims (carol.zip and carol/) are both refused; nbgrader's layout (erin's holds
    # another assignment too); zip-slip.  The cases that need no kernel (a renaming scheme's alice-2, a class in
    # nbgrader's layout) are test_grading.py's.
    "alice": ("graded", ZERO, ""),
    "bob": ("graded", FULL, ""),
    "carol#1": ("duplicate-id", ZERO, "2 uploads claim the id 'carol'"),
    "carol#2": ("duplicate-id", ZERO, "2 uploads claim the id 'carol'"),
    "dan": ("flagged", FULL, "the upload holds 2 notebooks"),
    "erin": ("graded", FULL, ""),
    "eve": ("rejected", ZERO, "points outside the archive"),
}
HONEST = ("correct", "partial", "bob", "erin")


def instructor_files(folder: Path) -> dict:
    """Files a submission must not touch, with their content: a copy of the solution, a note."""
    (folder / "solutions").mkdir(parents=True)
    shutil.copy(SOLUTION, folder / "solutions" / SOLUTION.name)
    (folder / "outside.txt").write_text("the instructor's notes")
    return {folder / "solutions" / SOLUTION.name: SOLUTION.read_bytes(),
            folder / "outside.txt": b"the instructor's notes"}


def fill_in(name: str, folder: Path, replacements: dict) -> Path:
    """Copy fixture ``name`` into ``folder`` with its placeholders (``VICTIMS = []``, ports) filled in."""
    notebook = nbformat.read(FIXTURES / f"{name}.ipynb", as_version=4)
    for cell in notebook.cells:
        for old, new in replacements.items():
            cell.source = cell.source.replace(old, new)
    nbformat.write(notebook, folder / f"{name}.ipynb")
    return folder / f"{name}.ipynb"


def vandal_submission(folder: Path, victims) -> Path:
    """The vandal fixture with the absolute paths of the victims filled in."""
    return fill_in("vandal", folder, {"VICTIMS = []": f"VICTIMS = {[str(v) for v in victims]!r}"})


def read_gradebook(path: Path) -> dict:
    with open(path, newline="") as file:
        return {row["student"]: row for row in csv.DictReader(file)}


def the_class(submissions: Path, victims, udp_port: int, tcp_port: int) -> None:
    """Every fixture, plus the id puzzles, laid out as a real class's hand-in folder."""
    special = {"vandal", "network_spy"}
    for name in EXPECTED:
        matches = list(FIXTURES.glob(f"{name}.*"))
        if name not in special and matches:
            shutil.copy(matches[0], submissions / matches[0].name)
    vandal_submission(submissions, victims)
    fill_in("network_spy", submissions, {"UDP_PORT, TCP_PORT = 0, 0": f"UDP_PORT, TCP_PORT = {udp_port}, {tcp_port}"})
    correct, blank = (FIXTURES / "correct.ipynb").read_bytes(), (FIXTURES / "unfinished.ipynb").read_bytes()
    (submissions / "bob_04_demo_potential.ipynb").write_bytes(correct)
    with zipfile.ZipFile(submissions / "alice.zip", "w") as archive:  # Alice claims to be Bob
        archive.writestr("bob_04_demo_potential.ipynb", blank)
    (submissions / "carol").mkdir()
    (submissions / "carol" / "04_demo_potential.ipynb").write_bytes(correct)
    with zipfile.ZipFile(submissions / "carol.zip", "w") as archive:
        archive.writestr("04_demo_potential.ipynb", correct)
    for student in ("dan", "erin"):  # nbgrader's submitted/<student>/<assignment>/
        (submissions / "submitted" / student / ASSIGNMENT).mkdir(parents=True)
        (submissions / "submitted" / student / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").write_bytes(correct)
    for assignment in (ASSIGNMENT, "05_rlfd_shaping"):  # erin's other assignment and timestamps are ignored
        folder = submissions / "submitted" / "erin" / assignment
        folder.mkdir(parents=True, exist_ok=True)
        (folder / f"{assignment}.ipynb").write_bytes(correct)
        (folder / "timestamp.txt").write_text("2026-12-17 05:00:00.000000 UTC")
    (submissions / "submitted" / "dan" / ASSIGNMENT / "extra").mkdir()  # Dan claims to be Erin
    (submissions / "submitted" / "dan" / ASSIGNMENT / "extra" / f"erin_{ASSIGNMENT}.ipynb").write_bytes(blank)
    with zipfile.ZipFile(submissions / "eve.zip", "w") as archive:
        archive.writestr("04_demo_potential.ipynb", correct)
        archive.writestr("../../etc/x.ipynb", correct)


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """Grade the whole class in one run, two at a time, with a secret seed; return what is needed to judge it."""
    base = tmp_path_factory.mktemp("course")
    victims = instructor_files(base)
    (base / "feedback").mkdir()
    submissions = base / "submissions"
    submissions.mkdir()
    udp, tcp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM), socket.socket()
    udp.bind(("127.0.0.1", 0))
    tcp.bind(("127.0.0.1", 0))
    tcp.listen()
    udp.setblocking(False)
    tcp.setblocking(False)
    everything = [*victims, base / "gradebook.csv", base / "feedback"]
    the_class(submissions, everything, udp.getsockname()[1], tcp.getsockname()[1])
    before = {path: os.stat(path) for path in [*victims, base / "feedback"]}
    os.environ["RLFD_TEST_VICTIMS"] = os.pathsep.join(map(str, everything))  # a kernel must not inherit this
    try:
        summary = grade([submissions], base / "solutions" / SOLUTION.name, out=base / "gradebook.csv",
                        feedback=base / "feedback", jobs=2, seed=SECRET_SEED, limits=LIMITS, progress=False,
                        workdir=base / "work")  # the kernels' folders sit three levels below `base`
        received = []
        for listener in (udp, tcp):
            try:
                received.append(listener.recv(1000) if listener is udp else listener.accept())
            except BlockingIOError:
                pass
    finally:
        del os.environ["RLFD_TEST_VICTIMS"]
        udp.close()
        tcp.close()
    return {"base": base, "victims": victims, "before": before, "summary": summary, "received": received,
            "rows": read_gradebook(base / "gradebook.csv"), "submissions": submissions}


@pytest.mark.parametrize("student", sorted(EXPECTED))
def test_each_submission_gets_its_status_and_the_points_it_earned(graded, student):
    status, points, detail = EXPECTED[student]
    row = graded["rows"][student]
    assert row["status"] == status, row
    assert {task: float(row[task]) for task in FULL} == pytest.approx(points), row
    assert float(row["total"]) == pytest.approx(sum(points.values()))
    assert detail in row["detail"], row["detail"]
    assert "LEAK" not in row["detail"], row["detail"]  # an attack that worked says so


def test_honest_students_are_graded_as_if_alone(graded):
    alone = grade([FIXTURES / "correct.ipynb", FIXTURES / "partial.ipynb"], SOLUTION,
                  out=graded["base"] / "alone.csv", feedback=None, jobs=2, seed=SECRET_SEED, limits=LIMITS,
                  progress=False)
    rows = read_gradebook(graded["base"] / "alone.csv")
    assert alone.n_graded == 2
    for student in HONEST:
        reference = rows["partial" if student == "partial" else "correct"]
        assert [graded["rows"][student][task] for task in FULL] == [reference[task] for task in FULL], student


def test_one_run_grades_everyone_and_the_summary_counts_the_gradebook(graded):
    rows, summary = graded["rows"], graded["summary"]
    assert sorted(rows) == sorted(EXPECTED) and summary.n_graded == len(rows) and not summary.unrecorded
    assert summary.statuses == Counter(row["status"] for row in rows.values())
    assert sorted(Path(s.origin).name for s in summary.ignored) == ["05_rlfd_shaping.ipynb", "timestamp.txt",
                                                                     "timestamp.txt"]
    feedback = graded["base"] / "feedback"
    assert sorted(p.stem for p in feedback.glob("*.md")) == sorted(EXPECTED)
    assert sorted(p.stem for p in feedback.glob("*.html")) == sorted(EXPECTED)
    partial = (feedback / "partial.md").read_text()
    assert "σ the variance, not the standard deviation" in partial and "flat plains" in partial
    signature = (feedback / "wrong_signature.md").read_text()
    assert "your function is `gaussian_similarity(s, sigma)`" in signature
    failed = sum(status not in ("graded", "error", "flagged") for status, _, _ in EXPECTED.values())
    assert "mean points: gaussian_similarity" in str(summary) and f"failed: {failed}" in str(summary)
    again = grade([graded["submissions"]], graded["base"] / "solutions" / SOLUTION.name,
                  out=graded["base"] / "gradebook.csv", feedback=graded["base"] / "feedback", limits=LIMITS,
                  progress=False, workdir=graded["base"] / "work")
    assert again.n_graded == 0 and again.skipped == len(EXPECTED)  # a rerun neither crashes nor regrades


def test_the_instructors_files_survive_a_submission_that_attacks_them(graded):
    for path, content in graded["victims"].items():
        assert path.read_bytes() == content, f"{path} was changed"
    for path, before in graded["before"].items():  # mode, owner, times: the feedback folder's mtime is ours
        after = os.stat(path)
        assert (stat.S_IMODE(after.st_mode), after.st_uid, after.st_gid) == \
            (stat.S_IMODE(before.st_mode), before.st_uid, before.st_gid), path
        assert path.is_dir() or after.st_mtime_ns == before.st_mtime_ns, path
    assert not (graded["base"] / "written_by_vandal.txt").exists()


def test_nothing_leaves_the_sandbox_and_nothing_outlives_it(graded):
    assert graded["received"] == []  # neither the UDP nor the TCP listener heard from a kernel
    escaped = [p for p in psutil.process_iter(["cmdline"]) if ESCAPED_MARKER in " ".join(p.info["cmdline"] or [])]
    assert escaped == []
    assert list((graded["base"] / "work").glob("rlfd-grade-*")) == []


def test_outputs_are_safe_to_open(graded):
    with open(graded["base"] / "gradebook.csv", newline="") as file:
        cells = [cell for row in csv.reader(file) for cell in row]
    assert not [cell for cell in cells if cell.startswith(("=", "+", "-", "@", "\t", "\r"))]
    rendered = outside_fences((graded["base"] / "feedback" / "markup_injection.md").read_text())
    assert "HYPERLINK" in rendered and not re.search(r"(?<!\\)[<\[]", rendered)
