"""Numbers in the prose are rendered from the computation (issue 23, point 1).

A markdown cell of a notebook's Jupytext source may hold placeholders (``{{ total }}``, ``{{ mean:.1f }}``);
``tools/notebooks/sync.py`` evaluates each in the kernel when the execution reaches its cell, stores the
rendered text in the notebook and keeps the template in the cell's ``prose`` metadata.  These tests run
tiny notebooks of their own: new data rewrites the sentence, a bad placeholder fails naming the cell and
the expression, ``--check`` catches a rendered text edited by hand, and ``rlfd-teach release --execute`` renders
a solution as sync does, its exercise showing the rendered text without the template.
"""

import sys
from pathlib import Path

import nbformat
import pytest

from rlfd_teach.cli import main as rlfd_teach
from rlfd_teach.release import release_notebook

sys.path.insert(0, str(Path(__file__).resolve().parent))
from prose_numbers import load_sync  # noqa: E402

sync = load_sync()
TIMEOUT = 300  # seconds a cell (and the kernel's start) may take: generous, for a loaded machine

CODE = "from pathlib import Path\nscores = [float(word) for word in Path('scores.txt').read_text().split()]"
PROSE = "The first episode scores {{ scores[0]:.0f }} points, the mean is {{ sum(scores) / len(scores):.1f }}."


def _course(tmp_path, *cells, folder="notebooks"):
    """A course with one notebook, ``tiny``, a lecture (or, with ``folder="solutions"``, an exercise's solution):
    the banner, then ``cells`` (pairs of "code" or "markdown" and a text)."""
    pair = sync.Pair(tmp_path, Path(folder, "tiny.ipynb"), Path(sync.SOURCE_FOLDERS[folder], "tiny.py"))
    (tmp_path / folder).mkdir(exist_ok=True)
    (tmp_path / pair.source).parent.mkdir(parents=True, exist_ok=True)
    parts = [f"# %% [markdown]\n# {sync.banner(pair)}\n"]
    for kind, text in cells:
        body = "\n".join(f"# {line}" if line else "#" for line in text.splitlines()) if kind == "markdown" else text
        parts.append(("# %% [markdown]\n" if kind == "markdown" else "# %%\n") + body + "\n")
    (tmp_path / pair.source).write_text("\n".join(parts), encoding="utf-8")
    return pair


def _markdown(pair):
    notebook = nbformat.read(pair.root / pair.notebook, as_version=4)
    return [cell for cell in notebook.cells if cell.cell_type == "markdown"]


def test_a_placeholder_is_rendered_from_the_kernel_and_new_data_rewrites_the_sentence(tmp_path):
    pair = _course(tmp_path, ("code", CODE), ("markdown", PROSE))
    (tmp_path / "notebooks" / "scores.txt").write_text("409 300 200")
    sync.sync(pair, timeout=TIMEOUT)
    cell = _markdown(pair)[1]
    assert cell.source == "The first episode scores 409 points, the mean is 303.0."
    assert cell.metadata["prose"] == {"template": PROSE, "values": {"scores[0]:.0f": "409",
                                                                    "sum(scores) / len(scores):.1f": "303.0"}}
    assert sync.problems(pair) == []
    assert "{{ scores[0]:.0f }}" in (tmp_path / pair.source).read_text(), "the source keeps the placeholder"

    (tmp_path / "notebooks" / "scores.txt").write_text("363 300 200")
    sync.sync(pair, timeout=TIMEOUT)
    assert _markdown(pair)[1].source == "The first episode scores 363 points, the mean is 287.7."
    assert sync.problems(pair) == []


def test_a_placeholder_takes_the_value_at_its_cell_not_the_final_one(tmp_path):
    pair = _course(tmp_path, ("code", "x = 6 * 7"), ("markdown", "Here x is {{ x }}."),
                   ("code", "x = 1"), ("markdown", "And here {{ x }}; a dict works too: {{ {'a': 2}['a'] }}."))
    sync.sync(pair, timeout=TIMEOUT)
    assert [cell.source for cell in _markdown(pair)[1:]] == ["Here x is 42.", "And here 1; a dict works too: 2."]
    notebook = nbformat.read(tmp_path / pair.notebook, as_version=4)
    assert [cell.execution_count for cell in notebook.cells if cell.cell_type == "code"] == [1, 2], \
        "rendering adds no execution count"
    first = (tmp_path / pair.notebook).read_bytes()
    sync.sync(pair, timeout=TIMEOUT)
    assert (tmp_path / pair.notebook).read_bytes() == first, "a rerun without changes writes the same bytes"
    sync.sync(pair, execute=False)
    assert (tmp_path / pair.notebook).read_bytes() == first, "so does --update"


