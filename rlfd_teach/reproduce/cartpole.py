"""Section 5.1 of the paper, reproduced: Figures 1 and 2 and the ablation of how Φᴰ is used.

"For each type, we generated 10 distinct demonstrations, each of which is used in
10 distinct trials. All experiments are therefore averaged over 100 trials ...
error bars indicate the 95% confidence interval."  The demonstrator is "an RL
agent that learned a near-optimal policy with the same setup as the RL baseline
agent. The demonstrations include 5% random moves." (footnote 3)
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..demonstrators.cartpole import train_cartpole_demonstrator
from ..demos import PAPER_RANDOM_MOVE_PROB, record
from ..domains.cartpole import CARTPOLE
from ..experiments.progress import TrialBar
from ..experiments.runner import run_trials
from ..methods import LOOK_AHEAD, SHAPING, paper_methods
from ..plots import plot_against_length, plot_learning_curves
from .cartpole_claims import FIGURE1_LENGTH, figure1_claims, figure2_claims
from .report import write_reproduction
from .summaries import Scale, arm_sample, ci_summary, per_demonstration, rl_band, scale_note, trial_rows

FIGURE2_LENGTHS = tuple(2**k for k in range(13))  # 1, 2, 4, ..., 4096


TRIAL_HEADER = ["method", "demonstration_length"]


def figure_methods() -> dict:
    """The arms of Figures 1 and 2: the paper's four methods and RLfD (shaping) with look-ahead advice.

    Look-ahead advice (acting on Q + Φᴰ, a′ = a*, Wiewiora et al. 2003) is not in the paper; see
    docs/reproduction.md.
    """
    return paper_methods("cartpole", with_look_ahead=True)


def cartpole_demonstrations(length: int, scale: Scale) -> list:
    """``scale.demos_used`` distinct ``length``-step demonstrations by the near-optimal RL agent, 5% random moves."""
    demonstrator = train_cartpole_demonstrator(seed=scale.seed)
    seeds = np.random.SeedSequence([scale.seed, length]).generate_state(scale.demos_used)
    return [record(CARTPOLE, demonstrator, length, PAPER_RANDOM_MOVE_PROB, seed=int(s)) for s in seeds]


def _run(method, scale: Scale, demonstrations, bar):
    return run_trials(CARTPOLE, method, n_trials=scale.n_trials, n_episodes=scale.n_episodes, seed=scale.seed,
                      demonstrations=demonstrations, n_jobs=scale.n_jobs, progress=bar)


def run_with_figure1_demonstrations(methods: dict, scale: Scale, name: str, progress: bool) -> dict:
    """Trials of every method with the 128-step demonstrations of Figure 1, under one progress bar."""
    demonstrations = cartpole_demonstrations(FIGURE1_LENGTH, scale)
    with TrialBar(len(methods) * scale.n_trials, name, progress) as bar:
        return {label: _run(method, scale, demonstrations, bar) for label, method in methods.items()}


def figure1(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """Figure 1: learning curves of RL, RLfD (shaping), RLfD (HAT), and the LfD level, 128-step demonstration."""
    methods = figure_methods()
    results = run_with_figure1_demonstrations(methods, scale, "cartpole-fig1", progress)

    figure, ax = plt.subplots(figsize=(6.4, 4.0))
    bands = {label: per_demonstration(label, r, scale.demos_used) for label, r in results.items()}
    plot_learning_curves({k: bands[k] for k in ("RL", SHAPING, "RLfD (HAT)", LOOK_AHEAD)}, ax,
                         levels={"LfD": bands["LfD"]},
                         title=f"Cart Pole, {FIGURE1_LENGTH}-step demonstration ({scale.n_trials} trials; 95% CI over "
                               f"{scale.demos_used} demonstrations)")
    speed = {label: r.curves.mean(axis=1) for label, r in results.items()}
    claims = {label: figure1_claims(results, label, n_demos=scale.demos_used) for label in (SHAPING, LOOK_AHEAD)}
    arrays = {f"{label}/{kind}": getattr(r, kind) for label, r in results.items()
              for kind in ("curves", "final", "final_explore")}
    curve_rows = []
    for label, r in results.items():
        mean, low, high = r.mean_curve()
        curve_rows += [[label, e + 1, float(mean[e]), float(low[e]), float(high[e])] for e in range(r.n_episodes)]
    rows = [row for label, r in results.items() for row in trial_rows(label, FIGURE1_LENGTH, r)]
    summary = {"figure": "cartpole-fig1", "scale": scale.__dict__, "demonstration_length": FIGURE1_LENGTH,
               "methods": {label: {kind: ci_summary(arm_sample(label, values, scale.demos_used))
                                   for kind, values in (("average", speed[label]), ("final", r.final),
                                                        ("final_explore", r.final_explore))}
                           for label, r in results.items()}}
    write_reproduction(out, "figure1", figure, arrays, TRIAL_HEADER, rows, curve_rows, summary, claims,
                  "Cart Pole, Figure 1: the paper's claims tested", scale_note(scale))
    return summary


def figure2(out: Path, scale: Scale = Scale(), lengths=FIGURE2_LENGTHS, progress: bool = True) -> dict:
    """Figure 2: (a) average and (b) final performance against demonstration length 1 ... 4096."""
    methods = figure_methods()
    learners = (SHAPING, LOOK_AHEAD, "RLfD (HAT)", "LfD")
    total = (1 + len(learners) * len(lengths)) * scale.n_trials
    per_length = {label: [] for label in learners}
    with TrialBar(total, "cartpole-fig2", progress) as bar:
        rl_results = _run(methods["RL"], scale, None, bar)
        for length in lengths:
            demonstrations = cartpole_demonstrations(length, scale)
            for label in learners:
                per_length[label].append(_run(methods[label], scale, demonstrations, bar))

    figure, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11.5, 4.0))
    bands = {label: [per_demonstration(label, r, scale.demos_used) for r in rs] for label, rs in per_length.items()}
    plot_against_length(lengths, {k: bands[k] for k in (SHAPING, LOOK_AHEAD, "RLfD (HAT)")}, ax_a,
                        metric="average", title="(a) average performance over learning")
    rl_band(ax_a, rl_results.curves.mean(axis=1))
    plot_against_length(lengths, bands, ax_b, metric="final",
                        title=f"(b) final performance (after {scale.n_episodes} episodes)")
    rl_band(ax_b, rl_results.final)
    figure.suptitle(f"Cart Pole: the effect of demonstration length ({scale.n_trials} trials per point; 95% CI over "
                    f"{scale.demos_used} demonstrations)")

    claims = {label: figure2_claims(lengths, per_length, label, rl=rl_results, n_demos=scale.demos_used)
              for label in (SHAPING, LOOK_AHEAD)}
    arrays = {"lengths": np.array(lengths), "RL/curves": rl_results.curves, "RL/final": rl_results.final}
    for label in learners:
        for kind in ("curves", "final", "final_explore"):
            arrays[f"{label}/{kind}"] = np.stack([getattr(r, kind) for r in per_length[label]])
    rows = trial_rows("RL", 0, rl_results) + [
        row for label in learners for length, r in zip(lengths, per_length[label])
        for row in trial_rows(label, length, r)]
    summary = {"figure": "cartpole-fig2", "scale": scale.__dict__, "lengths": list(lengths),
               "RL": {"average": ci_summary(rl_results.curves.mean(axis=1)), "final": ci_summary(rl_results.final)},
               "methods": {label: [{"length": length,
                                    "average": ci_summary(arm_sample(label, r.curves.mean(axis=1), scale.demos_used)),
                                    "final": ci_summary(arm_sample(label, r.final, scale.demos_used))}
                                   for length, r in zip(lengths, per_length[label])] for label in learners}}
    write_reproduction(out, "figure2", figure, arrays, TRIAL_HEADER, rows, None, summary, claims,
                  "Cart Pole, Figure 2: the paper's claims tested", scale_note(scale))
    return summary
