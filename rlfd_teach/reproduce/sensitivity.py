"""Under which reading do the paper's Cart Pole claims hold?  A sensitivity study of the unstated choices.

Section 5.1 of the paper fixes α, γ, ε, λ, the tilings, σ = 0.2 and "we both initialize and shape
with the potential function", and leaves the rest open.  docs/reproduction.md fixes one reading of
the rest (our *default*) and finds claims 1 and 3 fail under it.  This study asks whether any
reasonable reading makes Figures 1 and 2 look like the paper's.  A :class:`Reading` is one choice per
open question; the study runs

1. the default, and every other choice of each question alone (one change from the default);
2. then the *promising* combinations, chosen by a rule fixed in advance (:func:`promising`): a single
   change is promising when more claims hold under it than under the default, or when claim 1's
   effect (shaping's gain over RL) is larger than under the default (the best four of them); every
   pair of promising changes to different questions is run, and the combination of each question's
   best promising change.

Every reading is judged by the same claims with the same fixed criteria
(:mod:`rlfd_teach.reproduce.cartpole_claims`): claims 1-2 with 128-step demonstrations (Figure 1) and
claims 3-6 at the lengths :data:`LENGTHS` (Figure 2), never tuned per reading.  All trials of a stage
go to the trial backend as one batch (a Dask cluster with ``--scheduler``), under one progress bar.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from ..demonstrators.cartpole import train_cartpole_demonstrator
from ..demos import PAPER_RANDOM_MOVE_PROB, hand_coded_cartpole, record
from ..domains.cartpole import CARTPOLE, SPEC
from ..experiments.backends import JoblibBackend, current_backend
from ..experiments.progress import TrialBar
from ..experiments.runner import plan_trials, run_plans
from ..methods import PAPER_SIGMA, SHAPING, paper_methods
from .cartpole import TRIAL_HEADER, cartpole_demonstrations
from .cartpole_claims import FIGURE1_LENGTH, figure1_claims, figure2_claims
from .claims import decide
from .report import write_reproduction
from .summaries import Scale, scale_note
from .summaries import trial_rows as summary_rows

#: Figure 2's claims are judged at these demonstration lengths (a subset of 1 ... 4096).
LENGTHS = (2, 8, FIGURE1_LENGTH, 2048)
HAT, LFD = "RLfD (HAT)", "LfD"
CLAIM_NUMBERS = (1, 2, 3, 4, 5, 6)

#: The demonstrators: the paper's near-optimal RL agent with 5% random moves (footnote 3), the
#: same agent with 20%, and the hand-coded controller of rlfd_teach.demos (with 5%).
DEMONSTRATORS = ("RL agent, 5% random", "RL agent, 20% random", "hand-coded, 5% random")


@dataclasses.dataclass(frozen=True)
class Reading:
    """One answer to each question the paper leaves open; the defaults are docs/reproduction.md's set-up.

    Parameters
    ----------
    sigma : float
        σ of Σ = σI, a variance (the paper: 0.2).
    acting : {"Q", "Q + Φ"}
        The values the shaped agent acts on: Q (the paper's description) or Q + Φᴰ (Wiewiora's
        look-ahead advice).
    next_action : {"taken", "greedy"}
        The a' of F(s, a, s', a') = γΦ(s', a') − Φ(s, a) in the off-policy Q(λ).
    demonstrator : str
        One of :data:`DEMONSTRATORS`.
    cap : int
        The episode's step cap.  Each trial has the budget of the default's longest trial,
        ``n_episodes × 500`` steps: a longer cap runs ``n_episodes × 500 // cap`` episodes
        (every learner of the reading the same number, so the comparisons stay fair).
    reward : str
        One of :data:`rlfd_teach.domains.cartpole.REWARDS`: −1 on failure and 0 otherwise (the
        paper's "very sparse signal"), +1 per step alive, or −1 per step.
    initial_q : {"zero", "pessimistic"}
        θ₀ = 0, or θ₀ giving Q₀ = the return of the worst capped episode
        (:func:`~rlfd_teach.domains.cartpole.initial_value`).
    initialise_as : {"offset", "fitted"}
        How "initialise" is realised under tile coding, for shaping and HAT: Q = θᵀφ + b with θ₀ = 0,
        or θ₀ fitted so that θ₀ᵀφ ≈ b (:func:`~rlfd_teach.priors.prior_step.fitted_weights_into`).
    """

    sigma: float = PAPER_SIGMA["cartpole"]
    acting: str = "Q"
    next_action: str = "taken"
    demonstrator: str = DEMONSTRATORS[0]
    cap: int = SPEC.max_steps
    reward: str = "failure"
    initial_q: str = "zero"
    initialise_as: str = "offset"

    def changes(self) -> dict:
        """The choices that differ from the default reading, by name."""
        return {name: value for name, value in dataclasses.asdict(self).items()
                if value != getattr(DEFAULT, name)}

    @property
    def label(self) -> str:
        """``"default"``, or the changes from it, e.g. ``"sigma = 0.5; acting = Q + Φ"``."""
        return "; ".join(f"{name} = {value}" for name, value in self.changes().items()) or "default"

    def methods(self) -> dict:
        """RL, RLfD (shaping), RLfD (HAT) and LfD under this reading (the paper's parameters otherwise)."""
        return paper_methods("cartpole", sigma=self.sigma, next_action=self.next_action,
                             look_ahead=self.acting == "Q + Φ", initialise_as=self.initialise_as)

    @property
    def overrides(self) -> dict:
        """The fields of the Cart Pole spec (cap, reward) and of the learner (Q₀) this reading sets."""
        return {"max_steps": self.cap, "reward": self.reward, "initial_q": self.initial_q}

    def n_episodes(self, scale: Scale) -> int:
        """Learning episodes per trial: ``scale.n_episodes``, fewer when a long cap would exceed the step budget."""
        return max(1, min(scale.n_episodes, scale.n_episodes * SPEC.max_steps // self.cap))


DEFAULT = Reading()

#: Every question and the choices we try (the default's first).
QUESTIONS = {
    "sigma": (0.2, 0.05, 0.1, 0.5),
    "acting": ("Q", "Q + Φ"),
    "next_action": ("taken", "greedy"),
    "demonstrator": DEMONSTRATORS,
    "cap": (SPEC.max_steps, 200, 1000, 10_000),
    "reward": ("failure", "alive", "cost"),
    "initial_q": ("zero", "pessimistic"),
    "initialise_as": ("offset", "fitted"),
}


def task_change(reading: Reading) -> str | None:
    """Why ``reading`` changes the task itself rather than a choice the paper leaves open (None if it does not).

    Every reading is flagged wherever it appears: −1 per step pays an agent to fail early, and a cap other
    than 500 changes the episode budget (a trial's steps are fixed, so a long cap runs fewer episodes).
    """
    reasons = []
    if reading.reward == "cost":
        reasons.append("−1 per step: an agent gains by failing early")
    if reading.cap != DEFAULT.cap:
        reasons.append(f"a {reading.cap}-step cap changes the task: success is {reading.cap} steps balanced, in "
                       f"{reading.n_episodes(Scale())} episodes at the paper's scale")
    return "; ".join(reasons) or None


def single_readings() -> list[Reading]:
    """The default, then each other choice of each question alone."""
    return [DEFAULT] + [dataclasses.replace(DEFAULT, **{name: value})
                        for name, choices in QUESTIONS.items() for value in choices[1:]]


def sensitivity_demonstrations(demonstrator: str, length: int, scale: Scale) -> list:
    """``scale.demos_used`` distinct demonstrations of ``length`` steps by ``demonstrator``.

    The paper's demonstrator gives exactly the demonstrations of Figures 1 and 2, so the default
    reading's trials are those of ``rlfd-teach reproduce cartpole-fig1``/``fig2`` (shared in the cache).
    """
    if demonstrator == DEMONSTRATORS[0]:
        return cartpole_demonstrations(length, scale)
    policy, random_move_prob = {DEMONSTRATORS[1]: (train_cartpole_demonstrator(seed=scale.seed), 0.2),
                                DEMONSTRATORS[2]: (hand_coded_cartpole, PAPER_RANDOM_MOVE_PROB)}[demonstrator]
    seeds = np.random.SeedSequence([scale.seed, length]).generate_state(scale.demos_used)
    return [record(CARTPOLE, policy, length, random_move_prob, seed=int(s)) for s in seeds]


class Sweep:
    """The trials of many readings, run stage by stage as batches on one backend under one bar (or None)."""

    def __init__(self, scale: Scale, backend, bar, cache: bool = True):
        self.scale, self.backend, self.bar, self.cache = scale, backend, bar, cache
        self._demonstrations: dict = {}

    def demonstrations(self, demonstrator: str, length: int) -> list:
        """The demonstrations of ``demonstrator`` with ``length`` steps, recorded once and memoised."""
        key = (demonstrator, length)
        if key not in self._demonstrations:
            self._demonstrations[key] = sensitivity_demonstrations(demonstrator, length, self.scale)
        return self._demonstrations[key]

    def _plans(self, reading: Reading) -> list:
        scale, methods = self.scale, reading.methods()

        def plan(method, demonstrations):
            return plan_trials(CARTPOLE, method, scale.n_trials, reading.n_episodes(scale), seed=scale.seed,
                               demonstrations=demonstrations, cache=self.cache, **reading.overrides)

        plans = [plan(methods["RL"], None)]
        for length in LENGTHS:
            demonstrations = self.demonstrations(reading.demonstrator, length)
            plans += [plan(methods[label], demonstrations) for label in (SHAPING, HAT, LFD)]
        return plans

    def run(self, readings: list[Reading]) -> dict:
        """Every reading's results: ``{reading: {"RL": Results, label: [Results per length]}}``."""
        plans = {reading: self._plans(reading) for reading in readings}
        if self.bar is not None:
            self.bar.total = (self.bar.total or 0) + sum(plan.n_trials for p in plans.values() for plan in p)
            self.bar.refresh()
        flat = run_plans([plan for p in plans.values() for plan in p], self.backend, self.bar)
        results, first = {}, 0
        for reading, reading_plans in plans.items():
            mine = flat[first:first + len(reading_plans)]
            first += len(reading_plans)
            results[reading] = {"RL": mine[0], **{label: mine[1 + k::3] for k, label in enumerate((SHAPING, HAT, LFD))}}
        return results


def judge(reading: Reading, results: dict) -> list:
    """Claims 1-6 for one reading's results, by the fixed criteria of Figures 1 and 2 (relative to its cap).

    The tests are not yet adjusted: each claim's family is that claim across all readings
    (:func:`decide_readings`).  ``results`` maps "RL" to its Results and every other arm to its
    Results per length of :data:`LENGTHS`.
    """
    at_128 = LENGTHS.index(FIGURE1_LENGTH)
    figure1 = {"RL": results["RL"], **{label: results[label][at_128] for label in (SHAPING, HAT, LFD)}}
    per_length = {label: results[label] for label in (SHAPING, HAT, LFD)}
    claims = (figure1_claims(figure1, SHAPING, cap=reading.cap, family=False)
              + figure2_claims(LENGTHS, per_length, SHAPING, cap=reading.cap, rl=results["RL"], family=False))
    return [claim for claim in claims if claim.number in CLAIM_NUMBERS]


def decide_readings(verdicts: dict) -> dict:
    """Holm within each claim across all readings (the study's families); sets every claim's verdict."""
    for column in range(len(CLAIM_NUMBERS)):
        decide([claims[column] for claims in verdicts.values()])
    return verdicts


def claim_effect(claim) -> tuple[float, float | None]:
    """One effect size per claim and the p-value that decides it (None where the criterion is not a test).

    1, 2, 6: the effect's difference as a fraction of the comparator's mean (shaping's gain over RL; over
    HAT; the smaller gain of HAT and LfD over shaping); 3: HAT's smallest "quick" length over shaping's;
    4: the smallest length at which LfD is near-optimal; 5: LfD's (or the longest) near-optimal length over
    shaping's.  The p-value is the largest raw p of the claim's tests (every test must reject).
    """
    return _effect_interval(claim)[0], (max(t["p"] for t in claim.tests.values()) if claim.tests else None)


def _effect_interval(claim) -> tuple[float, list[float]]:
    effect = claim.effect or {"estimate": math.nan, "ci95": [math.nan, math.nan]}
    if claim.number in (1, 2, 6):
        test = next(t for t in claim.tests.values() if t["difference"] == effect["estimate"])
        scale = abs(test["mean_b"]) or math.nan
        return effect["estimate"] / scale, [bound / scale for bound in effect["ci95"]]
    return effect["estimate"], list(effect["ci95"])


def claim_record(claim) -> dict:
    """A claim's verdict as the summary and the digest keep it: held, effect [CI], raw and Holm p, probability."""
    effect, interval = _effect_interval(claim)
    tests = claim.tests.values()
    return {"held": bool(claim.held), "effect": effect, "ci95": interval,
            "p": max(t["p"] for t in tests) if tests else None,
            "p_holm": max(t["p_holm"] for t in tests) if tests else None, "probability": claim.probability}


def n_held(claims) -> int:
    """How many of ``claims`` held."""
    return sum(bool(claim.held) for claim in claims)


#: Stage 2 combines at most this many promising single changes (the best first), so it stays affordable.
MAX_PROMISING = 4


def promising(verdicts: dict) -> list[Reading]:
    """The single changes that make more claims hold than the default, or raise claim 1's effect.

    At most :data:`MAX_PROMISING`, the best first: most claims held, then the largest effect on claim 1.
    """
    default = verdicts[DEFAULT]
    default_gain = claim_effect(default[0])[0]
    chosen = [reading for reading, claims in verdicts.items() if reading != DEFAULT and len(reading.changes()) == 1
              and (n_held(claims) > n_held(default) or claim_effect(claims[0])[0] > default_gain)]
    ranked = sorted(chosen, key=lambda r: (n_held(verdicts[r]), claim_effect(verdicts[r][0])[0]), reverse=True)
    return [reading for reading in chosen if reading in ranked[:MAX_PROMISING]]


def combinations(verdicts: dict) -> list[Reading]:
    """Stage 2: every pair of promising changes to different questions, and each question's best combined."""
    chosen = promising(verdicts)
    combined = []
    for first, second in itertools.combinations(chosen, 2):
        changes = {**first.changes(), **second.changes()}
        if len(changes) == 2:
            combined.append(dataclasses.replace(DEFAULT, **changes))
    best = {}
    for reading in sorted(chosen, key=lambda r: (n_held(verdicts[r]), claim_effect(verdicts[r][0])[0]), reverse=True):
        (name, value), = reading.changes().items()
        best.setdefault(name, value)
    if len(best) > 2:
        combined.append(dataclasses.replace(DEFAULT, **best))
    return list(dict.fromkeys(combined))


def smallest_readings(verdicts: dict) -> list[Reading]:
    """The readings with the fewest changes from the default under which all six claims hold."""
    all_held = [reading for reading, claims in verdicts.items() if n_held(claims) == len(CLAIM_NUMBERS)]
    if not all_held:
        return []
    fewest = min(len(reading.changes()) for reading in all_held)
    return [reading for reading in all_held if len(reading.changes()) == fewest]


#: The heat map's two colours: not held (pale orange), held (blue); apart under every common colour-vision deficiency.
HELD_COLOURS = ListedColormap(["#f6d2b0", "#2f6ea8"])


def claims_heat_map(readings: list[dict]):
    """Readings × claims: ✓ on blue where the claim held, ✗ on pale orange where not, with the effect size.

    Blue and orange stay apart under every common colour-vision deficiency, and the marks say it
    without colour at all (in print, too).  ``readings`` is the summary's (and the shipped
    results') ``"readings"``: per reading its ``"label"`` and, by claim number, whether it
    ``"held"``, its ``"effect"`` with its ``"ci95"``, and the Holm-adjusted ``"p_holm"`` that decided it
    (:func:`claim_record`).
    """
    labels = [reading["label"] for reading in readings]
    held = np.array([[float(reading["claims"][str(n)]["held"]) for n in CLAIM_NUMBERS] for reading in readings])
    figure, ax = plt.subplots(figsize=(9.5, 0.6 * len(labels) + 1.6))
    ax.imshow(held, cmap=HELD_COLOURS, vmin=0.0, vmax=1.0, aspect="auto")
    for row, reading in enumerate(readings):
        for column, number in enumerate(CLAIM_NUMBERS):
            claim = reading["claims"][str(number)]
            lines = [("✓ " if claim["held"] else "✗ ") + _effect_text(number, claim["effect"]),
                     _interval_text(number, claim.get("ci95")),
                     "" if claim.get("p_holm") is None else f"Holm p={claim['p_holm']:.2g}"]
            text = "\n".join(line for line in lines if line)
            ax.text(column, row, text, ha="center", va="center", fontsize=6,
                    color="white" if claim["held"] else "black")
    ax.set_xticks(range(len(CLAIM_NUMBERS)), [f"claim {n}" for n in CLAIM_NUMBERS])
    ax.set_yticks(range(len(labels)), labels, fontsize=7.5)
    ax.xaxis.tick_top()
    ax.set_title("Cart Pole claims under each reading (✓ held, ✗ not; effect [95% CI] per demonstration; "
                 "Holm-adjusted p within the claim)", fontsize=9, pad=24)
    return figure


def _effect_text(number: int, effect: float) -> str:
    if effect is None or math.isnan(effect):
        return "–"
    if math.isinf(effect):
        return "∞" if number == 4 else "∞×"
    return f"{effect:+.1%}" if number in (1, 2, 6) else (f"{effect:.0f}" if number == 4 else f"{effect:.0f}×")


def _interval_text(number: int, interval) -> str:
    """``[low, high]`` in the effect's own form (a percentage, a length or a ratio); "" without one."""
    if not interval:
        return ""
    low, high = (_effect_text(number, bound) for bound in interval)
    return f"[{low}, {high}]"


def claims_table(verdicts: dict) -> str:
    """The claims × readings table of summary.md: held or not, effect [95% CI], raw and Holm p per cell."""
    lines = ["| reading | held | " + " | ".join(f"claim {n}" for n in CLAIM_NUMBERS) + " |",
             "|---|---|" + "---|" * len(CLAIM_NUMBERS)]
    for reading, claims in verdicts.items():
        cells = []
        for claim in claims:
            record = claim_record(claim)
            cells.append(("**yes**" if claim.held else "no") + f" {_effect_text(claim.number, record['effect'])} "
                         + _interval_text(claim.number, record["ci95"])
                         + ("" if record["p"] is None else f" (p = {record['p']:.2g}, Holm {record['p_holm']:.2g})"))
        lines.append(f"| {reading.label} | {n_held(claims)}/6 | " + " | ".join(cells) + " |")
    return "\n".join(lines)


DOCS_BLOCK = ("<!-- sensitivity table: written by rlfd_teach.reproduce.sensitivity.docs_block from the shipped "
              "digest -->", "<!-- end of the sensitivity table -->")


def docs_block(meta: dict) -> str:
    """docs/reproduction.md's summary of a sweep: its scale, then per reading the claims held and claim 1's test.

    ``meta`` is the shipped digest's ``"meta"`` (the summary of :func:`sensitivity`); the readings under
    which the most claims hold are in bold.  A test compares the docs with this, so the table there
    is always the shipped run's.
    """
    readings, scale = meta["readings"], Scale(**meta["scale"])
    most = max(reading["claims held"] for reading in readings)
    lines = [DOCS_BLOCK[0],
             f"Scale: {scale.n_trials} trials ({scale.demos_used} demonstrations) × "
             f"{scale.n_episodes} episodes per point, seed {scale.seed}; {len(readings)} readings.", "",
             "| reading | held | claim 1: shaping's gain over RL [95% CI], per demonstration | p | Holm p "
             "(claim 1 across readings) | which hold |", "|---|---|---|---|---|---|"]
    for reading in readings:
        gain = reading["claims"]["1"]
        held = [number for number, claim in reading["claims"].items() if claim["held"]]
        label = f"**{reading['label']}**" if reading["claims held"] == most else reading["label"]
        lines.append(f"| {label} | {reading['claims held']} | {gain['effect']:+.0%} "
                     f"[{gain['ci95'][0]:+.0%}, {gain['ci95'][1]:+.0%}] | {gain['p']:.2g} | {gain['p_holm']:.2g} | "
                     f"{', '.join(held) or 'none'} |")
    lines += ["", "Promising by the fixed rule, as the shipped run chose them (stage 2 combines them): "
              + (", ".join(meta["promising"]) or "none") + ". All six claims hold under: "
              + (", ".join(meta["smallest readings where all claims hold"]) or "no reading") + ".",
              DOCS_BLOCK[1]]
    return "\n".join(lines)


def readings_summary(verdicts: dict) -> list[dict]:
    """The summary's (and the digest's) ``"readings"``: per reading its label, changes and claims' records."""
    return [{"label": reading.label, "changes": reading.changes(), "claims held": n_held(claims),
             "claims": {str(c.number): claim_record(c) for c in claims}} for reading, claims in verdicts.items()]


def shipped_results(data: dict) -> dict:
    """A shipped digest's per-trial numbers as Results by reading, for :func:`judge` (curves: each trial's average).

    The readings are those of the digest's ``meta["readings"]``, rebuilt from their changes.
    """
    from ..experiments.results import Results

    def results(average, final):
        return Results(curves=np.asarray(average, dtype=float)[:, np.newaxis], final=np.asarray(final, dtype=float))

    out = {}
    for entry in data["meta"]["readings"]:
        reading, label = dataclasses.replace(DEFAULT, **entry["changes"]), entry["label"]
        out[reading] = {"RL": results(data[f"{label}/RL/average"], data[f"{label}/RL/final"]),
                        **{arm: [results(a, f) for a, f in zip(data[f"{label}/{arm}/average"],
                                                               data[f"{label}/{arm}/final"])]
                           for arm in (SHAPING, HAT, LFD)}}
    return out


def reanalyse(data: dict) -> dict:
    """Every reading of a shipped digest judged again from its arrays: ``{reading: [claims 1-6, decided]}``."""
    return decide_readings({reading: judge(reading, r) for reading, r in shipped_results(data).items()})


def shipped_arrays(results: dict, with_curves: list[Reading]) -> dict:
    """What the course needs: every arm's per-trial average and final by length.

    Figure 1's curves are kept for the readings ``with_curves``.

    Shipping every arm's mean curve would be megabytes; the notebooks draw the heat map and the
    learning curves of the default and of the smallest reading(s) under which all claims hold.
    """
    arrays = {"lengths": np.array(LENGTHS)}
    at_128 = LENGTHS.index(FIGURE1_LENGTH)
    for reading, r in results.items():
        arrays[f"{reading.label}/RL/average"] = r["RL"].curves.mean(axis=1)
        arrays[f"{reading.label}/RL/final"] = r["RL"].final
        if reading in with_curves:
            arrays[f"{reading.label}/RL/curves"] = r["RL"].curves
        for label in (SHAPING, HAT, LFD):
            arrays[f"{reading.label}/{label}/average"] = np.stack([x.curves.mean(axis=1) for x in r[label]])
            arrays[f"{reading.label}/{label}/final"] = np.stack([x.final for x in r[label]])
            if reading in with_curves:
                arrays[f"{reading.label}/{label}/curves"] = r[label][at_128].curves
    return arrays


def sensitivity(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """``rlfd-teach reproduce cartpole-sensitivity``: both stages, the table, the heat map and every curve."""
    backend = current_backend() or JoblibBackend(scale.n_jobs)
    with TrialBar(0, "cartpole-sensitivity", progress) as bar:
        sweep = Sweep(scale, backend, bar)
        results = sweep.run(single_readings())
        verdicts = decide_readings({reading: judge(reading, r) for reading, r in results.items()})
        chosen = promising(verdicts)  # by stage 1's verdicts (its families: each claim across stage 1)
        stage2 = [reading for reading in combinations(verdicts) if reading not in results]
        results.update(sweep.run(stage2))
    verdicts.update({reading: judge(reading, results[reading]) for reading in stage2})
    decide_readings(verdicts)

    smallest = smallest_readings(verdicts)
    summary = {
        "figure": "cartpole-sensitivity", "scale": scale.__dict__, "lengths": list(LENGTHS),
        "questions": {name: list(choices) for name, choices in QUESTIONS.items()},
        "readings": readings_summary(verdicts),
        "promising": [reading.label for reading in chosen],
        "smallest readings where all claims hold": [reading.label for reading in smallest],
    }
    preamble = (scale_note(scale) + "\n\n" + all_held_answer(smallest) + "\n\nPromising single changes (stage 2 "
                "combines them): " + (", ".join(r.label for r in chosen) or "none") + ".\n\n" + claims_table(verdicts))
    write_study(out, "sensitivity", results, verdicts, summary, "Cart Pole: under which reading do the paper's claims "
                "hold?", preamble, with_curves=[DEFAULT, *smallest])
    return summary


def all_held_answer(smallest: list[Reading], where: str = "in the grid") -> str:
    """The study's answer in one sentence: the fewest changes under which all six claims hold, or that none does."""
    return ("All six claims hold under: " + "; ".join(f"**{r.label}**" for r in smallest) + "."
            if smallest else f"**No reading {where} makes all six claims hold.**")


def write_study(out: Path, name: str, results: dict, verdicts: dict, summary: dict, title: str, preamble: str,
                with_curves: list[Reading]) -> None:
    """A study of readings on disk: the heat map, every trial's curves and rows, summary.md and the digest.

    ``results`` and ``verdicts`` by reading as :meth:`Sweep.run` and :func:`decide_readings` give them;
    the shipped digest keeps Figure 1's curves of the readings ``with_curves``.
    """
    arrays, trial_rows = {"lengths": np.array(LENGTHS)}, []
    for reading, r in results.items():
        arrays[f"{reading.label}/RL/curves"] = r["RL"].curves
        arrays[f"{reading.label}/RL/final"] = r["RL"].final
        trial_rows += [[reading.label, *row] for row in summary_rows("RL", 0, r["RL"])]
        for label in (SHAPING, HAT, LFD):
            for kind in ("curves", "final", "final_explore"):
                arrays[f"{reading.label}/{label}/{kind}"] = np.stack([getattr(x, kind) for x in r[label]])
            for length, x in zip(LENGTHS, r[label]):
                trial_rows += [[reading.label, *row] for row in summary_rows(label, length, x)]
    claims = {None: verdicts[DEFAULT],
              **{reading.label: verdicts[reading] for reading in verdicts if reading != DEFAULT}}
    write_reproduction(out, name, claims_heat_map(summary["readings"]), arrays, ["reading", *TRIAL_HEADER],
                       trial_rows, None, summary, claims, title, preamble,
                       shipped_arrays=shipped_arrays(results, with_curves),
                       reading_title="The same claims under the reading '{label}'",
                       reading_note="Each change is from the default reading (docs/reproduction.md); same criteria.")
