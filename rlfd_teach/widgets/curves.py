"""Learning curves in the paper's style, as a figure a dashboard can show.

"In every figure, error bars indicate the 95% confidence interval" (section 5):
each learning method is its mean curve over trials with a 95% CI band (smoothed
over 10 episodes, per trial, first); LfD, which does not learn, is a level with its band.
"""

from __future__ import annotations

from collections.abc import Mapping

from matplotlib.figure import Figure

from ..experiments.results import Results
from ..plots import plot_learning_curves

#: Methods that do not learn: drawn as a horizontal level, not as a curve.
LEVEL_METHODS = ("LfD",)
SMOOTHING_WINDOW = 10


def learning_curves_figure(results: Mapping[str, Results], title: str) -> Figure:
    """A new figure with :func:`rlfd_teach.plots.plot_learning_curves` of ``results``.

    Parameters
    ----------
    results : mapping of method label to Results
    title : str

    Returns
    -------
    matplotlib.figure.Figure
        One axes; a line (and band) per method, in the order of ``results``, LfD last.
    """
    figure = Figure(figsize=(7.0, 3.8))
    figure.subplots_adjust(left=0.1, right=0.97, bottom=0.14, top=0.9)
    curves = {label: result for label, result in results.items() if label not in LEVEL_METHODS}
    levels = {label: result for label, result in results.items() if label in LEVEL_METHODS}
    plot_learning_curves(curves, ax=figure.subplots(), window=SMOOTHING_WINDOW, levels=levels, title=title)
    return figure
