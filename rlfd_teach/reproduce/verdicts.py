"""Every claim of the paper judged from the shipped digests: the per-claim table and the power analysis of the docs.

:func:`shipped_claims` judges every figure's claims from ``rlfd_teach/data/*.npz`` with the same
functions as the reproductions (per demonstration, Holm within the figure); :func:`claims_block`
writes docs/reproduction.md's per-claim table from them, with the sensitivity readings under which
each Cart Pole claim holds; :func:`power_block` says how many distinct demonstrations would give each
test 80% power.  ``tools/sensitivity_docs.py`` writes both into the docs and a test compares them.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import stats

from ..experiments.results import Results
from ..methods import LOOK_AHEAD, SHAPING
from . import shipped
from .ablation import ablation_claims, measures_table
from .cartpole_claims import figure1_claims, figure2_claims, threshold_replications
from .claims import ALPHA, EQUIVALENCE_MARGIN, MUCH, SESOI_CAP_FRACTION
from .mario import WINDOW_KINDS
from .mario_claims import figure3_claims, figure4_claims, ranking_replications
from .sensitivity import CLAIM_NUMBERS, reanalyse
from .statistics import t_power

HAT, LFD = "RLfD (HAT)", "LfD"
#: The power the design should have, and the largest number of demonstrations the search tries.
POWER, MAX_DEMOS = 0.8, 10_000
#: The numbers of demonstrations per point at which the threshold claims' replications are simulated.
REPLICATION_SIZES = (10, 20, 40, 80)
BLOCKS = {
    "claims": ("<!-- per-claim table: written by tools/sensitivity_docs.py from the shipped digests -->",
               "<!-- end of the per-claim table -->"),
    "power": ("<!-- power table: written by tools/sensitivity_docs.py from the shipped digests -->",
              "<!-- end of the power table -->"),
    "ablation": ("<!-- ablation table: written by tools/sensitivity_docs.py from the shipped digest -->",
                 "<!-- end of the ablation table -->"),
    "replications": ("<!-- replication table: written by tools/sensitivity_docs.py from the shipped digests -->",
                     "<!-- end of the replication table -->"),
    "figure1": ("<!-- Figure 1 table: written by tools/sensitivity_docs.py from the shipped digest -->",
                "<!-- end of the Figure 1 table -->"),
    "powered": ("<!-- powered table: written by tools/sensitivity_docs.py from the shipped digests -->",
                "<!-- end of the powered table -->"),
}


def _results(data: dict, label: str, index=()) -> Results:
    average = np.asarray(data[f"{label}/average"], dtype=float)[index]
    return Results(curves=average[:, np.newaxis], final=np.asarray(data[f"{label}/final"], dtype=float)[index])


def _arms(data: dict, labels, kinds=("average", "final")) -> dict:
    return {label: {kind: np.asarray(data[f"{label}/{kind}"], dtype=float) for kind in kinds} for label in labels}


def _figure1_claims(data: dict, shaping: str) -> list:
    return figure1_claims({label: _results(data, label) for label in ("RL", shaping, HAT, LFD)}, shaping,
                          n_demos=_n_demos(data))


def _figure3_claims(data: dict) -> list:
    windows = tuple(kind for kind in WINDOW_KINDS if f"RL/{kind}" in data)
    return figure3_claims(_arms(data, ("RL", SHAPING, HAT, LFD), ("average", "final", *windows)), _n_demos(data),
                          early_episodes=data["meta"].get("early_episodes"))


def _n_demos(data: dict) -> int:
    scale = data["meta"]["scale"]
    return min(scale["n_demos"], scale["n_trials"])


def shipped_claims() -> dict:
    """Every figure's claims from the shipped digests: ``{(figure, reading): [Claim, ...]}``."""
    out = {}
    figure1 = shipped.load("cartpole-fig1")
    for shaping in (SHAPING, LOOK_AHEAD):
        out[("Figure 1", shaping)] = _figure1_claims(figure1, shaping)
    figure2 = shipped.load("cartpole-fig2")
    for shaping in (SHAPING, LOOK_AHEAD):
        out[("Figure 2", shaping)] = _figure2_claims(figure2, shaping)
    out[("ablation", None)] = _ablation_claims(shipped.load("cartpole-ablation"))
    out[("Figure 3", None)] = _figure3_claims(shipped.load("mario-fig3"))
    out[("Figure 4", None)] = _figure4_claims(shipped.load("mario-fig4"))
    return out


def _figure2_claims(data: dict, shaping: str) -> list:
    lengths, per_length = _figure2(data, shaping)
    return figure2_claims(lengths, per_length, shaping, rl=_results(data, "RL"), n_demos=_n_demos(data))


