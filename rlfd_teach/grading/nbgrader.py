"""nbgrader's conventions, which our exercise notebooks follow so nbgrader can use them as they are.

Cell metadata (``cell.metadata["nbgrader"]``, schema version 3)::

    {"grade": bool, "grade_id": str, "locked": bool, "points": number,
     "schema_version": 3, "solution": bool, "task": false}

* an *answer* cell has ``solution: true``; its answer sits between the markers
  ``### BEGIN SOLUTION`` and ``### END SOLUTION``;
* a *test* cell (``grade: true, solution: false``, with ``points``) holds a check
  such as ``check.gaussian_similarity(gaussian_similarity)``, and may hide more
  checks between ``### BEGIN HIDDEN TESTS`` and ``### END HIDDEN TESTS``.

Releasing replaces each answer by :data:`CODE_STUB` (indented like the BEGIN
marker) and deletes hidden tests, as nbgrader's ``generate_assignment`` does, and
stamps every answer, test and locked cell with nbgrader's ``cell_type`` and
``checksum`` (:func:`checksum`), with which ``nbgrader validate`` and
``autograde`` notice a test cell the student edited.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Callable

BEGIN_SOLUTION, END_SOLUTION = "### BEGIN SOLUTION", "### END SOLUTION"
BEGIN_HIDDEN_TESTS, END_HIDDEN_TESTS = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"
CODE_STUB = ("# YOUR CODE HERE", "raise NotImplementedError()")
MARKDOWN_STUB = ("YOUR ANSWER HERE",)
SCHEMA_VERSION = 3


class MarkerError(ValueError):
    """Markers that do not pair up, or that sit in a cell without the matching nbgrader metadata."""


def metadata(cell) -> dict:
    """The cell's nbgrader metadata (empty when it has none)."""
    value = cell.get("metadata", {}).get("nbgrader", {})
    return value if isinstance(value, dict) else {}


def is_answer_cell(cell) -> bool:
    return bool(metadata(cell).get("solution"))


def is_test_cell(cell) -> bool:
    """An autograded test cell: it carries points and holds no answer."""
    info = metadata(cell)
    return bool(info.get("grade")) and not info.get("solution")


def is_locked(cell) -> bool:
    """nbgrader's locked cell: a test cell, or one marked ``locked`` that is not an answer."""
    info = metadata(cell)
    if not info or info.get("solution"):
        return False
    return bool(info.get("grade")) or bool(info.get("locked"))


def checksum(cell) -> str:
    """nbgrader's checksum of a cell (``nbgrader.utils.compute_checksum``, 0.9).

    MD5 of, in this order: the source, the cell type, ``str`` of whether it is a
    test cell, an answer cell and a locked cell, its ``grade_id``, and for a
    test cell ``str(float(points))``.
    """
    info = metadata(cell)
    digest = hashlib.md5()
    for part in (source_text(cell), cell.cell_type, str(info.get("grade", False)), str(info.get("solution", False)),
                 str(is_locked(cell)), info["grade_id"]):
        digest.update(part.encode("utf-8"))
    if info.get("grade", False):
        digest.update(str(float(info["points"])).encode("utf-8"))
    return digest.hexdigest()


def source_text(cell) -> str:
    source = cell.get("source", "")
    return source if isinstance(source, str) else "".join(source)


def has_markers(source: str, begin: str) -> bool:
    return any(line.strip() == begin for line in source.splitlines())


def replace_regions(source: str, begin: str, end: str, replacement: Callable[[str], list[str]]) -> str:
    """Replace every ``begin`` … ``end`` block (marker lines included) by ``replacement(indent)``.

    Raises
    ------
    MarkerError
        For a nested, unclosed or unopened block.
    """
    lines, inside = [], False
    for number, line in enumerate(source.split("\n"), start=1):
        marker = line.strip()
        if marker == begin:
            if inside:
                raise MarkerError(f"line {number}: {begin!r} inside another {begin!r} block")
            inside = True
            lines.extend(replacement(re.match(r"\s*", line).group(0)))
        elif marker == end:
            if not inside:
                raise MarkerError(f"line {number}: {end!r} without a {begin!r} before it")
            inside = False
        elif not inside:
            lines.append(line)
    if inside:
        raise MarkerError(f"{begin!r} is never closed by {end!r}")
    return "\n".join(lines)
