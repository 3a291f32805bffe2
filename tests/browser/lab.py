"""One notebook open in JupyterLab, driven as a student drives it: the command palette, clicks, keys.

The page's JupyterLab application is exposed (``--LabApp.expose_app_in_browser``) only to
*read* state -- is the kernel idle, which cells have run, which outputs are errors.  Every
action goes through the UI, by what JupyterLab 4.x keeps stable from one minor release to the
next: the command palette (Ctrl+Shift+C, type a command's label, Enter), keyboard shortcuts
and clicks on cells.  Menus are not used: JupyterLab 4.7 changed the ARIA role of the Kernel
menu's items (``menuitem`` -> ``menuitemcheckbox``), which broke every test that looked them up.
"""

from __future__ import annotations

import re
from pathlib import Path

from playwright.sync_api import Locator, Page, expect

RUN_ALL_TIMEOUT_MS = 600_000
ACTION_TIMEOUT_MS = 120_000

# The open notebook: kernel status and, per cell, what the tests need (outputs only as a list of errors).
_NOTEBOOK_STATE = """() => {
  const panel = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  const kernel = panel && panel.sessionContext && panel.sessionContext.session
                 && panel.sessionContext.session.kernel;
  if (!panel || !panel.content || !panel.content.widgets || !kernel) return null;
  const cells = panel.content.widgets.map((cell, index) => {
    const code = cell.model.type === 'code';
    const outputs = code ? cell.model.outputs.toJSON() : [];
    return {
      index, code, source: cell.model.sharedModel.getSource(), tags: cell.model.getMetadata('tags') || [],
      count: code ? cell.model.executionCount : null,
      running: code && cell.node.querySelector('.jp-InputPrompt').textContent.includes('*'),
      errors: outputs.filter(o => o.output_type === 'error').map(o => `${o.ename}: ${o.evalue}`),
    };
  });
  return {kernel: kernel.status, cells};
}"""

_KERNEL_IDLE = f"() => {{ const state = ({_NOTEBOOK_STATE})(); return state && state.kernel === 'idle'; }}"

# Every non-empty code cell has run (or one failed, which stops Run All), and the kernel is idle.
_RUN_ALL_FINISHED = f"""() => {{
  const state = ({_NOTEBOOK_STATE})();
  if (!state || state.kernel !== 'idle') return false;
  const code = state.cells.filter(cell => cell.code && cell.source.trim());
  if (code.some(cell => cell.errors.length)) return true;
  return code.every(cell => cell.count !== null && !cell.running);
}}"""

_CELL_FINISHED = f"""([index, before]) => {{
  const state = ({_NOTEBOOK_STATE})();
  const cell = state && state.cells[index];
  return state && state.kernel === 'idle' && cell.count !== null && cell.count !== before && !cell.running;
}}"""

_CELL_TEXT = """(index) => {
  const cell = window.jupyterapp.shell.currentWidget.content.widgets[index];
  return cell.model.outputs.toJSON().map(o => o.output_type === 'stream' ? o.text
      : (o.data && o.data['text/plain']) || '').map(t => Array.isArray(t) ? t.join('') : t).join('');
}"""

# The document shown in the main area: its path relative to the server's root, or null.
_CURRENT_PATH = """() => {
  const widget = window.jupyterapp && window.jupyterapp.shell.currentWidget;
  return (widget && widget.context && widget.context.path) || null;
}"""


def current_path(page: Page) -> str | None:
    """The path of the document JupyterLab shows (``notebooks/00_welcome.ipynb``), or None."""
    return page.evaluate(_CURRENT_PATH)


def wait_for_document(page: Page, path: str, timeout_ms: float = ACTION_TIMEOUT_MS) -> None:
    """Wait until JupyterLab shows the document ``path`` (relative to the server's root)."""
    page.wait_for_function(f"(path) => ({_CURRENT_PATH})() === path", arg=path, timeout=timeout_ms)


# What ipywidgets shows instead of a widget that failed to render.
WIDGET_FAILURES = re.compile(r"Error displaying widget|Failed to (load|create) (model|view)|Loading widget\.\.\.")


