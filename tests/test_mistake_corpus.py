"""The checks against a corpus of real mistakes (tests/mistakes/<task>/).

Each folder holds plain Python files, written the way a student writes the task's function (from scratch,
not as a variant of the reference): ``mistake_*.py`` files, each a wrong answer, and ``correct_*.py`` files,
each a right answer written differently from the reference.  A file's docstring says what it does and, on
lines ``Hint: <text>``, what the diagnosis must say.  As in the notebook, where a task says "use your
``entropy``", the functions of the exercise's earlier tasks are defined before a file runs (:data:`EARLIER`,
taken from their own first correct answer); a file may define its own instead.

Every file is submitted through the same path as ``check.<task>(function)`` in a notebook (the inputs go
through the JSON wire, the function is called on fresh copies, the outcomes are compared with the reference):

- a mistake is rejected (some check fails), and every ``Hint:`` text appears in the diagnosis of a failed check;
- a check's fallback advice (said when no known mistake or symptom matches) is said of a mistake only when the
  file lists it among its hints, i.e. it was reviewed as true for that answer;
- a correct answer passes every check;
- every registered task has at least three mistakes and one correct answer.
"""

import ast
import runpy
from pathlib import Path

import pytest

from rlfd_teach import checks as check

CORPUS = Path(__file__).parent / "mistakes"
MIN_MISTAKES = 3
#: Task → the earlier tasks whose functions the exercise tells the student to use in it.
EARLIER = {"tile_indices": ("asymmetric_offsets",), "demo_potential": ("gaussian_similarity",),
           "information_gain": ("entropy",), "gain_ratio": ("entropy", "information_gain"),
           "best_threshold": ("entropy",), "pruning_errors": ("pessimistic_error",),
           "mario_initial_q": ("mario_state_vector",)}


def _earlier_functions(task_name: str) -> dict:
    """The student's correct functions of the tasks before ``task_name``, as a notebook has defined them."""
    functions = {}
    for name in EARLIER.get(task_name, ()):
        correct = sorted((CORPUS / name).glob("correct_*.py"))[0]
        functions[name] = runpy.run_path(str(correct), init_globals=_earlier_functions(name))[name]
    return functions


def _submissions(prefix: str) -> list[Path]:
    return sorted(CORPUS.glob(f"*/{prefix}_*.py"))


def _docstring(path: Path) -> str:
    text = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8")))
    assert text, f"{path.relative_to(CORPUS)} has no docstring saying what it does"
    return text


def _hints(path: Path) -> list[str]:
    return [line.removeprefix("Hint:").strip() for line in _docstring(path).splitlines() if line.startswith("Hint:")]


def _submit(path: Path):
    task = check.get_task(path.parent.name)
    namespace = runpy.run_path(str(path), init_globals=_earlier_functions(task.name), run_name=f"corpus_{path.stem}")
    assert task.function_name in namespace, f"{path.name} defines no function {task.function_name!r}"
    return task, task.run(namespace[task.function_name])


def _id(path: Path) -> str:
    return f"{path.parent.name}/{path.stem}"


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # a mistake's log 0 or 0/0 warns, as in the notebook
@pytest.mark.parametrize("path", _submissions("mistake"), ids=_id)
def test_a_mistake_is_rejected_with_a_hint_that_is_true_for_it(path):
    hints = _hints(path)
    assert hints, f"{_id(path)}: the docstring names no `Hint:` the diagnosis must give"
    task, report = _submit(path)
    assert report.status == "failed", report.text()
    failed = [(task.checks[i], result) for i, result in enumerate(report.checks) if not result.passed]
    explanations = [result.diagnosis.explanation for _, result in failed if result.diagnosis]
    for hint in hints:
        assert any(hint in explanation for explanation in explanations), (
            f"{_id(path)}: no diagnosis says {hint!r}\n{report.text()}")
    for checked, result in failed:
        advice = checked.hint
        if advice and result.diagnosis and result.diagnosis.explanation.endswith(f"; {advice}"):
            assert any(hint in advice for hint in hints), (
                f"{_id(path)}: check {checked.name!r} gives its fallback advice {advice!r}, which the file does not "
                f"list as true for it\n{report.text()}")


@pytest.mark.parametrize("path", _submissions("correct"), ids=_id)
def test_a_correct_answer_written_differently_passes(path):
    _docstring(path)
    _, report = _submit(path)
    assert report.passed, report.text()


@pytest.mark.parametrize("name", sorted(check.all_tasks()))
def test_every_task_has_three_mistakes_and_a_correct_answer(name):
    folder = CORPUS / name
    mistakes, correct = sorted(folder.glob("mistake_*.py")), sorted(folder.glob("correct_*.py"))
    assert len(mistakes) >= MIN_MISTAKES, f"{name}: {len(mistakes)} mistakes in the corpus, at least {MIN_MISTAKES} due"
    assert correct, f"{name}: no correct answer written differently from the reference"


def test_every_corpus_folder_is_a_task():
    folders = {path.name for path in CORPUS.iterdir() if path.is_dir() and not path.name.startswith("_")}
    assert folders <= set(check.all_tasks()), sorted(folders - set(check.all_tasks()))
    stray = [p.name for p in CORPUS.glob("*/*.py") if not p.name.startswith(("mistake_", "correct_"))]
    assert not stray, stray