def test_an_undefined_name_fails_naming_the_source_the_cell_and_the_expression(tmp_path):
    pair = _course(tmp_path, ("code", "x = 1"), ("markdown", "The value is {{ hat_first:.0f }}."))
    with pytest.raises(sync.PlaceholderError) as raised:
        sync.sync(pair, timeout=TIMEOUT)
    assert str(raised.value) == ("tools/notebooks/lectures/tiny.py, cell 3: the placeholder {{ hat_first:.0f }} "
                                 "failed in the kernel: NameError: name 'hat_first' is not defined")
    assert not (tmp_path / pair.notebook).exists(), "nothing is written"


def test_a_failing_expression_and_a_malformed_placeholder_are_clear_errors(tmp_path):
    pair = _course(tmp_path, ("code", "x = 'text'"), ("markdown", "Formatted: {{ x:.2f }}."))
    with pytest.raises(sync.PlaceholderError, match=r"cell 3: the placeholder \{\{ x:.2f \}\} failed in the kernel: "
                                                     "ValueError: Unknown format code 'f'"):
        sync.sync(pair, timeout=TIMEOUT)
    pair = _course(tmp_path, ("code", "x = 1"), ("markdown", "Open: {{ x and no end."))
    with pytest.raises(sync.PlaceholderError, match=r"cell 3: a placeholder is not closed on its line"):
        sync.sync(pair, timeout=TIMEOUT)


def test_update_re_renders_edited_prose_from_the_stored_values_and_refuses_a_new_placeholder(tmp_path):
    pair = _course(tmp_path, ("code", "x = 6 * 7"), ("markdown", "x is {{ x }}."))
    sync.sync(pair, timeout=TIMEOUT)
    source = tmp_path / pair.source
    source.write_text(source.read_text().replace("# x is {{ x }}.", "# Now x is {{ x }}, as computed."))
    sync.sync(pair, execute=False)
    assert _markdown(pair)[1].source == "Now x is 42, as computed."
    assert sync.problems(pair) == []
    source.write_text(source.read_text().replace("as computed.", "and twice that is {{ 2 * x }}."))
    with pytest.raises(sync.PlaceholderError, match=r"cell 3: no value for the placeholder \{\{ 2 \* x \}\}; run "
                                                     "without --update"):
        sync.sync(pair, execute=False)


def test_check_reports_rendered_text_edited_by_hand_and_a_source_edited_alone(tmp_path):
    pair = _course(tmp_path, ("code", "x = 6 * 7"), ("markdown", "x is {{ x }}."))
    sync.sync(pair, timeout=TIMEOUT)
    path = tmp_path / pair.notebook
    notebook = nbformat.read(path, as_version=4)
    notebook.cells[2].source = "x is 43."
    nbformat.write(notebook, path)
    assert sync.problems(pair) == [
        "notebooks/tiny.ipynb, cell 3: its text is not its template rendered with its stored values (edited in the "
        "notebook?): run `python tools/notebooks/sync.py tiny`"]
    del notebook.cells[2].metadata["prose"]
    notebook.cells[2].source = "x is {{ x }}."
    nbformat.write(notebook, path)
    assert sync.problems(pair) == ["notebooks/tiny.ipynb, cell 3 holds placeholders that were not rendered: run "
                                   "`python tools/notebooks/sync.py tiny`"]
    sync.sync(pair, timeout=TIMEOUT)
    source = tmp_path / pair.source
    source.write_text(source.read_text().replace("{{ x }}", "{{ x + 1 }}"))
    assert sync.problems(pair) == ["notebooks/tiny.ipynb differs from tools/notebooks/lectures/tiny.py (first at "
                                   "cell 3): edit the source and run `python tools/notebooks/sync.py tiny`"]


def test_release_execute_renders_a_solutions_placeholder_as_sync_does(tmp_path, capsys):
    """``rlfd-teach release --execute`` re-runs a solution through sync's own execution: the released exercise
    says what the new run computed (the rendered text, not the template, which could give an answer away), and
    the solution is byte for byte what sync writes from the same data."""
    pair = _course(tmp_path, ("code", CODE), ("markdown", PROSE), folder="solutions")
    data = tmp_path / "solutions" / "scores.txt"
    data.write_text("409 300 200")
    sync.sync(pair, timeout=TIMEOUT)
    data.write_text("363 300 200")
    folders = ["--solutions", str(tmp_path / "solutions"), "--exercises", str(tmp_path / "exercises")]
    assert rlfd_teach(["release", "--execute", *folders]) == 0
    rendered = "The first episode scores 363 points, the mean is 287.7."
    exercise = nbformat.read(tmp_path / "exercises" / "tiny.ipynb", as_version=4)
    assert exercise.cells[2].source == rendered, "the exercise shows the new run's numbers, not the stored ones"
    assert "prose" not in exercise.cells[2].metadata
    assert release_notebook(nbformat.read(tmp_path / pair.notebook, as_version=4)).cells[2].source == rendered
    released = (tmp_path / pair.notebook).read_bytes()
    sync.sync(pair, timeout=TIMEOUT)
    assert (tmp_path / pair.notebook).read_bytes() == released, "release --execute writes what sync writes"
    assert sync.problems(pair) == []
