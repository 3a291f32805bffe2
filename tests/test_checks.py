"""The exercise-check framework: comparisons, the JSON wire, diagnoses, and every registered task.

The generic tests at the bottom run over every task in the registry, so a task
another stage adds is covered as soon as it exists: its reference must agree
with its own inputs' types, and each "likely mistake" must both be detectable
(differ from the reference on its check's inputs) and produce its hint.
"""

import copy
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.distance import cdist
from scipy.stats import multivariate_normal

from rlfd_teach import checks as check
from rlfd_teach.checks import Check, Task, Tolerance
from rlfd_teach.checks.compare import WRONG_VALUE, format_pair, format_value
from rlfd_teach.checks.wire import Unreadable, WireError, call_cases, decode, encode, read_outcomes
from rlfd_teach.priors import DemoPotential


@pytest.fixture(autouse=True)
def progress_file(tmp_path, monkeypatch):
    """``check.<task>(...)`` records its result: keep it out of the user's data folder."""
    path = tmp_path / "progress.json"
    monkeypatch.setenv("RLFD_TEACH_PROGRESS", str(path))
    return path


def correct_similarity(s, s_d, sigma):
    return float(np.exp(-np.sum((s - s_d) ** 2) / (2 * sigma)))


def correct_potential(s, a, demo_states, demo_actions, sigma):
    return max((correct_similarity(s, d, sigma) for d in demo_states[demo_actions == a]), default=0.0)


def correct_shaping(potential, next_potential, gamma, next_is_terminal):
    return (0.0 if next_is_terminal else gamma * next_potential) - potential


# -- comparisons and formatting ------------------------------------------------------------------------

def test_tolerance_says_what_is_wrong():
    tolerance = Tolerance()
    assert tolerance.problem(0.5, 0.5 + 1e-12) is None
    assert tolerance.problem(0.5, 0.6) == WRONG_VALUE
    assert "None" in tolerance.problem(0.5, None) and "`return`" in tolerance.problem(0.5, None)
    assert "shape (1,)" in tolerance.problem(0.5, np.array([0.5]))
    assert "a str" in tolerance.problem(0.5, "0.5")
    assert "NaN" in tolerance.problem(0.5, float("nan"))
    assert tolerance.problem([1.0, 2.0], [1.0, 2.0]) is None


def test_values_are_shown_with_enough_digits_to_differ():
    assert format_pair(0.36787944, 0.3678) == ("0.3679", "0.3678")
    assert format_pair(0.367879, 0.367871) == ("0.36788", "0.36787")
    assert format_value(np.array([0, 1, 1])) == "[0, 1, 1]"
    assert format_value(np.arange(20)).count("...") == 1


# -- the wire: what travels between a submission's kernel and the grader -------------------------------

@pytest.mark.parametrize("value", [None, True, 3, -2.5, "text", [1, 2.5], (1, "a"),
                                   np.array([[0.1, float("nan")], [float("inf"), -1.0]]), np.arange(4),
                                   np.array([True, False]), np.float64(0.25), np.int64(7)])
def test_encode_then_decode_keeps_numbers_and_arrays(value):
    encoded = encode(value)
    decoded = decode(json.loads(json.dumps(encoded, allow_nan=False)))  # JSON-safe: NaN is encoded
    np.testing.assert_equal(np.asarray(decoded, dtype=object if isinstance(value, (str, tuple)) else None),
                            np.asarray(value, dtype=object if isinstance(value, (str, tuple)) else None))
    if isinstance(value, np.ndarray):
        assert decoded.dtype.kind == value.dtype.kind and decoded.shape == value.shape


def test_objects_travel_as_their_repr_and_never_as_code():
    class Sneaky:
        def __repr__(self):
            return "<sneaky>"

    decoded = decode(encode(Sneaky()))
    assert isinstance(decoded, Unreadable) and repr(decoded) == "<sneaky>"


@pytest.mark.parametrize("data", [{"__ndarray__": [1, 2, 3], "dtype": "float64", "shape": [2]},
                                  {"__ndarray__": [1], "dtype": "object", "shape": [1]},
                                  {"__ndarray__": ["x"], "dtype": "float64", "shape": [1]},
                                  {"__float__": "1e999999"}, {"py/object": "os.system"}, {"a": 1},
                                  json.loads("[" * 50 + "]" * 50)])
