"""Every notebook states its study time in one format, and lecture 00's study-time table is what its generator makes
of the headers as they are (issue 23, point 6).

The generator is the code cell of ``notebooks/00_welcome.ipynb`` that builds ``study_table``: it reads the line
``**Study time:** about N minutes`` (optionally ``(+M optional)``) of each lecture's and each exercise's header and
totals them per stage and for the course. These tests run that very cell (no second parser), in the notebooks'
folder as the notebook does.
"""

from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
WELCOME = ROOT / "notebooks" / "00_welcome.ipynb"
NOTEBOOKS = sorted(path for folder in ("notebooks", "solutions", "exercises")
                   for path in (ROOT / folder).glob("[0-9][0-9]_*.ipynb"))


@pytest.fixture(scope="module")
def generator():
    """The namespace left by 00's study-time cell, run in ``notebooks/`` on today's notebooks."""
    [cell] = [cell for cell in nbformat.read(WELCOME, as_version=4).cells
              if cell.cell_type == "code" and "study_table =" in cell.source]
    namespace = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(ROOT / "notebooks")
        exec(compile(cell.source, f"{WELCOME.name}, the study-time cell", "exec"), namespace)
    return namespace


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda path: f"{path.parent.name}/{path.stem}")
def test_every_notebook_states_its_study_time_once_in_the_one_format(generator, path):
    core, optional = generator["study_time"](path)  # raises, naming the notebook, unless exactly one line
    assert core > 0 and optional >= 0


def test_a_header_without_the_line_is_refused_naming_the_notebook(generator, tmp_path):
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("*banner*"),
                                               nbformat.v4.new_markdown_cell("# 99 · X\n\n**Study time.** About 5.")])
    path = tmp_path / "99_x.ipynb"
    nbformat.write(notebook, path)
    with pytest.raises(ValueError, match=r"99_x.ipynb: its header must state its study time once.*it has 0"):
        generator["study_time"](path)


def test_lecture_00s_table_is_what_the_generator_makes_of_todays_headers(generator):
    [cell] = [cell for cell in nbformat.read(WELCOME, as_version=4).cells
              if "{{ study_table }}" in cell.metadata.get("prose", {}).get("template", "")]
    assert cell.metadata["prose"]["values"]["study_table"] == generator["study_table"], (
        "a header's study time changed since lecture 00 was executed: run `python tools/notebooks/sync.py 00`")
    assert generator["study_table"] in cell.source
    stages = [line.split("|")[1].strip() for line in generator["study_table"].splitlines()[2:]]
    assert stages == [f"{stage:02d}" for stage in range(11)] + ["all"], "a row per stage, then the course's total"
