"""Numbers in a notebook's prose, rendered from the computation: placeholders in markdown, filled by the kernel.

A markdown cell may hold placeholders, ``{{ hat_first }}`` or ``{{ hat_first:.0f }}`` (an f-string's replacement
field: an expression, then optionally ``!r`` and a format spec), one per line's pair of braces.  When the notebook
executes (:func:`execute`), each placeholder is evaluated in the kernel at its cell's position (after every code
cell above it ran), and the cell holds the rendered text; its metadata ``prose`` keeps the template and the value
of each placeholder: ``{"template": text, "values": {field: rendered text}}``.

This is the one way a course notebook is executed: ``tools/notebooks/sync.py`` writes a notebook from its source
through it, and ``rlfd-teach release --execute`` re-runs a solution through it, so the two render the same text.
"""

from __future__ import annotations

import ast
import copy
import re
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbclient.util import ensure_async

#: cell metadata of a rendered markdown cell: {"template": its source's text, "values": {field: rendered text}}
PROSE_KEY = "prose"
#: a placeholder in markdown: ``{{ field }}`` on one line, spaces inside the braces (LaTeX's ``}}`` is not one),
#: the field being an f-string's replacement field
PLACEHOLDER = re.compile(r"\{\{\s(.+?)\s\}\}")
#: the kernel every course notebook runs in
KERNEL_NAME = "python3"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


class PlaceholderError(ValueError):
    """A placeholder that is malformed, has no value, or fails when the kernel evaluates it."""


def fields(text: str) -> list[str]:
    """The placeholders' fields in ``text``, in order, each once.

    Examples
    --------
    >>> fields("first {{ x:.2f }}, then {{ y }} and {{ x:.2f }} again")
    ['x:.2f', 'y']
    """
    return list(dict.fromkeys(match.group(1).strip() for match in PLACEHOLDER.finditer(text)))


def check_template(text: str, where: str) -> list[str]:
    """The fields of ``text``.

    Raises
    ------
    PlaceholderError
        For an opening ``{{ `` without its `` }}`` on the same line, or an empty field, naming ``where``.
    """
    for line in text.splitlines():
        if re.search(r"\{\{\s", PLACEHOLDER.sub("", line)):
            raise PlaceholderError(f"{where}: a placeholder is not closed on its line (write {{{{ field }}}} on one "
                                   f"line): {line.strip()!r}")
    found = fields(text)
    if "" in found:
        raise PlaceholderError(f"{where}: an empty placeholder {{{{ }}}}; write an expression inside it")
    return found


def fill(text: str, values: dict[str, str], where: str) -> str:
    """``text`` with every placeholder replaced by its value.

    Raises
    ------
    PlaceholderError
        For a field that ``values`` lacks, naming ``where`` and the field.

    Examples
    --------
    >>> fill("x is {{ x:.1f }}.", {"x:.1f": "4.2"}, "cell 3")
    'x is 4.2.'
    """
    missing = [field for field in fields(text) if field not in values]
    if missing:
        raise PlaceholderError(f"{where}: no value for the placeholder {{{{ {missing[0]} }}}}; run without "
                               "--update so that the notebook executes and renders it")
    return PLACEHOLDER.sub(lambda match: values[match.group(1).strip()], text)


def template(cell: nbformat.NotebookNode) -> str:
    """The text the source holds for ``cell``: its template when it was rendered, else its text."""
    return cell.metadata.get(PROSE_KEY, {}).get("template", cell.source)


