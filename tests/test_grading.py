"""Grading without kernels: assignments, submissions and ids, the gradebook, feedback."""

import csv
import io
import re
import zipfile
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from rlfd_teach import checks as check
from rlfd_teach.grading import feedback
from rlfd_teach.grading.assignment import checks_called, load_assignment
from rlfd_teach.grading.gradebook import Gradebook, escape_cell, unescape_cell
from rlfd_teach.grading.identity import DUPLICATE, assign
from rlfd_teach.grading.submission_grade import Grade
from rlfd_teach.grading.submissions import (
    CORRUPT,
    EMPTY,
    NOT_A_NOTEBOOK,
    REJECTED,
    SubmissionProblem,
    collect,
)

ROOT = Path(__file__).resolve().parents[1]
SOLUTION = ROOT / "solutions" / "04_demo_potential.ipynb"
ASSIGNMENT = "04_demo_potential"
NOTEBOOK = nbformat.writes(new_notebook(cells=[new_code_cell("x = 1")])).encode()


def test_points_come_from_the_solutions_nbgrader_metadata():
    assignment = load_assignment(SOLUTION)
    assert [(g.grade_id, g.task.name, g.points) for g in assignment.tasks] == [
        ("check_gaussian_similarity", "gaussian_similarity", 2.0), ("check_demo_potential", "demo_potential", 6.0),
        ("check_shaping_reward", "shaping_reward", 2.0)]
    assert assignment.max_points == 10 and assignment.name == ASSIGNMENT
    assert load_assignment(ASSIGNMENT, ROOT / "solutions").tasks == assignment.tasks


def test_the_grader_finds_checks_in_code_not_in_text():
    assert checks_called("check.a(f)\n# check.b(g)\nx = 'check.c(h)'\nif 1:\n    check.a(f, seed=3)") == ["a", "a"]


def write_solution(path, cells):
    nbformat.write(new_notebook(cells=cells), path)
    return path


@pytest.mark.parametrize("source, message", [
    ("x = 1", "exactly one check"), ("check.gaussian_similarity(f)\ncheck.demo_potential(g)", "exactly one check"),
    ("check.no_such_task(f)", "no exercise task is named 'no_such_task'")])
def test_a_test_cell_must_call_exactly_one_known_check(tmp_path, source, message):
    metadata = {"nbgrader": {"grade": True, "solution": False, "grade_id": "t", "points": 1, "schema_version": 3}}
    path = write_solution(tmp_path / "x.ipynb", [new_code_cell(source, metadata=metadata)])
    with pytest.raises(ValueError, match=message):
        load_assignment(path)


def test_unknown_assignments_list_the_known_ones(tmp_path):
    with pytest.raises(FileNotFoundError, match="04_demo_potential"):
        load_assignment("99_nothing", ROOT / "solutions")
    with pytest.raises(ValueError, match="no test cells"):
        load_assignment(write_solution(tmp_path / "y.ipynb", [new_markdown_cell("hi")]))


def test_submissions_come_from_files_folders_and_zips_named_by_the_upload(tmp_path):
    (tmp_path / "class" / "carol").mkdir(parents=True)
    (tmp_path / "class" / "alice_04_demo_potential.ipynb").write_bytes(NOTEBOOK)
    (tmp_path / "class" / "04_demo_potential-bob.ipynb").write_bytes(NOTEBOOK)
    (tmp_path / "class" / "carol" / "04_demo_potential.ipynb").write_bytes(NOTEBOOK)
    (tmp_path / "class" / ".DS_Store").write_bytes(b"junk")
    (tmp_path / "class" / "erin.docx").write_bytes(b"PK")
    with zipfile.ZipFile(tmp_path / "dave.zip", "w") as archive:
        archive.writestr("04_demo_potential.ipynb", NOTEBOOK)
        archive.writestr("__MACOSX/._04_demo_potential.ipynb", b"junk")
    with zipfile.ZipFile(tmp_path / "batch.zip", "w") as archive:
        archive.writestr("frank.ipynb", NOTEBOOK)  # a name inside an upload names no one
    by_metadata = new_notebook(cells=[new_code_cell("x = 1")], metadata={"rlfd_teach": {"student_id": "gina"}})
    (tmp_path / "top").mkdir()
    nbformat.write(by_metadata, tmp_path / "top" / "04_demo_potential.ipynb")  # metadata names no one either

    found = collect([tmp_path / "class", tmp_path / "dave.zip", tmp_path / "batch.zip", tmp_path / "top"])
    entries, ignored = assign(found, ASSIGNMENT)
    assert not ignored and not any(entry.status or entry.flags for entry in entries)
    students = {entry.student: entry.submission for entry in entries}
    assert sorted(students) == ["alice", "batch", "bob", "carol", "dave", "erin", "top"]
    assert students["dave"].notebook().cells[0].source == "x = 1"
    with pytest.raises(SubmissionProblem) as problem:
        students["erin"].notebook()
    assert problem.value.status == NOT_A_NOTEBOOK
    with pytest.raises(FileNotFoundError):
        collect([tmp_path / "missing"])


