"""The paper's Mario claims (section 5.2, Figures 3 and 4) as tests with fixed criteria, per demonstration.

The rule is :mod:`rlfd_teach.reproduce.claims`'s.  Each function takes per-trial numbers by arm
(``{"average": ..., "final": ...}``, NumPy arrays), so the reproduction and the shipped digest are
judged by the same code.  Within one demonstrator type the arms share its demonstrations (paired);
RL uses none, and a demonstrator's own scored runs are independent.
"""

from __future__ import annotations

import numpy as np

from .claims import BOOTSTRAP_SEED, EQUIVALENCE_MARGIN, MUCH, N_BOOT, Claim, decide, effect_of, measure
from .statistics import Sample, equivalent, non_inferior, resample_clusters

SHAPING, HAT, LFD = "RLfD (shaping)", "RLfD (HAT)", "LfD"
SECTION = "section 5.2"
QUOTES = {
    1: "RLfD (shaping) again yields much faster learning than RL alone, ...",
    2: "RLfD (shaping) generates faster learning compared to RL and RLfD (HAT).",
    3: "... while RLfD (HAT) yields a small initial improvement, but otherwise shows statistically the same "
       "behaviour as RL.",
    4: "Notice the LfD line, showing that the quality of a classifier derived from this suboptimal demonstration "
       "is low.",
    5: "In the following experiment, we look at four types of demonstrators, ordered by the quality of their "
       "demonstrations (the average demonstrator performance is indicated between brackets)",
    6: "Despite the suboptimality of demonstrations and differences in internals, RLfD (shaping) shows a higher "
       "sample-efficiency while converging on equally good policies as other techniques.",
    7: "RLfD (shaping) always outperforms or matches the performance of other techniques.",
    8: "Deriving a policy by using the C4.5 LfD technique alone is insufficient in this case.",
    9: "The consistency (or summarizability) of a demonstration clearly affects the LfD technique, with the simple "
       "hand-coded policy demonstrations yielding the best LfD performance, while the very inconsistent human "
       "demonstrations yield the worst LfD performance.",
    10: "Yet, using these low quality policies to bootstrap learning in RLfD (HAT) yields improved performance "
        "compared to just RL, while RLfD (shaping) remains more sample-efficient.",
}
SECTIONS = {2: "Figure 3's caption", 7: "Figure 4's caption"}


def _equivalence(a: Sample, b: Sample) -> dict:
    """TOST within :data:`EQUIVALENCE_MARGIN`, with its trial-level figure."""
    return measure(a, b, test=equivalent, margin=EQUIVALENCE_MARGIN)


def _non_inferiority(a: Sample, b: Sample) -> dict:
    return measure(a, b, test=non_inferior, margin=EQUIVALENCE_MARGIN)


def _claim(number: int, statement: str, criterion: str, tests: dict, effect_test: str | None, effect_name: str,
           **extra) -> Claim:
    return Claim(number, statement, criterion, None, extra.pop("evidence", {}), tests=tests, quote=QUOTES[number],
                 section=SECTIONS.get(number, SECTION),
                 effect=None if effect_test is None else effect_of(effect_name, tests[effect_test], relative=True),
                 **extra)


