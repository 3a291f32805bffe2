"""Figures in the paper's style.

Learning curves with 95% confidence bands, and
average/final performance against demonstration length (log x) with error bars.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np

from .experiments.results import Results, t_interval

#: One colour per method, the same in every figure of the course: Okabe & Ito's (2008) palette, whose
#: colours stay apart under the common colour-vision deficiencies (HAT and LfD were red and green).
METHOD_COLOURS = {
    "RL": "#4c4c4c",
    "RLfD (shaping)": "#0072b2",
    "RLfD (HAT)": "#d55e00",
    "LfD": "#009e73",
    "RLfD (shaping, look-ahead)": "#cc79a7",
}


def colour(label: str) -> str | None:
    """The fixed colour of a method's label in every figure (None: matplotlib's next colour)."""
    return METHOD_COLOURS.get(label)


def smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Moving average over ``window`` episodes (trailing; the first values average what exists)."""
    if window <= 1:
        return values
    values = np.asarray(values, dtype=float)
    cumulative = np.concatenate([np.zeros(values.shape[:-1] + (1,)), np.cumsum(values, axis=-1)], axis=-1)
    end = np.arange(1, values.shape[-1] + 1)
    start = np.maximum(end - window, 0)
    return (cumulative[..., end] - cumulative[..., start]) / (end - start)


def plot_learning_curves(results: Mapping[str, Results], ax=None, *, window: int = 10,
                         levels: Mapping[str, Results] | None = None, ylabel: str = "steps balanced",
                         title: str | None = None):
    """Mean learning curve of each method with its 95% CI band (over trials).

    Curves are smoothed per trial over ``window`` episodes before the interval
    is taken.  ``levels`` are methods drawn as horizontal lines with a CI band
    (LfD, whose performance does not change with episodes).

    Parameters
    ----------
    results : mapping of str to Results
        The trials of each method, by the label its curve is drawn (and coloured) with.
    ax : matplotlib Axes, optional
        Where to draw; a new 6.4 × 4 inch figure by default.
    window : int, default 10
        Episodes of the trailing moving average (:func:`smooth`); 1 draws the raw curves.
    levels : mapping of str to Results, optional
        Methods drawn as their mean over episodes and trials, a dashed line.
    ylabel, title : str
        Axis label and title (default title: the number of trials and "95% CI").

    Returns
    -------
    matplotlib Axes
    """
    ax = ax or plt.subplots(figsize=(6.4, 4.0))[1]
    for label, result in results.items():
        mean, low, high = t_interval(smooth(result.curves, window))
        episodes = np.arange(1, result.n_episodes + 1)
        (line,) = ax.plot(episodes, mean, label=label, color=colour(label), lw=1.6)
        if result.n_trials > 1:
            ax.fill_between(episodes, low, high, color=line.get_color(), alpha=0.2, lw=0)
    for label, result in (levels or {}).items():
        mean, low, high = t_interval(result.curves.mean(axis=1))
        line = ax.axhline(mean, color=colour(label), ls="--", lw=1.4, label=label)
        if result.n_trials > 1:
            ax.axhspan(low, high, color=line.get_color(), alpha=0.12, lw=0)
    ax.set_xlabel("episode")
    ax.set_ylabel(ylabel)
    ax.set_title(title or f"mean of {next(iter(results.values())).n_trials} trials, 95% CI")
    ax.legend(frameon=False)
    ax.grid(alpha=0.3)
    return ax


def plot_against_length(lengths: Sequence[int], results: Mapping[str, Sequence[Results]], ax=None, *,
                        metric: str = "average", ylabel: str = "steps balanced", title: str | None = None):
    """Average (over learning) or final performance of each method against demonstration length, log x.

    ``results[label][k]`` holds the trials run with a demonstration of ``lengths[k]`` steps;
    ``metric`` is ``"average"`` (Figure 2a) or ``"final"`` (Figure 2b).  Each point is
    the mean over trials with its 95% confidence interval as an error bar.

    Parameters
    ----------
    lengths : sequence of int
        Demonstration lengths, the x axis (log scale, base 2).
    results : mapping of str to sequence of Results
        Per method, one Results per length (a shorter sequence draws the first lengths).
    ax : matplotlib Axes, optional
        Where to draw; a new 6.4 × 4 inch figure by default.
    metric : {"average", "final"}
        :meth:`Results.average_performance` or :meth:`Results.final_performance`.
    ylabel, title : str
        Axis label and title.

    Returns
    -------
    matplotlib Axes
    """
    ax = ax or plt.subplots(figsize=(6.4, 4.0))[1]
    for label, per_length in results.items():
        stats = [r.average_performance() if metric == "average" else r.final_performance() for r in per_length]
        mean = np.array([s[0] for s in stats], dtype=float)
        low = np.array([s[1] for s in stats], dtype=float)
        high = np.array([s[2] for s in stats], dtype=float)
        ax.errorbar(lengths[: len(mean)], mean, yerr=[mean - low, high - mean], label=label, color=colour(label),
                    marker="o", ms=4, capsize=3, lw=1.4)  # one artist: the bars take the line's colour
    ax.set_xscale("log", base=2)
    ax.set_xlabel("demonstration length (steps)")
    ax.set_ylabel(ylabel)
    ax.set_title(title or ("average performance during learning" if metric == "average" else "final performance"))
    ax.legend(frameon=False)
    ax.grid(alpha=0.3, which="both")
    return ax
