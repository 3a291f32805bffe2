"""Write each course notebook from its Jupytext source, execute it, and check that the two agree.

Every notebook in ``notebooks/`` and ``solutions/`` is paired (Jupytext's prefix formats) with a
percent-format script, the one file to edit::

    notebooks/NAME.ipynb  <->  tools/notebooks/lectures/NAME.py
    solutions/NAME.ipynb  <->  tools/notebooks/solutions/NAME.py

The scripts keep prose and code out of the students' folders and open in any editor (and, with
Jupytext installed, in JupyterLab as notebooks).  This tool turns a script into its notebook the way
the course stores notebooks (docs/architecture.md, "Notebooks"): executed top to bottom by nbclient in a fresh
``python3`` kernel started in the notebook's folder, sequential execution counts, no timing metadata,
no stored widget state, stable cell ids (a rerun without changes writes the same bytes), written
atomically with :mod:`rlfd_teach.atomic`.  After a solution changes, ``exercises/`` is released
again (``rlfd-teach release``).

Usage::

    python tools/notebooks/sync.py [NAME ...]           # from the .py: update the cells, execute, write
    python tools/notebooks/sync.py --update [NAME ...]  # prose or metadata edits only: keep the stored outputs
    python tools/notebooks/sync.py --check [NAME ...]   # write nothing; exit 1 listing every disagreement

A NAME is the start of a notebook's name (``03``, ``04_demo``) or of its path (``solutions/04``);
no NAME means every notebook.

Numbers in the prose are rendered, never typed: a markdown cell of the source may hold placeholders,
``{{ hat_first }}`` or ``{{ hat_first:.0f }}`` (an f-string field: an expression, then optionally ``!r`` and a
format spec).  When the notebook executes, each placeholder is evaluated in the kernel at its cell's position
(after every code cell above it ran), and the stored notebook holds the rendered text; the cell's metadata
``prose`` keeps the template and the value of each placeholder, so ``--check`` tells a rendered cell from its
source and ``--update`` can re-render edited prose from the stored values.  A placeholder that fails names the
source, the cell and the expression.  The execution and the rendering are :mod:`rlfd_teach.notebook_prose`'s, which
``rlfd-teach release --execute`` runs too.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import jupytext
import nbformat
from jupytext.combine import combine_inputs_with_outputs

from rlfd_teach.atomic import write_text
from rlfd_teach.notebook_prose import (
    PROSE_KEY,
    PlaceholderError,
    check_template,
    fields,
    fill,
    template,
    unrendered,
)
from rlfd_teach.notebook_prose import execute as run_notebook

REPO = Path(__file__).resolve().parents[2]
#: notebook folder -> folder of its sources, both relative to the repository
SOURCE_FOLDERS = {"notebooks": "tools/notebooks/lectures", "solutions": "tools/notebooks/solutions"}
SOURCE_FORMAT = "py:percent"
BANNER_ID = "source-banner"
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
MAX_BYTES = 2_000_000
#: cell metadata that Jupytext keeps out of the source (it lives in the .ipynb only)
VOLATILE_CELL_METADATA = ("autoscroll", "collapsed", "scrolled", "trusted", "execution", "ExecuteTime")


@dataclass(frozen=True)
class Pair:
    """A notebook and its source, as paths relative to ``root`` (the repository)."""

    root: Path
    notebook: Path
    source: Path

    @property
    def name(self) -> str:
        return self.notebook.stem

    @property
    def formats(self) -> str:
        """The Jupytext pairing stored in the notebook's metadata."""
        return f"{self.notebook.parent.as_posix()}///ipynb,{self.source.parent.as_posix()}///{SOURCE_FORMAT}"

    def matches(self, name: str) -> bool:
        """Whether the command-line NAME selects this pair (start of the name or of either path)."""
        name = name.removesuffix(".ipynb").removesuffix(".py")
        return any(text.startswith(name) for text in
                   (self.name, self.notebook.with_suffix("").as_posix(), self.source.with_suffix("").as_posix()))


def all_pairs(root: Path = REPO) -> list[Pair]:
    """Every notebook and every source, paired by name (a missing half is reported by :func:`problems`)."""
    pairs = []
    for folder, source_folder in SOURCE_FOLDERS.items():
        names = {path.stem for path in (root / folder).glob("*.ipynb")}
        names |= {path.stem for path in (root / source_folder).glob("*.py")}
        pairs += [Pair(root, Path(folder, f"{name}.ipynb"), Path(source_folder, f"{name}.py"))
                  for name in sorted(names)]
    return pairs


def banner(pair: Pair) -> str:
    """The first cell of every notebook: which file to edit, and how to update the notebook from it."""
    return (f"*Generated from `{pair.source.as_posix()}`. Course authors: edit that file, then run "
            f"`python tools/notebooks/sync.py {pair.name}`; edits made only in this notebook are lost.*")


def cells(notebook: nbformat.NotebookNode) -> list[tuple[str, str, dict]]:
    """What source and notebook must agree on: each cell's type, text (a rendered cell's template) and
    (non-volatile) metadata."""
    return [(cell.cell_type, template(cell),
             {key: value for key, value in cell.metadata.items() if key not in (*VOLATILE_CELL_METADATA, PROSE_KEY)})
            for cell in notebook.cells]


