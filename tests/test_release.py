"""``rlfd-teach release``: exercises generated from solutions, nbgrader-compatible, deterministic, in sync."""

import argparse
import copy
import json
import re
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

from rlfd_teach import nbgrader_cells as nbgrader
from rlfd_teach import release

ROOT = Path(__file__).resolve().parents[1]
SOLUTIONS, EXERCISES = ROOT / "solutions", ROOT / "exercises"


def answer(grade_id):
    return {"nbgrader": {"grade": False, "grade_id": grade_id, "locked": False, "schema_version": 3,
                         "solution": True, "task": False}}


def check_cell(grade_id, points=1):
    return {"nbgrader": {"grade": True, "grade_id": grade_id, "locked": True, "points": points,
                         "schema_version": 3, "solution": False, "task": False}}


def solution_notebook():
    function = new_code_cell("def f(x):\n    \"\"\"Doc.\"\"\"\n    ### BEGIN SOLUTION\n    secret = 2 * x\n"
                             "    return secret\n    ### END SOLUTION", metadata=answer("f"))
    function.outputs = [new_output("stream", name="stdout", text="hi\n")]
    function.execution_count = 1
    function.metadata["execution"] = {"iopub.status.busy": "2024-01-01T00:00:00"}
    tests = new_code_cell("check.f(f)\n### BEGIN HIDDEN TESTS\nassert f(3) == 6\n### END HIDDEN TESTS",
                          metadata=check_cell("check_f", 2))
    prose = new_markdown_cell("Why?\n\n### BEGIN SOLUTION\nBecause.\n### END SOLUTION", metadata=answer("why"))
    whole = new_code_cell("y = 42", metadata=answer("whole"))
    notebook = new_notebook(cells=[new_markdown_cell("# Title"), function, tests, prose, whole],
                            metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                     "language": "python"},
                                      "widgets": {"application/vnd.jupyter.widget-state+json": {}}})
    for number, cell in enumerate(notebook.cells):
        cell.id = f"cell-{number}"
    return notebook


def test_release_replaces_answers_hides_tests_and_clears_outputs():
    released = release.release_notebook(solution_notebook())
    _, function, tests, prose, whole = released.cells
    assert function.source == 'def f(x):\n    """Doc."""\n    # YOUR CODE HERE\n    raise NotImplementedError()'
    assert tests.source == "check.f(f)"
    assert prose.source == "Why?\n\nYOUR ANSWER HERE"
    assert whole.source == "# YOUR CODE HERE\nraise NotImplementedError()"
    assert function.outputs == [] and function.execution_count is None and "execution" not in function.metadata
    assert "widgets" not in released.metadata
    stamped = function.metadata["nbgrader"]  # nbgrader can use the exercise as it is
    assert {k: v for k, v in stamped.items() if k not in ("cell_type", "checksum")} == answer("f")["nbgrader"]
    assert stamped["cell_type"] == "code" and stamped["checksum"] == nbgrader.checksum(function)
    assert "checksum" in tests.metadata["nbgrader"] and "nbgrader" not in released.cells[0].metadata
    assert tests.metadata["editable"] is False and tests.metadata["deletable"] is False
    text = release.render(released)
    assert "secret" not in text and "Because" not in text and "assert f(3)" not in text


def test_release_does_not_modify_its_input():
    notebook = solution_notebook()
    before = nbformat.writes(notebook)
    release.release_notebook(notebook)
    assert nbformat.writes(notebook) == before


@pytest.mark.parametrize("source, metadata, message", [
    ("### BEGIN SOLUTION\nx = 1", answer("a"), "never closed"),
    ("### BEGIN SOLUTION\n### BEGIN SOLUTION\n### END SOLUTION", answer("a"), "inside another"),
    ("x = 1\n### END SOLUTION", answer("a"), "without a"),
    ("### BEGIN SOLUTION\nx = 1\n### END SOLUTION", {}, "not solution: true"),
    ("### BEGIN HIDDEN TESTS\nx = 1\n### END HIDDEN TESTS", answer("a"), "not grade: true"),
    ("check.f(f)", {"nbgrader": {k: v for k, v in check_cell("t")["nbgrader"].items() if k != "points"}},
     "no points"),
])
def test_bad_markers_and_metadata_name_the_notebook_and_the_cell(source, metadata, message):
    notebook = new_notebook(cells=[new_markdown_cell("intro"), new_code_cell(source, metadata=metadata)])
    with pytest.raises(ValueError, match=message) as error:
        release.release_notebook(notebook, name="solutions/x.ipynb")
    assert "solutions/x.ipynb, cell 2" in str(error.value)


