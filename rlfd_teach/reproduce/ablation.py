"""How should Φᴰ enter Q(λ)?  The ablation behind docs/reproduction.md.

The paper initialises *and* shapes with Φᴰ in Cart Pole but leaves open (i) which
a' enters F(s, a, s', a') = γΦ(s', a') − Φ(s, a) for the off-policy Q(λ), and
(ii) whether the agent acts on Q or on Q + Φ, as Wiewiora et al. (2003) require
for state-action potentials ("look-ahead advice").  We run every combination with
the Figure 1 set-up (128-step demonstrations, the paper's parameters).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..domains.cartpole import SPEC
from ..methods import PAPER_SIGMA, rl, rlfd_shaping
from ..plots import plot_learning_curves
from .cartpole import FIGURE1_LENGTH, TRIAL_HEADER, run_with_figure1_demonstrations
from .claims import Claim, welch_greater
from .report import write_reproduction
from .summaries import Scale, ci_summary, scale_note, trial_rows

SIGMA = PAPER_SIGMA["cartpole"]


def variants() -> dict:
    """Every way of using Φᴰ we compare, by label."""
    return {
        "RL": rl(),
        "init": rlfd_shaping(SIGMA, shape=False),
        "shape, a' taken": rlfd_shaping(SIGMA, initialise=False),
        "shape, a' greedy": rlfd_shaping(SIGMA, initialise=False, next_action="greedy"),
        "shape + look-ahead": rlfd_shaping(SIGMA, initialise=False, next_action="greedy", look_ahead=True),
        "init + shape, a' taken (paper)": rlfd_shaping(SIGMA),
        "init + shape, a' greedy": rlfd_shaping(SIGMA, next_action="greedy"),
        "init + shape + look-ahead": rlfd_shaping(SIGMA, look_ahead=True),
    }


def ablation(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """The ablation of how Φᴰ is used: initialise, shape (a' taken or greedy), both, look-ahead advice."""
    results = run_with_figure1_demonstrations(variants(), scale, "cartpole-ablation", progress)

    figure, ax = plt.subplots(figsize=(7.5, 4.5))
    plot_learning_curves(results, ax, title=f"How Φᴰ enters Q(λ): {FIGURE1_LENGTH}-step demonstrations, 95% CI")
    for line in ax.get_lines():
        if "look-ahead" in line.get_label() or line.get_label() == "init":
            line.set_linestyle("--")
    ax.legend(frameon=False, fontsize=8)

    paper, rl_results = results["init + shape, a' taken (paper)"], results["RL"]
    speed = {label: r.curves.mean(axis=1) for label, r in results.items()}
    identical = bool(np.array_equal(results["init"].curves, results["shape + look-ahead"].curves))
    claims = [
        Claim(1, "Initialising with Φ and shaping with look-ahead advice are the same algorithm.",
              "Wiewiora et al. (2003): Q₀ = Φ and shaping with F (greedy a', acting on Q + Φ) see the same "
              "TD errors; with the same seeds the learning curves must be identical",
              identical, {"curves identical": identical}),
        Claim(2, "The paper's init + shape learns more slowly than plain RL (the 'plateau').",
              "mean performance over learning: RL > paper's init + shape, one-sided Welch t-test at α = 0.05",
              welch_greater(speed["RL"], speed["init + shape, a' taken (paper)"])["significant"],
              {"RL vs paper (average steps per episode)":
               welch_greater(speed["RL"], speed["init + shape, a' taken (paper)"])}),
        Claim(3, "The plateau is fragility, not a bad greedy policy: the paper's final greedy policy balances, "
                 "but fails under the 5% exploratory moves it makes while learning.",
              "greedy final ≥ 95% of the step cap, and greedy final > final with ε = 0.05 (one-sided Welch, α = 0.05)",
              paper.final.mean() >= 0.95 * SPEC.max_steps
              and welch_greater(paper.final, paper.final_explore)["significant"],
              {"paper greedy final vs final with ε": welch_greater(paper.final, paper.final_explore),
               "RL greedy final vs final with ε": welch_greater(rl_results.final, rl_results.final_explore)}),
        Claim(4, "Look-ahead advice removes the plateau.",
              "mean performance over learning: init + shape + look-ahead > paper's init + shape "
              "(one-sided Welch, α = 0.05)",
              welch_greater(speed["init + shape + look-ahead"], speed["init + shape, a' taken (paper)"])["significant"],
              {"look-ahead vs paper": welch_greater(speed["init + shape + look-ahead"],
                                                     speed["init + shape, a' taken (paper)"]),
               "look-ahead vs RL": welch_greater(speed["init + shape + look-ahead"], speed["RL"])}),
    ]
    table = ["| variant | average over learning | greedy final | final with ε = 0.05 |", "|---|---|---|---|"]
    for label, r in results.items():
        cells = [ci_summary(speed[label]), ci_summary(r.final), ci_summary(r.final_explore)]
        table.append(f"| {label} | " + " | ".join(f"{c['mean']:.1f} [{c['ci95'][0]:.1f}, {c['ci95'][1]:.1f}]"
                                                  for c in cells) + " |")
    summary = {"figure": "cartpole-ablation", "scale": scale.__dict__, "demonstration_length": FIGURE1_LENGTH,
               "variants": {label: {"average": ci_summary(speed[label]), "final": ci_summary(r.final),
                                    "final_explore": ci_summary(r.final_explore)} for label, r in results.items()}}
    arrays = {f"{label}/{kind}": getattr(r, kind) for label, r in results.items()
              for kind in ("curves", "final", "final_explore")}
    rows = [row for label, r in results.items() for row in trial_rows(label, FIGURE1_LENGTH, r)]
    write_reproduction(out, "ablation", figure, arrays, TRIAL_HEADER, rows, None, summary, claims,
                       "Cart Pole: how Φᴰ enters Q(λ) (ablation)",
                       scale_note(scale) + "\n\nMean and 95% CI over trials (steps balanced, cap 500).\n\n"
                       + "\n".join(table))
    return summary