def _ablation_claims(data: dict) -> list:
    labels = sorted({key.rsplit("/", 1)[0] for key in data if key != "meta"})
    identical = all(np.array_equal(data[f"init/{kind}"], data[f"shape + look-ahead/{kind}"])
                    for kind in ("average", "final", "final_explore", "mean_curve"))
    return ablation_claims(_arms(data, labels, ("average", "final", "final_explore")), identical, _n_demos(data))


def _figure4_claims(data: dict) -> list:
    order, arms = _figure4(data)
    return figure4_claims(order, arms, _arms(data, ["RL"])["RL"],
                          {t: np.asarray(data[f"demonstrator/{t}/points"], dtype=float) for t in order},
                          _n_demos(data))


def _figure2(data: dict, shaping: str) -> tuple[list[int], dict]:
    lengths = [int(length) for length in data["lengths"]]
    return lengths, {label: [_results(data, label, k) for k in range(len(lengths))] for label in (shaping, HAT, LFD)}


def _figure4(data: dict) -> tuple[list[str], dict]:
    """The demonstrator types in the paper's order, and every learner's per-trial numbers by type."""
    types = [key.split("/")[1] for key in data if key.startswith("demonstrator/")]
    order = sorted(types, key=["suboptimal RL", "hand-coded", "simulated human", "near-optimal RL"].index)
    return order, {label: {t: arm for t, arm in zip(order, _arms(data, [f"{label}/{t}" for t in order]).values())}
                   for label in (SHAPING, HAT, LFD)}


#: The powered replications this package can judge: the faithful reproduction's name -> (figure, judge by reading).
POWERED = {"cartpole-fig1": ("Figure 1", lambda data: {shaping: _figure1_claims(data, shaping)
                                                      for shaping in (SHAPING, LOOK_AHEAD)}),
           "cartpole-fig2": ("Figure 2", lambda data: {shaping: _figure2_claims(data, shaping)
                                                      for shaping in (SHAPING, LOOK_AHEAD)}),
           "cartpole-ablation": ("ablation", lambda data: {None: _ablation_claims(data)}),
           "mario-fig3": ("Figure 3", lambda data: {None: _figure3_claims(data)}),
           "mario-fig4": ("Figure 4", lambda data: {None: _figure4_claims(data)})}


def powered_replications() -> list[str]:
    """The shipped powered replications' digest names (``NAME.Ndemos``), in the order of :data:`POWERED`."""
    return [path.stem for name in POWERED for path in sorted(shipped.data_folder().glob(f"{name}.*demos.npz"))]


def _verdict_cell(claim) -> str:
    return f"{effect_text(claim)}; {verdict_text(claim)}"


def powered_block() -> str:
    """docs/reproduction.md's table: each claim of a powered replication beside the faithful one's verdict."""
    lines = [BLOCKS["powered"][0],
             "| figure (RLfD (shaping) as) | # | faithful: 10 demonstrations × 10 trials | powered | agree? |",
             "|---|---|---|---|---|"]
    for stem in powered_replications():
        name = stem.split(".")[0]
        figure, judge = POWERED[name]
        faithful, powered = judge(shipped.load(name)), judge(data := shipped.load(stem))
        n = _n_demos(data)
        for reading, claims in powered.items():
            where = figure if reading is None else \
                f"{figure} ({'look-ahead' if reading == LOOK_AHEAD else 'the paper'})"
            for before, after in zip(faithful[reading], claims):
                agree = "yes" if before.held == after.held else "**no**"
                lines.append(f"| {where} | {after.number} | {_verdict_cell(before)} | {n} demonstrations: "
                             f"{_verdict_cell(after)} | {agree} |")
    lines.append(BLOCKS["powered"][1])
    return "\n".join(lines)


def replication_block() -> str:
    """docs/reproduction.md's table: how often each threshold claim would hold with more demonstrations (simulated)."""
    figure2 = shipped.load("cartpole-fig2")
    rows = {}
    for shaping in (SHAPING, LOOK_AHEAD):
        lengths, per_length = _figure2(figure2, shaping)
        simulated = threshold_replications(lengths, per_length, shaping, REPLICATION_SIZES)
        for number in simulated[REPLICATION_SIZES[0]]:
            reading = "look-ahead" if shaping == LOOK_AHEAD else "the paper"
            rows[f"Figure 2 ({reading}), claim {number}"] = [simulated[n][number] for n in REPLICATION_SIZES]
    order, arms = _figure4(shipped.load("mario-fig4"))
    ranking = ranking_replications(order, arms, REPLICATION_SIZES)
    rows["Figure 4, claim 9"] = [ranking[n] for n in REPLICATION_SIZES]
    lines = [BLOCKS["replications"][0],
             "| threshold claim | " + " | ".join(f"{n} demonstrations" for n in REPLICATION_SIZES) + " |",
             "|---|" + "---|" * len(REPLICATION_SIZES)]
    lines += [f"| {name} | " + " | ".join(f"{p:.2f}" for p in probabilities) + " |"
              for name, probabilities in rows.items()]
    lines.append(BLOCKS["replications"][1])
    return "\n".join(lines)


