"""Does J48's exact split point change any tree behind the shipped results?  (Run by hand.)

The shipped results (rlfd_teach/data/*.npz) come from ``rlfd-teach reproduce cartpole-fig1 |
cartpole-fig2 | cartpole-ablation | mario-fig3 | mario-fig4``.  Their RLfD (HAT) and LfD arms fit
``C45Classifier()`` on each demonstration's normalised states (``rlfd_teach.priors.build_prior``).
This script rebuilds every demonstration those reproductions use at paper scale (``Scale()``) and
fits the tree twice: with the split point C4.5 uses now (the largest training value <= the cut's
midpoint, J48's plain comparison) and with the rule it used before (<= midpoint + 1e-6).  It
compares the two trees' printouts (structure and printed thresholds) and every array of their flat
form (exact thresholds; together they fix every prediction); for a tree that changed it counts the
predictions that differ on the demonstrated states and on uniform random states.  It prints one
line per demonstration set and one per changed tree.

    .venv/bin/python tools/c45/split_point_on_shipped_demonstrations.py
"""

from __future__ import annotations

import sys
from unittest import mock

import numpy as np

from rlfd_teach.c45 import C45Classifier, splits
from rlfd_teach.c45.criteria import SMALL
from rlfd_teach.demos.mario_demonstrators import paper_demonstrators, train_rl_demonstrator
from rlfd_teach.domains.cartpole import normalise as cartpole_normalise
from rlfd_teach.domains.mario.params import MARIO
from rlfd_teach.domains.mario.params import PAPER as MARIO_PAPER
from rlfd_teach.domains.mario.params import normalise as mario_normalise
from rlfd_teach.experiments.runner import demonstration_digest
from rlfd_teach.reproduce.cartpole import FIGURE2_LENGTHS, Scale, cartpole_demonstrations
from rlfd_teach.reproduce.mario import _demonstrator_row


def previous_reported_threshold(split, space):
    """The rule before the fix: the largest training value <= midpoint + 1e-6 (a tolerance J48 does not have)."""
    if split.nominal:
        return split
    values = space.training_values[split.feature]
    largest_below = np.searchsorted(values, split.threshold + SMALL, side="left") - 1
    return splits.Split(split.feature, float(values[largest_below]), None, split.gain, split.gain_ratio)


def fit_both(states: np.ndarray, actions: np.ndarray):
    now = C45Classifier().fit(states, actions)
    with mock.patch.object(splits, "reported_threshold", previous_reported_threshold):
        before = C45Classifier().fit(states, actions)
    return now, before


def compare(now, before, states, probe) -> tuple[bool, str]:
    """(identical?, description): printouts, every flat-tree array, predictions on the states and on ``probe``."""
    flat_now, flat_before = now.flat_tree_, before.flat_tree_
    differing = [field for field in flat_now._fields
                 if not np.array_equal(getattr(flat_now, field), getattr(flat_before, field), equal_nan=True)]
    if now.export_text() == before.export_text() and not differing:
        return True, f"identical ({now.n_leaves_} leaves)"
    if differing == ["threshold"]:
        moved = np.flatnonzero(~np.isnan(flat_now.threshold) & (flat_now.threshold != flat_before.threshold))
        shift = np.abs(flat_now.threshold[moved] - flat_before.threshold[moved]).max()
        what = f"same structure, {len(moved)} of {int(np.sum(~np.isnan(flat_now.threshold)))} thresholds moved " \
               f"(by at most {shift:.3g})"
    else:
        what = f"structure differs ({now.n_leaves_} vs {before.n_leaves_} leaves; {', '.join(differing)})"
    on_states = int(np.sum(now.predict(states) != before.predict(states)))
    on_probe = int(np.sum(now.predict(probe[1]) != before.predict(probe[1])))
    return False, f"{what}; predictions differ on {on_states} of {len(states)} demonstrated states and on " \
                  f"{on_probe} of {len(probe[1])} {probe[0]}"


def demonstration_sets():
    """(label, normalise, probe, demonstrations) for every demonstration set of the five reproductions.

    The probe: Cart Pole's states are continuous, so 100,000 uniform normalised states; MiniMario's
    priors are tables over its 7072 abstract states, so exactly those (``MARIO.state_vectors()``).
    """
    scale = Scale()
    cartpole_probe = ("uniform random normalised states", np.random.default_rng(0).random((100_000, 4)))
    for length in FIGURE2_LENGTHS:  # Figure 2's lengths include Figure 1's (and the ablation's) 128
        yield f"cartpole length {length}", cartpole_normalise, cartpole_probe, cartpole_demonstrations(length, scale)
    mario_probe = ("MiniMario abstract states (the prior table's rows)", MARIO.state_vectors())
    figure3 = _demonstrator_row("suboptimal RL", train_rl_demonstrator("suboptimal", MARIO_PAPER, scale.seed), scale, 0)
    yield "mario-fig3 suboptimal RL", mario_normalise, mario_probe, figure3["demonstrations"]
    for index, (label, demonstrator) in enumerate(paper_demonstrators(MARIO_PAPER, scale.seed).items()):
        demos = _demonstrator_row(label, demonstrator, scale, index)["demonstrations"]
        yield f"mario-fig4 {label}", mario_normalise, mario_probe, demos


def main() -> int:
    changed, seen = [], set()
    for label, normalise, probe, demos in demonstration_sets():
        verdicts = []
        for demo in demos:
            digest = demonstration_digest(demo)
            states = np.asarray(normalise(demo.states), dtype=np.float64)
            same, why = compare(*fit_both(states, demo.actions), states, probe)
            verdicts.append(why)
            if not same:
                changed.append((label, digest, why))
            seen.add(digest)
        n_same = sum(v.startswith("identical") for v in verdicts)
        print(f"{label}: {n_same} of {len(demos)} trees identical", flush=True)
    print(f"\n{len(seen)} distinct demonstrations; {len(changed)} trees changed")
    for label, digest, why in changed:
        print(f"CHANGED {label}, demonstration {digest[:12]}: {why}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
