"""``rlfd-teach release``: write the student notebooks in ``exercises/`` from ``solutions/``.

Each exercise has one source, its notebook in ``solutions/``, whose answers sit
between nbgrader's ``### BEGIN SOLUTION`` / ``### END SOLUTION`` markers (see
:mod:`rlfd_teach.nbgrader_cells`).  Releasing a notebook

* replaces every answer by ``# YOUR CODE HERE`` / ``raise NotImplementedError()``
  (indented like its marker; a Markdown answer by ``YOUR ANSWER HERE``),
* deletes hidden tests (``### BEGIN HIDDEN TESTS`` … ``### END HIDDEN TESTS``),
* clears outputs and execution counts, drops timing and widget metadata,
* locks the test cells (not deletable, not editable), as nbgrader does,
* stamps answer, test and locked cells with nbgrader's ``cell_type`` and
  ``checksum``, so the exercise is byte for byte what ``nbgrader
  generate_assignment`` makes and ``nbgrader validate`` catches an edited test
  cell,
* drops the notebook's Jupytext pairing (``metadata.jupytext``): exercises are
  plain notebooks, whatever their source is paired with.

The output is a pure function of the source, byte for byte, so
``rlfd-teach release --check`` can tell whether ``exercises/`` is stale, and
fails (exit status 1, listing the files) when it is.
"""

from __future__ import annotations

import argparse
import copy
from pathlib import Path

import nbformat

from . import nbgrader_cells as nbgrader
from . import notebook_prose
from .atomic import write_text

SOLUTIONS, EXERCISES = Path("solutions"), Path("exercises")
#: cell metadata an exercise does not carry: timing and view state, and ``prose`` (the template that
#: tools/notebooks/sync.py rendered a markdown cell from: the exercise shows the rendered text, and the template
#: of an answer cell would give the answer away)
_VOLATILE_CELL_METADATA = ("execution", "ExecuteTime", "collapsed", "scrolled", "prose")


def release_notebook(notebook: nbformat.NotebookNode, name: str = "notebook") -> nbformat.NotebookNode:
    """The student version of a solution notebook (the input is not modified).

    Raises
    ------
    ValueError
        Naming the notebook and the cell, for markers that do not pair up or sit
        in a cell without the matching nbgrader metadata, and for missing or
        repeated ``grade_id``.
    """
    released = copy.deepcopy(notebook)
    released.metadata.pop("widgets", None)
    released.metadata.pop("jupytext", None)
    grade_ids: set[str] = set()
    for number, cell in enumerate(released.cells, start=1):
        where = f"{name}, cell {number}"
        try:
            _release_cell(cell, grade_ids)
        except nbgrader.MarkerError as error:
            raise ValueError(f"{where}: {error}") from None
    return released


def _release_cell(cell, grade_ids: set[str]) -> None:
    info, source = nbgrader.metadata(cell), nbgrader.source_text(cell)
    if info.get("solution") or info.get("grade"):
        grade_id = info.get("grade_id")
        if not grade_id:
            raise nbgrader.MarkerError("an nbgrader cell needs a grade_id in its metadata")
        if grade_id in grade_ids:
            raise nbgrader.MarkerError(f"grade_id {grade_id!r} is used by an earlier cell; grade_ids must be unique")
        grade_ids.add(grade_id)
        if info.get("grade") and "points" not in info:
            raise nbgrader.MarkerError(f"the graded cell {grade_id!r} has no points in its metadata")
    if nbgrader.has_markers(source, nbgrader.BEGIN_SOLUTION) and not nbgrader.is_answer_cell(cell):
        raise nbgrader.MarkerError(f"{nbgrader.BEGIN_SOLUTION!r} in a cell whose nbgrader metadata is not "
                                   "solution: true (make it an answer cell)")
    if nbgrader.has_markers(source, nbgrader.BEGIN_HIDDEN_TESTS) and not info.get("grade"):
        raise nbgrader.MarkerError(f"{nbgrader.BEGIN_HIDDEN_TESTS!r} in a cell whose nbgrader metadata is not "
                                   "grade: true (make it a test cell)")
    if nbgrader.is_answer_cell(cell):
        stub = nbgrader.CODE_STUB if cell.cell_type == "code" else nbgrader.MARKDOWN_STUB
        if nbgrader.has_markers(source, nbgrader.BEGIN_SOLUTION) or nbgrader.has_markers(source, nbgrader.END_SOLUTION):
            source = nbgrader.replace_regions(source, nbgrader.BEGIN_SOLUTION, nbgrader.END_SOLUTION,
                                              lambda indent: [indent + line for line in stub])
        else:
            source = "\n".join(stub)  # nbgrader: an answer cell without markers is all answer
    source = nbgrader.replace_regions(source, nbgrader.BEGIN_HIDDEN_TESTS, nbgrader.END_HIDDEN_TESTS, lambda _: [])
    cell.source = source
    for key in _VOLATILE_CELL_METADATA:
        cell.metadata.pop(key, None)
    if cell.cell_type == "code":
        cell.outputs, cell.execution_count = [], None
    if info.get("locked") and not info.get("solution"):
        cell.metadata["editable"], cell.metadata["deletable"] = False, False
    elif info.get("solution"):
        cell.metadata["deletable"] = False
    if info.get("solution") or info.get("grade") or nbgrader.is_locked(cell):
        cell.metadata["nbgrader"] = {**info, "cell_type": cell.cell_type, "checksum": nbgrader.checksum(cell)}