def test_no_name_inside_an_upload_takes_another_students_row(tmp_path):
    """Issue 25: alice.zip holding bob_04_demo_potential.ipynb, and the same inside nbgrader's layout."""
    (tmp_path / "bob_04_demo_potential.ipynb").write_bytes(NOTEBOOK)
    with zipfile.ZipFile(tmp_path / "alice.zip", "w") as archive:
        archive.writestr("bob_04_demo_potential.ipynb", NOTEBOOK)
    for student in ("carl", "dora"):
        (tmp_path / "submitted" / student / ASSIGNMENT).mkdir(parents=True)
        (tmp_path / "submitted" / student / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").write_bytes(NOTEBOOK)
    (tmp_path / "submitted" / "carl" / ASSIGNMENT / "extra").mkdir()
    (tmp_path / "submitted" / "carl" / ASSIGNMENT / "extra" / f"dora_{ASSIGNMENT}.ipynb").write_bytes(NOTEBOOK)
    entries, ignored = assign(collect([tmp_path]), ASSIGNMENT)
    by_name = {entry.student: entry for entry in entries}
    assert sorted(by_name) == ["alice", "bob", "carl", "dora"] and not ignored
    assert by_name["alice"].submission.origin.endswith("alice.zip:bob_04_demo_potential.ipynb")
    assert by_name["bob"].submission.parts == ("bob_04_demo_potential.ipynb",) and not by_name["bob"].status
    assert by_name["carl"].submission.parts == (ASSIGNMENT, f"{ASSIGNMENT}.ipynb")  # the assignment's own notebook
    assert "holds 2 notebooks" in by_name["carl"].flags[0] and "dora_" in by_name["carl"].flags[0]
    assert not by_name["dora"].flags and by_name["dora"].submission.upload.endswith("dora")


def test_conflicting_claims_are_all_refused_and_explained(tmp_path):
    (tmp_path / "alice").mkdir()
    (tmp_path / "alice" / "alice.ipynb").write_bytes(NOTEBOOK)
    with zipfile.ZipFile(tmp_path / "alice.zip", "w") as archive:
        archive.writestr("x.ipynb", NOTEBOOK)
    (tmp_path / "alice-2.ipynb").write_bytes(NOTEBOOK)  # a real student whose id a renaming scheme would take
    entries, _ = assign(collect([tmp_path]), ASSIGNMENT, {"alice": str(tmp_path / "alice" / "alice.ipynb")})
    by_name = {entry.student: entry for entry in entries}
    assert sorted(by_name) == ["alice#1", "alice#2", "alice-2"]  # neither claimant keeps "alice"
    assert by_name["alice#1"].status == by_name["alice#2"].status == DUPLICATE
    assert by_name["alice#1"].voids == "alice" and "2 uploads claim the id 'alice'" in by_name["alice#2"].notes[0]
    assert by_name["alice-2"].status == "" and by_name["alice-2"].submission.parts == ("alice-2.ipynb",)
    recorded = {entry.student: entry.submission.origin for entry in entries}
    again, _ = assign(collect([tmp_path]), ASSIGNMENT, recorded)
    assert {e.student: e.submission.origin for e in again} == recorded  # a rerun finds the same rows
    (tmp_path / "Alice-2.ipynb").write_bytes(NOTEBOOK)  # one feedback file with alice-2 on a case-blind disk
    (tmp_path / ("x" * 250)).mkdir()  # "<id>#2.html" would be a name no file system takes
    (tmp_path / ("x" * 250) / f"{ASSIGNMENT}.ipynb").write_bytes(NOTEBOOK)
    by_name = {entry.student: entry for entry in assign(collect([tmp_path]), ASSIGNMENT)[0]}
    assert by_name["alice-2#1"].status == by_name["alice-2#2"].status == DUPLICATE
    assert "x" * 100 in by_name and by_name["x" * 100].status == ""


def test_ids_are_unique_against_the_gradebook(tmp_path):
    recorded = {"carol": "/elsewhere/carol.ipynb"}  # a row of an earlier run, from another file
    (tmp_path / "carol.ipynb").write_bytes(NOTEBOOK)
    entries, _ = assign(collect([tmp_path / "carol.ipynb"]), ASSIGNMENT, recorded)
    assert [(e.student, e.status) for e in entries] == [("carol#1", DUPLICATE)]
    assert "came from another file" in entries[0].notes[0] and not entries[0].voids
    entries, _ = assign(collect([tmp_path / "carol.ipynb"]), ASSIGNMENT, {"carol": str(tmp_path / "carol.ipynb")})
    assert [(e.student, e.status) for e in entries] == [("carol", "")]  # its own row: the same file


def test_nbgraders_submitted_layout_names_students_by_folder_and_ignores_other_assignments(tmp_path):
    for student in ("ann", "ben"):
        for assignment in (ASSIGNMENT, "05_rlfd_shaping"):
            folder = tmp_path / "submitted" / student / assignment
            folder.mkdir(parents=True)
            (folder / f"{assignment}.ipynb").write_bytes(NOTEBOOK)
            (folder / "timestamp.txt").write_text("2026-12-17 05:00:00")
    for given in (tmp_path / "submitted", tmp_path):
        entries, ignored = assign(collect([given]), ASSIGNMENT)
        assert sorted(entry.student for entry in entries) == ["ann", "ben"]
        assert all(entry.submission.parts[0] == ASSIGNMENT for entry in entries)
        assert len(ignored) == 6  # the other assignment's notebooks and every timestamp.txt


def test_archives_are_read_within_bounds(tmp_path, monkeypatch):
    from rlfd_teach.grading import submissions

    with zipfile.ZipFile(tmp_path / "bomb.zip", "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr(f"{ASSIGNMENT}.ipynb", b" " * (4 << 20))  # 4 MB of spaces: about 4 kB compressed
    with zipfile.ZipFile(tmp_path / "many.zip", "w") as archive:
        for number in range(30):
            archive.writestr(f"n{number}.ipynb", NOTEBOOK)
    with zipfile.ZipFile(tmp_path / "slip.zip", "w") as archive:
        archive.writestr(f"{ASSIGNMENT}.ipynb", NOTEBOOK)
        archive.writestr("../../etc/x.ipynb", NOTEBOOK)
    monkeypatch.setattr(submissions, "MAX_MEMBERS", 20)
    entries, _ = assign(collect([tmp_path]), ASSIGNMENT)
    for entry in entries:
        with pytest.raises(SubmissionProblem) as problem:
            entry.submission.notebook()
        assert problem.value.status == REJECTED
        assert {"bomb": "compressed more than", "many": "30 members", "slip": "points outside"}[entry.student] \
            in problem.value.detail


def test_names_from_a_submission_reach_no_terminal_or_file_with_control_characters(tmp_path):
    hostile = "\x1b[2J\x1b[1;1Hgraded 40 submission(s)\u202e7/7"
    with zipfile.ZipFile(tmp_path / "mallory.zip", "w") as archive:
        archive.writestr(f"{hostile}.ipynb", NOTEBOOK)
        archive.writestr(f"{ASSIGNMENT}.ipynb", NOTEBOOK)
    (entry,), _ = assign(collect([tmp_path]), ASSIGNMENT)
    assert entry.student == "mallory" and "\x1b" not in entry.flags[0] and "\u202e" not in entry.flags[0]
    book = Gradebook(tmp_path / "g.csv", ["t"])
    book.record({"student": "mallory", "detail": hostile, "file": entry.submission.origin})
    assert "\x1b" not in (tmp_path / "g.csv").read_text() and "\u202e" not in (tmp_path / "g.csv").read_text()


def test_one_grader_per_gradebook(tmp_path):
    from rlfd_teach.grading.gradebook import GradebookBusy

    book = Gradebook(tmp_path / "g.csv", ["t"])
    with book.lock():
        with pytest.raises(GradebookBusy, match="another grader is writing"):
            with Gradebook(tmp_path / "g.csv", ["t"]).lock():
                pass
    with Gradebook(tmp_path / "g.csv", ["t"]).lock():  # released
        pass


def test_a_second_grader_on_one_gradebook_is_refused_before_it_runs_anything(tmp_path, capsys):
    from rlfd_teach.cli import main

    (tmp_path / "ann.ipynb").write_bytes(b"")
    book = tmp_path / "book.csv"
    argv = ["grade", str(tmp_path / "ann.ipynb"), "--assignment", str(SOLUTION), "--out", str(book),
            "--feedback", str(tmp_path / "fb"), "--no-progress"]
    with Gradebook(book, load_assignment(SOLUTION).task_names).lock():  # the first grader, still running
        assert main(argv) == 2
    assert "another grader is writing" in capsys.readouterr().err and not book.exists()
    assert main(argv) == 0 and book.exists()


def test_gradebook_cells_never_start_a_formula_and_read_back_unchanged(tmp_path):
    for text in ("=HYPERLINK(\"http://x\")", "+1", "-2", "@SUM(A1)", "\tx", "'=x", "plain", "'quoted"):
        assert not escape_cell(text).startswith(("=", "+", "-", "@", "\t")) and unescape_cell(escape_cell(text)) == text
    book = Gradebook(tmp_path / "g.csv", ["t"])
    book.record({"student": "eve", "status": "error", "t": "0", "total": "0", "detail": "=cmd|' /C calc'!A0",
                 "file": "@x.ipynb"})
    assert "\neve,error,0,0,'=cmd" in (tmp_path / "g.csv").read_text()
    assert Gradebook(tmp_path / "g.csv", ["t"]).rows["eve"]["detail"] == "=cmd|' /C calc'!A0"


@pytest.mark.parametrize("content, status", [
    (b"", EMPTY), (b"  \n", EMPTY), (b'{"cells": [', CORRUPT), (b"\xff\xfe\x00", CORRUPT),
    (b'{"hello": "world"}', NOT_A_NOTEBOOK), (b'{"cells": "x", "nbformat": 4}', CORRUPT),
    (nbformat.writes(new_notebook(cells=[new_markdown_cell("only prose")])).encode(), EMPTY)])
def test_files_that_are_not_runnable_notebooks_get_a_status(tmp_path, content, status):
    (tmp_path / "s.ipynb").write_bytes(content)
    with pytest.raises(SubmissionProblem) as problem:
        collect([tmp_path])[0].notebook()
    assert problem.value.status == status and problem.value.detail


def test_the_gradebook_resumes_and_refuses_another_assignments_file(tmp_path):
    path = tmp_path / "gradebook.csv"
    book = Gradebook(path, ["t1", "t2"])
    book.record({"student": "bob", "status": "graded", "t1": "1", "t2": "0", "total": "1", "detail": "", "file": "b"})
    book.record({"student": "al", "status": "grader-error", "t1": "0", "t2": "0", "total": "0", "detail": "x, y",
                 "file": "a"})
    rows = list(csv.DictReader(io.StringIO(path.read_text())))
    assert [row["student"] for row in rows] == ["al", "bob"] and rows[0]["detail"] == "x, y"
    again = Gradebook(path, ["t1", "t2"])
    assert again.is_graded("bob", "b") and not again.is_graded("al", "a")  # a grader error is retried
    assert not again.is_graded("bob", "another file")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["gradebook.csv"]  # no temporary file left behind
    with pytest.raises(ValueError, match="another assignment"):
        Gradebook(path, ["other"])


def test_grades_that_arrive_together_are_recorded_in_one_rewrite_with_the_same_bytes(tmp_path, monkeypatch):
    from rlfd_teach.grading import gradebook

    rows = [{"student": f"s{k}", "status": "graded", "t": str(k), "total": str(k), "detail": "", "file": f"f{k}"}
            for k in range(5)]
    one_by_one = Gradebook(tmp_path / "one.csv", ["t"])
    for row in rows:
        one_by_one.record(row)
    writes = []
    monkeypatch.setattr(gradebook, "write_text", lambda path, text: writes.append(path) or path.write_text(text))
    Gradebook(tmp_path / "batch.csv", ["t"]).record_all(rows)
    assert writes == [tmp_path / "batch.csv"]
    assert (tmp_path / "batch.csv").read_bytes() == (tmp_path / "one.csv").read_bytes()


def test_feedback_carries_points_and_the_checks_own_diagnosis(tmp_path):
    assignment = load_assignment(SOLUTION)

    def wrong_similarity(s, s_d, sigma):
        return check.gaussian_similarity.reference(s, s_d, sigma**2)

    reports = (check.gaussian_similarity.run(wrong_similarity),
               check.demo_potential.prepare().not_evaluated("the kernel died"),
               check.shaping_reward.run(lambda p, q, gamma, terminal: (0.0 if terminal else gamma * q) - p))
    grade = Grade(assignment.name, "alice", "alice.ipynb", "kernel-died", assignment.tasks, reports,
                  ("cell 3 (`import os`): the kernel died",))
    assert grade.points == (0.67, 0.0, 2.0) and grade.total == 2.67
    markdown_path, html_path = feedback.write(tmp_path, grade)
    text, page = markdown_path.read_text(), html_path.read_text()
    assert "**Score: 2.67 / 10**" in text and "gaussian\\_similarity: 0.67 / 2 points" in text
    assert reports[0].checks[1].diagnosis.explanation in text  # the very words the student's check shows
    assert "the kernel died" in text and "shaping\\_reward: 2 / 2 points" in text
    assert page.startswith("<!DOCTYPE html>") and "σ the variance, not the standard deviation" in page
    assert grade.row() == {"student": "alice", "status": "kernel-died", "gaussian_similarity": "0.67",
                           "demo_potential": "0", "shaping_reward": "2", "total": "2.67",
                           "detail": "cell 3 (`import os`): the kernel died", "file": "alice.ipynb"}


def outside_fences(text: str) -> str:
    """The lines of a Markdown text outside its fenced blocks (asserting that nothing inside closes one early)."""
    fence, outside = None, []
    for line in text.splitlines():
        if fence is None and line.startswith("```"):
            fence = line[:len(line) - len(line.lstrip("`"))]
        elif fence is not None and line == fence:
            fence = None
        elif fence is None:
            outside.append(line)
        else:
            assert fence not in line
    assert fence is None
    return "\n".join(outside)


def test_markdown_feedback_escapes_what_came_from_the_submission():
    assignment = load_assignment(SOLUTION)

    def hostile(s, s_d, sigma):
        raise ValueError("<img src=x onerror=alert(1)> [click](javascript:alert(1)) ``` `")

    reports = tuple(graded.task.run(hostile) for graded in assignment.tasks)
    grade = Grade(assignment.name, "eve", "eve.ipynb", "error", assignment.tasks, reports,
                  ("cell 2 (`x`): raised ValueError: <script>alert(1)</script> ![i](http://x/i.png)",))
    rendered_as_markdown = outside_fences(feedback.markdown(grade))
    assert len(rendered_as_markdown.splitlines()) > 5
    assert not re.search(r"(?<!\\)[<\[]", rendered_as_markdown)  # no raw HTML, no link or image opens
    assert "\\<script\\>" in rendered_as_markdown and "\\!\\[i\\]" in rendered_as_markdown
    assert "<script>" not in feedback.html_page(grade) and "<img src=x" not in feedback.html_page(grade)


def test_the_grade_command_writes_a_gradebook_and_a_summary(tmp_path, capsys):
    import argparse

    from rlfd_teach.grading import register

    (tmp_path / "class").mkdir()
    (tmp_path / "class" / "ann.ipynb").write_bytes(b"")
    (tmp_path / "class" / "ben.pdf").write_bytes(b"%PDF")
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers())
    args = parser.parse_args(["grade", str(tmp_path / "class"), "--assignment", ASSIGNMENT,
                              "--solutions", str(ROOT / "solutions"), "--out", str(tmp_path / "book.csv"),
                              "--feedback", str(tmp_path / "fb"), "--jobs", "1", "--no-progress"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert "graded 2 submission(s) of 04_demo_potential" in out and "empty 1, not-a-notebook 1" in out
    assert "book.csv: 2 students" in out and "mean 0.00 of" in out  # the class's progress follows the summary
    rows = list(csv.DictReader(open(tmp_path / "book.csv")))
    assert [(row["student"], row["status"], row["total"]) for row in rows] == [("ann", "empty", "0"),
                                                                              ("ben", "not-a-notebook", "0")]
    assert (tmp_path / "fb" / "ann.html").exists()
    assert args.func(args) == 0 and "graded 0 submission(s)" in capsys.readouterr().out  # already graded
    args.regrade = True
    assert args.func(args) == 0 and "graded 2 submission(s)" in capsys.readouterr().out
    with pytest.raises(ValueError, match="--jobs"):
        args.jobs = 0
        args.func(args)


def test_cold_kernels_on_the_command_line_start_no_spare_kernel(tmp_path, monkeypatch):
    import argparse

    from rlfd_teach.grading import grader, register
    from rlfd_teach.grading.bwrap import SandboxUnavailable

    given = []

    def grade(*args, **options):
        given.append(options["warm"])
        raise SandboxUnavailable("stop here")

    monkeypatch.setattr(grader, "grade", grade)
    parser = argparse.ArgumentParser()
    register(parser.add_subparsers())
    common = ["grade", str(tmp_path), "--assignment", ASSIGNMENT, "--solutions", str(ROOT / "solutions"),
              "--out", str(tmp_path / "book.csv"), "--no-progress"]
    for extra in ([], ["--cold-kernels"]):
        args = parser.parse_args(common + extra)
        assert args.func(args) == 2
    assert given == [True, False]


def test_class_progress_counts_each_tasks_full_marks_from_a_gradebook(tmp_path, capsys):
    from rlfd_teach.cli import main

    tasks = load_assignment(SOLUTION).tasks
    first, second = tasks[0], tasks[1]
    book = tmp_path / "book.csv"
    names = [graded.task.name for graded in tasks]
    with open(book, "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["student", "status", *names, "total", "detail"])
        writer.writerow(["ann", "graded", *[graded.points for graded in tasks], 0, ""])
        writer.writerow(["ben", "graded", 0, *[graded.points for graded in tasks[1:]], 0, ""])
        writer.writerow(["cem", "timeout", *[""] * len(tasks), 0, "ran out of time"])
    argv = ["class-progress", str(book), "--assignment", ASSIGNMENT, "--solutions", str(ROOT / "solutions")]
    assert main(argv) == 0
    lines = {line.split()[0]: line for line in capsys.readouterr().out.splitlines()[2:]}
    assert " 1/3 " in lines[first.task.name] and f"mean {first.points / 3:.2f} of {first.points:g}" in \
        lines[first.task.name]
    assert " 2/3 " in lines[second.task.name]
    assert main(["class-progress", str(tmp_path / "none.csv"), "--assignment", ASSIGNMENT]) == 2
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.parametrize("source, found", [
    ("gaussian_similarity = check.gaussian_similarity.reference", ["`reference`"]),
    ("from rlfd_teach.checks import get_task\nf = get_task('demo_potential')", ["`get_task`"]),
    ("from rlfd_teach.priors import DemoPotential", ["`import rlfd_teach.priors`"]),
    ("import inspect\nprint(inspect.getsource(check))", ["`getsource`"]),
    ("display({'application/vnd.rlfd-teach.outcomes+json': {}}, raw=True)", ["the text"]),
    ("%time x = 1\nfrom rlfd_teach.priors import DemoPotential", ["`import rlfd_teach.priors`"]),  # issue 25
    ("%time f = check.gaussian_similarity.reference", ["`reference`"]),  # the code a magic carries
    ("%%time\nf = check.gaussian_similarity.reference", ["`reference`"]),
    ("def gaussian_similarity(s, s_d, sigma:\n    return 1", ["not Python"]),  # unreadable: never cleared
    ("import gc\nkey = [o for o in gc.get_objects() if isinstance(o, bytes)]", ["`get_objects`"]),
    ("def gaussian_similarity(s, s_d, sigma):\n    reference = 1\n    return np.exp(-np.sum((s - s_d) ** 2) / sigma)",
     []),
    ("def shaping_reward(potential, next_potential, gamma, next_is_terminal):\n    return 0.0", []),
    ("%matplotlib inline\n!pip list\nx = 1", []),
])
def test_answers_that_reach_for_the_reference_are_found_by_reading_them(source, found):
    from rlfd_teach.grading import cell_reader, copying

    tasks = [graded.task for graded in load_assignment(SOLUTION).tasks]
    names, modules = copying.reference_names(tasks)
    assert "rlfd_teach.priors" in modules and "shaping_reward" not in names  # the student's own name is innocent
    (position, reached), = cell_reader.read_cells({"rules": copying.rules(tasks), "cells": [[3, source]]}) or \
        [(3, [])]
    assert position == 3 and [any(word in item for item in reached) for word in found] == [True] * len(found)
    assert bool(reached) == bool(found), reached


def test_the_reader_s_own_process_transforms_magics_as_ipython_does_without_loading_ipython_s_shell():
    """The reader loads IPython's transform without IPython's package initialisation (half its start-up)."""
    import asyncio
    import subprocess
    import sys

    from rlfd_teach.grading import cell_reader, copying

    tasks = [graded.task for graded in load_assignment(SOLUTION).tasks]
    cells = [{"cell_type": "code", "source": source} for source in (
        "%time f = check.gaussian_similarity.reference", "%%time\nx = 1\nfrom rlfd_teach.priors import DemoPotential",
        "%matplotlib inline\n!pip list\nx = 1")]
    found = asyncio.run(copying.reaching_cells(cells, set(), tasks))
    assert [(position, reached) for position, _, reached in found] == [(1, ["`reference`"]),
                                                                       (2, ["`import rlfd_teach.priors`"])]
    probe = (f"import runpy, sys; sys.argv = [{cell_reader.__file__!r}]; sys.stdin = open('/dev/null')\n"
             "try:\n    runpy.run_path(sys.argv[0], run_name='__main__')\nexcept Exception:\n    pass\n"
             "from IPython.core.inputtransformer2 import TransformerManager\n"
             "print('IPython.core.interactiveshell' in sys.modules)")
    done = subprocess.run([sys.executable, "-I", "-c", probe], capture_output=True, text=True, timeout=60)
    assert done.stdout.split()[-1] == "False", done.stderr


def test_the_copying_check_reads_cells_in_a_bounded_subprocess(monkeypatch):
    """A cell built to exhaust the parser (issue 25: 4 MB cost the grader 2.1 GB) costs a subprocess its bound."""
    import asyncio
    import resource

    from rlfd_teach.grading import copying

    tasks = [graded.task for graded in load_assignment(SOLUTION).tasks]
    monkeypatch.setattr(copying, "SECONDS", 2.0)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    cells = [new_code_cell("x = 1"), new_code_cell("x = (" + "1+" * 2_000_000 + "1)")]
    flagged = asyncio.run(copying.reaching_cells(cells, set(), tasks))
    assert flagged == [(0, "", ["code that could not be read within 1024 MB and 2 s"])]
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 200_000  # kB: not parsed here
    given = {"from rlfd_teach.priors import DemoPotential"}  # the exercise's own cells are not the student's
    assert asyncio.run(copying.reaching_cells([new_code_cell(next(iter(given)))], given, tasks)) == []


def test_the_start_up_clean_up_never_acts_through_a_link(tmp_path):
    """Issue 25: a planted /tmp/rlfd-grade-* link made the root grader chmod the temporary folder to 0700."""
    import stat

    from rlfd_teach.grading.kernel import FOLDER_PREFIX, remove_leftovers, remove_tree

    tmp_path.chmod(0o1777)
    victim = tmp_path / "victim"
    victim.mkdir()
    victim.chmod(0o755)
    (victim / "keep.txt").write_text("the instructor's")
    link = tmp_path / f"{FOLDER_PREFIX}999999999-planted"  # a dead grader's pid, as a link
    link.symlink_to(victim)
    stale = tmp_path / f"{FOLDER_PREFIX}999999999-left"  # a dead grader's real folder, made unwritable inside
    (stale / "locked").mkdir(parents=True)
    (stale / "locked" / "file").write_text("x")
    (stale / "locked").chmod(0)
    assert [path for path in remove_leftovers(tmp_path) if path.parent == tmp_path] == [stale]
    assert not stale.exists()
    remove_tree(link)
    assert link.is_symlink() and (victim / "keep.txt").read_text() == "the instructor's"
    assert stat.S_IMODE(victim.stat().st_mode) == 0o755 and stat.S_IMODE(tmp_path.stat().st_mode) == 0o1777


def test_the_terminal_summary_and_the_files_carry_no_escape_sequence_from_a_submission(tmp_path, capsys):
    """Issue 25: a zip member's name printed in the summary could erase lines and print a fake summary."""
    from rlfd_teach.cli import main

    fake = "\x1b[2K\x1b[1Agraded 1 submission(s): mallory 7/7\u202e"
    (tmp_path / "class").mkdir()
    with zipfile.ZipFile(tmp_path / "class" / "mallory.zip", "w") as archive:
        archive.writestr(f"{ASSIGNMENT}.ipynb", b"")
        archive.writestr(f"{fake}.txt", b"ignored, and printed as such")
        archive.writestr(f"{fake}.ipynb", b"a second notebook: flagged, and named in the detail")
    argv = ["grade", str(tmp_path / "class"), "--assignment", str(SOLUTION), "--out", str(tmp_path / "book.csv"),
            "--feedback", str(tmp_path / "fb"), "--no-progress"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "ignored 1 file(s)" in out and "mallory.zip:?[2K?[1Agraded" in out
    written = [out, (tmp_path / "book.csv").read_text(), *(p.read_text() for p in (tmp_path / "fb").iterdir())]
    assert not [text for text in written if "\x1b" in text or "\u202e" in text]


def test_kernel_cgroups_are_found_where_delegated_and_their_absence_is_said_out_loud(tmp_path, monkeypatch):
    from rlfd_teach.grading import cgroup
    from rlfd_teach.grading.isolation import describe_isolation

    (tmp_path / "unified" / "grader").mkdir(parents=True)
    (tmp_path / "unified" / "grader" / "cgroup.subtree_control").write_text("cpu memory pids\n")
    for name in ("memory", "pids"):
        (tmp_path / name / "grader").mkdir(parents=True)
    v2 = [(str(tmp_path / "unified"), "cgroup2", {"rw"})]
    v1 = [(str(tmp_path / name), "cgroup", {"rw", name}) for name in ("memory", "pids")]
    own = {"": "/grader", "memory": "/grader", "pids": "/grader"}
    assert cgroup._v2(v2, own).folders == (("unified", str(tmp_path / "unified" / "grader")),)
    assert dict(cgroup._v1(v1, own).folders) == {name: str(tmp_path / name / "grader") for name in ("memory", "pids")}
    (tmp_path / "unified" / "grader" / "cgroup.subtree_control").write_text("cpu\n")  # not delegated
    assert cgroup._v2(v2, own) is None and cgroup._v1(v1[:1], own) is None  # no pids hierarchy either
    monkeypatch.setattr(cgroup, "_mounts", lambda: v2)
    monkeypatch.setattr(cgroup, "_own_cgroups", lambda: own)
    cgroup.controllers.cache_clear()
    try:
        assert not cgroup.controllers().available
        assert "NO CGROUP (the grader may not make cgroups" in describe_isolation(True)
        assert "per process, not per submission" in describe_isolation(False)
    finally:
        cgroup.controllers.cache_clear()
