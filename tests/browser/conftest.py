"""Fixtures: Chromium through Playwright, a JupyterLab server on a throwaway copy, one page per notebook.

Without Chromium the tests skip and say why; with ``RLFD_REQUIRE_BROWSER=1`` (``.ci/run``)
they fail instead (:mod:`.availability`).
Every browser, server and kernel started here is stopped by a fixture's teardown, also when
a test fails.  Each notebook's page is saved as a PNG under ``test-artifacts/browser/``.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from .availability import require_chromium
from .notebooks import ARTIFACTS, ROOT, artifact_name, throwaway_copy, write_scratch
from .server import JupyterLab

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run"]
VIEWPORT = {"width": 1280, "height": 1400}
#: What ``make lab`` serves and reads, copied for the tests (notebook folders with their outputs cleared).
NOTEBOOK_FOLDERS = ("notebooks", "exercises", "solutions")
LAB_FILES = ("Makefile", "jupyter")


@pytest.fixture(scope="module")
def browser():
    """Headless Chromium, driven by Playwright."""
    chromium_path = require_chromium()
    from playwright.sync_api import sync_playwright

    playwright = sync_playwright().start()
    try:
        chromium = playwright.chromium.launch(executable_path=str(chromium_path), args=CHROMIUM_ARGS)
    except BaseException:
        playwright.stop()
        raise
    yield chromium
    try:
        chromium.close()
    finally:
        playwright.stop()


@pytest.fixture(scope="module")
def lab_root(tmp_path_factory) -> Path:
    """A throwaway copy of the repository as ``make lab`` serves it, plus ``scratch/`` with our own notebooks."""
    root = tmp_path_factory.mktemp("lab") / "root"
    for folder in NOTEBOOK_FOLDERS:
        throwaway_copy(ROOT / folder, root / folder)
    for name in LAB_FILES:
        (shutil.copytree if (ROOT / name).is_dir() else shutil.copy2)(ROOT / name, root / name)
    write_scratch(root)
    return root


@pytest.fixture(scope="module")
def jupyter_lab(browser, lab_root):
    """JupyterLab as ``make lab`` starts it, serving :func:`lab_root` (started once a browser is there to use it)."""
    server = JupyterLab(lab_root, home=lab_root.parent / "jupyter", log=lab_root.parent / "jupyter-lab.log")
    yield server
    server.stop()


@pytest.fixture
def open_notebook(browser, jupyter_lab):
    """``open_notebook("scratch/x.ipynb")`` -> a :class:`~.lab.NotebookPage` in a fresh browser context.

    At teardown the page is saved to ``test-artifacts/browser/<folder>__<notebook>.png`` and
    closed, and every kernel of the server is shut down.
    """
    from .lab import NotebookPage  # imports playwright, which the browser fixture has found

    opened = []

    def open_(path: str) -> NotebookPage:
        context = browser.new_context(viewport=VIEWPORT)
        opened.append((context, path))
        return NotebookPage(context.new_page(), jupyter_lab.url, path)

    yield open_
    try:
        for context, path in opened:
            try:
                ARTIFACTS.mkdir(parents=True, exist_ok=True)
                context.pages[0].screenshot(path=str(ARTIFACTS / f"{artifact_name(path)}.png"))
            finally:
                context.close()
    finally:
        jupyter_lab.shut_down_kernels()
