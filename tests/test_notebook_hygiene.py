"""Every notebook of the course is a clean, tested artefact (docs/architecture.md, "Notebooks").

Covers whatever notebooks exist in ``notebooks/``, ``solutions/`` and ``exercises/``.
"""

from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted(p for folder in ("notebooks", "solutions", "exercises") for p in (ROOT / folder).glob("*.ipynb"))
MAX_BYTES = 2 * 1024 * 1024


@pytest.fixture(params=NOTEBOOKS, ids=lambda path: str(path.relative_to(ROOT)))
def notebook(request):
    return request.param, nbformat.read(request.param, as_version=4)


def test_there_are_notebooks_to_check():
    assert any(path.parent.name == "solutions" for path in NOTEBOOKS)


def test_notebook_is_valid_and_small(notebook):
    path, nb = notebook
    nbformat.validate(nb)
    assert path.stat().st_size < MAX_BYTES, f"{path.name} is {path.stat().st_size / 1e6:.1f} MB (limit 2 MB)"


def test_kernel_is_python3(notebook):
    _, nb = notebook
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"


def test_no_widget_state_or_timing_metadata(notebook):
    _, nb = notebook
    assert "widgets" not in nb.metadata, "stored widget state (clear it: Widgets > Clear Widget State)"
    timed = [i for i, cell in enumerate(nb.cells, start=1)
             if "execution" in cell.metadata or "ExecuteTime" in cell.metadata]
    assert not timed, f"cells {timed} store timing metadata"


def test_execution_counts_are_sequential(notebook):
    _, nb = notebook
    counts = [cell.execution_count for cell in nb.cells if cell.cell_type == "code" and cell.source.strip()]
    if all(count is None for count in counts):
        assert not any(cell.get("outputs") for cell in nb.cells if cell.cell_type == "code"), "outputs without counts"
        return
    assert counts == list(range(1, len(counts) + 1)), f"execution counts {counts}: run all cells once, in order"
