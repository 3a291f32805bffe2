"""The paper-scale results shipped for the notebooks: a reduced rerun has the same format and seed."""

import json
from pathlib import Path

import numpy as np
import pytest

from rlfd_teach.reproduce import REPRODUCTIONS, reproduce
from rlfd_teach.reproduce.shipped import load, shipped_path

# The sensitivity study and its hold-out ship a different digest (the study's stage-2 readings depend on its stage-1
# results; the hold-out's readings on the study's, and its seed is the study's + 1): tests/test_sensitivity.py and
# tests/test_holdout.py check their shipped files.
SHIPPED = sorted(name for name in REPRODUCTIONS if shipped_path(name).exists()
                 and name not in ("cartpole-sensitivity", "cartpole-holdout"))


def test_the_course_ships_the_cartpole_results():
    assert {"cartpole-fig1", "cartpole-ablation"} <= set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_a_reduced_rerun_matches_the_shipped_format_and_seed(name, tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path / "cache"))
    shipped = load(name)
    assert shipped["meta"]["figure"] == name and shipped["meta"]["scale"]["n_trials"] == 100
    reproduce(name, tmp_path / "out", n_trials=2, n_episodes=5, n_jobs=1, seed=shipped["meta"]["scale"]["seed"],
              progress=False)
    with np.load(Path(tmp_path / "out" / "package_data.npz")) as fresh:
        regenerated = {key: fresh[key] for key in fresh.files}
    meta = json.loads(str(regenerated.pop("meta")))
    assert meta["scale"]["seed"] == shipped["meta"]["scale"]["seed"]
    assert set(regenerated) == set(shipped) - {"meta"}
    for key, value in regenerated.items():
        assert value.dtype == shipped[key].dtype, key
        assert value.ndim == shipped[key].ndim, key
        if key.endswith(("mean_curve", "ci_low", "ci_high")) or key == "lengths":
            assert value.shape[:-1] == shipped[key].shape[:-1], key  # all but the episode axis


# Points of the shipped Cart Pole figures and how many of their first trials to rerun: the long demonstrations
# (where the k-d search and the C4.5 tree work hardest) and the 128-step one of Figure 1.  HAT's second trial at
# 4096 steps is the one a stale digest got wrong after the J48 split-point fix.
RERUN_POINTS = [
    ("cartpole-fig2", "RL", None, 1),
    ("cartpole-fig2", "RLfD (shaping)", 4096, 2),
    ("cartpole-fig2", "RLfD (shaping, look-ahead)", 2048, 1),
    ("cartpole-fig2", "RLfD (HAT)", 4096, 2),
    ("cartpole-fig2", "LfD", 4096, 2),
    ("cartpole-fig1", "RLfD (HAT)", 128, 2),
    ("cartpole-fig1", "RLfD (shaping)", 128, 1),
]


@pytest.mark.parametrize("name, label, length, n_trials", RERUN_POINTS)
def test_the_shipped_cartpole_figures_are_what_the_code_computes(name, label, length, n_trials):
    """The first trials of a shipped point, rerun at the paper's scale and seed without the cache, equal it exactly.

    Each trial's average and final performance are means of whole step counts, so equality is exact on any CPU
    whose trajectories are the same (make test runs the notebooks in a perturbed one: tests/numeric_perturbation.py).
    """
    from rlfd_teach.experiments import run_trials
    from rlfd_teach.reproduce.cartpole import FIGURE2_LENGTHS, cartpole_demonstrations, figure_methods
    from rlfd_teach.reproduce.summaries import Scale

    shipped = load(name)
    scale = Scale(**shipped["meta"]["scale"])
    method = figure_methods()[label]
    demonstrations = None if length is None else cartpole_demonstrations(length, scale)
    rerun = run_trials("cartpole", method, n_trials=n_trials, n_episodes=scale.n_episodes, seed=scale.seed,
                       demonstrations=demonstrations, cache=False, progress=False)
    point = () if name == "cartpole-fig1" or length is None else (FIGURE2_LENGTHS.index(length),)
    for kind, values in (("average", rerun.curves.mean(axis=1)), ("final", rerun.final)):
        expected = shipped[f"{label}/{kind}"][point][:n_trials]
        np.testing.assert_array_equal(values.astype(expected.dtype), expected, err_msg=f"{name} {label} {kind}")