def ablation_block() -> str:
    """docs/reproduction.md's ablation table from the shipped digest: mean [95% CI per demonstration] per variant."""
    data = shipped.load("cartpole-ablation")
    labels = list(dict.fromkeys(key.rsplit("/", 1)[0] for key in sorted(data) if key != "meta"))
    order = sorted(labels, key=lambda label: (label != "RL", ABLATION_ORDER.index(label) if label in ABLATION_ORDER
                                              else len(ABLATION_ORDER)))
    table = measures_table(_arms(data, order, ("average", "final", "final_explore")))
    return "\n".join([BLOCKS["ablation"][0], *table, BLOCKS["ablation"][1]])


def figure1_block() -> str:
    """docs/reproduction.md's Figure 1 table from the shipped digest: mean [95% CI per demonstration] per method."""
    data = shipped.load("cartpole-fig1")
    table = measures_table(_arms(data, ("RL", SHAPING, LOOK_AHEAD, HAT, LFD), ("average", "final", "final_explore")))
    return "\n".join([BLOCKS["figure1"][0], table[0].replace("variant", "method"), *table[1:], BLOCKS["figure1"][1]])


#: The ablation table's rows in the order of :func:`rlfd_teach.reproduce.ablation.variants`.
ABLATION_ORDER = ("RL", "init", "shape, a' taken", "shape, a' greedy", "shape + look-ahead",
                  "init + shape, a' taken (paper)", "init + shape, a' greedy", "init + shape + look-ahead")


def holding_readings(name: str = "cartpole-sensitivity") -> dict:
    """Per Cart Pole claim number, the readings of study ``name`` under which it holds (each claim's family).

    ``name``: the shipped sensitivity study, or its confirmatory hold-out (``"cartpole-holdout"``, the same
    digest format), each judged again from its arrays.
    """
    verdicts = reanalyse(shipped.load(name))
    return {number: [reading.label for reading, claims in verdicts.items() if claims[column].held]
            for column, number in enumerate(CLAIM_NUMBERS)}


def verdict_text(claim) -> str:
    """Held / not held / not judged, with the adjusted p of the deciding test or the bootstrap probability."""
    if claim.held is None:
        return "not judged"
    parts = ["**held**" if claim.held else "**not held**"]
    if claim.tests:
        parts.append(f"Holm p = {max(t['p_holm'] for t in claim.tests.values()):.2g}")
    if claim.probability is not None:
        parts.append(f"P(verdict) = {claim.probability:.2f}")
    return ", ".join(parts)


def effect_text(claim) -> str:
    """The claim's headline effect and its 95% interval per demonstration (– when it has none)."""
    effect = claim.effect
    if not effect:
        return "–"
    low, high = effect["ci95"]
    return f"{effect['name']}: {_number(effect['estimate'])} [{_number(low)}, {_number(high)}]"


def _number(value: float) -> str:
    if math.isinf(value):
        return "∞"
    return f"{value:.0f}" if abs(value) >= 100 or float(value).is_integer() else f"{value:.1f}"


def claims_block(claims: dict | None = None, readings: dict | None = None, confirmed: dict | None = None) -> str:
    """docs/reproduction.md's per-claim table: the paper's words, our criterion, effect [CI], verdict, readings.

    The last two columns: the sensitivity readings under which a Cart Pole claim holds (``readings``), and
    those under which it holds in the confirmatory hold-out on fresh seeds (``confirmed``), the answer.
    """
    claims = shipped_claims() if claims is None else claims
    readings = holding_readings() if readings is None else readings
    confirmed = holding_readings("cartpole-holdout") if confirmed is None else confirmed
    lines = [BLOCKS["claims"][0],
             "| figure (RLfD (shaping) as) | # | the paper's words | our criterion | effect [95% CI], per "
             "demonstration | verdict | sensitivity readings under which it holds | … and in the hold-out (fresh "
             "seeds and demonstrations) |",
             "|---|---|---|---|---|---|---|---|"]
    for (figure, reading), figure_claims in claims.items():
        where = f"{figure} ({'look-ahead' if reading == LOOK_AHEAD else 'the paper'})" if reading else figure
        for claim in figure_claims:
            cartpole = figure in ("Figure 1", "Figure 2") and reading == SHAPING and claim.number in CLAIM_NUMBERS
            held_under = (", ".join(readings[claim.number]) or "none") if cartpole else "–"
            held_out = (", ".join(confirmed[claim.number]) or "none") if cartpole else "–"
            quote = f"“{claim.quote}” ({claim.section})" if claim.quote else f"— ({claim.section})"
            lines.append(f"| {where} | {claim.number} | {quote} | {claim.criterion} | {effect_text(claim)} | "
                         f"{verdict_text(claim)} | {held_under} | {held_out} |")
    lines.append(BLOCKS["claims"][1])
    return "\n".join(lines)


