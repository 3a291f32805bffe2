"""Which source code a computation depends on: the modules on its path, and their digest.

A cached result (a trial, a trained demonstrator) is valid as long as the code that computed
it is unchanged.  Hashing the whole package would throw every result away after a docstring edit
in ``widgets``; hashing one file would miss an edit of a function it calls.  The *code path* of a
module is the module itself and, transitively, every ``rlfd_teach`` module it imports — at the top
of a file or inside a function, by ``import`` or ``from ... import`` — plus the ``__init__`` of
each package on the way (Python runs it on import).  A name taken from a package
(``from ..priors import build_prior``, or a lazily exported ``from ..c45 import C45Classifier``)
is followed to the module that defines it; what a package's ``__init__`` imports only to
re-export is not followed, since a module that does not take it does not run it.

Nothing here imports the rest of the package: the modules are read as text (``ast``) and only
resolved with :mod:`importlib` where a name has to be looked up.

>>> path = code_path("rlfd_teach.tiles")
>>> "rlfd_teach.tiles" in path and "rlfd_teach.validation" in path
True
>>> any(name.startswith("rlfd_teach.widgets") for name in path)
False
"""

from __future__ import annotations

import ast
import functools
import hashlib
import importlib
import importlib.util
import inspect
from pathlib import Path

PACKAGE = __name__.partition(".")[0]


def _source_file(module_name: str) -> Path:
    spec = importlib.util.find_spec(module_name)
    if spec is None or spec.origin is None:
        raise ModuleNotFoundError(f"no module named {module_name!r} on the code path")
    return Path(spec.origin)


def _is_module(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except ModuleNotFoundError:
        return False


def _packages_of(module_name: str) -> list[str]:
    """The packages Python imports before ``module_name``: ``a.b.c`` -> ``a``, ``a.b``."""
    parts = module_name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts))]


def _defining_module(package: str, name: str) -> str:
    """The module that defines ``package.name`` (a lazily exported name resolves to its home)."""
    if _is_module(f"{package}.{name}"):
        return f"{package}.{name}"
    value = getattr(importlib.import_module(package), name, None)
    home = inspect.getmodule(value) if value is not None else None
    return home.__name__ if home is not None and home.__name__.startswith(PACKAGE + ".") else package


def _imports(module_name: str) -> set[str]:
    """The ``rlfd_teach`` modules that ``module_name`` imports anywhere in its source."""
    path = _source_file(module_name)
    is_package = path.name == "__init__.py"
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names if alias.name.split(".")[0] == PACKAGE)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                anchor = module_name.split(".")
                anchor = anchor if is_package else anchor[:-1]
                anchor = anchor[:len(anchor) - node.level + 1]
                base = ".".join(anchor + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            if base.split(".")[0] != PACKAGE:
                continue
            found.add(base)
            found.update(_defining_module(base, alias.name) for alias in node.names if alias.name != "*")
    return found


@functools.lru_cache(maxsize=None)
def code_path(*roots: str) -> tuple[str, ...]:
    """Every ``rlfd_teach`` module the modules ``roots`` depend on, themselves included (sorted).

    Parameters
    ----------
    *roots : str
        Dotted module names, e.g. ``"rlfd_teach.experiments.cartpole"``.

    Returns
    -------
    tuple of str
        Sorted dotted names; packages appear as their ``__init__`` (the package's name).
    """
    seen: set[str] = set()
    todo = list(roots)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        todo.extend(_packages_of(name))
        if _source_file(name).name != "__init__.py":
            todo.extend(_imports(name))
    return tuple(sorted(seen))


@functools.lru_cache(maxsize=None)
def code_digest(*roots: str) -> str:
    """SHA-256 (hex) of the names and sources of :func:`code_path` ``(*roots)``.

    Two runs compute the same digest exactly when every module on the path has the same bytes.
    """
    digest = hashlib.sha256()
    for name in code_path(*roots):
        digest.update(name.encode() + b"\0")
        digest.update(_source_file(name).read_bytes())
    return digest.hexdigest()
