"""Every test states what it proves: no ``test_*`` function without an assertion.

A test function passes this scan when its body holds an ``assert``, a call that asserts by name
(``pytest.raises``/``warns``/``fail``, Playwright's ``expect``, ``numpy.testing.assert_*``,
``unittest``'s ``assert*``), or a call to a helper of ``tests/`` that does (followed through the
helper's own calls, in its module or imported from another module of ``tests/``).  A test that only
runs code "to see that it does not raise" fails the scan: say what must then be true.
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

TESTS = Path(__file__).resolve().parent

#: Calls that assert by their name (the last part of a dotted name).
ASSERTING_CALLS = frozenset({"raises", "warns", "fail", "deprecated_call", "expect"})

#: Tests whose assertions live in a third-party checker that raises on failure -- and why.
ALLOWED = {
    "test_c45_estimator.py::test_scikit_learn_estimator_checks":
        "each scikit-learn estimator check (parametrize_with_checks) raises when the estimator breaks its contract",
    "test_mario_env.py::test_passes_gymnasiums_env_checker":
        "gymnasium.utils.env_checker.check_env raises when the environment breaks the Env API",
}


def called_name(call: ast.Call) -> tuple[str | None, str | None]:
    """``(qualifier, name)`` of a call.

    ``checks.check_x(a)`` -> ``("checks", "check_x")``; ``f(a)`` -> ``(None, "f")``.  The qualifier is None
    unless the call is an attribute of a plain name.
    """
    function = call.func
    if isinstance(function, ast.Name):
        return None, function.id
    if isinstance(function, ast.Attribute):
        qualifier = function.value.id if isinstance(function.value, ast.Name) else None
        return qualifier, function.attr
    return None, None


class Module:
    """The functions of one module of ``tests/`` and the names it imports from other modules there."""

    def __init__(self, path: Path):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        self.path = path
        self.functions = {node.name: node for node in ast.walk(tree)
                          if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))}
        self.imported_functions: dict[str, tuple[str, str]] = {}  # local name -> (module stem, its name)
        self.imported_modules: dict[str, str] = {}  # local name -> module stem
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                source = (node.module or "").rsplit(".", 1)[-1]
                for alias in node.names:
                    local = alias.asname or alias.name
                    if source:
                        self.imported_functions[local] = (source, alias.name)
                    self.imported_modules.setdefault(local, alias.name)  # `from . import checks`
            elif isinstance(node, ast.Import):
                for alias in node.names:
                    self.imported_modules[alias.asname or alias.name.rsplit(".", 1)[-1]] = alias.name.rsplit(".", 1)[-1]


class Scan:
    """Which functions of ``tests/`` assert, directly or through the helpers they call."""

    def __init__(self, folder: Path = TESTS):
        self.folder = folder
        self.modules = {path: Module(path) for path in sorted(folder.rglob("*.py"))}
        self.by_stem: dict[str, list[Module]] = {}
        for module in self.modules.values():
            self.by_stem.setdefault(module.path.stem, []).append(module)
        self._asserts: dict[tuple[Path, str], bool] = {}

    def resolve(self, module: Module, call: ast.Call) -> list[tuple[Module, str]]:
        """The helpers of ``tests/`` that ``call`` may run."""
        qualifier, name = called_name(call)
        if name is None:
            return []
        if qualifier is None:
            if name in module.functions:
                return [(module, name)]
            if name in module.imported_functions:
                stem, original = module.imported_functions[name]
                return [(other, original) for other in self.by_stem.get(stem, []) if original in other.functions]
            return []
        stem = module.imported_modules.get(qualifier)
        return [(other, name) for other in self.by_stem.get(stem or "", []) if name in other.functions]

    def asserts(self, module: Module, name: str) -> bool:
        """True when function ``name`` of ``module`` asserts, itself or through a helper it calls."""
        key = (module.path, name)
        if key not in self._asserts:
            self._asserts[key] = False  # a recursive helper counts once
            self._asserts[key] = self._body_asserts(module, module.functions[name])
        return self._asserts[key]

    def _body_asserts(self, module: Module, function: ast.AST) -> bool:
        for node in ast.walk(function):
            if isinstance(node, ast.Assert):
                return True
            if isinstance(node, ast.Call):
                name = called_name(node)[1]
                if name and (name.startswith("assert") or name in ASSERTING_CALLS):
                    return True
                if any(self.asserts(other, helper) for other, helper in self.resolve(module, node)):
                    return True
        return False

    def tests_without_assertions(self) -> list[str]:
        """``file::test_name`` (relative to the scanned folder) of every test function that asserts nothing."""
        found = []
        for module in self.modules.values():
            if not module.path.name.startswith("test_"):
                continue
            for name in module.functions:
                if name.startswith("test_") and not self.asserts(module, name):
                    found.append(f"{module.path.relative_to(self.folder).as_posix()}::{name}")
        return found


@functools.cache
def silent_tests() -> tuple[str, ...]:
    """:meth:`Scan.tests_without_assertions` of ``tests/``, scanned once per run."""
    return tuple(Scan().tests_without_assertions())


def test_every_test_function_asserts_something():
    silent = [test for test in silent_tests() if test not in ALLOWED]
    assert silent == [], "these tests assert nothing: add an assert saying what must be true"


def test_the_allow_list_holds_only_tests_that_exist_and_need_it():
    found = silent_tests()
    assert sorted(ALLOWED) == sorted(test for test in found if test in ALLOWED), "stale entries in ALLOWED"
    assert len(ALLOWED) <= 3 and all(reason for reason in ALLOWED.values())


def test_the_scan_flags_a_silent_test_and_follows_helpers(tmp_path):
    (tmp_path / "helpers.py").write_text("def check_sum(x):\n    assert x == 2\n\n"
                                         "def deeper(x):\n    check_sum(x)\n\ndef quiet(x):\n    return x\n")
    (tmp_path / "test_cases.py").write_text(
        "import pytest\nimport helpers\nfrom helpers import deeper, quiet\n\n"
        "def test_runs_only():\n    sum([1, 1])\n\n"
        "def test_calls_a_quiet_helper():\n    quiet(2)\n\n"
        "def test_asserts():\n    assert sum([1, 1]) == 2\n\n"
        "def test_raises():\n    with pytest.raises(ZeroDivisionError):\n        1 / 0\n\n"
        "def test_through_an_imported_helper():\n    deeper(2)\n\n"
        "def test_through_a_module_attribute():\n    helpers.check_sum(2)\n\n"
        "def test_numpy_testing():\n    np.testing.assert_array_equal([1], [1])\n\n"
        "def local_helper():\n    test_asserts()\n\n"
        "def test_through_a_local_helper():\n    local_helper()\n")
    assert Scan(tmp_path).tests_without_assertions() == ["test_cases.py::test_runs_only",
                                                         "test_cases.py::test_calls_a_quiet_helper"]