def test_grade_ids_must_be_unique():
    notebook = new_notebook(cells=[new_code_cell("x = 1", metadata=answer("same")),
                                   new_code_cell("y = 1", metadata=answer("same"))])
    with pytest.raises(ValueError, match="grade_id 'same'"):
        release.release_notebook(notebook)


def run_cli(*argv):
    parser = argparse.ArgumentParser()
    release.register(parser.add_subparsers())
    args = parser.parse_args(["release", *map(str, argv)])
    return args.func(args)


def test_release_is_deterministic_and_check_finds_stale_files(tmp_path, capsys):
    solutions, exercises = tmp_path / "solutions", tmp_path / "exercises"
    solutions.mkdir()
    nbformat.write(solution_notebook(), solutions / "01_x.ipynb")
    assert run_cli("--check", "--solutions", solutions, "--exercises", exercises) == 1
    assert "exercises/01_x.ipynb is missing" in capsys.readouterr().out

    assert run_cli("--solutions", solutions, "--exercises", exercises) == 0
    first = (exercises / "01_x.ipynb").read_bytes()
    assert release.release(solutions, exercises) == []  # nothing changed, nothing written
    (exercises / "01_x.ipynb").unlink()
    release.release(solutions, exercises)
    assert (exercises / "01_x.ipynb").read_bytes() == first  # byte-identical rerun
    assert run_cli("--check", "--solutions", solutions, "--exercises", exercises) == 0

    (exercises / "01_x.ipynb").write_bytes(first.replace(b"# YOUR CODE HERE", b"# my edit"))
    (exercises / "99_orphan.ipynb").write_bytes(first)
    capsys.readouterr()
    assert run_cli("--check", "--solutions", solutions, "--exercises", exercises) == 1
    out = capsys.readouterr().out
    assert "01_x.ipynb is out of date" in out and "99_orphan.ipynb has no source" in out
    release.release(solutions, exercises)
    assert not (exercises / "99_orphan.ipynb").exists() and release.stale(solutions, exercises) == []


def test_the_course_exercises_are_in_sync_with_their_solutions(capsys):
    assert run_cli("--check", "--solutions", SOLUTIONS, "--exercises", EXERCISES) == 0, capsys.readouterr().out


@pytest.mark.parametrize("solution", sorted(SOLUTIONS.glob("*.ipynb")), ids=lambda p: p.name)
def test_solution_cells_carry_complete_nbgrader_metadata(solution):
    notebook = nbformat.read(solution, as_version=4)
    graded = [cell for cell in notebook.cells if nbgrader.metadata(cell)]
    assert any(nbgrader.is_answer_cell(cell) for cell in graded) and any(nbgrader.is_test_cell(c) for c in graded)
    for cell in graded:
        info = nbgrader.metadata(cell)
        assert {"grade", "grade_id", "locked", "schema_version", "solution"} <= set(info)
        assert info["schema_version"] == nbgrader.SCHEMA_VERSION
        if nbgrader.is_test_cell(cell):
            assert info["points"] > 0 and info["locked"]
            # nbgrader gives no credit to a test cell that writes to stderr: a passing check must not
            assert not [o for o in cell.outputs if o.output_type == "stream" and o.name == "stderr"]
            assert not [o for o in cell.outputs if o.output_type == "error"]


