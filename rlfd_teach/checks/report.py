"""What a check found, and how it is shown: in a notebook, a terminal, or feedback files.

The same :class:`TaskReport` is shown to a student by ``check.<task>(...)`` and
written into the instructor's feedback, so the two always say the same thing.
"""

from __future__ import annotations

import html
import sys
from dataclasses import dataclass

PASSED = "passed"
FAILED = "failed"
NOT_IMPLEMENTED = "not implemented"
MISSING = "missing"
NOT_EVALUATED = "not evaluated"

_GREEN, _RED, _GREY = "#1a7f37", "#cf222e", "#57606a"


@dataclass(frozen=True)
class Diagnosis:
    """The first input on which a check failed, both answers, and why they differ."""

    arguments: str
    expected: str
    received: str
    explanation: str
    n_wrong: int
    n_cases: int


@dataclass(frozen=True)
class CheckResult:
    """Whether one check passed, its weight, and the diagnosis of its first wrong input when it did not."""

    name: str
    weight: float
    passed: bool
    diagnosis: Diagnosis | None = None


@dataclass(frozen=True)
class TaskReport:
    """The result of checking one task.

    ``status`` is one of ``"passed"``, ``"failed"``, ``"not implemented"``,
    ``"missing"`` (no such function) and ``"not evaluated"`` (the grader could not
    call it: the kernel died or timed out first); ``message`` explains the last
    three, and a wrong signature.
    """

    task: str
    function: str
    status: str
    checks: tuple[CheckResult, ...]
    message: str = ""

    @property
    def passed(self) -> bool:
        """Whether every check passed."""
        return self.status == PASSED

    @property
    def fraction(self) -> float:
        """Share of the task's points earned: the weight of the passed checks over all weights."""
        total = sum(check.weight for check in self.checks)
        return sum(check.weight for check in self.checks if check.passed) / total if total else 0.0

    @property
    def n_passed(self) -> int:
        """The number of checks passed."""
        return sum(check.passed for check in self.checks)

    def summary(self) -> str:
        """One line: '✓ gaussian_similarity: all 3 checks passed', '○ …: not implemented yet' or what went wrong."""
        if self.passed:
            count = {1: "the check", 2: "both checks"}.get(len(self.checks), f"all {len(self.checks)} checks")
            return f"✓ {self.task}: {count} passed"
        if self.message:
            return f"{'○' if self.status == NOT_IMPLEMENTED else '✗'} {self.task}: {self.message}"
        return f"✗ {self.task}: {self.n_passed} of {len(self.checks)} checks passed"

    def text(self) -> str:
        """Plain text, for terminals and ``text/plain``."""
        lines = [self.summary()]
        if not self.message:
            for check in self.checks:
                lines.append(f"  {'✓' if check.passed else '✗'} {check.name}")
                if check.diagnosis:
                    d = check.diagnosis
                    lines += [f"      input:    {d.arguments}", f"      expected: {d.expected}",
                              f"      received: {d.received}", f"      {_wrong_count(d)}",
                              f"      → {d.explanation}"]
        return "\n".join(lines)

    def markdown(self) -> str:
        """Markdown, for feedback files."""
        lines = [f"**{_escape_markdown(self.summary())}**", ""]
        if not self.message:
            for check in self.checks:
                lines.append(f"- {'✓' if check.passed else '✗'} {_escape_markdown(check.name)}")
                if check.diagnosis:
                    d = check.diagnosis
                    lines += [f"    - input: `{_code(d.arguments)}`", f"    - expected: `{_code(d.expected)}`",
                              f"    - received: `{_code(d.received)}`", f"    - {_wrong_count(d)}",
                              f"    - {_escape_markdown(d.explanation)}"]
        return "\n".join(lines)

    def html(self) -> str:
        """HTML, for notebooks and feedback files."""
        colour = _GREEN if self.passed else _GREY if self.status == NOT_IMPLEMENTED else _RED
        parts = [f'<div class="rlfd-check"><div style="color:{colour};font-weight:bold">'
                 f"{html.escape(self.summary())}</div>"]
        if not self.message:
            parts.append('<ul style="margin:0.3em 0;list-style:none">')
            for check in self.checks:
                mark = f'<span style="color:{_GREEN if check.passed else _RED}">{"✓" if check.passed else "✗"}</span>'
                parts.append(f"<li>{mark} {html.escape(check.name)}")
                if check.diagnosis:
                    d = check.diagnosis
                    rows = [("input", d.arguments), ("expected", d.expected), ("received", d.received)]
                    parts.append('<table style="margin:0.2em 0">' + "".join(
                        f'<tr><td style="color:{_GREY};text-align:left">{label}</td>'
                        f'<td style="text-align:left"><code>{html.escape(value)}</code></td></tr>'
                        for label, value in rows) + "</table>")
                    parts.append(f"<div>{html.escape(_wrong_count(d))}</div>"
                                 f"<div><b>→</b> {html.escape(d.explanation)}</div>")
                parts.append("</li>")
            parts.append("</ul>")
        parts.append("</div>")
        return "".join(parts)

    def show(self, signal_failure: bool = True) -> None:
        """Display the report (HTML in Jupyter, text elsewhere); a failure also writes its summary to stderr.

        The stderr line makes nbgrader, which gives no credit for a test cell that
        writes to stderr, grade our check cells correctly (``signal_failure=False``
        leaves it out, for nbgrader's partial credit).
        """
        shell = _ipython_kernel()
        if shell is None:
            print(self.text())
        else:
            from IPython.display import display

            display({"text/plain": self.text(), "text/html": self.html()}, raw=True)
        if signal_failure and not self.passed:
            print(self.summary(), file=sys.stderr)


def _wrong_count(diagnosis: Diagnosis) -> str:
    return f"wrong on {diagnosis.n_wrong} of {diagnosis.n_cases} inputs"


def _escape_markdown(text: str) -> str:
    """Escape Markdown's special characters outside `code spans` (which keep them literally)."""
    pieces = text.split("`")
    for i in range(0, len(pieces), 2):  # even pieces are outside code spans
        pieces[i] = "".join("\\" + c if c in "\\*<>" else c for c in pieces[i])
    return "`".join(pieces)


def _code(text: str) -> str:
    return text.replace("`", "'").replace("\n", " ")


def _ipython_kernel():
    """The running IPython shell when it can display rich output, else ``None``."""
    if "IPython" not in sys.modules:
        return None
    from IPython import get_ipython

    shell = get_ipython()
    return shell if shell is not None and shell.__class__.__name__ == "ZMQInteractiveShell" else None
