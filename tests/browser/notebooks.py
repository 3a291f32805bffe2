"""The notebooks the browser tests open: course notebooks with widgets, and scratch notebooks of our own.

- :func:`course_notebooks` finds every notebook of ``notebooks/`` and ``solutions/`` whose
  code uses widgets (imports ``rlfd_teach.widgets`` or ``ipywidgets``);
- :func:`expected_widgets` says which of the course's dashboards a notebook must show,
  from the constructors its code calls;
- :func:`throwaway_copy` copies a folder of notebooks with outputs and execution counts
  cleared, so everything the browser shows comes from this run;
- :data:`SCRATCH` are small notebooks written at test time, one per widget, so every
  widget is covered even before a course notebook uses it; :data:`TEST_OF_THE_TEST` holds
  sliders whose label is not the value the kernel gets, and a failing cell;
- :func:`run_all_course_notebooks` says whether the course notebooks themselves are run in the
  browser too (``RLFD_BROWSER_RUN_ALL=1``: CI's weekly job; ``make test`` runs them once, in nbval).

A cell tagged :data:`PROBE_TAG` prints, as JSON, the values the kernel holds; the tests
run it again through the UI after moving the controls.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = ROOT / "test-artifacts" / "browser"
COURSE_FOLDERS = ("notebooks", "solutions")
SCRATCH_FOLDER = "scratch"
PROBE_TAG = "rlfd-probe"
#: ``RLFD_BROWSER_RUN_ALL=1`` adds the course notebooks with widgets to the browser tests (CI's weekly job).
RUN_ALL_VARIABLE = "RLFD_BROWSER_RUN_ALL"

#: Constructor of each course dashboard -> CSS class of the container it displays.
DASHBOARDS = {
    "sigma_explorer": "rlfd-sigma-explorer",
    "demonstration_recorder": "rlfd-recorder",
    "learning_curve_dashboard": "rlfd-dashboard",
    "mario_player": "rlfd-mario-player",
}
USES_WIDGETS = re.compile(r"\brlfd_teach\.widgets\b|\bfrom\s+rlfd_teach\s+import\b[^\n]*\bwidgets\b|\bipywidgets\b")


def code_of(notebook: nbformat.NotebookNode) -> str:
    return "\n".join(cell.source for cell in notebook.cells if cell.cell_type == "code")


def uses_widgets(notebook: nbformat.NotebookNode) -> bool:
    """True when the notebook's code imports or calls ``rlfd_teach.widgets`` or ``ipywidgets``."""
    return bool(USES_WIDGETS.search(code_of(notebook)))


def expected_widgets(notebook: nbformat.NotebookNode) -> set[str]:
    """CSS classes of the dashboards the notebook's code builds (``sigma_explorer(`` -> ``rlfd-sigma-explorer``)."""
    code = code_of(notebook)
    return {css for constructor, css in DASHBOARDS.items() if re.search(rf"\b{constructor}\s*\(", code)}


def course_notebooks(root: Path = ROOT) -> list[Path]:
    """Every course notebook with widgets, as paths relative to ``root`` (e.g. ``notebooks/04_....ipynb``)."""
    found = []
    for folder in COURSE_FOLDERS:
        for path in sorted((root / folder).glob("*.ipynb")):
            if uses_widgets(nbformat.read(path, as_version=4)):
                found.append(path.relative_to(root))
    return found


def run_all_course_notebooks() -> bool:
    """True when the browser tests run the course notebooks with widgets too (``RLFD_BROWSER_RUN_ALL=1``)."""
    return os.environ.get(RUN_ALL_VARIABLE) == "1"


