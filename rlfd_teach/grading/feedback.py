"""Feedback for one student, in Markdown and HTML: each task, its points, and the checks' diagnoses.

The diagnoses are the very :class:`~rlfd_teach.checks.TaskReport` the student's
own check cell shows, so the feedback says nothing the student could not have
seen, only on the grading inputs.

Much of it comes from the submission (exception messages, returned values,
function signatures), so nothing in it may become markup an instructor's viewer
acts on: in the Markdown, every ASCII punctuation character of such text is
backslash-escaped (no raw HTML, no links, no images) and each report is a fenced
block of plain text, fenced longer than any run of backticks in it; the HTML
escapes everything it did not write itself.  Neither holds a control or
bidirectional character (:func:`~rlfd_teach.grading.safe_text.printable`), and
both are bounded: at most :data:`MAX_INCIDENTS` incidents of at most
:data:`MAX_LINE` characters, and at most :data:`MAX_REPORT` characters of each
task's report.
"""

from __future__ import annotations

import html
import re
import string
from pathlib import Path

from ..atomic import write_text
from .safe_text import printable

_MARKDOWN_SPECIAL = frozenset(string.punctuation)
#: Incidents listed in a feedback file (the rest are counted).
MAX_INCIDENTS = 50
#: Characters kept of one incident.
MAX_LINE = 1000
#: Characters kept of one task's report.
MAX_REPORT = 20_000


def _cut(text: str, limit: int) -> str:
    return text if len(text) <= limit else f"{text[:limit]} ... ({len(text) - limit} more characters)"


def _incidents(grade) -> list[str]:
    shown = [_cut(printable(incident), MAX_LINE) for incident in grade.incidents[:MAX_INCIDENTS]]
    more = len(grade.incidents) - MAX_INCIDENTS
    return shown + ([f"... and {more} more"] if more > 0 else [])


def _report_text(report) -> str:
    return _cut(printable(report.text(), keep_newlines=True), MAX_REPORT)


def _points(value: float) -> str:
    return f"{value:g}"


def escape_markdown(text: str) -> str:
    """``text`` as inert Markdown: punctuation backslash-escaped, on one line."""
    return "".join("\\" + c if c in _MARKDOWN_SPECIAL else c for c in " ".join(printable(text).split()))


def fenced(text: str) -> str:
    """``text`` as a fenced block of plain text that nothing inside can close."""
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    fence = "`" * max(3, longest + 1)
    return f"{fence}text\n{text}\n{fence}"


def markdown(grade) -> str:
    """The feedback of a :class:`~rlfd_teach.grading.submission_grade.Grade` as Markdown."""
    score = (f"**Score: {_points(grade.total)} / {_points(grade.max_points)}** "
             f"(status: {escape_markdown(grade.status)})")
    lines = [f"# Feedback on {escape_markdown(grade.assignment)}: {escape_markdown(grade.student)}", "", score, ""]
    if grade.incidents:
        lines += ["While running your notebook:", ""]
        lines += [f"- {escape_markdown(incident)}" for incident in _incidents(grade)] + [""]
    for graded, report, points in zip(grade.tasks, grade.reports, grade.points):
        heading = f"## {escape_markdown(graded.task.name)}: {_points(points)} / {_points(graded.points)} points"
        lines += [heading, "", fenced(_report_text(report)), ""]
    return "\n".join(lines)


def html_page(grade) -> str:
    """The feedback as a standalone HTML page."""
    title = html.escape(printable(f"Feedback on {grade.assignment}: {grade.student}"))
    parts = [(f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{title}</title></head>'
              f'<body style="font-family:sans-serif;max-width:50em;margin:2em auto"><h1>{title}</h1>'),
             (f"<p><b>Score: {_points(grade.total)} / {_points(grade.max_points)}</b> "
              f"(status: {html.escape(grade.status)})</p>")]
    if grade.incidents:
        parts.append("<p>While running your notebook:</p><ul>"
                     + "".join(f"<li>{html.escape(incident)}</li>" for incident in _incidents(grade)) + "</ul>")
    for graded, report, points in zip(grade.tasks, grade.reports, grade.points):
        parts.append(f"<h2>{html.escape(graded.task.name)}: {_points(points)} / {_points(graded.points)} points</h2>")
        page = printable(report.html(), keep_newlines=True)
        parts.append(page if len(page) <= MAX_REPORT else f"<pre>{html.escape(_report_text(report))}</pre>")
    parts.append("</body></html>\n")
    return "".join(parts)


def write(folder, grade) -> tuple[Path, Path]:
    """Write ``<student>.md`` and ``<student>.html`` into ``folder`` (atomically); return their paths."""
    folder = Path(folder)
    return (write_text(folder / f"{grade.student}.md", markdown(grade)),
            write_text(folder / f"{grade.student}.html", html_page(grade)))