def figure3_claims(arms: dict, n_demos: int = 10, early_episodes: int | None = None) -> list[Claim]:
    """Claims 1 to 4 of Figure 3 (single-run suboptimal RL demonstrations), decided as one family.

    ``arms[label]`` has per-trial ``"average"`` and ``"final"``; claims 3 and 4 also need ``"early"``
    (the mean of each trial's first ``early_episodes``), ``"late"`` (the rest) and RL's ``"last"``
    (its last ``early_episodes``): without them they are not judged (held None).
    """
    source = "suboptimal RL demonstrations"

    def sample(label, kind):
        values = arms[label][kind]
        return Sample.independent(values) if label == "RL" else Sample.by_demonstration(values, n_demos, source)

    faster = measure(sample(SHAPING, "average"), sample("RL", "average"), ratio=1 + MUCH)
    over_hat = measure(sample(SHAPING, "average"), sample(HAT, "average"))
    claims = [
        _claim(1, "RLfD (shaping) learns much faster than RL from the suboptimal demonstration.",
               f"mean points over all learning episodes: shaping > (1 + {MUCH:.0%}) × RL ('much'), one-sided, "
               "per demonstration, Holm within Figure 3", {"shaping > 1.1 × RL (average)": faster},
               "shaping > 1.1 × RL (average)", "shaping − RL, average points per episode"),
        _claim(2, "RLfD (shaping) learns faster than RL and than RLfD (HAT).",
               "mean points over learning: shaping > RL (claim 1's test) and shaping > HAT, paired by demonstration, "
               "one-sided, Holm within Figure 3", {"shaping > HAT (average)": over_hat,
                                                   "shaping > RL (average)": measure(sample(SHAPING, "average"),
                                                                                     sample("RL", "average"))},
               "shaping > HAT (average)", "shaping − HAT, average points per episode"),
    ]
    have = all(kind in arms[label] for label, kind in ((HAT, "early"), ("RL", "early"), (HAT, "late"),
                                                        ("RL", "late"), ("RL", "last")))
    window = f"first {early_episodes} episodes" if early_episodes else "first 10% of the episodes"
    missing = " — NOT JUDGED: the per-trial early/late means are not in the data given"
    if have:
        early = measure(sample(HAT, "early"), sample("RL", "early"))
        same = _equivalence(sample(HAT, "late"), sample("RL", "late"))
        poor = measure(sample("RL", "last"), sample(LFD, "average"))
        tests_3 = {f"HAT > RL ({window})": early, f"HAT ≡ RL within ±{EQUIVALENCE_MARGIN:.0%} (the rest, TOST)": same}
        tests_4 = {"RL's last episodes > LfD": poor}
    claims += [
        _claim(3, "RLfD (HAT) yields a small initial improvement, but otherwise statistically the same behaviour "
                  "as RL.",
               f"mean points over the {window}: HAT > RL (one-sided); over the remaining episodes HAT and RL are "
               f"equivalent within ±{EQUIVALENCE_MARGIN:.0%} of RL's mean (TOST); Holm within Figure 3"
               + ("" if have else missing), tests_3 if have else {},
               f"HAT > RL ({window})" if have else None, f"HAT − RL, {window}"),
        _claim(4, "The LfD policy derived from the suboptimal demonstration is poor.",
               f"LfD's mean points < RL's mean points over its last {window.split()[1]} learning episodes "
               "(one-sided, Holm within Figure 3)" + ("" if have else missing), tests_4 if have else {},
               "RL's last episodes > LfD" if have else None, "RL's last episodes − LfD, points"),
    ]
    return decide(claims)