def _prepare_prose(notebook: nbformat.NotebookNode, pair: Pair, stored_values: dict | None) -> None:
    """Give every markdown cell that holds placeholders its ``prose`` metadata; with ``stored_values`` (cell id
    -> values of the last execution: the ``--update`` path) render it from them."""
    for number, cell in enumerate(notebook.cells, start=1):
        where = f"{pair.source}, cell {number}"
        names = check_template(cell.source, where) if cell.cell_type == "markdown" else []
        if not names:
            continue
        cell.metadata[PROSE_KEY] = {"template": cell.source, "values": {}}
        if stored_values is not None:
            known = stored_values.get(cell.id, {})
            cell.source = fill(cell.source, known, where)
            cell.metadata[PROSE_KEY]["values"] = {field: known[field] for field in names}


def _rendering_problems(notebook: nbformat.NotebookNode, pair: Pair) -> list[str]:
    """Rendered cells whose text is not their template filled with their stored values, and markdown cells
    that still hold placeholders."""
    found = []
    for number, cell in enumerate(notebook.cells, start=1):
        where = f"{pair.notebook}, cell {number}"
        prose = cell.metadata.get(PROSE_KEY)
        if prose is None:
            if cell.cell_type == "markdown" and fields(cell.source):
                found.append(f"{where} holds placeholders that were not rendered: run "
                             f"`python tools/notebooks/sync.py {pair.name}`")
            continue
        try:
            rendered = fill(prose["template"], prose["values"], where)
        except PlaceholderError as error:
            found.append(str(error))
            continue
        if rendered != cell.source or set(prose["values"]) != set(fields(prose["template"])):
            found.append(f"{where}: its text is not its template rendered with its stored values (edited in the "
                         f"notebook?): run `python tools/notebooks/sync.py {pair.name}`")
    return found


def problems(pair: Pair) -> list[str]:
    """Everything that makes ``pair.notebook`` disagree with ``pair.source``; empty when they agree."""
    notebook_path, source_path = pair.root / pair.notebook, pair.root / pair.source
    if not source_path.exists():
        return [f"{pair.notebook} has no source {pair.source}: create it with "
                f"`jupytext --set-formats {pair.formats} {pair.notebook}`, then add the banner cell"]
    if not notebook_path.exists():
        return [f"{pair.source} has no notebook {pair.notebook}: run `python tools/notebooks/sync.py {pair.name}` "
                "(or delete the source)"]
    source = jupytext.read(source_path)
    notebook = nbformat.read(notebook_path, as_version=4)
    found = []
    if not source.cells or source.cells[0].cell_type != "markdown" or source.cells[0].source != banner(pair):
        found.append(f"{pair.source} must start with the banner cell (markdown): {banner(pair)}")
    if notebook.metadata.get("jupytext", {}).get("formats") != pair.formats:
        found.append(f"{pair.notebook} is not paired with its source: its metadata jupytext.formats must be "
                     f"{pair.formats!r}")
    expected, stored = cells(source), cells(notebook)
    differing = [number for number, (a, b) in enumerate(zip(expected, stored), start=1) if a != b]
    if len(expected) != len(stored) or differing:
        where = f"first at cell {differing[0]}" if differing else f"{len(expected)} cells vs {len(stored)}"
        found.append(f"{pair.notebook} differs from {pair.source} ({where}): edit the source and run "
                     f"`python tools/notebooks/sync.py {pair.name}`")
    return found + _rendering_problems(notebook, pair)


def sync(pair: Pair, *, execute: bool = True, timeout: int = 600) -> nbformat.NotebookNode:
    """Write ``pair.notebook`` from ``pair.source``: cells from the source, then executed (or, with
    ``execute=False``, the stored outputs kept, which is allowed only when no code cell changed)."""
    notebook_path, source_path = pair.root / pair.notebook, pair.root / pair.source
    source = jupytext.read(source_path)
    if not source.cells or source.cells[0].source != banner(pair):
        raise ValueError(f"{pair.source} must start with the banner cell (markdown): {banner(pair)}")
    stored = nbformat.read(notebook_path, as_version=4) if notebook_path.exists() else nbformat.v4.new_notebook()
    stored_values = {cell.get("id"): cell.metadata[PROSE_KEY]["values"]
                     for cell in stored.cells if PROSE_KEY in cell.metadata}
    stored = unrendered(stored)  # cells match their source by text, and a rendered cell's text is its template
    if not execute:
        changed = _changed_code(source, stored)
        if changed:
            raise ValueError(f"{pair.source}: code cell {changed} differs from the stored notebook, so its stored "
                             "outputs would be stale; run without --update to execute the notebook")
    notebook = combine_inputs_with_outputs(source, stored, fmt=SOURCE_FORMAT)
    notebook.metadata["kernelspec"] = dict(KERNELSPEC)
    notebook.metadata.setdefault("jupytext", {})["formats"] = pair.formats
    _stable_ids(notebook, known={cell.get("id") for cell in stored.cells})
    _prepare_prose(notebook, pair, None if execute else stored_values)
    if execute:
        run_notebook(notebook, notebook_path.parent, where=str(pair.source), timeout=timeout)
        _check_outputs(notebook, pair)
    _drop_volatile_metadata(notebook)
    write_notebook(notebook, notebook_path)
    return notebook


