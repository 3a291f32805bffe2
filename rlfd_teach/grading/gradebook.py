"""The gradebook: one CSV row per student, rewritten atomically after every submission (or batch of them).

Columns: ``student, status, <one per task>, total, detail, file``.  Because the
whole file is replaced (:mod:`rlfd_teach.atomic`) each time grades are added
(:meth:`Gradebook.record`, or :meth:`Gradebook.record_all` for the grades that
arrived together: one rewrite for all of them), a grader killed at any moment
leaves a complete, valid gradebook of the students recorded so far; rerunning
grades the rest.  ``file`` says which submission a row
came from, so that ids stay unique across runs
(:mod:`rlfd_teach.grading.identity`).

A spreadsheet opening the file must not run anything in it: a cell that starts
with ``=``, ``+``, ``-``, ``@``, a tab or a carriage return is written with a
leading ``'`` (OWASP's rule against CSV injection) and read back without it;
every cell is written without control or bidirectional characters
(:func:`~rlfd_teach.grading.safe_text.printable`).

One grader at a time writes a gradebook: :meth:`Gradebook.lock` takes an
exclusive ``fcntl`` lock on ``.<name>.lock`` beside it, and a second grader is
refused with :class:`GradebookBusy` before it runs anything.
"""

from __future__ import annotations

import csv
import fcntl
import io
import os
from contextlib import contextmanager
from pathlib import Path

from ..atomic import write_text
from .safe_text import printable

#: A row with this status is graded again on the next run (the grader, not the student, failed).
GRADER_ERROR = "grader-error"
#: The first characters that make a spreadsheet treat a cell as a formula (OWASP).
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def escape_cell(text: str) -> str:
    """``text`` as a cell no spreadsheet evaluates: prefixed with ``'`` when it starts like a formula."""
    text = str(text)
    return "'" + text if text.startswith(FORMULA_STARTS) or (text.startswith("'") and text[1:2] in
                                                            FORMULA_STARTS + ("'",)) else text


class GradebookBusy(ValueError):
    """Another grader is writing the gradebook ``--out`` names (a ValueError: the command says so and stops)."""


def unescape_cell(text: str) -> str:
    """The inverse of :func:`escape_cell`."""
    return text[1:] if text.startswith("'") and text[1:2] in FORMULA_STARTS + ("'",) else text


class Gradebook:
    """Rows by student, loaded from ``path`` if it exists.

    Raises
    ------
    ValueError
        When the existing file has other columns (a gradebook of another assignment, or of an older grader).
    """

    def __init__(self, path, task_names):
        self.path = Path(path)
        self.columns = ["student", "status", *task_names, "total", "detail", "file"]
        self.rows: dict[str, dict] = {}
        self._lines: dict[tuple, str] = {}  # a row's values -> its CSV line: each row is rendered once
        if self.path.exists():
            self._load()

    def _load(self) -> None:
        with open(self.path, newline="", encoding="utf-8") as file:
            reader = csv.DictReader(file)
            if reader.fieldnames != self.columns:
                raise ValueError(f"{self.path} has the columns {reader.fieldnames}, not {self.columns}: it is the "
                                 "gradebook of another assignment (or of an older grader); pass another --out")
            for row in reader:
                row = {column: unescape_cell(value or "") for column, value in row.items()}
                self.rows[row["student"]] = row

    def files(self) -> dict:
        """Each recorded student id and the submission file its row came from."""
        return {student: row["file"] for student, row in self.rows.items()}

    def is_graded(self, student: str, file: str) -> bool:
        """Whether the student has a row, from ``file``, that needs no regrading."""
        row = self.rows.get(student)
        return row is not None and row["status"] != GRADER_ERROR and row["file"] == file

    def record(self, row: dict) -> None:
        """Add or replace the student's row and rewrite the file."""
        self.record_all([row])

    def record_all(self, rows) -> None:
        """Add or replace each student's row of ``rows``, then rewrite the file once (atomically)."""
        for row in rows:
            self.rows[row["student"]] = {column: printable(row.get(column, "")) for column in self.columns}
        self.write()

    def remove(self, student: str) -> None:
        """Drop the student's row, if any (the next :meth:`record` rewrites the file)."""
        self.rows.pop(student, None)

    @contextmanager
    def lock(self):
        """Hold the gradebook's lock for a grading run; :class:`GradebookBusy` if another grader holds it."""
        lock_path = self.path.with_name(f".{self.path.name}.lock")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        descriptor = os.open(lock_path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC, 0o600)
        try:
            try:
                fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise GradebookBusy(f"another grader is writing {self.path} (it holds {lock_path}); wait for it to "
                                    "finish, or pass another --out") from None
            yield self
        finally:
            os.close(descriptor)

    def write(self) -> None:
        """Rewrite the whole file atomically.

        Each row's CSV line is rendered once and kept until the row changes: after every
        submission a class of 10,000 rewrites 10,000 lines, not 10,000 rows cell by cell.
        """
        rows = [tuple(self.rows[student][column] for column in self.columns) for student in sorted(self.rows)]
        self._lines = {values: self._lines.get(values) or _csv_line(map(escape_cell, values)) for values in rows}
        write_text(self.path, _csv_line(self.columns) + "".join(self._lines[values] for values in rows))


def _csv_line(cells) -> str:
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow(cells)
    return buffer.getvalue()
