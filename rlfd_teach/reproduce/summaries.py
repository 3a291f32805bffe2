"""What every reproduction reports besides its claims: its scale, mean ± 95% CI, one row per trial, RL's band."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..experiments.results import Results, t_interval
from ..plots import colour
from .statistics import Sample, demonstration_of

#: The paper's design (section 5): "10 distinct demonstrations, each of which is used in 10 distinct trials".
PAPER_DEMONSTRATIONS, TRIALS_PER_DEMONSTRATION = 10, 10


@dataclass(frozen=True)
class Scale:
    """How big a reproduction is: the paper's scale by default."""

    n_trials: int = PAPER_DEMONSTRATIONS * TRIALS_PER_DEMONSTRATION
    n_demos: int = PAPER_DEMONSTRATIONS
    n_episodes: int = 1000
    n_jobs: int = 2
    seed: int = 2015

    @property
    def demos_used(self) -> int:
        """Distinct demonstrations: ``n_demos``, or fewer when there are fewer trials."""
        return min(self.n_demos, self.n_trials)


def arm_sample(label: str, values, n_demos: int, source=None) -> Sample:
    """An arm's per-trial values as a :class:`~rlfd_teach.reproduce.statistics.Sample`.

    RL uses no demonstration, so its trials are independent; every other arm's trial i used
    demonstration i mod ``n_demos`` (``source`` names them, for paired comparisons).
    """
    if label == "RL":
        return Sample.independent(values)
    return Sample.by_demonstration(values, n_demos, source)


def per_demonstration(label: str, results: Results, n_demos: int) -> Results:
    """An arm's Results with one row per demonstration (the mean of its trials), so that a figure's band is over them.

    RL's trials are independent and stay as they are.
    """
    if label == "RL":
        return results

    ids = demonstration_of(results.n_trials, n_demos)

    def means(values):
        return None if values is None else np.stack([np.asarray(values)[ids == d].mean(axis=0)
                                                     for d in range(ids.max() + 1)])
    return Results(curves=means(results.curves), final=means(results.final),
                   final_explore=means(results.final_explore), config=results.config)


def ci_summary(values) -> dict:
    """The mean of ``values`` and its 95% confidence interval (Student's t), as plain floats for JSON.

    ``values`` a :class:`~rlfd_teach.reproduce.statistics.Sample`: the interval is over its cluster means
    (one per demonstration), the unit of the design.  An array: over its values as given.
    """
    values = values.means() if isinstance(values, Sample) else values
    mean, low, high = t_interval(np.asarray(values, dtype=float))
    return {"mean": float(mean), "ci95": [float(low), float(high)]}


def trial_rows(label: str, group, results) -> list:
    """One CSV row per trial: label, group (length or demonstrator), trial, average, final, final_explore."""
    return [[label, group, i, float(results.curves[i].mean()), float(results.final[i]),
             float(results.final_explore[i])] for i in range(results.n_trials)]


def rl_band(ax, values) -> None:
    """RL's mean (dotted line) and 95% CI (band) across ``ax``: the level a method must beat."""
    mean, low, high = t_interval(np.asarray(values, dtype=float))
    ax.axhline(mean, color=colour("RL"), ls=":", lw=1.4, label="RL")
    if not np.isnan(low):
        ax.axhspan(low, high, color=colour("RL"), alpha=0.1, lw=0)
    ax.legend(frameon=False)


def scale_note(scale: Scale) -> str:
    """The sentence that opens summary.md: the scale, and a warning when it is not the paper's."""
    paper = scale == Scale(n_jobs=scale.n_jobs, seed=scale.seed)
    powered = scale == Scale(n_trials=TRIALS_PER_DEMONSTRATION * scale.n_demos, n_demos=scale.n_demos,
                             n_jobs=scale.n_jobs, seed=scale.seed) and scale.n_demos > PAPER_DEMONSTRATIONS
    verdict = (" — the paper's scale." if paper else f" — a POWERED replication: the paper's design with "
               f"{scale.n_demos} distinct demonstrations instead of {PAPER_DEMONSTRATIONS}." if powered
               else " — REDUCED scale: treat verdicts as indicative only.")
    return (f"Scale: {scale.n_trials} trials ({scale.demos_used} demonstrations), {scale.n_episodes} episodes, "
            f"seed {scale.seed}" + verdict
            + " Criteria are fixed in advance and identical at every scale (see rlfd_teach/reproduce/claims.py); "
              "see docs/reproduction.md for what reproduces and why.")