def demonstrations_for_power(t: dict, effect: float, power: float = POWER) -> int | None:
    """Distinct demonstrations (per arm, 10 trials each) for ``power`` if the contrast's true value is ``effect``.

    Scales the test's standard error from its k demonstrations to n as √(k/n) and its degrees of freedom
    in proportion; None when the effect is not in the claimed direction (no number of demonstrations
    helps).  k is the smaller side's clusters (a one-sample test: its only side's): against RL, whose 10
    independent trials per demonstration grow with them, the demonstrations set the scale (with k the
    larger side's 100 trials, a contrast with RL would need ten times too many demonstrations).
    """
    k = min(clusters for clusters in t["clusters"] if clusters)  # a one-sample test has no second side
    df = t["df"] if np.ndim(t["df"]) == 0 else min(t["df"])
    se = abs((t["difference"] - t["ci95"][0]) / stats.t.ppf(1 - ALPHA / 2, df)) if t["ci95"][0] != t["difference"] \
        else 0.0
    if effect <= 0:
        return None
    for n in range(2, MAX_DEMOS + 1):
        if t_power(effect, se * math.sqrt(k / n), max(1.0, (df + 1) * n / k - 1)) >= power:
            return n
    return None


def _tested_effect(name: str, t: dict, claim_number: int, figure: str) -> tuple[float, float | None]:
    """The observed value of the contrast a test asks about, and (Cart Pole) the contrast at the SESOI itself."""
    cap_sesoi = SESOI_CAP_FRACTION * 500 if figure in ("Figure 1", "Figure 2", "ablation") else None
    difference, mean_b = t["difference"], t["mean_b"]
    if "margin" in t:  # TOST: the nearer bound decides
        margin = EQUIVALENCE_MARGIN * abs(mean_b)
        return margin - abs(difference), margin
    if "1.1 ×" in name:
        return difference - MUCH * mean_b, MUCH * abs(mean_b)
    if "≥ (1 −" in name:
        return difference + EQUIVALENCE_MARGIN * abs(mean_b), EQUIVALENCE_MARGIN * abs(mean_b)
    if "cap / 2" in name:
        return -difference, None
    if "SESOI" in name:
        return difference - cap_sesoi, cap_sesoi
    return difference, None


def power_block(claims: dict | None = None) -> str:
    """docs/reproduction.md's power table: per test, the demonstrations needed for 80% power."""
    claims = shipped_claims() if claims is None else claims
    lines = [BLOCKS["power"][0],
             "| figure | # | test | difference [95% CI], per demonstration | demonstrations for 80% power if the "
             "observed effect is the true one | … to detect the declared effect (SESOI; 10% for 'much'; no "
             "difference for TOST and non-inferiority) |", "|---|---|---|---|---|---|"]
    for (figure, reading), figure_claims in claims.items():
        if reading == LOOK_AHEAD:
            continue
        for claim in figure_claims:
            for name, t in claim.tests.items():
                observed, sesoi = _tested_effect(name, t, claim.number, figure)
                at_observed = demonstrations_for_power(t, observed)
                at_sesoi = None if sesoi is None else demonstrations_for_power(t, sesoi)
                lines.append(f"| {figure} | {claim.number} | {name} | {t['difference']:+.1f} "
                             f"[{t['ci95'][0]:+.1f}, {t['ci95'][1]:+.1f}] | "
                             f"{_n_text(at_observed, observed)} | "
                             f"{'–' if sesoi is None else _n_text(at_sesoi, sesoi)} |")
    lines.append(BLOCKS["power"][1])
    return "\n".join(lines)


def _n_text(n: int | None, effect: float) -> str:
    if n is None:
        return "never (the effect is against the claim)" if effect <= 0 else f"> {MAX_DEMOS:,}"
    return f"{n:,}"
