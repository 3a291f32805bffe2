"""The paper-scale results shipped for the notebooks: a reduced rerun has the same format and seed."""

import json
from pathlib import Path

import numpy as np
import pytest

from rlfd_teach.reproduce import REPRODUCTIONS, reproduce
from rlfd_teach.reproduce.shipped import load, shipped_path

# The sensitivity study ships a different digest (its stage-2 readings depend on its stage-1 results, and it
# ran below the paper's scale): tests/test_sensitivity.py checks its shipped file.
SHIPPED = sorted(name for name in REPRODUCTIONS if shipped_path(name).exists() and name != "cartpole-sensitivity")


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
