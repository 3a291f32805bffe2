"""``make lab`` opens the course as a student needs it.

The welcome notebook first, every link reachable, no news prompt, none of nbgrader's instructor menus, and a
predict-then-run answer (a cell with ``jupyter.outputs_hidden``) collapsed until the student asks for it.

The server is started with the Makefile's own options (:func:`~.server.course_lab_options`) in a
throwaway copy of the repository, so what is checked here is what ``make lab`` serves.
"""

import json
import re
import urllib.error
import urllib.parse
import urllib.request

import nbformat
import pytest
from playwright.sync_api import expect

from .availability import require_playwright
from .notebooks import ROOT, make_notebook, scratch_path, write_notebooks

require_playwright()
from .lab import ACTION_TIMEOUT_MS, current_path, wait_for_document  # noqa: E402  (needs playwright)

pytestmark = pytest.mark.xdist_group("browser")

LINK_FOLDERS = ("notebooks", "exercises", "solutions")
MARKDOWN_LINK = re.compile(r"\]\(([^)\s]+)\)")
NEWS_PROMPT = re.compile("official Jupyter news")


def local_links(notebook_path):
    """Every link of the notebook's Markdown cells that is not a URL or an anchor, without its ``#fragment``."""
    notebook = nbformat.read(notebook_path, as_version=4)
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            for target in MARKDOWN_LINK.findall(cell.source):
                if not re.match(r"[a-z]+:|#", target):
                    yield urllib.parse.unquote(target.split("#")[0])


def first_heading(notebook_path) -> str:
    """The text of the notebook's first Markdown heading, up to its first formula: ``04 · The demonstration potential``."""
    notebook = nbformat.read(notebook_path, as_version=4)
    headings = (re.match(r"#+\s*([^$\n]*)", cell.source) for cell in notebook.cells if cell.cell_type == "markdown")
    return next(heading for heading in headings if heading).group(1).strip()  # past the "Generated from" banner


@pytest.mark.parametrize("folder", LINK_FOLDERS)
def test_every_link_between_notebooks_lies_inside_what_make_lab_serves(folder):
    broken = []
    for path in sorted((ROOT / folder).glob("*.ipynb")):
        for target in local_links(path):
            resolved = (path.parent / target).resolve()
            if not resolved.exists() or ROOT.resolve() not in resolved.parents:
                broken.append(f"{path.relative_to(ROOT)} -> {target}")
    assert broken == [], "links that make lab's server cannot open"


def test_the_link_check_sees_links():
    links = list(local_links(ROOT / "notebooks" / "04_demonstrations_and_the_gaussian_potential.ipynb"))
    assert "../exercises/04_demo_potential.ipynb" in links


def test_make_lab_opens_the_welcome_notebook_first(browser, jupyter_lab):
    page = browser.new_page()
    try:
        page.goto(jupyter_lab.url)  # the server's first page, as `make lab` opens it in the browser
        wait_for_document(page, "notebooks/00_welcome.ipynb")
        expect(page.locator(".jp-RenderedMarkdown h1").first).to_be_visible(timeout=ACTION_TIMEOUT_MS)
    finally:
        page.close()


def test_a_lecture_links_to_its_exercise_and_the_exercise_opens(open_notebook):
    page = open_notebook("notebooks/04_demonstrations_and_the_gaussian_potential.ipynb")
    link = page.page.locator(".jp-RenderedMarkdown a", has_text="exercises/04_demo_potential").first
    link.scroll_into_view_if_needed()
    link.click()
    wait_for_document(page.page, "exercises/04_demo_potential.ipynb")
    page.wait_until_idle()
    assert current_path(page.page) == "exercises/04_demo_potential.ipynb"
    title = first_heading(ROOT / "exercises" / "04_demo_potential.ipynb")  # shown only once the exercise is open
    expect(page.page.get_by_role("heading", name=re.compile(f"^{re.escape(title)}"))).to_be_visible(
        timeout=ACTION_TIMEOUT_MS)
    expect(page.page.get_by_role("dialog")).to_have_count(0)  # no "File Load Error"
    assert page.console_errors == [], "the browser console shows errors"


