"""Feedback for one student, in Markdown and HTML: each task, its points, and the checks' diagnoses.

The diagnoses are the very :class:`~rlfd_teach.checks.TaskReport` the student's
own check cell shows, so the feedback says nothing the student could not have
seen, only on the grading inputs.

Much of it comes from the submission (exception messages, returned values,
function signatures), so nothing in it may become markup an instructor's viewer
acts on: in the Markdown, every ASCII punctuation character of such text is
backslash-escaped (no raw HTML, no links, no images) and each report is a fenced
block of plain text, fenced longer than any run of backticks in it; the HTML
escapes everything it did not write itself.
"""

from __future__ import annotations

import html
import re
import string
from pathlib import Path

from ..atomic import write_text

_MARKDOWN_SPECIAL = frozenset(string.punctuation)


def _points(value: float) -> str:
    return f"{value:g}"


def escape_markdown(text: str) -> str:
    """``text`` as inert Markdown: punctuation backslash-escaped, on one line."""
    return "".join("\\" + c if c in _MARKDOWN_SPECIAL else c for c in " ".join(str(text).split()))


def fenced(text: str) -> str:
    """``text`` as a fenced block of plain text that nothing inside can close."""
    longest = max((len(run) for run in re.findall(r"`+", text)), default=0)
    fence = "`" * max(3, longest + 1)
    return f"{fence}text\n{text}\n{fence}"


def markdown(grade) -> str:
    """The feedback of a :class:`~rlfd_teach.grading.grader.Grade` as Markdown."""
    score = (f"**Score: {_points(grade.total)} / {_points(grade.max_points)}** "
             f"(status: {escape_markdown(grade.status)})")
    lines = [f"# Feedback on {escape_markdown(grade.assignment)}: {escape_markdown(grade.student)}", "", score, ""]
    if grade.incidents:
        lines += ["While running your notebook:", ""]
        lines += [f"- {escape_markdown(incident)}" for incident in grade.incidents] + [""]
    for graded, report, points in zip(grade.tasks, grade.reports, grade.points):
        heading = f"## {escape_markdown(graded.task.name)}: {_points(points)} / {_points(graded.points)} points"
        lines += [heading, "", fenced(report.text()), ""]
    return "\n".join(lines)


def html_page(grade) -> str:
    """The feedback as a standalone HTML page."""
    title = html.escape(f"Feedback on {grade.assignment}: {grade.student}")
    parts = [(f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{title}</title></head>'
              f'<body style="font-family:sans-serif;max-width:50em;margin:2em auto"><h1>{title}</h1>'),
             (f"<p><b>Score: {_points(grade.total)} / {_points(grade.max_points)}</b> "
              f"(status: {html.escape(grade.status)})</p>")]
    if grade.incidents:
        parts.append("<p>While running your notebook:</p><ul>"
                     + "".join(f"<li>{html.escape(str(incident))}</li>" for incident in grade.incidents) + "</ul>")
    for graded, report, points in zip(grade.tasks, grade.reports, grade.points):
        parts.append(f"<h2>{html.escape(graded.task.name)}: {_points(points)} / {_points(graded.points)} points</h2>")
        parts.append(report.html())
    parts.append("</body></html>\n")
    return "".join(parts)


def write(folder, grade) -> tuple[Path, Path]:
    """Write ``<student>.md`` and ``<student>.html`` into ``folder`` (atomically); return their paths."""
    folder = Path(folder)
    return (write_text(folder / f"{grade.student}.md", markdown(grade)),
            write_text(folder / f"{grade.student}.html", html_page(grade)))