def run_as_a_student_who_wrote_nothing(exercise: Path) -> list[nbformat.NotebookNode]:
    """Execute ``exercise`` untouched: every cell in order up to the first error, then its answer and check cells.

    Returns the code cells that ran, with their outputs (every code cell when none fails).  The cells after the
    first error that are neither answers nor checks are the solution's own cells (``rlfd-teach release --check``
    and nbgrader's generate_assignment say so), which nbval runs in the solution; untouched, they would only
    stop again at a stub, and some of them (training a demonstrator) take half a minute.
    """
    notebook = nbformat.read(exercise, as_version=4)
    client = NotebookClient(notebook, timeout=120, kernel_name="python3", allow_errors=True, record_timing=False,
                            resources={"metadata": {"path": str(exercise.parent)}})
    ran = []
    with client.setup_kernel():
        for index, cell in enumerate(notebook.cells):
            stopped = any(output.output_type == "error" for done in ran for output in done.outputs)
            graded = nbgrader.is_answer_cell(cell) or nbgrader.is_test_cell(cell)
            if cell.cell_type == "code" and (graded or not stopped):
                client.execute_cell(cell, index)
                ran.append(cell)
    return ran


@pytest.mark.parametrize("exercise", sorted(EXERCISES.glob("*.ipynb")), ids=lambda p: p.name)
def test_an_exercise_stops_at_a_stubs_not_implemented_error_and_every_check_says_so(exercise):
    ran = run_as_a_student_who_wrote_nothing(exercise)
    errors = [output for cell in ran for output in cell.outputs if output.output_type == "error"]
    assert {error.ename for error in errors} <= {"NotImplementedError"}, [(e.ename, e.evalue) for e in errors]
    checks = [cell for cell in ran if nbgrader.is_test_cell(cell)]
    expected = [cell for cell in nbformat.read(exercise, as_version=4).cells if nbgrader.is_test_cell(cell)]
    assert len(checks) == len(expected) > 0, "every check cell runs"
    for cell in checks:  # each check says so plainly, and fails under nbgrader (stderr)
        text = json.dumps([output for output in cell.outputs])
        assert "not implemented yet" in text
        assert any(o.output_type == "stream" and o.name == "stderr" for o in cell.outputs)


# -- nbgrader itself ------------------------------------------------------------------------------------

NBGRADER_CONFIG = ROOT / "docs" / "nbgrader" / "nbgrader_config.py"


def nbgrader_course(root: Path, solutions: dict) -> "NbGraderAPI":  # noqa: F821
    """An nbgrader course in ``root`` with the example configuration and ``solutions`` (name -> notebook)."""
    from nbgrader.apps import NbGraderAPI
    from traitlets.config.loader import PyFileConfigLoader

    for name, notebook in solutions.items():
        (root / "source" / name).mkdir(parents=True)
        nbformat.write(notebook, root / "source" / name / f"{name}.ipynb")
    config = PyFileConfigLoader(NBGRADER_CONFIG.name, path=str(NBGRADER_CONFIG.parent)).load_config()
    config.CourseDirectory.root = str(root)
    return NbGraderAPI(config=config)


def without_jupytext(text: str) -> dict:
    """The notebook without its Jupytext pairing and its cells' ``prose`` templates (our release drops both)."""
    notebook = json.loads(text)
    notebook["metadata"].pop("jupytext", None)
    for cell in notebook["cells"]:
        cell["metadata"].pop("prose", None)
    return notebook


def test_exercises_are_byte_identical_to_nbgraders_generate_assignment(tmp_path):
    solutions = {path.stem: nbformat.read(path, as_version=4) for path in sorted(SOLUTIONS.glob("*.ipynb"))}
    api = nbgrader_course(tmp_path, solutions)
    for name in solutions:
        result = api.generate_assignment(name, force=True, create=True)
        assert result["success"], result.get("error")
        theirs = (tmp_path / "release" / name / f"{name}.ipynb").read_text(encoding="utf-8")
        ours = (EXERCISES / f"{name}.ipynb").read_text(encoding="utf-8")
        if "jupytext" in solutions[name].metadata:  # a paired source: nbgrader keeps the pairing, we drop it
            assert without_jupytext(ours) == without_jupytext(theirs), name
        else:
            assert ours == theirs, name


def test_release_stamps_nbgraders_checksums():
    from nbgrader.utils import compute_checksum

    for exercise in sorted(EXERCISES.glob("*.ipynb")):
        for cell in nbformat.read(exercise, as_version=4).cells:
            info = nbgrader.metadata(cell)
            if info.get("grade") or info.get("solution") or info.get("locked"):
                assert info["cell_type"] == cell.cell_type and info["checksum"] == compute_checksum(cell), exercise


