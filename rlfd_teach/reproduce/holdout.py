"""A confirmatory hold-out of the sensitivity study: the readings it selects, rerun on fresh seeds and demonstrations.

The sensitivity study (:mod:`rlfd_teach.reproduce.sensitivity`) tries 15 single changes and then
combines the *promising* ones, chosen by a rule fixed in advance from the very data it judges them on.
A reading picked because it looked good on those trials would look good on them by selection alone (the
winner's curse).  The hold-out answers the question on data the selection never saw:

1. the readings are the default, every promising single change and every stage-2 combination, chosen by
   the study's fixed rule (:func:`~rlfd_teach.reproduce.sensitivity.promising`,
   :func:`~rlfd_teach.reproduce.sensitivity.combinations`) from the *shipped* exploratory digest, judged per
   demonstration with Holm within each claim across stage 1 — as the study itself chooses;
2. each is rerun with a fresh root seed (:data:`HOLDOUT_SEED_OFFSET` above the study's): fresh trials, a
   freshly trained demonstrator and so fresh demonstrations;
3. every reading is judged by the same claims with the same criteria, Holm within each claim across the
   hold-out's readings.  The answer reported is the hold-out's; the exploratory verdicts stand beside it.

Readings that change the task rather than an unstated choice are flagged
(:func:`~rlfd_teach.reproduce.sensitivity.task_change`).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from ..experiments.backends import JoblibBackend, current_backend
from ..experiments.progress import TrialBar
from . import shipped
from .sensitivity import (
    DEFAULT,
    Reading,
    Sweep,
    all_held_answer,
    claims_table,
    combinations,
    decide_readings,
    judge,
    promising,
    readings_summary,
    shipped_results,
    smallest_readings,
    task_change,
    write_study,
)
from .summaries import Scale, scale_note

#: The hold-out's root seed is the exploratory study's plus this: no trial, demonstrator or demonstration is shared.
HOLDOUT_SEED_OFFSET = 1
#: The shipped digest whose selection the hold-out confirms.
EXPLORATORY = "cartpole-sensitivity"


def exploratory_selection(data: dict) -> tuple[list[Reading], list[Reading]]:
    """The promising single changes and the stage-2 combinations the study's rule selects from digest ``data``.

    Stage 1 (the default and every single change) is judged again from the digest's per-trial numbers,
    per demonstration, with Holm within each claim across stage 1, exactly as
    :func:`~rlfd_teach.reproduce.sensitivity.sensitivity` chooses before it runs stage 2.
    """
    results = {reading: r for reading, r in shipped_results(data).items() if len(reading.changes()) <= 1}
    verdicts = decide_readings({reading: judge(reading, r) for reading, r in results.items()})
    return promising(verdicts), combinations(verdicts)


def holdout_readings(data: dict) -> list[Reading]:
    """The default, then the promising single changes, then the combinations: what the hold-out reruns."""
    chosen, combined = exploratory_selection(data)
    return list(dict.fromkeys([DEFAULT, *chosen, *combined]))


def holdout_scale(scale: Scale, exploratory_seed: int) -> Scale:
    """``scale`` with the fresh root seed; refuses a seed the exploratory study used."""
    fresh = dataclasses.replace(scale, seed=scale.seed + HOLDOUT_SEED_OFFSET)
    if fresh.seed == exploratory_seed:
        raise ValueError(f"seed={scale.seed}: the hold-out would reuse the exploratory study's seed "
                         f"{exploratory_seed}; pass another --seed")
    return fresh


def confirmation(exploratory: dict, holdout: dict) -> list[dict]:
    """Per reading, the claims held in the study and in the hold-out, and whether the selection is confirmed.

    A selected reading is *confirmed* when, in the hold-out, it still makes more claims hold than the
    hold-out's default — the first half of the rule that selected it (the second half, a larger effect
    on claim 1, is reported as the effect itself).  ``exploratory`` and ``holdout`` are
    :func:`readings_summary` lists.
    """
    before = {entry["label"]: entry for entry in exploratory}
    default = next(entry for entry in holdout if entry["label"] == DEFAULT.label)
    rows = []
    for entry in holdout:
        reading = dataclasses.replace(DEFAULT, **entry["changes"])
        seen = before.get(entry["label"])
        rows.append({"label": entry["label"], "task change": task_change(reading),
                     "held (study)": None if seen is None else [n for n, c in seen["claims"].items() if c["held"]],
                     "held (hold-out)": [n for n, c in entry["claims"].items() if c["held"]],
                     "claim 1 (study)": None if seen is None else seen["claims"]["1"],
                     "claim 1 (hold-out)": entry["claims"]["1"],
                     "confirmed": None if reading == DEFAULT else entry["claims held"] > default["claims held"]})
    return rows


def holdout(out: Path, scale: Scale = Scale(), progress: bool = True) -> dict:
    """``rlfd-teach reproduce cartpole-holdout``: the selected readings on fresh seeds, judged as the study judges."""
    data = shipped.load(EXPLORATORY)
    study_scale = Scale(**data["meta"]["scale"])
    fresh = holdout_scale(scale, study_scale.seed)
    readings = holdout_readings(data)
    backend = current_backend() or JoblibBackend(fresh.n_jobs)
    with TrialBar(0, "cartpole-holdout", progress) as bar:
        results = Sweep(fresh, backend, bar).run(readings)
    verdicts = decide_readings({reading: judge(reading, r) for reading, r in results.items()})
    smallest = smallest_readings(verdicts)
    summary = {
        "figure": "cartpole-holdout", "scale": fresh.__dict__, "exploratory seed": study_scale.seed,
        "readings": readings_summary(verdicts),
        "confirmation": confirmation(data["meta"]["readings"], readings_summary(verdicts)),
        "smallest readings where all claims hold": [reading.label for reading in smallest],
    }
    confirmed = [row["label"] for row in summary["confirmation"] if row["confirmed"]]
    preamble = (scale_note(fresh) + f"\n\nA hold-out: the readings the sensitivity study (seed {study_scale.seed}) "
                "selected, rerun on fresh seeds and demonstrations, Holm within each claim across these "
                f"{len(readings)} readings.\n\n" + all_held_answer(smallest, "of the hold-out")
                + "\n\nConfirmed (more claims hold than under the hold-out's default): "
                + (", ".join(confirmed) or "none") + ".\n\n" + claims_table(verdicts))
    write_study(out, "holdout", results, verdicts, summary, "Cart Pole: the sensitivity study's selection, held out",
                preamble, with_curves=[DEFAULT, *smallest])
    return summary


DOCS_BLOCK = ("<!-- hold-out table: written by rlfd_teach.reproduce.holdout.docs_block from the shipped digest -->",
              "<!-- end of the hold-out table -->")


def _gain(claim: dict | None) -> str:
    if claim is None:
        return "–"
    low, high = claim["ci95"]
    return f"{claim['effect']:+.0%} [{low:+.0%}, {high:+.0%}]"


def docs_block(meta: dict) -> str:
    """docs/reproduction.md's hold-out table from the shipped digest's ``"meta"``: study beside hold-out, per reading.

    Per reading: what it changes in the task (if anything), the claims held in the study and in the
    hold-out, claim 1's effect [95% CI per demonstration] in each, and whether the selection is confirmed.
    """
    scale = Scale(**meta["scale"])
    lines = [DOCS_BLOCK[0],
             f"Hold-out: seed {scale.seed} (the study's: {meta['exploratory seed']}), {scale.n_trials} trials "
             f"({scale.demos_used} fresh demonstrations) × {scale.n_episodes} episodes per point; "
             f"{len(meta['readings'])} readings, Holm within each claim across them.", "",
             "| reading | changes the task? | claims held: study → hold-out | claim 1, shaping's gain over RL: "
             "study → hold-out | confirmed |", "|---|---|---|---|---|"]
    for row in meta["confirmation"]:
        study_held = "–" if row["held (study)"] is None else ", ".join(row["held (study)"]) or "none"
        confirmed = {None: "(reference)", True: "**yes**", False: "no"}[row["confirmed"]]
        lines.append(f"| {row['label']} | {row['task change'] or 'no'} | {study_held} → "
                     f"{', '.join(row['held (hold-out)']) or 'none'} | {_gain(row['claim 1 (study)'])} → "
                     f"{_gain(row['claim 1 (hold-out)'])} | {confirmed} |")
    smallest = meta["smallest readings where all claims hold"]
    lines += ["", "In the hold-out, all six claims hold under: " + (", ".join(smallest) or "no reading") + ".",
              DOCS_BLOCK[1]]
    return "\n".join(lines)


__all__ = ["DOCS_BLOCK", "EXPLORATORY", "HOLDOUT_SEED_OFFSET", "confirmation", "docs_block", "exploratory_selection",
           "holdout", "holdout_readings", "holdout_scale"]