def render(notebook: nbformat.NotebookNode) -> str:
    """The notebook as nbformat writes it (sorted keys, one-space indent) plus a final newline."""
    nbformat.validate(notebook)
    return nbformat.writes(notebook, version=4) + "\n"


def released_text(solution: Path) -> str:
    """The exercise notebook of ``solution``, as text."""
    return render(release_notebook(nbformat.read(solution, as_version=4), name=str(solution)))


def _pairs(solutions: Path, exercises: Path) -> list[tuple[Path, Path]]:
    if not solutions.is_dir():
        raise FileNotFoundError(f"no solutions folder at {solutions} (run from the course's root, "
                                "or pass --solutions DIR)")
    return [(path, exercises / path.name) for path in sorted(solutions.glob("*.ipynb"))]


def _orphans(solutions: Path, exercises: Path) -> list[Path]:
    sources = {path.name for path in solutions.glob("*.ipynb")}
    return sorted(path for path in exercises.glob("*.ipynb") if path.name not in sources)


def stale(solutions: Path = SOLUTIONS, exercises: Path = EXERCISES) -> list[str]:
    """What ``release`` would change, one line per file (empty when ``exercises/`` is up to date)."""
    problems = []
    for solution, exercise in _pairs(solutions, exercises):
        if not exercise.exists():
            problems.append(f"{exercise} is missing (its source is {solution})")
        elif exercise.read_text(encoding="utf-8") != released_text(solution):
            problems.append(f"{exercise} is out of date with {solution}")
    problems += [f"{orphan} has no source in {solutions}/" for orphan in _orphans(solutions, exercises)]
    return problems


def release(solutions: Path = SOLUTIONS, exercises: Path = EXERCISES) -> list[Path]:
    """Write every exercise whose content changed and delete exercises without a source; return the changes."""
    changed = []
    for solution, exercise in _pairs(solutions, exercises):
        text = released_text(solution)
        if not exercise.exists() or exercise.read_text(encoding="utf-8") != text:
            changed.append(write_text(exercise, text))
    for orphan in _orphans(solutions, exercises):
        orphan.unlink()
        changed.append(orphan)
    return changed


def execute_in_place(path: Path, timeout: int = 600) -> None:
    """Run a solution notebook top to bottom and save it with its outputs and its prose rendered.

    The run is :func:`rlfd_teach.notebook_prose.execute`, the one that ``tools/notebooks/sync.py`` uses: a
    markdown cell's placeholders (its ``prose`` template) are rendered from the kernel's values when the execution
    reaches it, so the released exercise says what this run computed.  No timing or widget metadata is stored; a
    cell or a placeholder that fails stops the run (the file is then left as it was).
    """
    notebook = nbformat.read(path, as_version=4)
    notebook_prose.execute(notebook, Path(path).parent, where=str(path), timeout=timeout)
    write_text(path, render(notebook))


def register(subparsers) -> None:
    """Add the ``release`` command (``--check``, ``--execute``) to the ``rlfd-teach`` command line."""
    parser = subparsers.add_parser(
        "release", help="write exercises/ from solutions/ (answers and hidden tests removed)",
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 and list the stale files when exercises/ is out of date")
    parser.add_argument("--execute", action="store_true",
                        help="first re-run every solution notebook in place (outputs stored, prose rendered)")
    parser.add_argument("--solutions", type=Path, default=SOLUTIONS, help="folder of solution notebooks")
    parser.add_argument("--exercises", type=Path, default=EXERCISES, help="folder of exercise notebooks")
    parser.set_defaults(func=main)


def main(args) -> int:
    """``rlfd-teach release``: write ``exercises/`` from ``solutions/``, or with ``--check`` list what is stale.

    With ``--execute`` every solution is first re-run in place, its prose rendered as
    ``tools/notebooks/sync.py`` renders it; one that raises (a cell or a placeholder)
    stops the command before anything is released.

    Returns
    -------
    int
        The exit status: 0 when done (or up to date), 1 when ``--check`` finds stale
        files or a solution raised.
    """
    if args.check:
        problems = stale(args.solutions, args.exercises)
        for problem in problems:
            print(problem)
        if problems:
            print(f"{len(problems)} stale file(s): run `rlfd-teach release`")
        return 1 if problems else 0
    if args.execute:
        from nbclient.exceptions import CellExecutionError

        for solution, _ in _pairs(args.solutions, args.exercises):
            print(f"executing {solution}")
            try:
                execute_in_place(solution)
            except (CellExecutionError, notebook_prose.PlaceholderError) as error:
                print(f"{solution} raised while executing; nothing was released:\n{error}")
                return 1
    changed = release(args.solutions, args.exercises)
    print("\n".join(f"wrote {path}" if path.exists() else f"deleted {path}" for path in changed)
          or f"{args.exercises}/ is up to date")
    return 0
