"""The paper's Cart Pole claims (section 5.1) as tests with fixed criteria, at the demonstration level.

Each function takes the measured Results and the label of the method that stands for RLfD
(shaping) -- the paper's reading, or look-ahead advice -- so the same criteria judge both readings.
The rule (unit, one-sided tests, smallest effect of interest, families, thresholds) is
:mod:`rlfd_teach.reproduce.claims`'s.  Trial i used demonstration i mod ``n_demos``; the arms that
share a demonstration length share its demonstrations, and are compared paired.
"""

from __future__ import annotations

import numpy as np

from ..domains.cartpole import SPEC
from .claims import (
    BOOTSTRAP_SEED,
    MUCH,
    N_BOOT,
    NEAR_OPTIMAL_FRACTION,
    SESOI_CAP_FRACTION,
    Claim,
    decide,
    effect_of,
    measure,
)
from .statistics import Sample, resample_clusters

FIGURE1_LENGTH = 128
#: The lengths below which claim 4 says LfD is never near-optimal ("only with the longest").
LONGEST_FROM = 1024
#: The longest demonstration length Figure 2's claims are judged at, in Figure 2 and in the sensitivity study alike
#: ("for the longest demonstrations", claims 4-6): the study runs 2, 8, 128 and 2048 steps (4096 would double its
#: cost), so Figure 2 judges at 2048 too and only draws 4096.  One claim, one criterion, wherever it is tested.
LONGEST_JUDGED = 2048
#: "Just two samples" (claim 8).
TWO_SAMPLES = 2
HAT, LFD = "RLfD (HAT)", "LfD"

SECTION = "section 5.1"
QUOTES = {
    1: "Given this demonstration, RLfD (shaping) manages to learn much faster compared to basic RL that only learns "
       "from the sparse reward signal.",
    2: "RLfD (HAT) performs worse, as the demonstration is not sufficient to derive a meaningful classifier that "
       "summarizes the demonstrator's policy, as shown by the LfD performance in the graph.",
    3: "RLfD (shaping) needs many fewer demonstrated samples to quickly learn good policies than RLfD (HAT), which "
       "requires more samples in order to derive a meaningful classifier.",
    4: "LfD on its own manages to build near-optimal policies only with the longest of demonstrations.",
    5: "Finally, RLfD (shaping) obtains near-optimal policies with demonstrations that are orders of magnitude "
       "smaller, and does so much faster than basic RL.",
    6: "The fact that for the longest demonstrations, RLfD (shaping) is outperformed by RLfD (HAT) and LfD can be "
       "explained by C4.5 smoothing out the inconsistencies present in the demonstrations (5% random moves) ...",
    7: "RLfD (HAT), biasing learning with the classifiers built by our LfD implementation, improves final policy "
       "quality over basic LfD through on-line experiences.",
    8: "In Cart Pole, an optimal policy can be sufficiently well demonstrated with just two samples, and RLfD "
       "(shaping) manages to take advantage of this.",
}


def _average(results) -> np.ndarray:
    return np.asarray(results.curves, dtype=float).mean(axis=1)


def figure1_claims(results: dict, shaping: str, cap: int = SPEC.max_steps, *, n_demos: int = 10,
                   family: bool = True) -> list[Claim]:
    """Claims 1 and 2, with ``results[shaping]`` standing for RLfD (shaping); ``cap``: the episodes' step cap.

    ``family=False`` leaves the Holm adjustment and the verdicts to the caller (the sensitivity
    study's families are each claim across its readings).
    """
    source = f"{FIGURE1_LENGTH}-step demonstrations"
    rl = Sample.independent(_average(results["RL"]))
    arm = {label: Sample.by_demonstration(_average(results[label]), n_demos, source) for label in (shaping, HAT, LFD)}
    sesoi = SESOI_CAP_FRACTION * cap
    faster = measure(arm[shaping], rl, ratio=1 + MUCH)
    hat_worse = measure(arm[shaping], arm[HAT], shift=sesoi)
    lfd_poor = measure(arm[LFD], None, shift=0.5 * cap, alternative="less")
    claims = [
        Claim(1, f"With a {FIGURE1_LENGTH}-step demonstration, RLfD (shaping) learns much faster than RL.",
              f"mean performance over all learning episodes: shaping > (1 + {MUCH:.0%}) × RL ('much'), one-sided, "
              "per demonstration, Holm within Figure 1",
              None, {"relative gain over RL": faster["difference"] / faster["mean_b"]},
              tests={"shaping > 1.1 × RL (average)": faster}, quote=QUOTES[1], section=SECTION,
              effect=effect_of("shaping − RL, average steps per episode", faster, relative=True)),
        Claim(2, "RLfD (HAT) does worse than RLfD (shaping), and LfD alone is poor.",
              f"mean performance over learning: shaping > HAT by at least {SESOI_CAP_FRACTION:.0%} of the cap "
              f"({sesoi:g} steps), paired by demonstration; and LfD's mean < half the step cap; one-sided, Holm "
              "within Figure 1",
              None, {"LfD mean steps": lfd_poor["mean_a"], "half the step cap": 0.5 * cap},
              tests={"shaping > HAT + SESOI (average)": hat_worse, "LfD < cap / 2": lfd_poor}, quote=QUOTES[2],
              section=SECTION, effect=effect_of("shaping − HAT, average steps per episode", hat_worse)),
    ]
    return decide(claims) if family else claims


