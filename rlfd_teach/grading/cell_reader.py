"""Reading submitted cells for what they reach, in a process of its own: ``python -I cell_reader.py``.

Run by :func:`rlfd_teach.grading.copying.reaching_cells` as a script in a
subprocess bounded in memory and time, so that a notebook built to exhaust
Python's parser costs the grader nothing.  It imports nothing of the package
(only :mod:`ast` and IPython's own transform, loaded without IPython's package
initialisation, which would import the whole interactive shell: about 0.08 of the
reader's 0.14 CPU-s per submission), so it starts fast; it reads
``{"rules": ..., "cells": [[position, source], ...]}`` as JSON on its standard
input and writes ``[[position, [reach, ...]], ...]`` for each cell that
reaches for something, or is not Python even after IPython's transform
(:data:`UNREADABLE`).
"""

from __future__ import annotations

import ast
import importlib.util
import json
import sys
import types

#: What a cell that is not Python, even after IPython's transform, is reported as reaching for.
UNREADABLE = "code that is not Python (it cannot be read, so it cannot be cleared)"


def _imported_modules(node) -> list[str]:
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    if isinstance(node, ast.ImportFrom) and node.module:
        return [node.module] + [f"{node.module}.{alias.name}" for alias in node.names]
    return []


def _magic_arguments(node) -> list[str]:
    """The code a magic carries: ``%time x = 1`` and ``%%time`` bodies become strings in IPython's Python."""
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
            and node.func.attr in ("run_line_magic", "run_cell_magic"):
        return [arg.value for arg in node.args[1:] if isinstance(arg, ast.Constant) and isinstance(arg.value, str)]
    return []


def reaches(source: str, rules: dict, depth: int = 0) -> list[str] | None:
    """What the code of one cell reaches for, in the order found; ``None`` when it is not Python.

    ``rules`` holds ``names`` (any name or attribute), ``attributes`` (only as
    attributes), ``modules`` (imports), ``module_prefixes`` and ``texts``
    (string constants).  The cell is first turned into Python as IPython itself
    would run it (``%magic`` lines, ``!shell`` commands), and the code a magic
    carries is read too.
    """
    from IPython.core.inputtransformer2 import TransformerManager

    try:
        tree = ast.parse(TransformerManager().transform_cell(source))
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return None
    names, attributes, modules = set(rules["names"]), set(rules["attributes"]), set(rules["modules"])
    prefixes, texts = tuple(rules["module_prefixes"]), tuple(rules["texts"])
    found = []
    for node in ast.walk(tree):
        word = (node.attr if isinstance(node, ast.Attribute) else node.id if isinstance(node, ast.Name)
                else None)
        if word in names or (isinstance(node, ast.Attribute) and word in attributes):
            found.append(f"`{word}`")
        for module in _imported_modules(node):
            if module in modules or module.startswith(prefixes):
                found.append(f"`import {module}`")
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and any(t in node.value for t in texts):
            found.append(f"the text {node.value[:40]!r}")
        for carried in (_magic_arguments(node) if depth < 3 else []):
            found += reaches(carried, rules, depth + 1) or []  # a shell command's text is not Python
    return list(dict.fromkeys(found))


def _bare_ipython_package() -> None:
    """Give ``IPython`` as a bare package (its real folder, its ``__init__`` not run); only in the reader's process.

    ``IPython.core.inputtransformer2`` needs only the standard library and
    ``IPython.utils.tokenutil``; IPython's ``__init__`` would import the whole
    interactive shell first.
    """
    spec = importlib.util.find_spec("IPython")
    package = types.ModuleType("IPython")
    package.__path__, package.__spec__ = list(spec.submodule_search_locations), spec
    sys.modules["IPython"] = package


def read_cells(request: dict) -> list:
    """``[position, reaches]`` for each cell of ``request`` that reaches for something or is not Python."""
    flagged = []
    for position, source in request["cells"]:
        found = reaches(source, request["rules"])
        if found is None:
            flagged.append([position, [UNREADABLE]])
        elif found:
            flagged.append([position, found])
    return flagged


if __name__ == "__main__":
    sys.setrecursionlimit(10_000)
    _bare_ipython_package()
    print(json.dumps(read_cells(json.loads(sys.stdin.buffer.read()))))
