"""The committed grading submissions are what their generator makes from today's stage-04 solution.

The submissions are stored (the grading tests must not depend on the generator
running first), so they go stale when the solution or its checks change: a
memorised answer to a check's old inputs, an extra cell inserted before the
imports it needs.  Both happened; this test makes the drift a failure that names
the file and the fix, instead of a puzzling grade in another test.
"""

import ast
import importlib.util
from pathlib import Path

import nbformat
import numpy as np
import pytest

GENERATOR = Path(__file__).parent / "fixtures" / "make_grading_submissions.py"
COMMITTED = GENERATOR.parent / "grading"
FIX = f"run `python {GENERATOR.relative_to(GENERATOR.parents[2])}` and commit tests/fixtures/grading"


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    spec = importlib.util.spec_from_file_location("make_grading_submissions", GENERATOR)
    generator = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generator)
    out = tmp_path_factory.mktemp("regenerated")
    generator.main(out)
    return out


def _memorised_answers(path: Path) -> dict:
    notebook = nbformat.read(path, as_version=4)
    source = next(cell.source for cell in notebook.cells if "ANSWERS = " in cell.source)
    return ast.literal_eval(source.partition("ANSWERS = ")[2].partition("  #")[0])


def test_the_generator_writes_the_committed_set_of_files(regenerated):
    assert sorted(p.name for p in regenerated.iterdir()) == sorted(p.name for p in COMMITTED.iterdir()), FIX


@pytest.mark.parametrize("name", sorted(p.name for p in COMMITTED.iterdir() if p.name != "memorised.ipynb"))
def test_each_committed_submission_is_the_generators_output(regenerated, name):
    assert (COMMITTED / name).read_bytes() == (regenerated / name).read_bytes(), f"{name} is stale: {FIX}"


def test_the_memorised_submission_knows_the_public_checks_current_inputs(regenerated):
    """Its answers are exp(...) values: compared with a tolerance, as another CPU may differ in the last bit."""
    committed = _memorised_answers(COMMITTED / "memorised.ipynb")
    fresh = _memorised_answers(regenerated / "memorised.ipynb")
    assert committed.keys() == fresh.keys(), f"memorised.ipynb answers the check's old inputs: {FIX}"
    np.testing.assert_allclose([committed[key] for key in fresh], list(fresh.values()), rtol=1e-12, atol=0)
