"""Each notebook has one source to edit (docs/architecture.md, "Notebooks"): a Jupytext script that it agrees with.

``tools/notebooks/sync.py`` writes ``notebooks/NAME.ipynb`` from ``tools/notebooks/lectures/NAME.py`` and
``solutions/NAME.ipynb`` from ``tools/notebooks/solutions/NAME.py``; these tests fail when a notebook was
edited without its source (or the reverse), when a banner is missing, or when a half of a pair is missing.
"""

import ast
import importlib.util
import shutil
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
_SPEC = importlib.util.spec_from_file_location("notebook_sync", ROOT / "tools" / "notebooks" / "sync.py")
sync = sys.modules["notebook_sync"] = importlib.util.module_from_spec(_SPEC)  # dataclasses look it up
_SPEC.loader.exec_module(sync)

PAIRS = sync.all_pairs(ROOT)


@pytest.mark.parametrize("pair", PAIRS, ids=lambda pair: pair.notebook.as_posix())
def test_notebook_agrees_with_its_source(pair):
    assert sync.problems(pair) == []


def test_every_notebook_folder_is_covered():
    notebooks = {path.relative_to(ROOT) for folder in sync.SOURCE_FOLDERS for path in (ROOT / folder).glob("*.ipynb")}
    assert notebooks == {pair.notebook for pair in PAIRS}
    assert Path("solutions/04_demo_potential.ipynb") in notebooks
    assert {pair.notebook.parts[0] for pair in PAIRS} == {"notebooks", "solutions"}


def test_the_banner_names_the_source_and_the_command():
    pair = next(pair for pair in PAIRS if pair.name == "04_demo_potential")
    first = nbformat.read(ROOT / pair.notebook, as_version=4).cells[0]
    assert first.cell_type == "markdown"
    assert "`tools/notebooks/solutions/04_demo_potential.py`" in first.source
    assert "`python tools/notebooks/sync.py 04_demo_potential`" in first.source
    assert len(first.source.splitlines()) == 1


@pytest.fixture
def course(tmp_path):
    """A copy of one lecture notebook and its source in a course of its own."""
    pair = next(pair for pair in PAIRS if pair.name.startswith("00_"))
    for path in (pair.notebook, pair.source):
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / path, tmp_path / path)
    return sync.Pair(tmp_path, pair.notebook, pair.source)


def _edit_source(pair, old, new):
    path = pair.root / pair.source
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def test_a_notebook_edited_without_its_source_is_reported(course):
    path = course.root / course.notebook
    notebook = nbformat.read(path, as_version=4)
    notebook.cells[3].source += "\n# an edit made in JupyterLab"
    nbformat.write(notebook, path)
    assert sync.problems(course) == [
        f"{course.notebook} differs from {course.source} (first at cell 4): edit the source and run "
        f"`python tools/notebooks/sync.py {course.name}`"]


def test_a_missing_banner_or_pairing_is_reported(course):
    _edit_source(course, sync.banner(course), "*An old banner.*")
    path = course.root / course.notebook
    notebook = nbformat.read(path, as_version=4)
    del notebook.metadata["jupytext"]
    nbformat.write(notebook, path)
    found = sync.problems(course)
    assert any("must start with the banner cell" in problem for problem in found)
    assert any("is not paired with its source" in problem for problem in found)
    with pytest.raises(ValueError, match="must start with the banner cell"):
        sync.sync(course, execute=False)


def test_a_half_of_a_pair_alone_is_reported(course):
    (course.root / course.notebook).unlink()
    orphan = sync.all_pairs(course.root)
    assert orphan == [course]
    assert "has no notebook" in sync.problems(course)[0]
    (course.root / course.source).rename(course.root / "x.py")
    (course.root / "notebooks" / "new.ipynb").write_text(nbformat.writes(nbformat.v4.new_notebook()))
    [pair] = sync.all_pairs(course.root)
    assert "has no source tools/notebooks/lectures/new.py" in sync.problems(pair)[0]


def test_update_from_an_unchanged_source_rewrites_the_same_bytes(course):
    path = course.root / course.notebook
    before = path.read_bytes()
    sync.sync(course, execute=False)
    assert path.read_bytes() == before


def test_update_takes_new_prose_and_keeps_the_outputs(course):
    path = course.root / course.notebook
    before = nbformat.read(path, as_version=4)
    _edit_source(course, "\n# # 00 · Welcome", "\n# A new first line.\n#\n# # 00 · Welcome")
    after = sync.sync(course, execute=False)
    assert sync.problems(course) == []
    assert "A new first line." in after.cells[1].source
    code = [(cell.id, cell.outputs, cell.execution_count) for cell in before.cells if cell.cell_type == "code"]
    assert code == [(cell.id, cell.outputs, cell.execution_count) for cell in after.cells if cell.cell_type == "code"]


def test_update_refuses_a_changed_code_cell(course):
    _edit_source(course, "\n# %%\n", "\n# %%\nanswer = 42\n")
    with pytest.raises(ValueError, match="code cell 1 differs .* run without --update"):
        sync.sync(course, execute=False)


def test_sync_executes_and_stores_a_clean_notebook(tmp_path):
    pair = sync.Pair(tmp_path, Path("notebooks/tiny.ipynb"), Path("tools/notebooks/lectures/tiny.py"))
    (tmp_path / "notebooks").mkdir()
    (tmp_path / pair.source).parent.mkdir(parents=True)
    (tmp_path / pair.source).write_text(
        f"# %% [markdown]\n# {sync.banner(pair)}\n\n# %%\nx = 6 * 7\n\n# %%\nprint(x)\n", encoding="utf-8")
    sync.sync(pair, timeout=60)
    notebook = nbformat.read(tmp_path / pair.notebook, as_version=4)
    assert [cell.execution_count for cell in notebook.cells if cell.cell_type == "code"] == [1, 2]
    assert notebook.cells[2].outputs[0].text == "42\n"
    assert notebook.cells[0].id == sync.BANNER_ID
    assert notebook.metadata.kernelspec.name == "python3"
    assert "widgets" not in notebook.metadata
    assert not any("execution" in cell.metadata for cell in notebook.cells)
    assert sync.problems(pair) == []
    first = (tmp_path / pair.notebook).read_bytes()
    sync.sync(pair, timeout=60)
    assert (tmp_path / pair.notebook).read_bytes() == first, "a rerun without changes must write the same bytes"


def test_names_select_notebooks_and_unknown_names_are_errors():
    assert [pair.notebook.as_posix() for pair in sync.select(["solutions/04"], PAIRS)] == [
        "solutions/04_demo_potential.ipynb"]
    assert {pair.notebook.parts[0] for pair in sync.select(["03"], PAIRS)} == {"notebooks", "solutions"}
    with pytest.raises(SystemExit, match="no notebook matches 99_nothing"):
        sync.select(["99_nothing"], PAIRS)


def test_the_notebooks_import_the_library_from_at_most_ten_module_paths():
    """The course's public face (issue 15): `from rlfd_teach import ...` and a few domain-specific modules."""
    paths = {}
    for source in sorted((ROOT / "tools" / "notebooks").glob("*/*.py")):
        for node in ast.walk(ast.parse(source.read_text())):
            modules = ([node.module] if isinstance(node, ast.ImportFrom) and node.module
                       else [alias.name for alias in node.names] if isinstance(node, ast.Import) else [])
            for module in modules:
                if module.split(".")[0] == "rlfd_teach":
                    paths.setdefault(module, []).append(source.name)
    assert len(paths) <= 10, "\n".join(f"{module}: {sorted(set(files))}" for module, files in sorted(paths.items()))
