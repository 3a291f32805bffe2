"""The paper's Cart Pole claims (section 5.1) as tests with fixed criteria.

Each function takes the measured Results and the label of the method that stands
for RLfD (shaping) -- the paper's reading, or look-ahead advice -- so the same
criteria judge both readings.
"""

from __future__ import annotations

from ..domains.cartpole import SPEC
from .claims import NEAR_OPTIMAL_FRACTION, Claim, smallest_length, welch_greater

FIGURE1_LENGTH = 128


def figure1_claims(results: dict, shaping: str, cap: int = SPEC.max_steps) -> list[Claim]:
    """Claims 1 and 2, with ``results[shaping]`` standing for RLfD (shaping); ``cap``: the episodes' step cap."""
    speed = {label: r.curves.mean(axis=1) for label, r in results.items()}
    faster = welch_greater(speed[shaping], speed["RL"])
    hat_worse = welch_greater(speed[shaping], speed["RLfD (HAT)"])
    lfd_level = float(results["LfD"].curves.mean())
    return [
        Claim(1, f"With a {FIGURE1_LENGTH}-step demonstration, RLfD (shaping) learns much faster than RL.",
              "mean performance over all learning episodes: shaping > RL by a one-sided Welch t-test at α = 0.05, "
              "and by at least 10% of RL's mean ('much')",
              faster["significant"] and faster["difference"] >= 0.1 * faster["mean_b"],
              {"shaping vs RL (average steps per episode)": faster,
               "relative improvement": faster["difference"] / faster["mean_b"]}),
        Claim(2, "RLfD (HAT) does worse than RLfD (shaping), and LfD alone is poor.",
              "mean performance over learning: shaping > HAT (one-sided Welch, α = 0.05), and the LfD policy "
              "balances for less than half of the step cap on average",
              hat_worse["significant"] and lfd_level < 0.5 * cap,
              {"shaping vs HAT (average steps per episode)": hat_worse, "LfD mean steps": lfd_level,
               "half the step cap": 0.5 * cap}),
    ]


def figure2_claims(lengths, per_length: dict, shaping: str, cap: int = SPEC.max_steps) -> list[Claim]:
    """Claims 3 to 6; ``per_length[shaping]`` (one Results per length) stands for RLfD (shaping).

    ``cap`` as above.
    """
    compared = (shaping, "RLfD (HAT)", "LfD")
    average = {label: [r.curves.mean() for r in per_length[label]] for label in compared}
    final = {label: [float(r.final.mean()) for r in per_length[label]] for label in compared}
    best_average = max(max(values) for label, values in average.items() if label != "LfD")
    quick = 0.9 * best_average
    l_shaping, l_hat = smallest_length(lengths, average[shaping], quick), smallest_length(
        lengths, average["RLfD (HAT)"], quick)
    near = NEAR_OPTIMAL_FRACTION * cap
    lfd_near = [length for length, value in zip(lengths, final["LfD"]) if value >= near]
    first_near = {label: smallest_length(lengths, final[label], near) for label in compared}
    longest = len(lengths) - 1
    hat_beats = welch_greater(per_length["RLfD (HAT)"][longest].final, per_length[shaping][longest].final)
    lfd_beats = welch_greater(per_length["LfD"][longest].final, per_length[shaping][longest].final)
    return [
        Claim(3, "RLfD (shaping) needs far fewer demonstrated samples than RLfD (HAT) to learn quickly.",
              "'learning quickly' = average performance over learning ≥ 90% of the best average any learner reaches "
              "at any length; the smallest such length for shaping is at most 1/4 of HAT's (or HAT never gets there)",
              l_shaping is not None and (l_hat is None or l_shaping * 4 <= l_hat),
              {"threshold (steps per episode)": quick, "smallest length, shaping": l_shaping,
               "smallest length, HAT": l_hat}),
        Claim(4, "LfD is near-optimal only with the longest demonstrations.",
              f"LfD's final performance is ≥ {NEAR_OPTIMAL_FRACTION:.0%} of the step cap at the longest length, "
              "and at no length below 1024",
              bool(lfd_near) and lengths[longest] in lfd_near and min(lfd_near) >= 1024,
              {"lengths where LfD is near-optimal": lfd_near, "LfD final by length": final["LfD"]}),
        Claim(5, "RLfD (shaping) reaches near-optimal final policies with demonstrations orders of magnitude shorter.",
              f"the shortest length at which shaping's final performance is ≥ {NEAR_OPTIMAL_FRACTION:.0%} of the cap "
              "is at least 100× shorter than LfD's (or than the longest length, if LfD never gets there)",
              first_near[shaping] is not None
              and first_near[shaping] * 100 <= (first_near["LfD"] or lengths[longest]),
              {"shortest near-optimal length": first_near, "shaping final by length": final[shaping]}),
        Claim(6, "With the longest demonstrations, RLfD (HAT) and LfD outperform RLfD (shaping).",
              f"at {lengths[longest]} steps, final performance HAT > shaping and LfD > shaping, each by a one-sided "
              "Welch t-test at α = 0.05",
              hat_beats["significant"] and lfd_beats["significant"],
              {"HAT vs shaping (final)": hat_beats, "LfD vs shaping (final)": lfd_beats}),
    ]