def filled_exercise(solution: nbformat.NotebookNode, answers: dict | None = None):
    from rlfd_teach.grading.bench import synthetic_submission

    return synthetic_submission(solution, answers or {})


def test_nbgrader_validate_passes_our_exercise_and_catches_an_edited_test_cell(tmp_path):
    from nbgrader.validator import Validator
    from traitlets.config.loader import PyFileConfigLoader

    solution = nbformat.read(SOLUTIONS / "04_demo_potential.ipynb", as_version=4)
    honest = filled_exercise(solution)
    edited = copy.deepcopy(honest)
    test_cell = next(cell for cell in edited.cells if nbgrader.is_test_cell(cell))
    test_cell.source = "pass  # the check is gone"
    nbformat.write(honest, tmp_path / "honest.ipynb")
    nbformat.write(edited, tmp_path / "edited.ipynb")
    config = PyFileConfigLoader(NBGRADER_CONFIG.name, path=str(NBGRADER_CONFIG.parent)).load_config()
    validator = Validator(config=config)
    assert validator.validate(str(tmp_path / "honest.ipynb")) == {}
    changed = validator.validate(str(tmp_path / "edited.ipynb"))
    assert [cell["source"] for cell in changed["changed"]] == ["pass  # the check is gone"]


def with_points_in_test_cells(solution: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The solution with each test cell ``check.x(f)`` written ``check.x(f, points=P)`` (nbgrader's partial credit).

    Its hidden tests go: nbgrader scores a cell by its value, its last line, which would be a hidden check's.
    """
    partial = copy.deepcopy(solution)
    for cell in partial.cells:
        if nbgrader.is_test_cell(cell):
            points = nbgrader.metadata(cell)["points"]
            source = nbgrader.replace_regions(cell.source, nbgrader.BEGIN_HIDDEN_TESTS, nbgrader.END_HIDDEN_TESTS,
                                              lambda _: [])
            cell.source = re.sub(r"^(check\.\w+\(\w+)\)$", rf"\1, points={points})", source, flags=re.MULTILINE)
            assert f"points={points}" in cell.source, cell.source
    return partial


def test_nbgrader_gives_the_same_partial_credit_as_our_grader(tmp_path):
    from nbgrader.api import Gradebook

    from rlfd_teach.grading.bench import MISTAKES
    from rlfd_teach.grading.grader import grade
    from rlfd_teach.grading.runner import Limits

    solution = with_points_in_test_cells(nbformat.read(SOLUTIONS / "04_demo_potential.ipynb", as_version=4))
    api = nbgrader_course(tmp_path, {"04_demo_potential": solution})
    assert api.generate_assignment("04_demo_potential", force=True, create=True)["success"]
    carol = filled_exercise(solution, MISTAKES["sigma_as_std"])  # one of gaussian_similarity's checks fails
    submitted = tmp_path / "submitted" / "carol" / "04_demo_potential"
    submitted.mkdir(parents=True)
    nbformat.write(carol, submitted / "04_demo_potential.ipynb")
    (submitted / "timestamp.txt").write_text("2026-12-17 05:00:00.000000 UTC")
    result = api.autograde("04_demo_potential", "carol", force=True, create=True)
    assert result["success"], result.get("log")
    ours = grade([submitted / "04_demo_potential.ipynb"], SOLUTIONS / "04_demo_potential.ipynb",
                 out=tmp_path / "ours.csv", feedback=None, progress=False, limits=Limits(cell_timeout=60))
    total = sum(sum(points) for points in ours.points.values())
    assert ours.statuses == {"graded": 1} and 0 < total < 7, str(ours)
    with Gradebook(f"sqlite:///{tmp_path / 'gradebook.db'}") as gradebook:
        score = gradebook.find_submission("04_demo_potential", "carol").score
        autograded = (tmp_path / "autograded" / "carol" / "04_demo_potential" / "04_demo_potential.ipynb")
    assert score == pytest.approx(total), autograded.read_text()[-3000:]  # partial credit, not all or nothing
