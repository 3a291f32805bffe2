"""Every example in the package's docstrings runs and prints what it says (``pytest --doctest-modules rlfd_teach``).

One test per module that has examples, so a stale example names its module; the examples run in this process
with the package's numba cache, like the rest of the suite.
"""

import doctest
import importlib
from pathlib import Path

import matplotlib
import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "rlfd_teach"


def modules_with_examples() -> list[str]:
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if ">>>" in path.read_text(encoding="utf-8"):
            parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
            names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return names


def test_examples_are_found():
    expected = {"rlfd_teach", "rlfd_teach.priors.prior_step", "rlfd_teach.methods", "rlfd_teach.learners.tabular"}
    assert expected <= set(modules_with_examples())


@pytest.mark.parametrize("name", modules_with_examples())
def test_docstring_examples_hold(name, tmp_path, monkeypatch):
    matplotlib.use("Agg")
    monkeypatch.chdir(tmp_path)  # examples that write files write them here
    module = importlib.import_module(name)
    tests = [test for test in doctest.DocTestFinder(exclude_empty=True).find(module, name) if test.examples]
    assert tests, f"{name} has '>>>' in its source but no example doctest can find"
    report = []
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in tests:
        runner.run(test, out=report.append)
    assert runner.summarize(verbose=False).failed == 0, "".join(report)