def unrendered(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of ``notebook`` whose rendered cells hold their templates again (and no ``prose`` metadata)."""
    notebook = copy.deepcopy(notebook)
    for cell in notebook.cells:
        cell.source = template(cell)
        cell.metadata.pop(PROSE_KEY, None)
    return notebook


def _f_string(field: str, where: str) -> str:
    """The expression that formats ``field`` as an f-string does (``x:.2f`` -> ``f'''{ x:.2f}'''``)."""
    quotes = "'" * 3
    if quotes in field or "\\" in field:
        raise PlaceholderError(f"{where}: the placeholder {{{{ {field} }}}} may not hold {quotes} or a backslash")
    return f"f{quotes}{{ {field}}}{quotes}"  # the space: a field may start with a brace (a dict)


class RenderingClient(NotebookClient):
    """An nbclient that also renders the placeholders of a markdown cell when the execution reaches it.

    A markdown cell is rendered when its metadata holds ``prose`` (its template). The fields go to the kernel as
    the ``user_expressions`` of a silent, empty execute request: each is evaluated in the namespace the code cells
    above left, and adds no execution count and no output. ``where`` names the notebook in errors.
    """

    where: str = "notebook"

    async def async_execute_cell(self, cell, cell_index, execution_count=None, store_history=True):
        """Render a templated markdown cell; execute any other cell as nbclient does."""
        if cell.cell_type == "markdown" and PROSE_KEY in cell.metadata:
            await self._render(cell, f"{self.where}, cell {cell_index + 1}")
            return cell
        return await super().async_execute_cell(cell, cell_index, execution_count, store_history)

    async def _render(self, cell, where: str) -> None:
        prose = cell.metadata[PROSE_KEY]
        names = check_template(prose["template"], where)
        expressions = {f"field{number}": _f_string(field, where) for number, field in enumerate(names)}
        msg_id = await ensure_async(self.kc.execute("", silent=True, store_history=False,
                                                    user_expressions=expressions))
        reply = await self.async_wait_for_reply(msg_id)
        results = reply["content"].get("user_expressions", {})
        values = {}
        for number, field in enumerate(names):
            result = results.get(f"field{number}", {"ename": "no reply", "evalue": reply["content"].get("status")})
            if result.get("status") != "ok":
                raise PlaceholderError(f"{where}: the placeholder {{{{ {field} }}}} failed in the kernel: "
                                       f"{result.get('ename')}: {result.get('evalue')}")
            values[field] = ast.literal_eval(result["data"]["text/plain"])
        prose["values"] = values
        cell.source = fill(prose["template"], values, where)


def coalesce_streams(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """Join consecutive ``stdout`` (or ``stderr``) outputs of a cell into one.

    How a kernel chunks what a cell prints depends on timing (a loaded machine flushes more often), so without
    this a rerun could store the same text in other pieces and write other bytes.
    """
    for cell in notebook.cells:
        joined = []
        for output in cell.get("outputs", []):
            previous = joined[-1] if joined else None
            if (output.output_type == "stream" and previous is not None and previous.output_type == "stream"
                    and previous.name == output.name):
                previous.text += output.text
            else:
                joined.append(output)
        if "outputs" in cell:
            cell.outputs = joined
    return notebook


def execute(notebook: nbformat.NotebookNode, folder: Path, *, where: str, timeout: int = 600) -> None:
    """Run ``notebook`` top to bottom in a fresh ``python3`` kernel started in ``folder``, in place.

    Every markdown cell with ``prose`` metadata is rendered when the execution reaches it; outputs are stored
    without timing metadata or widget state (a widget's view, which shows nothing without its state, is dropped),
    and each cell's consecutive stream outputs are joined.

    Raises
    ------
    nbclient.exceptions.CellExecutionError
        When a cell raises (the notebook is then partly executed; write nothing).
    PlaceholderError
        When a placeholder fails, naming ``where``, the cell and the expression.
    """
    client = RenderingClient(notebook, kernel_name=KERNEL_NAME, timeout=timeout, startup_timeout=timeout,
                             record_timing=False, store_widget_state=False,
                             resources={"metadata": {"path": str(folder)}})
    client.where = where
    client.execute()
    coalesce_streams(notebook)
    notebook.metadata.pop("widgets", None)
    for cell in notebook.cells:
        for key in ("execution", "ExecuteTime"):
            cell.metadata.pop(key, None)
        if any(WIDGET_VIEW in output.get("data", {}) for output in cell.get("outputs", [])):
            cell.outputs = []
