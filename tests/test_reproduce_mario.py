"""The MiniMario reproductions at reduced scale: every file, the summary's structure, byte-identical reruns,
a real human's demonstration in the place of the simulated one."""

import pytest
from reproduction_checks import run_twice_and_check

from rlfd_teach.demonstrators import mario as md
from rlfd_teach.reproduce.cartpole import Scale
from rlfd_teach.reproduce.mario import figure4
from rlfd_teach.widgets.mario_player import player_demonstration, player_start, player_step

FILES = {"mario-fig3": ["figure3.png", "figure3.svg", "curves.csv"], "mario-fig4": ["figure4.png", "figure4.svg"]}
CLAIMS = {"mario-fig3": [1, 2, 3, 4], "mario-fig4": [5, 6, 7, 8, 9, 10]}
TYPES = ["suboptimal RL", "hand-coded", "simulated human", "near-optimal RL"]


@pytest.fixture(autouse=True)
def small_world(tmp_path_factory, monkeypatch):
    """A fresh result cache, and a near-optimal demonstrator trained for 400 episodes instead of 20,000."""
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))
    monkeypatch.setitem(md.RL_DEMONSTRATORS, "near_optimal", (400, 200, "near_optimal_rl_mario"))
    monkeypatch.setattr("rlfd_teach.reproduce.mario.DEMONSTRATOR_RUNS", 12)


@pytest.mark.parametrize("name, trials, episodes", [("mario-fig3", 3, 12), ("mario-fig4", 2, 6)])
def test_reduced_reproduction_writes_every_file_and_reruns_byte_identically(name, trials, episodes, tmp_path):
    first, summary, markdown = run_twice_and_check(name, trials, episodes, tmp_path, FILES[name], CLAIMS[name])

    if name == "mario-fig3":
        demonstrator = summary["demonstrator"]
        assert len(demonstrator["outcomes"]) == trials  # single runs: one demonstration per trial here
        assert set(demonstrator["outcomes"]) <= {"win", "death", "timeout"}
        assert set(summary["methods"]) == {"RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"}
    else:
        assert summary["demonstrator_order"] == TYPES and set(summary["demonstrators"]) == set(TYPES)
        assert "simulated human" in markdown and "simulated human" in (first / "trials.csv").read_text()
        assert all(set(per_type) == set(TYPES) for per_type in summary["methods"].values())


def test_a_real_humans_demonstration_replaces_the_simulated_one(tmp_path):
    state = player_start()
    for action in [8] * 30 + [10] * 12 + [11] * 40:
        state = player_step(state, action)
    assert state.ended is None and state.episode == 0  # one unfinished episode: its points so far count
    human = player_demonstration(state)
    summary = figure4(tmp_path, Scale(n_trials=2, n_episodes=4, n_jobs=1), progress=False,
                      human_demonstrations=[human])
    assert summary["demonstrator_order"] == ["suboptimal RL", "hand-coded", "human", "near-optimal RL"]
    assert summary["demonstrators"]["human"]["points"]["mean"] == state.points
    assert "simulated human" not in (tmp_path / "summary.md").read_text()
    with pytest.raises(TypeError, match="human_demonstrations"):
        figure4(tmp_path, Scale(n_trials=2, n_episodes=4, n_jobs=1), progress=False, human_demonstrations=["me"])