def _first(lengths: np.ndarray, values: np.ndarray, threshold) -> np.ndarray:
    """The smallest length whose value reaches ``threshold`` along the last axis (NaN where none does)."""
    reached = values >= np.asarray(threshold)[..., np.newaxis]
    return np.where(reached.any(axis=-1), lengths[np.argmax(reached, axis=-1)], np.nan)


def thresholds(lengths, average: dict, final: dict, cap: int, shaping: str) -> dict:
    """Claims 3, 4, 5 (its first half) and 8 on per-length means, along the last axis (leading axes: draws).

    ``average[label]`` and ``final[label]`` are arrays (..., n_lengths).  Returns, per claim, whether
    it holds and its effect: 3, HAT's smallest "quick" length over shaping's (∞: HAT never, 0: shaping
    never); 4, LfD's smallest near-optimal length (∞: never); 5, LfD's (or the longest) near-optimal
    length over shaping's (0: shaping never); 8, shaping's final at two samples.
    """
    lengths = np.asarray(lengths, dtype=float)
    best = np.maximum(average[shaping].max(axis=-1), average[HAT].max(axis=-1))
    l_shaping, l_hat = (_first(lengths, average[label], 0.9 * best) for label in (shaping, HAT))
    near = NEAR_OPTIMAL_FRACTION * cap
    lfd_near = final[LFD] >= near
    first_shaping = _first(lengths, final[shaping], near)
    first_lfd = np.nan_to_num(_first(lengths, final[LFD], near), nan=lengths[-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio_3 = np.where(np.isnan(l_shaping), 0.0, np.where(np.isnan(l_hat), np.inf, l_hat / l_shaping))
        ratio_5 = np.where(np.isnan(first_shaping), 0.0, first_lfd / first_shaping)
    out = {3: (~np.isnan(l_shaping) & (np.isnan(l_hat) | (4 * l_shaping <= l_hat)), ratio_3),
           4: (lfd_near[..., -1] & ~lfd_near[..., lengths < LONGEST_FROM].any(axis=-1),
               np.nan_to_num(_first(lengths, final[LFD], near), nan=np.inf)),
           5: (~np.isnan(first_shaping) & (first_shaping * 100 <= first_lfd), ratio_5)}
    if TWO_SAMPLES in lengths:
        at_two = final[shaping][..., list(lengths).index(TWO_SAMPLES)]
        out[8] = (at_two >= near, at_two)
    return out


def _cluster_means(per_length, n_demos: int, of) -> np.ndarray:
    """(n_lengths, n_demos) per-demonstration means of ``of(results)`` at every length."""
    return np.stack([Sample.by_demonstration(of(r), n_demos).means() for r in per_length])


def _bootstrap(lengths, means_average: dict, means_final: dict, cap: int, shaping: str,
               size: int | None = None) -> dict:
    """Each threshold claim's probability of holding and its effect's 95% interval, over cluster-bootstrap draws.

    At each length the arms share their demonstrations, so one draw of demonstrations resamples every arm.
    ``size``: demonstrations per draw (default: as many as there are), to simulate a larger replication.
    """
    n_lengths, n_clusters = next(iter(means_average.values())).shape
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    draws = np.stack([resample_clusters(n_clusters, N_BOOT, rng, size) for _ in range(n_lengths)], axis=1)
    rows = np.arange(n_lengths)[np.newaxis, :, np.newaxis]

    def resampled(means):
        return {label: m[rows, draws].mean(axis=-1) for label, m in means.items()}

    verdicts = thresholds(lengths, resampled(means_average), resampled(means_final), cap, shaping)
    return {number: (float(held.mean()), [float(v) for v in np.quantile(effect, [0.025, 0.975],
                                                                          method="inverted_cdf")])
            for number, (held, effect) in verdicts.items()}


def threshold_replications(lengths, per_length: dict, shaping: str, sizes, cap: int = SPEC.max_steps,
                           n_demos: int = 10) -> dict:
    """``{size: {claim: probability}}``: how often claims 3, 4, 5 (first half) and 8 would hold with ``size``.

    A cluster-level simulation: ``size`` demonstrations per length are drawn, with their trials' means, from the
    observed ones, which stand for the population of demonstrations.
    """
    compared = (shaping, HAT, LFD)
    cm_average = {label: _cluster_means(per_length[label], n_demos, _average) for label in compared}
    cm_final = {label: _cluster_means(per_length[label], n_demos, lambda r: r.final) for label in compared}
    return {size: {number: probability for number, (probability, _) in
                   _bootstrap(lengths, cm_average, cm_final, cap, shaping, size).items()} for size in sizes}


def figure2_claims(lengths, per_length: dict, shaping: str, cap: int = SPEC.max_steps, *, rl=None,
                   n_demos: int = 10, family: bool = True) -> list[Claim]:
    """Claims 3 to 8; ``per_length[shaping]`` (one Results per length) stands for RLfD (shaping).

    ``cap`` as above; ``rl``: RL's Results, for the second half of claim 5 ("and does so much faster
    than basic RL"): without it claim 5 is not judged (held = None).  ``family`` as for
    :func:`figure1_claims`.  Only the lengths up to :data:`LONGEST_JUDGED` are judged.
    """
    judged = [k for k, length in enumerate(lengths) if int(length) <= LONGEST_JUDGED]
    lengths = [int(lengths[k]) for k in judged]
    per_length = {label: [results[k] for k in judged] for label, results in per_length.items()}
    compared = (shaping, HAT, LFD)
    cm_average = {label: _cluster_means(per_length[label], n_demos, _average) for label in compared}
    cm_final = {label: _cluster_means(per_length[label], n_demos, lambda r: r.final) for label in compared}
    point = thresholds(lengths, {k: v.mean(axis=1) for k, v in cm_average.items()},
                       {k: v.mean(axis=1) for k, v in cm_final.items()}, cap, shaping)
    boot = _bootstrap(lengths, cm_average, cm_final, cap, shaping)
    near, sesoi, longest = NEAR_OPTIMAL_FRACTION * cap, SESOI_CAP_FRACTION * cap, len(lengths) - 1

    def sample(label, index, kind="final"):
        r = per_length[label][index]
        return Sample.by_demonstration(r.final if kind == "final" else _average(r), n_demos,
                                       f"{lengths[index]}-step demonstrations")

    final_means = {label: cm_final[label].mean(axis=1) for label in compared}
    average_means = {label: cm_average[label].mean(axis=1) for label in compared}
    quick = 0.9 * max(average_means[shaping].max(), average_means[HAT].max())

    def threshold_claim(number, statement, criterion, effect_name, evidence, **extra):
        held, effect = point[number]
        probability, interval = boot[number]
        return Claim(number, statement, criterion, bool(held), evidence, quote=QUOTES[number], section=SECTION,
                     conditions={"threshold verdict": bool(held), **extra.pop("conditions", {})},
                     effect={"name": effect_name, "estimate": float(effect), "ci95": interval},
                     probability=probability, **extra)

    claims = [
        threshold_claim(
            3, "RLfD (shaping) needs far fewer demonstrated samples than RLfD (HAT) to learn quickly.",
            "'learning quickly' = average performance over learning ≥ 90% of the best average any learner reaches "
            "at any length; the smallest such length for shaping is at most 1/4 of HAT's (or HAT never gets there)",
            "HAT's smallest quick length / shaping's (∞: HAT never; 0: shaping never)",
            {"threshold (steps per episode)": quick,
             "smallest length, shaping": _int_or_none(_first(np.array(lengths), average_means[shaping], quick)),
             "smallest length, HAT": _int_or_none(_first(np.array(lengths), average_means[HAT], quick))}),
        threshold_claim(
            4, "LfD is near-optimal only with the longest demonstrations.",
            f"LfD's final performance is ≥ {NEAR_OPTIMAL_FRACTION:.0%} of the step cap at the longest length, "
            f"and at no length below {LONGEST_FROM}",
            "LfD's smallest near-optimal length (∞: never)",
            {"lengths where LfD is near-optimal": [n for n, v in zip(lengths, final_means[LFD]) if v >= near],
             "LfD final by length": final_means[LFD].tolist()}),
        _claim_5(lengths, point, boot, final_means, shaping, rl, per_length, n_demos, near),
        _claim_6(lengths, longest, sample, shaping, sesoi),
        _claim_7(lengths, sample, final_means, near, sesoi),
    ]
    if 8 in point:
        claims.append(threshold_claim(
            8, "Two demonstrated samples suffice: RLfD (shaping) is near-optimal with a 2-step demonstration.",
            f"shaping's final performance with {TWO_SAMPLES}-step demonstrations ≥ {NEAR_OPTIMAL_FRACTION:.0%} "
            "of the step cap", f"shaping's final performance at {TWO_SAMPLES} steps",
            {"near-optimal level": near}))
    return decide(claims) if family else claims


def _int_or_none(value) -> int | None:
    return None if np.isnan(value) else int(value)


def _claim_5(lengths, point, boot, final_means, shaping, rl, per_length, n_demos, near) -> Claim:
    """Claim 5 as a whole sentence: near-optimal with far shorter demonstrations, *and* much faster than RL."""
    held, effect = point[5]
    probability, interval = boot[5]
    first = _first(np.array(lengths), final_means[shaping], near)
    tests, conditions = {}, {"near-optimal ≥ 100× shorter than LfD": bool(held)}
    if rl is not None and not np.isnan(first):
        index = lengths.index(int(first))
        tests["shaping > 1.1 × RL (average), at that length"] = measure(
            Sample.by_demonstration(_average(per_length[shaping][index]), n_demos, f"{lengths[index]}-step"),
            Sample.independent(_average(rl)), ratio=1 + MUCH)
    elif rl is not None:
        conditions["shaping near-optimal at some length"] = False
    claim = Claim(
        5, "RLfD (shaping) reaches near-optimal final policies with demonstrations orders of magnitude shorter, "
           "and does so much faster than RL.",
        f"the shortest length at which shaping's final performance is ≥ {NEAR_OPTIMAL_FRACTION:.0%} of the cap is "
        "at least 100× shorter than LfD's (or than the longest length, if LfD never gets there); and at that "
        "length shaping's average over learning > 1.1 × RL's (one-sided, Holm within Figure 2)"
        + ("" if rl is not None else " — NOT JUDGED: no RL results were given"),
        None, {"shortest near-optimal length, shaping": _int_or_none(first),
               "shaping final by length": final_means[shaping].tolist()},
        tests=tests, conditions=conditions, quote=QUOTES[5], section=SECTION,
        effect={"name": "LfD's (or the longest) near-optimal length / shaping's (0: shaping never)",
                "estimate": float(effect), "ci95": interval}, probability=probability)
    if rl is None:
        claim.conditions = {}
    return claim


def _claim_6(lengths, longest, sample, shaping, sesoi) -> Claim:
    tests = {f"{label} > shaping + SESOI (final, {lengths[longest]}-step demonstrations)":
             measure(sample(label, longest), sample(shaping, longest), shift=sesoi) for label in (HAT, LFD)}
    smaller = min(tests.values(), key=lambda t: t["difference"])
    return Claim(6, "With the longest demonstrations, RLfD (HAT) and LfD outperform RLfD (shaping).",
                 f"at {lengths[longest]} steps, final performance HAT > shaping and LfD > shaping, each by at least "
                 f"{SESOI_CAP_FRACTION:.0%} of the cap ({sesoi:g} steps), paired by demonstration, one-sided, Holm "
                 "within Figure 2", None, {}, tests=tests, quote=QUOTES[6], section=SECTION,
                 effect=effect_of("the smaller of HAT − shaping and LfD − shaping, final steps", smaller))


def _claim_7(lengths, sample, final_means, near, sesoi) -> Claim:
    room = [k for k, value in enumerate(final_means[LFD]) if value < near]
    tests = {f"HAT > LfD + SESOI (final, {lengths[k]}-step demonstrations)": measure(sample(HAT, k), sample(LFD, k),
                                                                                     shift=sesoi)
             for k in room}
    smallest = min(tests.values(), key=lambda t: t["difference"]) if tests else None
    return Claim(7, "RLfD (HAT) improves final policy quality over LfD alone.",
                 f"at every length where LfD's final policy is not near-optimal (< {NEAR_OPTIMAL_FRACTION:.0%} of the "
                 f"cap), HAT's final performance > LfD's by at least {sesoi:g} steps, paired by demonstration, "
                 "one-sided, Holm within Figure 2", None,
                 {"lengths tested": [lengths[k] for k in room]}, tests=tests,
                 conditions={} if tests else {"some length leaves LfD room to improve": False}, quote=QUOTES[7],
                 section=SECTION, effect=None if smallest is None else effect_of(
                     "the smallest HAT − LfD over the lengths tested, final steps", smallest))


