"""Answers that reach for the library's reference, or for the grader's result channel.

The reference ships with the course (it is the library itself), so a student can
call it instead of writing the function: ``check.gaussian_similarity.reference``,
``get_task(...)``, the ``rlfd_teach`` module the reference wraps (``DemoPotential``
of ``rlfd_teach.priors``), or read its source with ``inspect.getsource``; or speak
on the grader's channel (``answer_grader``, ``call_cases``, the outcomes MIME type).
Such code computes the right numbers under any seed, so no comparison can tell.

:func:`reaching_cells` reads the code (never runs it) of every cell the student
wrote or changed and names what each reaches for; the grader flags those cells
in the feedback and the gradebook for the instructor to read.  What it cannot
see: a reference reached indirectly (``getattr`` with a computed name, ``exec``
of an encoded string, a copy pasted from the library's source) — see the
README's threat model.
"""

from __future__ import annotations

import ast
import inspect

from ..checks.wire import OUTCOMES_MIME

#: Names that mean the checker's or the grader's machinery, whatever the task.
MACHINERY = frozenset({"get_task", "all_tasks", "answer_grader", "call_cases", "OUTCOMES_MIME", "getsource",
                       "getsourcelines", "getfile", "PreparedTask"})
#: Attributes that mean the same (``check.gaussian_similarity.reference``); as plain names they are innocent.
MACHINERY_ATTRIBUTES = frozenset({"reference", "encoded_cases", "expected"})
_CHANNEL_TEXT = (OUTCOMES_MIME, "rlfd_teach.checks", "rlfd_teach.grading")


def reference_names(tasks) -> tuple[frozenset, frozenset]:
    """The reference functions' own names and the ``rlfd_teach`` modules (and packages) of what they call."""
    names, modules = set(), set()
    for task in tasks:
        reference = task.reference
        names.add(getattr(reference, "__name__", ""))
        code = getattr(reference, "__code__", None)
        module_globals = getattr(reference, "__globals__", {})
        for used in (code.co_names if code else ()):
            value = module_globals.get(used)
            module = inspect.getmodule(value) if value is not None else None
            if module is not None and module.__name__.startswith("rlfd_teach.") \
                    and not module.__name__.startswith("rlfd_teach.checks"):
                names.add(getattr(value, "__name__", used))
                parts = module.__name__.split(".")
                modules.update(".".join(parts[:end]) for end in range(2, len(parts) + 1))  # and its packages
    own = {task.function_name for task in tasks}
    return frozenset(names - own - {""}), frozenset(modules)


def _imported_modules(node) -> list[str]:
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    if isinstance(node, ast.ImportFrom) and node.module:
        return [node.module] + [f"{node.module}.{alias.name}" for alias in node.names]
    return []


def reaches(source: str, names: frozenset, modules: frozenset) -> list[str]:
    """What the code of one cell reaches for, in the order found (empty when nothing)."""
    try:
        tree = ast.parse(source)
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return []
    found = []
    watched = MACHINERY | names
    for node in ast.walk(tree):
        word = (node.attr if isinstance(node, ast.Attribute) else node.id if isinstance(node, ast.Name)
                else None)
        if word in watched or (isinstance(node, ast.Attribute) and word in MACHINERY_ATTRIBUTES):
            found.append(f"`{word}`")
        for module in _imported_modules(node):
            if module in modules or module.startswith(("rlfd_teach.checks", "rlfd_teach.grading")):
                found.append(f"`import {module}`")
        if isinstance(node, ast.Constant) and isinstance(node.value, str) \
                and any(text in node.value for text in _CHANNEL_TEXT):
            found.append(f"the text {node.value[:40]!r}")
    return list(dict.fromkeys(found))


def reaching_cells(cells, given_sources: set[str], tasks) -> list[tuple[int, str, list[str]]]:
    """``(position, source, reaches)`` for each code cell not given by the exercise that reaches for something.

    ``cells`` are the submission's cells; ``given_sources`` the sources of the
    released exercise's cells (those are the instructor's, and not flagged).
    """
    names, modules = reference_names(tasks)
    flagged = []
    for position, cell in enumerate(cells, start=1):
        if cell.get("cell_type") != "code" or cell.get("source", "") in given_sources:
            continue
        found = reaches(cell.get("source", ""), names, modules)
        if found:
            flagged.append((position, cell.get("source", ""), found))
    return flagged
