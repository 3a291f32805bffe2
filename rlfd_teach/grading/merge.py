"""Joining the gradebooks of shards: ``rlfd-teach grade-merge SHARD.csv... --out gradebook.csv``.

Each shard of a class (:mod:`~rlfd_teach.grading.shards`) writes a gradebook of
its own; :func:`merge_gradebooks` joins them into one, written atomically.  The
gradebooks must have the same columns (the same assignment).  A student found
in more than one of them is taken once when the rows agree; a ``grader-error``
row (the grader failed, nothing was graded) gives way to a real grade from
another gradebook; any other disagreement is a conflict, and the merge refuses
with every conflicting student named and writes nothing.  The merge holds
``out``'s lock (:meth:`~rlfd_teach.grading.gradebook.Gradebook.lock`), so no
grader writes it meanwhile.  An existing ``out``
is one more input, so merging again after a shard was rerun brings its new rows
in and keeps the others.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

from .gradebook import GRADER_ERROR, Gradebook

#: The columns around the tasks' in a gradebook: ``student, status, <tasks>, total, detail, file``.
HEAD, TAIL = ["student", "status"], ["total", "detail", "file"]
#: Conflicts listed in the error (the rest are counted).
SHOWN_CONFLICTS = 10


@dataclass
class Merged:
    """What a merge did: the rows it wrote, and from where.

    Attributes
    ----------
    out : Path
        The merged gradebook.
    rows : int
        Students in it.
    sources : dict
        Each input gradebook and its number of rows.
    superseded : list of str
        Students whose ``grader-error`` row gave way to a grade from another gradebook.
    """

    out: Path
    rows: int = 0
    sources: dict = field(default_factory=dict)
    superseded: list = field(default_factory=list)

    def __str__(self) -> str:
        lines = [f"merged {len(self.sources)} gradebook(s) into {self.out}: {self.rows} students"]
        lines += [f"  {path}: {n} rows" for path, n in self.sources.items()]
        if self.superseded:
            lines.append(f"{len(self.superseded)} grader-error row(s) replaced by a grade from another gradebook: "
                         + ", ".join(self.superseded[:SHOWN_CONFLICTS]) + (" ..." if len(self.superseded) >
                                                                              SHOWN_CONFLICTS else ""))
        return "\n".join(lines)


def task_columns(path: Path) -> list[str]:
    """The task columns of the gradebook at ``path``; a clear error when it is not a gradebook."""
    try:
        with open(path, newline="", encoding="utf-8") as file:
            header = next(csv.reader(file), [])
    except FileNotFoundError:
        raise FileNotFoundError(f"no gradebook at {path}") from None
    if header[:2] != HEAD or header[-3:] != TAIL or len(header) < 6:
        raise ValueError(f"{path} is not a gradebook of `rlfd-teach grade` (its columns are {header}; a gradebook's "
                         f"are {', '.join(HEAD)}, one per task, {', '.join(TAIL)})")
    return header[2:-3]


def _describe(path: Path, row: dict) -> str:
    return f"{path} has {row['status']} {row['total']} from {row['file']}"


def merge_gradebooks(paths, out) -> Merged:
    """Merge the gradebooks ``paths`` (and ``out``, if it exists) into ``out``.

    Parameters
    ----------
    paths : iterable of path
        The shards' gradebooks.
    out : path
        The merged gradebook, written atomically, and only when there is no conflict.

    Returns
    -------
    Merged

    Raises
    ------
    ValueError
        When the gradebooks have different columns, or disagree on a student (each one named).
    ~rlfd_teach.grading.gradebook.GradebookBusy
        When a grader is writing ``out``.
    """
    out = Path(out)
    inputs = list(dict.fromkeys(Path(path) for path in paths))
    if not inputs:
        raise ValueError("grade-merge needs at least one gradebook to merge")
    tasks = task_columns(inputs[0])
    with Gradebook(out, tasks).lock():  # no grader writes ``out`` meanwhile
        return _merge(inputs, out, tasks)


def _merge(inputs: list[Path], out: Path, tasks: list[str]) -> Merged:
    existed = out.exists()
    target = Gradebook(out, tasks)
    books = ([target] if existed else []) + [Gradebook(path, tasks) for path in inputs if path != out]
    merged, where, conflicts, result = {}, {}, [], Merged(out)
    for book in books:
        result.sources[book.path] = len(book.rows)
        for student, row in book.rows.items():
            kept = merged.get(student)
            if kept is None or kept == row or kept["status"] == GRADER_ERROR:
                if kept is not None and kept != row and row["status"] != GRADER_ERROR:
                    result.superseded.append(student)
                merged[student], where[student] = row, book.path
            elif row["status"] != GRADER_ERROR:
                conflicts.append(f"{student}: {_describe(where[student], kept)}, {_describe(book.path, row)}")
    if conflicts:
        shown = "\n  ".join(conflicts[:SHOWN_CONFLICTS])
        more = f"\n  ... and {len(conflicts) - SHOWN_CONFLICTS} more" if len(conflicts) > SHOWN_CONFLICTS else ""
        raise ValueError(f"the gradebooks disagree on {len(conflicts)} student(s); nothing was written:\n  {shown}"
                         f"{more}\nEvery shard must grade the same submissions with the same --shard I/N count; "
                         "rerun the shard that is wrong (or remove its row), and delete an old merged gradebook "
                         f"({out}) after a --regrade")
    target.rows = merged
    target.write()
    result.rows = len(merged)
    return result
