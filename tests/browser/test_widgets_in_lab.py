"""The course's widgets in a real browser: JupyterLab in Debian's Chromium, used as a student uses them.

For every scratch notebook, one per widget (and, in CI's weekly job with ``RLFD_BROWSER_RUN_ALL=1``,
every course notebook with widgets, :func:`~.notebooks.course_notebooks`), restart the kernel and
run all cells through the command palette; then no error output, no widget that failed to render,
every dashboard the code builds on the page, each dashboard played (:mod:`.checks`), the probe
cells printing the values the page shows, and no console error.  The course notebooks' own cells
run once per ``make test``, in nbval; every widget they build has its scratch notebook here.  The
test of the test: the same checks flag sliders whose label is not the value the kernel gets, a
failing cell and a console error.

One module, so ``--dist loadscope`` keeps it on one worker with one server and one browser.
"""

import nbformat
import pytest

from .availability import require_playwright
from .notebooks import (ARTIFACTS, DASHBOARDS, PROBE_TAG, ROOT, SCRATCH, artifact_name, course_notebooks,
                        expected_widgets, make_notebook, run_all_course_notebooks, scratch_path, uses_widgets)

require_playwright()
from . import checks  # noqa: E402  (needs playwright)

pytestmark = pytest.mark.xdist_group("browser")

COURSE = [path.as_posix() for path in course_notebooks()]
NOTEBOOKS = [scratch_path(stem) for stem in SCRATCH] + (COURSE if run_all_course_notebooks() else [])

#: How to play each course dashboard: (page, widget, the notebook's folder) -> the values it shows.
PLAY = {
    "rlfd-sigma-explorer": lambda page, widget, folder: checks.check_sigma_explorer(page, widget),
    "rlfd-recorder": checks.check_demonstration_recorder,
    "rlfd-dashboard": lambda page, widget, folder: checks.check_learning_curve_dashboard(page, widget),
    "rlfd-mario-player": checks.check_mario_player,
}


def test_every_widget_notebook_is_found():
    assert set(PLAY) == set(DASHBOARDS.values())
    for stem, notebook in SCRATCH.items():
        assert uses_widgets(notebook) and expected_widgets(notebook) == {DASHBOARDS[stem.removeprefix("scratch_")]}
    assert uses_widgets(make_notebook("from rlfd_teach import plots, widgets"))
    assert expected_widgets(make_notebook("import rlfd_teach.widgets as w\nw.learning_curve_dashboard( )")) == {
        "rlfd-dashboard"}
    prose = make_notebook("import numpy as np")
    prose.cells.insert(0, nbformat.v4.new_markdown_cell("Next time: `rlfd_teach.widgets.sigma_explorer()`."))
    assert not uses_widgets(prose) and expected_widgets(prose) == set()


def test_every_widget_of_the_course_has_its_scratch_notebook():
    """What the course notebooks build is played here, in scratch notebooks, on every make test."""
    built = {css for path in COURSE for css in expected_widgets(nbformat.read(ROOT / path, as_version=4))}
    assert built and built <= {DASHBOARDS[stem.removeprefix("scratch_")] for stem in SCRATCH}
    assert {"rlfd-sigma-explorer", "rlfd-recorder", "rlfd-dashboard", "rlfd-mario-player"} <= built


@pytest.mark.parametrize("notebook", NOTEBOOKS)
def test_widgets_work_as_a_student_sees_them(notebook, open_notebook, lab_root):
    page = open_notebook(notebook)
    page.restart_and_run_all()
    assert page.error_outputs() == [], "Run All showed errors"
    assert page.widget_failures() == [], "a widget did not render"
    expected = expected_widgets(nbformat.read(lab_root / notebook, as_version=4))
    shown, found = {}, set()
    for css_class, play in PLAY.items():
        for number, widget in enumerate(page.widgets(css_class), start=1):
            found.add(css_class)
            shown.update(play(page, widget, (lab_root / notebook).parent))
            page.screenshot(ARTIFACTS / f"{artifact_name(notebook)}--{css_class}-{number}.png", of=widget)
    assert expected <= found, f"the code builds {sorted(expected)}, the page shows {sorted(found)}"
    for probe in page.tagged_cells(PROBE_TAG):
        checks.check_kernel_values(page, probe, shown)
    assert page.console_errors == [], "the browser console shows errors"


def test_the_checks_flag_a_label_that_is_not_the_value_an_error_and_a_console_error(open_notebook):
    page = open_notebook(scratch_path("scratch_test_of_the_test"))
    page.restart_and_run_all()
    assert page.error_outputs() == ["cell 4: ZeroDivisionError: division by zero"]
    case = {name: page.page.locator(f".rlfd-case-{name}") for name in ("honest", "mislabelled", "off-grid")}

    def check(name):
        return checks.check_echoed_slider(page, case[name], "sigma", [case[name].locator(".rlfd-landscape-output")])

    shown = {"honest": check("honest")}
    with pytest.raises(AssertionError, match=r"shows 0\.2 but the kernel received σ = 0\.21 \(as first displayed\)"):
        check("mislabelled")
    with pytest.raises(AssertionError, match=r"shows 0\.2 but the kernel received σ = 0\.2\d+ \(after pressing"):
        check("off-grid")
    probe = page.tagged_cells(PROBE_TAG)[0]
    checks.check_kernel_values(page, probe, shown)
    for name in ("mislabelled", "off-grid"):
        label = checks.Slider(case[name], "rlfd-sigma-slider").shown()
        with pytest.raises(AssertionError, match="the kernel holds"):
            checks.check_kernel_values(page, probe, {name: label})
    assert page.console_errors == []
    page.page.evaluate("console.error('seen by the test, not by a student')")
    assert page.console_errors == ["seen by the test, not by a student"]