def test_malformed_data_from_a_kernel_is_rejected(data):
    with pytest.raises(WireError):
        decode(data)


def test_malformed_outcomes_are_a_wire_error():
    with pytest.raises(WireError):
        read_outcomes({"defined": True, "callable": True, "outcomes": [{"nonsense": 1}]}, 1)
    with pytest.raises(WireError):
        read_outcomes({"defined": True, "callable": True, "outcomes": []}, 2)


def test_each_call_gets_fresh_inputs():
    def scribbles(s, s_d, sigma):
        s[:] = 99.0
        return 0.0

    cases = [encode((np.zeros(2), np.zeros(2), 0.5))] * 2
    call_cases(scribbles, cases)
    assert decode(cases[0])[0].tolist() == [0.0, 0.0]


def test_the_wire_says_which_arguments_a_function_wrote_into():
    def scales_in_place(x, factor):
        x *= factor
        return x

    response = json.loads(json.dumps(call_cases(scales_in_place, [encode((np.ones(2), 3.0))])))
    assert response["outcomes"][0]["changed"] == [0]
    (outcome,) = read_outcomes(response, 1)
    assert outcome.arguments == (0,) and outcome.returned.tolist() == [3.0, 3.0]
    clean = call_cases(lambda x, factor: x * factor, [encode((np.ones(2), 3.0))])
    assert "changed" not in clean["outcomes"][0]  # a clean function's reply is what it always was
    for bad in ([], ["0"], [True], [99]):
        with pytest.raises(WireError):
            read_outcomes({"defined": True, "callable": True, "outcomes": [{"returned": 1.0, "changed": bad}]}, 1)


def test_writing_into_an_argument_fails_unless_the_exercise_allows_it():
    def reference(x, factor):
        return np.asarray(x) * factor

    def scales_in_place(x, factor):
        x *= factor
        return x

    checks = (Check("scales", lambda rng: [(np.ones(3), 2.0)]),)
    strict = Task("strict", reference=reference, parameters=("x", "factor"), checks=checks)
    report = strict.run(scales_in_place)
    assert not report.passed
    assert "changed the contents of its argument `x`" in report.checks[0].diagnosis.explanation
    assert report.checks[0].diagnosis.received == "[2, 2, 2]"  # what it returned, which is right
    allowed = Task("allowed", reference=reference, parameters=("x", "factor"), checks=checks, may_change=("x",))
    assert allowed.run(scales_in_place).passed


# -- diagnoses ---------------------------------------------------------------------------------------------

def test_a_correct_function_passes_every_check():
    for name, function in (("gaussian_similarity", correct_similarity), ("demo_potential", correct_potential),
                           ("shaping_reward", correct_shaping)):
        report = check.get_task(name).run(function)
        assert report.passed and report.fraction == 1.0, report.text()


def test_sigma_as_standard_deviation_gets_the_papers_hint():
    report = check.gaussian_similarity.run(lambda s, s_d, sigma: correct_similarity(s, s_d, sigma**2))
    variance_check = next(c for c in report.checks if "variance" in c.name)
    explanation = variance_check.diagnosis.explanation
    # distance 1 with σ = 0.2: the paper's g is exp(−1/(2·0.2)) = 0.08208, the mistake gives exp(−12.5) = 3.727e-06
    assert "at distance 1 with σ = 0.2 is 3.727e-06 but should be 0.08208" in explanation
    assert "σ the variance, not the standard deviation" in explanation
    assert 0 < report.fraction < 1  # identical states still pass: partial credit


def test_an_unsquared_norm_fails_the_variance_check_with_its_own_hint():
    report = check.gaussian_similarity.run(lambda s, s_d, sigma: float(np.exp(-np.linalg.norm(s - s_d) / (2 * sigma))))
    variance_check = next(c for c in report.checks if "variance" in c.name)
    assert not variance_check.passed, "at distance 1 only, ‖s − sᵈ‖ = ‖s − sᵈ‖²: the check must try other distances"
    assert "the exponent holds the *squared* distance" in variance_check.diagnosis.explanation
    assert "standard deviation" not in variance_check.diagnosis.explanation


def test_a_sum_instead_of_the_max_is_reported_as_such_and_only_as_such():
    def summed(s, a, demo_states, demo_actions, sigma):
        return sum(correct_similarity(s, d, sigma) for d in demo_states[demo_actions == a])

    report = check.demo_potential.run(summed)
    failed = [c for c in report.checks if not c.passed]
    assert next(c for c in report.checks if c.name == "only samples with the same action count").passed
    assert failed and all("the max over the same-action samples, not their sum" in c.diagnosis.explanation
                          for c in failed), report.text()