def test_the_news_prompt_is_switched_off(open_notebook, jupyter_lab):
    schema = jupyter_lab.api("settings/@jupyterlab/apputils-extension:notification", prefix="lab/api")["schema"]["properties"]
    assert (schema["fetchNews"]["default"], schema["checkForUpdates"]["default"]) == ("false", False), json.dumps(
        schema)
    page = open_notebook("notebooks/00_welcome.ipynb")
    page.page.wait_for_timeout(2_000)  # the prompt is emitted once the settings have loaded
    expect(page.page.get_by_text(NEWS_PROMPT)).to_have_count(0)


NBGRADER_COMMANDS = ("nbgrader:open-formgrader", "nbgrader:open-create-assignment", "nbgrader:open-course-list",
                     "nbgrader:open-assignment-list")


def test_nbgraders_instructor_tools_are_hidden_from_students(open_notebook, jupyter_lab):
    page = open_notebook("notebooks/00_welcome.ipynb")
    commands = page.page.evaluate("names => names.map(name => window.jupyterapp.commands.hasCommand(name))",
                                  ["docmanager:open", *NBGRADER_COMMANDS])
    assert commands == [True] + [False] * len(NBGRADER_COMMANDS)  # the lab's own commands are there, nbgrader's not
    plugins = page.page.evaluate("() => window.jupyterapp.listPlugins().filter(id => id.includes('nbgrader'))")
    assert plugins == []
    with pytest.raises(urllib.error.HTTPError, match="404"):  # nor is its server side: no formgrader to open
        urllib.request.urlopen(f"{jupyter_lab.url}/formgrader", timeout=5.0)


#: How the course shows a predict-then-run answer: a neutral first line, then the answer.  JupyterLab's placeholder
#: for collapsed outputs shows the first non-empty line of the first output, so that line must not be the answer.
LEAD_IN = "Your prediction, checked:"


def answer_notebook(answer: str) -> nbformat.NotebookNode:
    """A cell shown as usual, then two collapsed answers (``jupyter.outputs_hidden``): with a lead-in line, and without."""
    notebook = make_notebook("print('shown from the start')", f"print({LEAD_IN!r})\nprint({answer!r})",
                             f"print({answer!r})")
    texts = ("shown from the start\n", f"{LEAD_IN}\n{answer}\n", f"{answer}\n")
    for count, (cell, text) in enumerate(zip(notebook.cells, texts), start=1):
        cell.execution_count = count
        cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text=text)]
    for cell in notebook.cells[1:]:
        cell.metadata["jupyter"] = {"outputs_hidden": True}
    return notebook


def test_a_predict_then_run_answer_is_hidden_on_open_and_appears_on_click(open_notebook, lab_root):
    answer = "the answer: 42 episodes"
    write_notebooks({"scratch_hidden_answer": answer_notebook(answer)}, lab_root / "scratch")
    page = open_notebook(scratch_path("scratch_hidden_answer"))
    shown, question, bare = (page.page.locator(".jp-Notebook .jp-CodeCell").nth(index) for index in range(3))
    outputs = {name: cell.locator(".jp-Cell-outputWrapper") for name, cell in (("question", question), ("bare", bare))}
    expect(shown.locator(".jp-OutputArea-output")).to_have_text("shown from the start", timeout=ACTION_TIMEOUT_MS)
    placeholder = question.locator(".jp-OutputPlaceholder")
    expect(placeholder).to_have_text(LEAD_IN)  # collapsed: only the lead-in shows
    expect(outputs["question"]).not_to_contain_text(answer)
    expect(outputs["bare"]).to_contain_text(answer)  # the test of the test: an answer as first line shows when collapsed
    expect(bare.locator(".jp-OutputArea-output")).to_have_count(0)
    placeholder.click()
    expect(question.locator(".jp-OutputArea-output")).to_have_text(f"{LEAD_IN}\n{answer}", timeout=ACTION_TIMEOUT_MS)
    assert page.console_errors == [], "the browser console shows errors"
