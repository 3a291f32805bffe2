"""The pieces every dashboard is built from: exact-valued sliders, read-outs, figure areas.

Two promises the browser tests rely on:

- a slider's value is one of a fixed list of options (``SelectionSlider``: the browser
  sends an *index*, the kernel looks the option up), so the kernel receives exactly
  ``0.2`` -- never ``0.20000000001`` or ``0.21``;
- every control carries a stable CSS class (``rlfd-...``) and the value the kernel
  last received is echoed in a small read-out, with the same formatting as the
  slider's label (``repr`` of the float: the shortest text that *is* that float).

Figures are rendered to PNG and placed into an ``ipywidgets.Output`` by setting its
``outputs`` in one assignment: no ``clear_output`` flicker, no dependence on which
cell is running, and testable without a browser.  :func:`static_picture` stacks the
figures a dashboard shows into one still PNG: a stored notebook (or GitHub's rendering of
it) keeps no widget, but it keeps that picture.
"""

from __future__ import annotations

import base64
import io

import ipywidgets as widgets
import matplotlib.image
import numpy as np
from IPython.display import Image, display
from matplotlib.figure import Figure

from ..domains.cartpole import PAPER

#: σ values offered by the σ sliders: a 1-2-5 sequence around the paper's σ = 0.2 (Cart Pole)
#: and 0.5 (Mario).  Written out as literals so that 0.2 here *is* the float 0.2.
SIGMA_OPTIONS = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)

#: Demonstration lengths 1, 2, 4, ..., 4096: the x axis of the paper's Figure 2.
LENGTH_OPTIONS = tuple(2**k for k in range(13))

#: The demonstration length of the paper's Figure 1 ("an expert demonstration of 128 steps").
DEFAULT_LENGTH = 128

FIGURE_DPI = 90


def format_value(value) -> str:
    """How sliders and read-outs show a value: ``repr`` for floats (``0.2``), ``str`` otherwise."""
    return repr(float(value)) if isinstance(value, float) else str(value)


def selection_slider(description: str, options, value, css_class: str, **layout) -> widgets.SelectionSlider:
    """A slider over a fixed list of ``options``, labelled with :func:`format_value`.

    The value the kernel receives is always one of ``options`` itself.  It reports on
    release (``continuous_update=False``), so dragging does not queue a computation per tick.
    """
    slider = widgets.SelectionSlider(
        description=description,
        options=[(format_value(option), option) for option in options],
        value=value,
        continuous_update=False,
        style={"description_width": "initial"},
        layout=widgets.Layout(width="420px", **layout),
    )
    slider.add_class(css_class)
    return slider


def sigma_slider(value: float = PAPER.sigma) -> widgets.SelectionSlider:
    """σ of Σ = σI, a variance (CSS class ``rlfd-sigma-slider``); default the paper's Cart Pole σ = 0.2."""
    return selection_slider("σ (variance of Σ = σI)", SIGMA_OPTIONS, value, "rlfd-sigma-slider")


def length_slider(value: int = DEFAULT_LENGTH) -> widgets.SelectionSlider:
    """Demonstration length in steps, 1 ... 4096 in powers of 2 (CSS class ``rlfd-length-slider``)."""
    return selection_slider("demonstration length (steps)", LENGTH_OPTIONS, value, "rlfd-length-slider")


def label(css_class: str, text: str = "") -> widgets.Label:
    """A one-line text read-out with a CSS class, e.g. the ``σ = 0.2`` the kernel received."""
    readout = widgets.Label(value=text)
    readout.add_class(css_class)
    return readout


def step_count_text(state) -> str:
    """The read-out of a recording widget: "steps recorded: N" (the browser tests read N)."""
    return f"steps recorded: {state.n_steps}"


def button(description: str, css_class: str, tooltip: str = "", **kwargs) -> widgets.Button:
    """A button with a stable description and CSS class, wide enough for its whole description."""
    kwargs.setdefault("layout", widgets.Layout(width="auto"))
    control = widgets.Button(description=description, tooltip=tooltip or description, **kwargs)
    control.add_class(css_class)
    return control


def figure_output(css_class: str) -> widgets.Output:
    """An ``Output`` area that holds one figure at a time."""
    output = widgets.Output()
    output.add_class(css_class)
    return output


def figure_png(figure: Figure) -> bytes:
    """The figure as PNG bytes (at :data:`FIGURE_DPI`)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=FIGURE_DPI)
    return buffer.getvalue()


def show_figure(output: widgets.Output, figure: Figure, alt: str) -> None:
    """Replace what ``output`` shows by ``figure`` (as PNG, with ``alt`` as its plain-text form)."""
    png = base64.b64encode(figure_png(figure)).decode("ascii")
    output.outputs = ({"output_type": "display_data", "data": {"image/png": png, "text/plain": alt}, "metadata": {}},)


class Dashboard:
    """What every dashboard object offers: ``.widget`` (displayable), self-display, and its figures.

    Subclasses build ``self.widget``; the callbacks they wire up are plain functions
    of this package, testable without a browser.
    """

    widget: widgets.Widget

    def figures(self) -> list[Figure]:
        """The figures the dashboard shows now, top to bottom."""
        return []

    def _ipython_display_(self):
        display(self.widget)


def static_picture(dashboard: Dashboard) -> Image:
    """What ``dashboard`` shows now -- its figures stacked top to bottom -- as one still PNG.

    Show it in the cell before the live widget, so that a reader of the stored notebook
    sees the widget's first state::

        explorer = sigma_explorer()
        display(static_picture(explorer))
        explorer

    Raises
    ------
    ValueError
        When the dashboard shows no figure yet (the learning-curve dashboard before its
        first run: call ``dashboard.run()`` first).
    """
    figures = [figure for figure in dashboard.figures() if figure is not None]
    if not figures:
        raise ValueError(f"the {type(dashboard).__name__} shows no figure yet, so there is nothing to picture; "
                         "run it first (e.g. dashboard.run())")
    images = [matplotlib.image.imread(io.BytesIO(figure_png(figure)), format="png") for figure in figures]
    width = max(image.shape[1] for image in images)
    rows = [np.pad(image, ((0, 0), (0, width - image.shape[1]), (0, 0)), constant_values=1.0) for image in images]
    buffer = io.BytesIO()
    matplotlib.image.imsave(buffer, np.vstack(rows), format="png")
    return Image(data=buffer.getvalue(), format="png")
