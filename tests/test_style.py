"""The code's shape, enforced: layers (import-linter), lint (ruff), no private names imported across modules."""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "rlfd_teach"


def tool(name: str) -> str:
    """The console script ``name`` of this interpreter's environment (or on PATH)."""
    local = Path(sys.executable).with_name(name)
    found = str(local) if local.exists() else shutil.which(name)
    if found is None:
        pytest.fail(f"{name} is not installed: pip install -e '.[test]' (it is a test dependency)")
    return found


def run(*command: str) -> subprocess.CompletedProcess:
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_imports_go_down_the_layers():
    """import-linter's layers contract in pyproject.toml ([tool.importlinter]; CONTRIBUTING.md lists the layers)."""
    result = run(tool("lint-imports"), "--no-cache")
    assert result.returncode == 0, result.stdout + result.stderr


def test_ruff_is_clean():
    """pyflakes, pycodestyle, isort and numpydoc-style docstrings of the public API ([tool.ruff] in pyproject.toml)."""
    result = run(tool("ruff"), "check", "--no-cache", ".")
    assert result.returncode == 0, result.stdout + result.stderr


def private_cross_imports(package: Path = PACKAGE) -> list[str]:
    """``from X import _name`` where X is another module of the package: a private helper used as if public."""
    found = []
    for path in sorted(package.rglob("*.py")):
        module = ".".join(path.relative_to(package.parent).with_suffix("").parts)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                private = [alias.name for alias in node.names if alias.name.startswith("_")
                           and not alias.name.startswith("__") and not (path.parent / f"{alias.name}.py").exists()]
                if private and not (node.level == 0 and not (node.module or "").startswith("rlfd_teach")):
                    found.append(f"{module}:{node.lineno} imports {', '.join(private)} from "
                                 f"{'.' * node.level}{node.module or ''}")
    return found


def test_no_private_helper_is_imported_across_modules():
    assert private_cross_imports() == []


def test_the_private_import_finder_finds_one(tmp_path):
    """The finder above can fail: a package whose module imports another's private helper is reported."""
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "a.py").write_text("def _helper():\n    return 1\n")
    (package / "b.py").write_text("from .a import _helper\n")
    assert private_cross_imports(package) == ["pkg.b:1 imports _helper from .a"]