def cleared(notebook: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The notebook with no outputs, execution counts or stored widget state."""
    for cell in notebook.cells:
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
    notebook.metadata.pop("widgets", None)
    return notebook


def throwaway_copy(source: Path, destination: Path) -> Path:
    """Copy the folder ``source`` to ``destination``, notebooks cleared (:func:`cleared`); returns ``destination``."""
    shutil.copytree(source, destination, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    for path in destination.rglob("*.ipynb"):
        nbformat.write(cleared(nbformat.read(path, as_version=4)), path)
    return destination


def make_notebook(*sources: str, probe: str | None = None) -> nbformat.NotebookNode:
    """A python3 notebook of code cells; ``probe`` becomes a last cell tagged :data:`PROBE_TAG`."""
    notebook = nbformat.v4.new_notebook()
    notebook.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
    notebook.cells = [nbformat.v4.new_code_cell(source) for source in sources]
    if probe is not None:
        notebook.cells.append(nbformat.v4.new_code_cell(probe, metadata={"tags": [PROBE_TAG]}))
    return notebook


def write_notebooks(notebooks: dict[str, nbformat.NotebookNode], folder: Path) -> dict[str, Path]:
    """Write ``{stem: notebook}`` as ``folder/stem.ipynb``; returns ``{stem: path}``."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = {}
    for stem, notebook in notebooks.items():
        paths[stem] = folder / f"{stem}.ipynb"
        nbformat.write(notebook, paths[stem])
    return paths


#: One small notebook per course widget, each with a probe of the values its kernel holds.
SCRATCH = {
    "scratch_sigma_explorer": make_notebook(
        "import json\nfrom rlfd_teach.widgets import sigma_explorer",
        "explorer = sigma_explorer(n_trials=2, n_episodes=20)\nexplorer",
        probe='print(json.dumps({"sigma": explorer.sigma.value, "length": explorer.length.value}))',
    ),
    "scratch_demonstration_recorder": make_notebook(
        "import json\nfrom rlfd_teach.widgets import demonstration_recorder",
        "recorder = demonstration_recorder(seed=3)\nrecorder",
        probe='print(json.dumps({"steps": recorder.state.n_steps, "actions": list(recorder.state.actions)}))',
    ),
    "scratch_learning_curve_dashboard": make_notebook(
        "import json\nfrom rlfd_teach.widgets import learning_curve_dashboard",
        "dashboard = learning_curve_dashboard()\ndashboard",
        probe=('print(json.dumps({"length": dashboard.length.value, "sigma": dashboard.sigma.value,\n'
               '                  "trials": dashboard.trials.value, "episodes": dashboard.episodes.value,\n'
               '                  "methods": dashboard.selected_methods()}))'),
    ),
    "scratch_mario_player": make_notebook(
        "import json\nfrom rlfd_teach.widgets import mario_player",
        "player = mario_player()\nplayer",
        probe='print(json.dumps({"steps": player.state.n_steps, "actions": list(player.state.actions)}))',
    ),
}

_ECHOED_SLIDER = '''\
import json
import ipywidgets as widgets
from IPython.display import display


def echoed(case, slider):
    """Wire ``slider`` like the course does: a read-out the callback writes, and an output that depends on it."""
    echo, output = widgets.Label(), widgets.Output()
    slider.add_class("rlfd-sigma-slider")
    echo.add_class("rlfd-sigma-value")
    output.add_class("rlfd-landscape-output")

    def on_change(change=None):
        echo.value = f"σ = {slider.value!r}"
        output.outputs = ({"output_type": "stream", "name": "stdout", "text": f"Φᴰ drawn for σ = {slider.value!r}"},)

    slider.observe(on_change, names="value")
    on_change()
    box = widgets.VBox([widgets.HBox([slider, echo]), output])
    box.add_class(f"rlfd-case-{case}")
    return box
'''

#: The test of the test: the check that passes the course's sliders must flag two of these and pass the honest
#: one; the last cell fails, which Run All must report as an error output.
TEST_OF_THE_TEST = make_notebook(
    _ECHOED_SLIDER,
    'honest = widgets.SelectionSlider(options=[("0.1", 0.1), ("0.2", 0.2), ("0.5", 0.5), ("1.0", 1.0)], value=0.2,\n'
    '                                 description="σ", continuous_update=False)\n'
    'mislabelled = widgets.SelectionSlider(options=[("0.1", 0.1), ("0.2", 0.21), ("0.5", 0.5), ("1.0", 1.0)],\n'
    '                                      value=0.21, description="σ", continuous_update=False)\n'
    'off_grid = widgets.FloatSlider(value=0.2, min=0.0, max=1.0, step=0.03, readout_format=".1f",\n'
    '                               description="σ", continuous_update=False)\n'
    'display(echoed("honest", honest), echoed("mislabelled", mislabelled), echoed("off-grid", off_grid))',
    probe='print(json.dumps({"honest": honest.value, "mislabelled": mislabelled.value, "off-grid": off_grid.value}))',
)
TEST_OF_THE_TEST.cells.append(nbformat.v4.new_code_cell("1 / 0"))


def scratch_path(stem: str) -> str:
    """Where the scratch notebook ``stem`` lies, relative to the server's root folder."""
    return f"{SCRATCH_FOLDER}/{stem}.ipynb"


def write_scratch(root: Path) -> None:
    """Write :data:`SCRATCH` and :data:`TEST_OF_THE_TEST` (as ``scratch_test_of_the_test``) into ``root``."""
    write_notebooks({**SCRATCH, "scratch_test_of_the_test": TEST_OF_THE_TEST}, root / SCRATCH_FOLDER)


def artifact_name(path: str) -> str:
    """The screenshot name of a notebook: ``"scratch/x.ipynb"`` -> ``"scratch__x"`` (in :data:`ARTIFACTS`)."""
    return path.removesuffix(".ipynb").replace("/", "__")
