"""A checked exercise task: the reference, seeded inputs, a tolerance, likely mistakes.

A :class:`Task` is data.  Its checks form a list, so a task with three checks
passed two-thirds is worth two-thirds of its points.  Running a task has two
halves (see :mod:`rlfd_teach.checks.wire`): :func:`~rlfd_teach.checks.wire.call_cases`
records what the student's function does with the inputs, and
:meth:`PreparedTask.evaluate` compares that with the reference, in whatever
process holds the reference.

Example: the first task of stage 04 (see ``rlfd_teach/checks/tasks/demo_potential.py``)::

    gaussian_similarity = Task(
        name="gaussian_similarity",
        reference=similarity_by_the_library,          # the library's own Φᴰ, never a copy
        parameters=("s", "s_d", "sigma"),
        quantity="similarity",
        where=lambda s, s_d, sigma: f"at distance {np.linalg.norm(s - s_d):.3g} with σ = {sigma:g}",
        checks=(
            Check("σ is the variance of Σ = σI", several_distances,
                  mistakes=(Mistake(lambda s, s_d, sigma: similarity_by_the_library(s, s_d, sigma**2),
                                    "Σ = σI makes σ the variance, not the standard deviation"),)),
            Check("random normalised states", random_pairs, tolerance=Tolerance(rtol=1e-6)),
        ),
    )
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from .compare import WRONG_VALUE, Tolerance, format_pair, format_value
from .report import FAILED, MISSING, NOT_EVALUATED, NOT_IMPLEMENTED, PASSED, CheckResult, Diagnosis, TaskReport
from .wire import ChangedInputs, Raised, WireError, call_cases, decode, encode, read_outcomes

#: The seed of the inputs students see; graders may pass a secret one instead.
PUBLIC_SEED = 2015


@dataclass(frozen=True)
class Mistake:
    """A likely mistake: a wrong variant of the reference, and the hint it deserves.

    When the student's output on a failing input equals ``variant``'s output there
    (within the check's tolerance), the diagnosis ends with ``hint``.

    Parameters
    ----------
    variant : callable
        Same parameters as the reference, preferably written *with* the reference
        (``lambda s, s_d, sigma: reference(s, s_d, sigma**2)``), never a second copy of it.
    hint : str
        What the mistake is and how to fix it, in one sentence.
    """

    variant: Callable
    hint: str


@dataclass(frozen=True)
class Symptom:
    """A fact about a wrong answer, and the hint it deserves: said only when ``test`` holds for the answer.

    A check's plain ``hint`` is advice, said whenever no mistake matches; a hint that states something
    about the student's output ("other entries of the table changed", "the table has too few
    columns") is a symptom, so that it is said only when it is true of that output.

    Parameters
    ----------
    test : callable
        ``test(received, expected, *args) -> bool``: whether the received answer shows the symptom
        (``args`` are the check's input); an exception counts as False.
    hint : str
        What the symptom means and how to fix it, in one sentence.
    """

    test: Callable[..., bool]
    hint: str

    def shown_by(self, received, expected, args: tuple) -> bool:
        """Whether ``received`` shows the symptom (False when its test raises)."""
        try:
            return bool(self.test(received, expected, *args))
        except Exception:  # a symptom test must not turn a diagnosis into a crash (a str where an array was due)
            return False


def different_shape(received, expected, *args) -> bool:
    """The :class:`Symptom` test of an answer whose shape is not the reference's."""
    return np.shape(received) != np.shape(expected)


@dataclass(frozen=True)
class Check:
    """One property of the answer, tested on a list of inputs.

    Parameters
    ----------
    name : str
        What is checked, as the student reads it: "σ is the variance of Σ = σI".
    inputs : callable
        ``inputs(rng) -> sequence of argument tuples``; ``rng`` is a seeded
        :class:`numpy.random.Generator` (edge cases may ignore it).
    mistakes : sequence of Mistake
        Likely wrong variants, tried in order on the first failing input.
    tolerance : Tolerance
        How close to the reference counts as equal.
    hint : str
        Advice said when the check fails and neither a mistake nor a symptom matches; it must be true
        whatever the wrong answer was (a statement about the answer belongs in ``symptoms``).
    symptoms : sequence of Symptom
        Facts about a wrong answer, tried in order after the mistakes.
    weight : float
        Share of the task's points (relative to the other checks).
    """

    name: str
    inputs: Callable[[np.random.Generator], Sequence[tuple]]
    mistakes: Sequence[Mistake] = ()
    tolerance: Tolerance = field(default_factory=Tolerance)
    hint: str = ""
    weight: float = 1.0
    symptoms: Sequence[Symptom] = ()


@dataclass(frozen=True)
class Task:
    """An exercise task: ``check.<name>(student_function)`` in a notebook.

    Parameters
    ----------
    name : str
        The task's name, as called from notebooks (``check.gaussian_similarity``).
    reference : callable
        The library's own implementation, wrapped to the exercise's parameters.
    parameters : tuple of str
        The parameters of the function the student writes, in order; the inputs
        are passed positionally, so the student may rename them.
    checks : sequence of Check
    quantity : str
        What the function returns, for diagnoses ("your similarity ... is 0.61").
    where : callable, optional
        ``where(*args) -> str`` describes an input in words ("at distance 1 with
        σ = 0.5"); without it, diagnoses say "for the input above".
    function : str, optional
        Name of the student's function in the notebook (default: ``name``).
    may_change : tuple of str, optional
        The parameters the function may write into (the exercise says so, e.g. "return the table after the
        update: a copy, or ``q`` itself updated"); writing into any other argument fails the input.
    """

    name: str
    reference: Callable
    parameters: tuple[str, ...]
    checks: Sequence[Check]
    quantity: str = "result"
    where: Callable[..., str] | None = None
    function: str = ""
    may_change: tuple[str, ...] = ()

    @property
    def function_name(self) -> str:
        """The name of the student's function: ``function``, else the task's name."""
        return self.function or self.name

    def prepare(self, seed: int | None = None) -> PreparedTask:
        """Draw every check's inputs from ``seed`` and compute the reference answers."""
        return PreparedTask(self, PUBLIC_SEED if seed is None else int(seed))

    def run(self, function, seed: int | None = None) -> TaskReport:
        """Check ``function`` here, in this process; return the report."""
        prepared = self.prepare(seed)
        return prepared.evaluate(call_cases(function, prepared.encoded_cases))

    def __call__(self, function, seed: int | None = None, points: float | None = None) -> float | None:
        """Check ``function``, show the result and record it for ``check.progress()``.

        The result is a green pass, or what is wrong and why.

        With ``points`` (a test cell's value in nbgrader's partial-credit mode:
        ``check.gaussian_similarity(gaussian_similarity, points=2)``), return
        ``points`` times the share of checks passed and write nothing to stderr,
        so that nbgrader grades the cell by that number, as ``rlfd-teach grade`` does.
        """
        report = self.run(function, seed)
        report.show(signal_failure=points is None)
        for listener in REPORT_LISTENERS:
            listener(report)
        return None if points is None else round(float(points) * report.fraction, 2)


#: Called with every report a student's ``check.<task>(function)`` produces: :mod:`.progress` adds its
#: ``record`` here when it is imported (as ``rlfd_teach.checks`` does), so ``check.progress()`` sees the
#: result while this module needs nothing of the progress file, which reads the registry of tasks.
REPORT_LISTENERS: list[Callable[[TaskReport], object]] = []


class PreparedTask:
    """A task with its inputs drawn and its reference (and mistake) answers computed.

    Preparing once and evaluating many submissions is how the grader stays fast.
    """

    def __init__(self, task: Task, seed: int):
        self.task, self.seed = task, seed
        streams = np.random.SeedSequence([seed, zlib.crc32(task.name.encode())]).spawn(len(task.checks))
        drawn = [(index, tuple(args)) for index, (check, stream) in enumerate(zip(task.checks, streams))
                 for args in check.inputs(np.random.default_rng(stream))]
        #: The inputs as they travel to the student's function, and (check index, arguments) as it sees them.
        self.encoded_cases = [encode(args) for _, args in drawn]
        self.cases = [(index, decode(encoded)) for (index, _), encoded in zip(drawn, self.encoded_cases)]
        self.expected = [task.reference(*args) for _, args in self.cases]
        self.variants = [[mistake.variant(*args) for mistake in task.checks[index].mistakes]
                         for index, args in self.cases]

    def not_evaluated(self, reason: str) -> TaskReport:
        """The report of a task whose function could not be called (the kernel died, timed out, ...)."""
        return self._task_level(NOT_EVALUATED, reason)

    def evaluate(self, response: dict) -> TaskReport:
        """Compare the outcomes of :func:`~rlfd_teach.checks.wire.call_cases` with the reference."""
        task, name = self.task, self.task.function_name
        try:
            outcomes = read_outcomes(response, len(self.cases))
        except WireError as error:
            return self.not_evaluated(f"the grader could not read what `{name}` returned ({error})")
        if not response["defined"]:
            return self._task_level(MISSING, f"no function named `{name}` is defined: keep the name the "
                                             "exercise gives it and run its cell")
        if not response["callable"]:
            return self._task_level(MISSING, f"`{name}` is not a function")
        raised = [outcome for outcome in outcomes if isinstance(outcome, Raised)]
        if len(raised) == len(outcomes) and all(r.kind == "NotImplementedError" for r in raised):
            return self._task_level(NOT_IMPLEMENTED, f"`{name}` is not implemented yet: replace "
                                                     "`raise NotImplementedError()` with your code, then run its cell")
        if any(r.bad_signature for r in raised):
            call = f"{name}({', '.join(task.parameters)})"
            return self._task_level(FAILED, f"your function is `{response['signature']}`, but the exercise calls "
                                            f"it as `{call}`: keep the parameters the exercise gives")
        results = [self._check_result(index, check, outcomes) for index, check in enumerate(task.checks)]
        status = PASSED if all(result.passed for result in results) else FAILED
        return TaskReport(task.name, name, status, tuple(results))

    def _task_level(self, status: str, message: str) -> TaskReport:
        results = tuple(CheckResult(check.name, check.weight, False, None) for check in self.task.checks)
        return TaskReport(self.task.name, self.task.function_name, status, results, message)

    def _check_result(self, index: int, check: Check, outcomes: list) -> CheckResult:
        """The check passes when every one of its inputs is right; else the first wrong one is diagnosed."""
        positions = [i for i, (case_check, _) in enumerate(self.cases) if case_check == index]
        wrong = [(i, explanation) for i in positions
                 if (explanation := self._explain(i, check, outcomes[i])) is not None]
        if not wrong:
            return CheckResult(check.name, check.weight, True)
        first, explanation = wrong[0]
        expected, received = self._shown(first, outcomes[first])
        arguments = ", ".join(f"{p} = {format_value(a)}" for p, a in zip(self.task.parameters, self.cases[first][1]))
        return CheckResult(check.name, check.weight, False,
                           Diagnosis(arguments, expected, received, explanation, len(wrong), len(positions)))

    def _shown(self, case: int, outcome) -> tuple[str, str]:
        if isinstance(outcome, ChangedInputs):
            outcome = outcome.returned
        if isinstance(outcome, Raised):
            return format_value(self.expected[case]), f"raised {outcome.kind}"
        return format_pair(self.expected[case], outcome)

    def _explain(self, case: int, check: Check, outcome) -> str | None:
        """``None`` if the outcome is right, else one sentence on what is wrong (and the hint)."""
        task, args = self.task, self.cases[case][1]
        where = task.where(*args) if task.where else "for the input above"
        if isinstance(outcome, Raised):
            return _sentence(f"`{task.function_name}` raised {outcome.kind}: {outcome.message} ({where})", check.hint)
        if isinstance(outcome, ChangedInputs):
            changed = self._forbidden_changes(outcome)
            if changed:
                return self._changed_sentence(changed, where)
            outcome = outcome.returned
        problem = check.tolerance.problem(self.expected[case], outcome)
        if problem is None:
            return None
        if problem != WRONG_VALUE:
            return _sentence(f"`{task.function_name}` {where} {problem}", self._fallback(case, check, outcome))
        expected, received = format_pair(self.expected[case], outcome)
        found = f"your {task.quantity} {where} is {received} but should be {expected}"
        for mistake, variant in zip(check.mistakes, self.variants[case]):
            if check.tolerance.matches(variant, outcome):
                return f"{found}: {mistake.hint}"
        return _sentence(found, self._fallback(case, check, outcome))

    def _forbidden_changes(self, outcome: ChangedInputs) -> list[str]:
        names = self.task.parameters
        return [names[i] for i in outcome.arguments if i < len(names) and names[i] not in self.task.may_change]

    def _changed_sentence(self, changed: list[str], where: str) -> str:
        names = " and ".join(f"`{name}`" for name in changed)
        copy = changed[0]
        return (f"`{self.task.function_name}` changed the contents of its argument{'s' * (len(changed) > 1)} "
                f"{names} {where}: the caller's data must stay as it was, so write into a copy "
                f"(e.g. `{copy} = np.array({copy})` first), never into the argument itself")

    def _fallback(self, case: int, check: Check, outcome) -> str:
        """The hint of the first symptom the answer shows, else the check's advice."""
        args = self.cases[case][1]
        shown = (symptom.hint for symptom in check.symptoms if symptom.shown_by(outcome, self.expected[case], args))
        return next(shown, check.hint)


def _sentence(statement: str, hint: str) -> str:
    return f"{statement}; {hint}" if hint else statement
