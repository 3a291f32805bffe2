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
from .claims import SESOI_CAP_FRACTION, Claim, decide, effect_of, measure
from .report import write_reproduction
from .summaries import Scale, arm_sample, ci_summary, per_demonstration, scale_note, trial_rows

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


PAPER_VARIANT, LOOK_AHEAD_VARIANT = "init + shape, a' taken (paper)", "init + shape + look-ahead"
SECTION = "the ablation (not in the paper)"
#: The paper's one sentence about how Φᴰ is used in Cart Pole (claim 5).
BEST_ALTERNATIVE = ("Also, the potential function can be used to shape, initialize or both. In Cart Pole, both "
                    "initializing and shaping proved to be the best alternative, ...")


SOURCE = f"{FIGURE1_LENGTH}-step demonstrations"


def ablation_claims(arms: dict, identical: bool, n_demos: int = 10, cap: int = SPEC.max_steps) -> list[Claim]:
    """The ablation's claims 1 to 5, decided as one family.

    ``arms[label]`` has per-trial ``"average"``, ``"final"`` and ``"final_explore"``; ``identical``:
    whether init and shape + look-ahead gave identical learning curves.
    """
    def s(label, kind="average"):
        return arm_sample(label, arms[label][kind], n_demos, SOURCE)

    sesoi = SESOI_CAP_FRACTION * cap
    plateau = measure(s("RL"), s(PAPER_VARIANT), shift=sesoi)
    fragile = measure(s(PAPER_VARIANT, "final"), s(PAPER_VARIANT, "final_explore"), shift=sesoi)
    paper_final = s(PAPER_VARIANT, "final").mean
    removes = measure(s(LOOK_AHEAD_VARIANT), s(PAPER_VARIANT), shift=sesoi)
    best = {f"init + shape > {other} + SESOI (average)": measure(s(PAPER_VARIANT), s(other), shift=sesoi)
            for other in ("init", "shape, a' taken")}
    claims = [
        Claim(1, "Initialising with Φ and shaping with look-ahead advice are the same algorithm.",
              "Wiewiora et al. (2003): Q₀ = Φ and shaping with F (greedy a', acting on Q + Φ) see the same "
              "TD errors; with the same seeds the learning curves must be identical",
              identical, {"curves identical": identical}, conditions={"curves identical": identical},
              section=SECTION),
        Claim(2, "The paper's init + shape learns more slowly than plain RL (the 'plateau').",
              f"mean performance over learning: RL > paper's init + shape by at least {sesoi:g} steps, one-sided, "
              "per demonstration, Holm within the ablation", None, {}, tests={"RL > paper + SESOI (average)": plateau},
              section=SECTION, effect=effect_of("RL − paper's init + shape, average steps", plateau)),
        Claim(3, "The plateau is fragility, not a bad greedy policy: the paper's final greedy policy balances, "
                 "but fails under the 5% exploratory moves it makes while learning.",
              f"greedy final ≥ 95% of the step cap, and greedy final > final with ε = 0.05 by at least {sesoi:g} "
              "steps (paired by demonstration, one-sided, Holm within the ablation)", None,
              {"paper's greedy final": paper_final},
              tests={"paper greedy final > final with ε + SESOI": fragile},
              conditions={"greedy final ≥ 95% of the cap": paper_final >= 0.95 * cap}, section=SECTION,
              effect=effect_of("greedy final − final with ε, steps", fragile)),
        Claim(4, "Look-ahead advice removes the plateau.",
              f"mean performance over learning: init + shape + look-ahead > paper's init + shape by at least "
              f"{sesoi:g} steps (paired by demonstration, one-sided, Holm within the ablation)", None, {},
              tests={"look-ahead > paper + SESOI (average)": removes}, section=SECTION,
              effect=effect_of("look-ahead − paper, average steps", removes)),
        Claim(5, "Both initialising and shaping is the best way of using Φᴰ in Cart Pole.",
              f"mean performance over learning: the paper's init + shape > init only and > shape only (a' taken), "
              f"each by at least {sesoi:g} steps (paired by demonstration, one-sided, Holm within the ablation)",
              None, {}, tests=best, quote=BEST_ALTERNATIVE, section="section 6",
              effect=effect_of("init + shape − init only, average steps",
                               best["init + shape > init + SESOI (average)"])),
    ]
    return decide(claims)


def measures_table(arms: dict, n_demos: int = 10) -> list[str]:
    """A table of Figure 1's set-up (docs/reproduction.md): per arm, mean [95% CI per demonstration] of each measure.

    ``arms[label]`` has per-trial ``"average"``, ``"final"`` and ``"final_explore"``; RL's interval is over its trials.
    """
    table = ["| variant | average over learning | greedy final | final with ε = 0.05 |", "|---|---|---|---|"]
    for label, numbers in arms.items():
        cells = [ci_summary(arm_sample(label, numbers[kind], n_demos, SOURCE))
                 for kind in ("average", "final", "final_explore")]
        table.append(f"| {label} | " + " | ".join(f"{c['mean']:.1f} [{c['ci95'][0]:.1f}, {c['ci95'][1]:.1f}]"
                                                  for c in cells) + " |")
    return table


def ablation(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """The ablation of how Φᴰ is used: initialise, shape (a' taken or greedy), both, look-ahead advice."""
    results = run_with_figure1_demonstrations(variants(), scale, "cartpole-ablation", progress)

    figure, ax = plt.subplots(figsize=(7.5, 4.5))
    plot_learning_curves({label: per_demonstration(label, r, scale.demos_used) for label, r in results.items()}, ax,
                         title=f"How Φᴰ enters Q(λ): {FIGURE1_LENGTH}-step demonstrations, 95% CI over demonstrations")
    for line in ax.get_lines():
        if "look-ahead" in line.get_label() or line.get_label() == "init":
            line.set_linestyle("--")
    ax.legend(frameon=False, fontsize=8)

    arms = {label: {"average": r.curves.mean(axis=1), "final": r.final, "final_explore": r.final_explore}
            for label, r in results.items()}
    identical = bool(np.array_equal(results["init"].curves, results["shape + look-ahead"].curves))
    claims = ablation_claims(arms, identical, scale.demos_used)
    table = measures_table(arms, scale.demos_used)
    summary = {"figure": "cartpole-ablation", "scale": scale.__dict__, "demonstration_length": FIGURE1_LENGTH,
               "variants": {label: {kind: ci_summary(arm_sample(label, values, scale.demos_used, SOURCE))
                                    for kind, values in numbers.items()} for label, numbers in arms.items()}}
    arrays = {f"{label}/{kind}": getattr(r, kind) for label, r in results.items()
              for kind in ("curves", "final", "final_explore")}
    rows = [row for label, r in results.items() for row in trial_rows(label, FIGURE1_LENGTH, r)]
    write_reproduction(out, "ablation", figure, arrays, TRIAL_HEADER, rows, None, summary, claims,
                       "Cart Pole: how Φᴰ enters Q(λ) (ablation)",
                       scale_note(scale) + "\n\nMean and 95% CI per demonstration (RL: over its independent "
                       "trials; steps balanced, cap 500).\n\n" + "\n".join(table))
    return summary