class NotebookPage:
    """A notebook open in JupyterLab in one browser page.

    Parameters
    ----------
    page : playwright.sync_api.Page
    base_url : str
        The server, e.g. ``http://127.0.0.1:8888``.
    path : str
        The notebook, relative to the server's root folder.

    Attributes
    ----------
    console_errors : list of str
        Every console error and uncaught exception of the page, in order.
    """

    def __init__(self, page: Page, base_url: str, path: str):
        self.page, self.path = page, path
        self.console_errors: list[str] = []
        page.on("console", lambda message: message.type == "error" and self.console_errors.append(message.text))
        page.on("pageerror", lambda error: self.console_errors.append(f"uncaught {error}"))
        page.goto(f"{base_url}/lab/tree/{path}?reset")  # ?reset: a fresh workspace, no other tabs
        self.page.wait_for_function(_KERNEL_IDLE, timeout=ACTION_TIMEOUT_MS)
        left_panel = page.locator(".jp-SideBar.jp-mod-left .lm-TabBar-tab.lm-mod-current")
        if left_panel.count():
            left_panel.click()  # fold the file browser away: the notebook gets the width a student gives it

    def state(self) -> dict:
        return self.page.evaluate(_NOTEBOOK_STATE)

    def wait_until_idle(self, timeout_ms: float = ACTION_TIMEOUT_MS) -> None:
        self.page.wait_for_function(_KERNEL_IDLE, timeout=timeout_ms)

    def run_command(self, label: str) -> None:
        """Run a command from the palette: Ctrl+Shift+C, type ``label``, check it is the first match, Enter."""
        self.page.keyboard.press("Control+Shift+C")
        search = self.page.locator(".lm-CommandPalette-input")
        expect(search).to_be_focused(timeout=ACTION_TIMEOUT_MS)
        search.fill(label)
        first = self.page.locator(".lm-CommandPalette-item.lm-mod-active .lm-CommandPalette-itemLabel")
        expect(first).to_have_text(re.compile(rf"^{re.escape(label)}"), timeout=ACTION_TIMEOUT_MS)
        self.page.keyboard.press("Enter")

    def confirm(self) -> None:
        """Press Enter in the dialog that opens (its default button), and wait until it has closed."""
        dialog = self.page.get_by_role("dialog")
        expect(dialog).to_be_visible(timeout=ACTION_TIMEOUT_MS)
        self.page.keyboard.press("Enter")
        expect(dialog).to_have_count(0, timeout=ACTION_TIMEOUT_MS)

    def restart_and_run_all(self, timeout_ms: float = RUN_ALL_TIMEOUT_MS) -> None:
        """Restart Kernel and Run All Cells… from the palette, confirm, and wait until every cell has run."""
        self.run_command("Restart Kernel and Run All Cells")
        self.confirm()
        self.page.wait_for_function(_RUN_ALL_FINISHED, timeout=timeout_ms)

    def error_outputs(self) -> list[str]:
        """``"cell 3: ValueError: ..."`` for every error output of the notebook."""
        return [f"cell {cell['index'] + 1}: {error}" for cell in self.state()["cells"] for error in cell["errors"]]

    def widget_failures(self) -> list[str]:
        """Texts ipywidgets shows in place of a widget that did not render."""
        outputs = self.page.locator(".jp-Notebook .jp-OutputArea-output", has_text=WIDGET_FAILURES)
        return [text.strip()[:200] for text in outputs.all_inner_texts()]

    def tagged_cells(self, tag: str) -> list[int]:
        return [cell["index"] for cell in self.state()["cells"] if tag in cell["tags"]]

    def run_cell(self, index: int, timeout_ms: float = ACTION_TIMEOUT_MS) -> str:
        """Select cell ``index`` (a click on its prompt), run it with Ctrl+Enter; returns its text output."""
        before = self.state()["cells"][index]["count"]
        self.page.locator(".jp-Notebook .jp-Cell").nth(index).locator(".jp-InputPrompt").click()
        self.page.keyboard.press("Control+Enter")
        self.page.wait_for_function(_CELL_FINISHED, arg=[index, before], timeout=timeout_ms)
        return self.page.evaluate(_CELL_TEXT, index)

    def widgets(self, css_class: str) -> list[Locator]:
        """Every displayed widget with CSS class ``css_class``, in notebook order."""
        return self.page.locator(f".jp-Notebook .{css_class}").all()

    def screenshot(self, path: Path, of: Locator | None = None) -> None:
        """Save a PNG of the page as shown (or of one element, scrolled into view)."""
        path.parent.mkdir(parents=True, exist_ok=True)
        (of or self.page).screenshot(path=str(path))