def figure4_claims(types: list[str], arms: dict, rl: dict, demonstrator_points: dict, n_demos: int = 10) -> list[Claim]:
    """Claims 5 to 10 of Figure 4 (four demonstrator types, in the paper's order), decided as one family.

    ``arms[label][type]`` and ``rl`` have per-trial ``"average"`` and ``"final"``;
    ``demonstrator_points[type]``: the demonstrator's scored runs.
    """
    def sample(label, t, kind):
        return Sample.by_demonstration(arms[label][t][kind], n_demos, f"{t} demonstrations")

    rl_sample = {kind: Sample.independent(rl[kind]) for kind in ("average", "final")}
    order = {f"{low} < {high}": measure(Sample.independent(demonstrator_points[high]),
                                        Sample.independent(demonstrator_points[low]))
             for low, high in zip(types, types[1:])}
    faster = {f"shaping > {other}, {t}": measure(sample(SHAPING, t, "average"),
                                                 rl_sample["average"] if other == "RL" else sample(other, t, "average"))
              for t in types for other in ("RL", HAT)}
    as_good = {f"shaping ≡ {other}, final, {t}": _equivalence(
                   sample(SHAPING, t, "final"), rl_sample["final"] if other == "RL" else sample(other, t, "final"))
               for t in types for other in ("RL", HAT)}
    matches = {f"shaping ≥ (1 − {EQUIVALENCE_MARGIN:.0%}) {other}, {kind}, {t}": _non_inferiority(
                   sample(SHAPING, t, kind), rl_sample[kind] if other == "RL" else sample(other, t, kind))
               for t in types for kind in ("average", "final") for other in ("RL", HAT, LFD)
               if not (other == LFD and kind == "average")}
    lfd_below = {f"shaping > LfD, final, {t}": measure(sample(SHAPING, t, "final"), sample(LFD, t, "final"))
                 for t in types}
    hat_above = {f"HAT > RL, {t}": measure(sample(HAT, t, "average"), rl_sample["average"]) for t in types}
    shaping_above = {f"shaping > HAT, {t}": faster[f"shaping > {HAT}, {t}"] for t in types}
    human = types[2]
    held_9, probability_9, lfd_means = _lfd_ranking(types, arms, n_demos, human)
    claims = [
        _claim(5, f"The demonstrators are ordered by quality: {' < '.join(types)}.",
               "mean points of each demonstrator's own runs (independent runs): every demonstrator > the one "
               "before it, one-sided Welch, Holm within Figure 4 (set-up in the paper; tested because our "
               "demonstrators are not the paper's)", order, next(iter(order)), "demonstrator points, first step"),
        _claim(6, "RLfD (shaping) learns faster than RL and HAT and converges on policies as good, for every "
                  "demonstrator.",
               "for every demonstrator type: shaping's mean points over learning > RL's and > HAT's (one-sided); "
               f"and its final performance equivalent to RL's and HAT's within ±{EQUIVALENCE_MARGIN:.0%} (TOST); "
               "Holm within Figure 4", {**faster, **as_good}, None, ""),
        _claim(7, "RLfD (shaping) always outperforms or matches the other techniques.",
               f"for every demonstrator type: shaping's average and final ≥ (1 − {EQUIVALENCE_MARGIN:.0%}) × RL's and "
               "HAT's, and its final ≥ that fraction of LfD's (non-inferiority, one-sided), Holm within Figure 4",
               matches, None, ""),
        _claim(8, "Deriving a policy with C4.5 LfD alone is insufficient.",
               "for every demonstrator type, shaping's final performance > LfD's (paired by demonstration, "
               "one-sided), Holm within Figure 4", lfd_below, None, ""),
        Claim(9, f"LfD is best with the hand-coded demonstrations and worst with the {human} ones.",
              "LfD's mean points is highest with the hand-coded demonstrator and lowest with the human one "
              "(a ranking of point estimates; reported with its cluster-bootstrap probability)",
              None, {"LfD mean points by demonstrator": lfd_means}, conditions={"ranking": held_9},
              quote=QUOTES[9], section=SECTION, probability=probability_9),
        _claim(10, "Bootstrapping from the LfD policies, RLfD (HAT) improves on RL, while shaping remains faster.",
               "for every demonstrator type: HAT's mean points over learning > RL's, and shaping's > HAT's "
               "(one-sided), Holm within Figure 4", {**hat_above, **shaping_above}, None, ""),
    ]
    for claim in claims:
        if claim.tests and claim.effect is None:
            weakest = min(claim.tests.items(), key=lambda item: item[1]["difference"] / abs(item[1]["mean_b"]))
            claim.effect = effect_of(f"the weakest comparison: {weakest[0]}", weakest[1], relative=True)
    return decide(claims)


def _lfd_ranking(types, arms, n_demos, human, size: int | None = None) -> tuple[bool, float, dict]:
    """Claim 9: is LfD best with hand-coded and worst with ``human``; and that verdict's bootstrap probability.

    ``size``: demonstrations per bootstrap draw (default: as many as there are), to simulate a larger replication.
    """
    means = np.stack([Sample.by_demonstration(arms[LFD][t]["final"], n_demos).means() for t in types])
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    draws = np.stack([resample_clusters(means.shape[1], N_BOOT, rng, size) for _ in types], axis=1)
    boot = means[np.arange(len(types))[np.newaxis, :, np.newaxis], draws].mean(axis=-1)
    best, worst = types.index("hand-coded"), types.index(human)

    def holds(values):
        return (values.argmax(axis=-1) == best) & (values.argmin(axis=-1) == worst)

    point = means.mean(axis=1)
    return bool(holds(point)), float(holds(boot).mean()), dict(zip(types, point.tolist()))


def ranking_replications(types: list[str], arms: dict, sizes, n_demos: int = 10) -> dict:
    """``{size: probability}`` that claim 9's ranking would hold with ``size`` demonstrations per type (simulated)."""
    return {size: _lfd_ranking(types, arms, n_demos, types[2], size)[1] for size in sizes}