def _changed_code(source: nbformat.NotebookNode, stored: nbformat.NotebookNode) -> int | None:
    """The number (1-based, among code cells) of the first code cell whose text is not the stored one."""
    new = [cell.source for cell in source.cells if cell.cell_type == "code"]
    old = [cell.source for cell in stored.cells if cell.cell_type == "code"]
    for number, (a, b) in enumerate(zip(new, old), start=1):
        if a != b:
            return number
    return None if len(new) == len(old) else min(len(new), len(old)) + 1


def _stable_ids(notebook: nbformat.NotebookNode, known: set) -> None:
    """Keep the ids of cells matched to stored ones; derive the others from the cell's text (no random ids)."""
    taken: set[str] = set()
    for index, cell in enumerate(notebook.cells):
        if cell.get("id") not in known or cell.id in taken:
            digest = hashlib.sha1(f"{cell.cell_type}\n{cell.source}".encode()).hexdigest()[:8]
            cell.id = BANNER_ID if index == 0 else digest if digest not in taken else f"{digest}-{index}"
        taken.add(cell.id)


def _check_outputs(notebook: nbformat.NotebookNode, pair: Pair) -> None:
    """Refuse what nbval or a reader would trip over."""
    count = 0
    for number, cell in enumerate(notebook.cells, start=1):
        if cell.cell_type != "code":
            continue
        count += 1
        where = f"{pair.source}, cell {number}"
        if cell.execution_count not in (None, count):
            raise RuntimeError(f"{where} has execution count {cell.execution_count}, expected {count}")
        shows_figure = any("image/png" in output.get("data", {}) for output in cell.outputs)
        if shows_figure and cell.source.rstrip().splitlines()[-1].strip() != "plt.show()":
            # nbval's kernel does not honour a trailing ';', so the figure's last call would print its repr
            raise RuntimeError(f"{where} draws a figure but does not end with plt.show()")
        for output in cell.outputs:
            if output.get("output_type") == "stream" and output.get("name") == "stderr" and "Warning" in output.text:
                raise RuntimeError(f"{where} printed a warning (nbval would compare it):\n{output.text}")


def _drop_volatile_metadata(notebook: nbformat.NotebookNode) -> None:
    notebook.metadata.pop("widgets", None)
    for cell in notebook.cells:
        for key in ("execution", "ExecuteTime"):
            cell.metadata.pop(key, None)


def write_notebook(notebook: nbformat.NotebookNode, path: Path) -> int:
    """Validate ``notebook`` and write it atomically as nbformat does (plus a final newline); return its size."""
    nbformat.validate(notebook)
    text = nbformat.writes(notebook) + "\n"
    size = len(text.encode("utf-8"))
    if size > MAX_BYTES:
        raise RuntimeError(f"{path.name} would be {size / 1e6:.2f} MB, above the course's 2 MB limit; "
                           "make its figures smaller")
    write_text(path, text, make_parents=False)
    return size


def select(names: list[str], pairs: list[Pair]) -> list[Pair]:
    """The pairs the command line names (all of them without names); an unknown name is an error."""
    if not names:
        return pairs
    chosen = [pair for pair in pairs if any(pair.matches(name) for name in names)]
    unknown = [name for name in names if not any(pair.matches(name) for pair in pairs)]
    if unknown:
        known = ", ".join(pair.notebook.with_suffix("").as_posix() for pair in pairs)
        raise SystemExit(f"sync.py: no notebook matches {', '.join(unknown)}; the notebooks are: {known}")
    return chosen


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("names", nargs="*", metavar="NAME", help="start of a notebook's name or path (default: all)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--update", action="store_true",
                      help="do not execute: take the cells from the source and keep the stored outputs")
    mode.add_argument("--check", action="store_true",
                      help="write nothing; exit 1 when a notebook and its source disagree")
    parser.add_argument("--timeout", type=int, default=600, help="seconds one cell may run (default 600)")
    args = parser.parse_args(argv)
    pairs = select(args.names, all_pairs())
    if args.check:
        found = [problem for pair in pairs for problem in problems(pair)]
        print("\n".join(found) or f"{len(pairs)} notebooks agree with their sources")
        return 1 if found else 0
    for pair in pairs:
        started = time.perf_counter()
        sync(pair, execute=not args.update, timeout=args.timeout)
        ran = "kept outputs" if args.update else f"executed in {time.perf_counter() - started:.1f} s"
        print(f"wrote {pair.notebook} from {pair.source} ({ran})")
    if any(pair.notebook.parts[0] == "solutions" for pair in pairs):
        from rlfd_teach.cli import main as rlfd_teach

        return rlfd_teach(["release", "--solutions", str(REPO / "solutions"), "--exercises", str(REPO / "exercises")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
