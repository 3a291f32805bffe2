"""Per-trial learning curves, their mean and a 95% confidence interval.

"All experiments are therefore averaged over 100 trials for statistical
significance. In every figure, error bars indicate the 95% confidence interval."
(paper, section 5).  The interval is Student's t: mean ± t₀.₉₇₅,ₙ₋₁ · s / √n.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from ..validation import check_interval


def t_interval(samples: np.ndarray, confidence: float = 0.95,
               axis: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and the (low, high) Student-t confidence interval along ``axis``.

    With a single sample the interval is undefined and returned as NaN.

    >>> mean, low, high = t_interval(np.array([1.0, 2.0, 3.0]))
    >>> float(mean), round(float(high - mean), 4)
    (2.0, 2.4841)
    """
    confidence = check_interval("confidence", confidence, 0.0, 1.0, low_open=True, high_open=True,
                                hint="e.g. 0.95 for a 95% interval")
    samples = np.asarray(samples, dtype=np.float64)
    if samples.size == 0:
        raise ValueError("samples is empty: an interval needs at least one sample (two for its width)")
    if np.isnan(samples).any():
        raise ValueError("samples contains NaN: drop the failed trials, or find where the NaN came from")
    if np.isinf(samples).any():
        raise ValueError("samples contains infinite values: a mean and its interval are then undefined")
    n = samples.shape[axis]
    mean = samples.mean(axis=axis)
    if n < 2:
        nan = np.full_like(mean, np.nan)
        return mean, nan, nan
    half_width = stats.t.ppf(0.5 + confidence / 2, n - 1) * samples.std(axis=axis, ddof=1) / np.sqrt(n)
    return mean, mean - half_width, mean + half_width


@dataclass(frozen=True)
class Results:
    """The outcome of :func:`rlfd_teach.experiments.run_trials`.

    Attributes
    ----------
    curves:
        (n_trials, n_episodes) performance of every learning episode (Cart Pole:
        steps balanced; MiniMario: points).
    final:
        (n_trials,) performance of the final greedy policy (mean over the
        evaluation episodes after learning; for LfD the tree's policy).
    final_explore:
        (n_trials,) the same final policy evaluated with the learner's ε: how
        robust it is to the exploratory moves made while learning.
    config:
        Everything that determined the numbers (method, domain parameters,
        episodes, seeds, demonstrations' digests).
    """

    curves: np.ndarray
    final: np.ndarray
    final_explore: np.ndarray | None = None
    config: dict = field(default_factory=dict)

    @property
    def n_trials(self) -> int:
        """The number of trials (rows of ``curves``)."""
        return self.curves.shape[0]

    @property
    def n_episodes(self) -> int:
        """The number of learning episodes per trial (columns of ``curves``)."""
        return self.curves.shape[1]

    def mean_curve(self, confidence: float = 0.95):
        """Per-episode mean and confidence band over trials: (mean, low, high)."""
        return t_interval(self.curves, confidence)

    def average_performance(self, confidence: float = 0.95):
        """Mean over all learning episodes (the paper's "speed of learning"), with its CI over trials."""
        return t_interval(self.curves.mean(axis=1), confidence)

    def final_performance(self, confidence: float = 0.95):
        """Performance of the final policies, with its CI over trials."""
        return t_interval(self.final, confidence)