def test_forgetting_minus_q_gets_its_own_hint_never_the_other_entries_one():
    def forgets(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
        q = np.array(q, dtype=float)
        target = reward + (0.0 if next_is_terminal else gamma * q[next_state].max())
        q[state, action] += alpha * target  # δ without − Q(s, a)
        return q

    report = check.q_learning_update.run(forgets)
    failed = [c for c in report.checks if not c.passed]
    assert failed and all("δ subtracts the current estimate" in c.diagnosis.explanation for c in failed), report.text()
    assert "entries other than Q(s, a) changed" not in report.text()


def test_changing_other_entries_is_said_only_when_it_happened():
    def also_clears_the_next_row(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
        q = check.q_learning_update.reference(q, state, action, reward, next_state, next_is_terminal, alpha, gamma)
        q[next_state] = 0.0
        return q

    first = check.q_learning_update.run(also_clears_the_next_row).checks[0]
    assert "entries other than Q(s, a) changed" in first.diagnosis.explanation


def test_ignoring_the_action_is_diagnosed():
    report = check.demo_potential.run(
        lambda s, a, states, actions, sigma: correct_potential(s, a, states, np.full(len(actions), a), sigma))
    same_action = next(c for c in report.checks if c.name == "only samples with the same action count")
    assert not same_action.passed
    assert "only samples demonstrated with the same action" in same_action.diagnosis.explanation


def test_an_unhandled_empty_max_raises_with_the_flat_plains_hint():
    def no_default(s, a, demo_states, demo_actions, sigma):
        return max(correct_similarity(s, d, sigma) for d in demo_states[demo_actions == a])

    report = check.demo_potential.run(no_default)
    never = next(c for c in report.checks if "never demonstrated" in c.name)
    assert not never.passed and "raised ValueError" in never.diagnosis.explanation
    assert "flat plains" in never.diagnosis.explanation
    assert report.fraction == pytest.approx(4 / 5)


def test_not_implemented_yet_is_said_plainly():
    def stub(s, s_d, sigma):
        raise NotImplementedError()

    report = check.gaussian_similarity.run(stub)
    assert report.status == "not implemented" and report.fraction == 0
    assert "not implemented yet" in report.summary()


def test_a_wrong_signature_names_both_signatures():
    report = check.gaussian_similarity.run(lambda s, sigma: 1.0)
    assert report.fraction == 0
    assert "(s, sigma)" in report.message and "gaussian_similarity(s, s_d, sigma)" in report.message


def test_a_missing_function_and_a_non_function():
    assert check.gaussian_similarity.prepare().evaluate(call_cases(None, [])).status == "missing"
    assert "not a function" in check.gaussian_similarity.prepare().evaluate(call_cases(3.0, [])).message


def test_the_grader_sees_the_same_diagnosis_as_the_student():
    """The outcomes survive a JSON round trip (the kernel → grader path) with an identical report."""
    def wrong(s, s_d, sigma):
        return correct_similarity(s, s_d, sigma / 2)

    prepared = check.gaussian_similarity.prepare()
    response = json.loads(json.dumps(call_cases(wrong, json.loads(json.dumps(prepared.encoded_cases)))))
    assert prepared.evaluate(response) == check.gaussian_similarity.run(wrong)


def test_a_secret_seed_changes_the_inputs_but_not_the_verdict():
    public, secret = check.demo_potential.prepare(), check.demo_potential.prepare(seed=987654)
    assert public.encoded_cases != secret.encoded_cases
    assert check.demo_potential.run(correct_potential, seed=987654).passed


def test_show_prints_and_a_failure_writes_its_summary_to_stderr(capsys):
    check.shaping_reward(correct_shaping)
    out, err = capsys.readouterr()
    assert out.startswith("✓ shaping_reward") and err == ""
    check.shaping_reward(lambda p, q, gamma, terminal: gamma * q - p)
    out, err = capsys.readouterr()
    assert "terminal state is 0" in out and err.startswith("✗ shaping_reward: 1 of 2 checks passed")


def test_unknown_task_names_suggest_close_ones():
    with pytest.raises(AttributeError, match="did you mean gaussian_similarity"):
        check.gausian_similarity  # noqa: B018


def test_checks_are_weighted_for_partial_credit():
    task = Task("weighted", reference=lambda x: 2 * x, parameters=("x",), checks=(
        Check("small", lambda rng: [(1.0,)], weight=3.0), Check("large", lambda rng: [(1e6,)], weight=1.0)))
    assert task.run(lambda x: 2 * x if x < 10 else 0.0).fraction == pytest.approx(0.75)


# -- the references are the paper's formulas (outside truth: SciPy) ------------------------------------------

def test_similarity_reference_is_the_unnormalised_gaussian_with_covariance_sigma_identity():
    rng = np.random.default_rng(0)
    for n, sigma in ((1, 0.5), (2, 0.2), (4, 0.05)):
        s, s_d = rng.random(n), rng.random(n)
        density = multivariate_normal(mean=s_d, cov=sigma * np.eye(n)).pdf(s)
        expected = density * (2 * np.pi * sigma) ** (n / 2)  # remove the normalisation: g(sᵈ) = 1
        assert check.gaussian_similarity.reference(s, s_d, sigma) == pytest.approx(expected, rel=1e-12)


def test_potential_reference_is_the_max_over_same_action_samples():
    rng = np.random.default_rng(1)
    states, actions, queries = rng.random((30, 4)), rng.integers(0, 3, 30), rng.random((10, 4))
    similarity = np.exp(-cdist(queries, states, "sqeuclidean") / (2 * 0.2))
    for q, query in enumerate(queries):
        for a in range(3):
            expected = similarity[q, actions == a].max() if np.any(actions == a) else 0.0
            assert check.demo_potential.reference(query, a, states, actions, 0.2) == pytest.approx(expected)
    np.testing.assert_allclose(DemoPotential(states, actions, 0.2, 3).values(queries),
                               [[check.demo_potential.reference(q, a, states, actions, 0.2) for a in range(3)]
                                for q in queries])


# -- every registered task, including those of other stages --------------------------------------------------

TASKS = sorted(check.all_tasks().values(), key=lambda task: task.name)


@pytest.mark.parametrize("task", TASKS, ids=lambda task: task.name)
def test_inputs_are_seeded_and_references_run(task):
    first, again = task.prepare(), task.prepare()
    assert first.encoded_cases == again.encoded_cases
    assert len(first.cases) >= len(task.checks) and all(math.isfinite(float(np.sum(e))) for e in first.expected)
    assert task.run(task.reference).passed  # the reference passes its own checks (through the wire)
    assert task.where is None or all(isinstance(task.where(*args), str) for _, args in first.cases)


@pytest.mark.parametrize("task", TASKS, ids=lambda task: task.name)
def test_every_likely_mistake_is_caught_and_explained(task):
    """Each mistake fails some check that lists it; where a listing check fails it, a mistake's hint is said.

    (A check may list a mistake its inputs cannot show: the mistake is then simply never matched there.)
    """
    for mistake in {id(m): m for checked in task.checks for m in checked.mistakes}.values():
        report = task.run(mistake.variant)
        listing = [index for index, checked in enumerate(task.checks) if mistake in checked.mistakes]
        caught = [index for index in listing if not report.checks[index].passed]
        assert caught, f"{task.name}: no check that lists it catches {mistake.hint!r}"
        for index in caught:
            explanation = report.checks[index].diagnosis.explanation
            assert any(other.hint in explanation for other in task.checks[index].mistakes), explanation


def _likely_mistakes(task):
    """Every Mistake of the task, each once, in the order its checks list them."""
    found = {}
    for checked in task.checks:
        for mistake in checked.mistakes:
            found.setdefault(id(mistake), mistake)
    return list(found.values())


def _first_wrong(task, prepared, index, answer):
    """The input of check ``index`` that a diagnosis is about (its first wrong one), and the answer there."""
    checked = task.checks[index]
    for case, (case_index, args) in enumerate(prepared.cases):
        if case_index == index:
            received = answer(*copy.deepcopy(args))
            if not checked.tolerance.matches(prepared.expected[case], received):
                return case, args, received
    raise AssertionError(f"{task.name}: check {checked.name!r} failed without a wrong input")


@pytest.mark.parametrize("task", TASKS, ids=lambda task: task.name)
def test_every_hint_shown_is_true_for_the_answer_that_triggered_it(task):
    """Submit each likely mistake of the task to every check, and an answer of the wrong shape: wherever a
    diagnosis names a mistake, the answer is that mistake's output on the diagnosed input; wherever it states a
    symptom, the answer shows it.  (A check's plain ``hint`` is advice and may always be said.)"""
    prepared = task.prepare()
    answers = [mistake.variant for mistake in _likely_mistakes(task)]
    answers.append(lambda *args: np.append(np.ravel(np.asarray(task.reference(*args), dtype=float)), 0.0))
    mistakes = _likely_mistakes(task)
    for answer in answers:
        report = task.run(answer)
        for index, result in enumerate(report.checks):
            if result.passed or result.diagnosis is None:
                continue
            case, args, received = _first_wrong(task, prepared, index, answer)
            explanation = result.diagnosis.explanation
            for hint in {mistake.hint for mistake in mistakes}:
                if explanation.endswith(f": {hint}"):  # how a diagnosis names a mistake (several may share a hint)
                    assert any(task.checks[index].tolerance.matches(mistake.variant(*copy.deepcopy(args)), received)
                               for mistake in mistakes if mistake.hint == hint), (
                        f"{task.name}, {result.name!r}: says {hint!r} of an answer that is not that mistake")
            for symptom in task.checks[index].symptoms:
                if explanation.endswith(f"; {symptom.hint}"):
                    assert symptom.test(received, prepared.expected[case], *args), (
                        f"{task.name}, {result.name!r}: says {symptom.hint!r} of an answer without that symptom")


@pytest.mark.parametrize("task", [t for t in TASKS if any(c.symptoms for c in t.checks)], ids=lambda t: t.name)
def test_a_correct_answer_shows_no_symptom(task):
    prepared = task.prepare()
    for case, (index, args) in enumerate(prepared.cases):
        for symptom in task.checks[index].symptoms:
            assert not symptom.test(prepared.expected[case], prepared.expected[case], *args), symptom.hint


# -- the catalogue of tasks and a student's progress ---------------------------------------------------------

def test_all_tasks_is_a_readable_table_of_every_task():
    catalogue = check.all_tasks()
    text = repr(catalogue)
    lines = text.splitlines()
    assert len(lines) == 2 + len(catalogue) and len(text) < 8000
    assert lines[0].split() == ["exercise", "task", "returns", "checks"]
    assert "04_demo_potential" in next(line for line in lines if "check.gaussian_similarity(s, s_d, sigma)" in line)
    assert catalogue._repr_html_().count("<tr>") == 1 + len(catalogue)
    assert catalogue["demo_potential"] is check.demo_potential  # still the mapping the grader reads


def test_each_task_belongs_to_the_exercise_whose_check_cells_call_it():
    import re

    import nbformat

    solutions = Path(__file__).resolve().parents[1] / "solutions"
    called = {}
    for path in sorted(solutions.glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.metadata.get("nbgrader", {}).get("grade"):
                called.update({name: path.stem for name in re.findall(r"check\.(\w+)\(", cell.source)})
    assert called == check.all_tasks().exercises


def _row(table, exercise="Exercise 04"):
    return next(row for row in table.rows if row.label == exercise)


def test_progress_shows_the_last_result_of_each_task(progress_file):
    check.shaping_reward(lambda p, q, gamma, terminal: gamma * q - p)  # fails on terminal transitions
    check.gaussian_similarity(correct_similarity)
    row = _row(check.progress())
    assert (row.passed, row.total) == (1, 3)
    assert "✓ gaussian_similarity" in row.detail and "◐ shaping_reward 1/2 checks" in row.detail
    assert "· demo_potential" in row.detail
    check.shaping_reward(correct_shaping)  # the last run counts
    row = _row(check.progress())
    assert row.passed == 2 and row.bar(width=3) == "██░"
    assert "Your progress: 2 of 32 tasks pass" in repr(check.progress())
    assert json.loads(progress_file.read_text())["tasks"]["shaping_reward"]["status"] == "passed"


def test_a_partial_pass_shows_its_checks_and_points_and_never_the_mark_of_a_stub(progress_file):
    def stub(*args):
        raise NotImplementedError()

    check.shaping_reward(lambda p, q, gamma, terminal: gamma * q - p)  # 1 of 2 checks: half its points
    check.demo_potential(stub)
    check.gaussian_similarity(lambda s, s_d, sigma: 2.0)  # runs, passes nothing
    exercises = Path(__file__).resolve().parents[1] / "exercises"
    table = check.progress(exercises=exercises)
    detail = _row(table).detail
    assert "◐ shaping_reward 1/2 checks, 1 of 2 points" in detail
    assert "○ demo_potential (6 points)" in detail and "demo_potential 0/" not in detail
    assert "✗ gaussian_similarity 0/3 checks, 0 of 2 points" in detail
    assert "1 more passes some of its checks" in table.title and "of 89 points" in table.title
    marks = {line.split()[0] for line in detail.split("  ") if line}
    assert marks == {"◐", "○", "✗"}
    assert check.demo_potential.run(stub).summary().startswith("○ demo_potential")


def test_points_come_from_the_test_cells_of_the_exercise(tmp_path, progress_file):
    import nbformat

    notebook = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("check.shaping_reward(shaping_reward)")
    cell.metadata["nbgrader"] = {"grade": True, "grade_id": "c", "points": 5, "solution": False}
    notebook.cells.append(cell)
    nbformat.write(notebook, tmp_path / "04_demo_potential.ipynb")
    check.shaping_reward(lambda p, q, gamma, terminal: gamma * q - p)
    detail = _row(check.progress(exercises=tmp_path)).detail
    assert "◐ shaping_reward 1/2 checks, 2.5 of 5 points" in detail and "· demo_potential" in detail


def test_a_check_run_in_a_lecture_never_marks_the_exercise(progress_file, monkeypatch):
    from rlfd_teach.checks.progress import record

    report = check.gaussian_similarity.run(correct_similarity)
    assert record(report, notebook=Path("notebooks/00_welcome.ipynb")) is False
    monkeypatch.setenv("JPY_SESSION_NAME", "notebooks/00_welcome.ipynb")  # what JupyterLab tells the kernel
    check.gaussian_similarity(correct_similarity)  # lecture 00 shows this very call
    assert "· gaussian_similarity" in _row(check.progress()).detail and not progress_file.exists()
    monkeypatch.setenv("JPY_SESSION_NAME", "exercises/04_demo_potential.ipynb")
    check.gaussian_similarity(correct_similarity)
    assert "✓ gaussian_similarity" in _row(check.progress()).detail
    assert record(report, notebook=Path("04_demo_potential-Copy1.ipynb")) is True  # a copy of the exercise counts


def test_what_a_student_reads_names_no_file_and_no_internal_name(progress_file):
    check.shaping_reward(lambda p, q, gamma, terminal: gamma * q - p)
    table = check.progress()
    shown = repr(table) + table._repr_html_()
    assert str(progress_file) not in shown and "progress.json" not in shown and str(Path.home()) not in shown
    assert "rlfd-teach" not in shown and str(progress_file.parent) not in shown
    assert not any(exercise in shown for exercise in check.all_tasks().exercises.values())
    assert "rlfd_teach" not in shown and ".py" not in shown and ".ipynb" not in shown


def test_progress_survives_an_unreadable_or_unwritable_file(progress_file, capsys):
    progress_file.write_text("{ not json")
    assert check.progress().rows[0].passed == 0
    blocked = progress_file.parent / "a-file"
    blocked.write_text("")
    from rlfd_teach.checks.progress import record

    assert record(check.shaping_reward.run(correct_shaping), blocked / "progress.json") is False
    check.shaping_reward(correct_shaping)  # the check itself always shows its result
    assert capsys.readouterr().out.startswith("✓ shaping_reward")


def test_gradebook_progress_counts_students_with_all_points(tmp_path):
    gradebook = tmp_path / "gradebook.csv"
    gradebook.write_text("student,status,gaussian_similarity,demo_potential,total,detail\n"
                         "ada,graded,2,3,5,\nbob,graded,2,1.5,3.5,\ncyd,timeout,,,0,killed\n")
    table = check.gradebook_progress(gradebook, {"gaussian_similarity": 2, "demo_potential": 3})
    assert [(row.label, row.passed, row.total) for row in table.rows] == [
        ("gaussian_similarity", 2, 3), ("demo_potential", 1, 3)]
    assert "mean 1.50 of 3 points" in table.rows[1].detail and "3 students" in table.text()
    with pytest.raises(ValueError, match="has no column shaping_reward"):
        check.gradebook_progress(gradebook, {"shaping_reward": 2})
