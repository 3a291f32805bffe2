"""The four MiniMario demonstrators: what each does, single runs, determinism per seed, replay, bad input."""

import numpy as np
import pytest

from rlfd_teach.demonstrators import mario as md
from rlfd_teach.demonstrators.mario import (
    GreedyTabularMario,
    HandCodedMario,
    SimulatedHuman,
    demonstrations,
    hazard_ahead,
    mean_points,
    play_run,
    replay_points,
    train_rl_demonstrator,
)
from rlfd_teach.demos import PAPER_RANDOM_MOVE_PROB, Demonstration
from rlfd_teach.domains.mario import abstraction, engine, levels
from rlfd_teach.domains.mario.domain import SPEC, MarioSpec
from rlfd_teach.domains.mario.env import ACTION_MEANINGS

LEVEL = SPEC.level()


def runs_of_equal_actions(actions) -> list[int]:
    change = np.flatnonzero(np.diff(actions)) + 1
    return np.diff(np.concatenate([[0], change, [len(actions)]])).tolist()


@pytest.mark.parametrize("demonstrator", [HandCodedMario(), SimulatedHuman()], ids=["hand-coded", "human"])
def test_a_demonstration_is_one_run_of_the_level_and_the_same_seed_gives_the_same_run(demonstrator):
    run = play_run(demonstrator, LEVEL, seed=4)
    demo = run.demonstration
    assert demo.n_episodes == 1 and run.outcome in ("win", "death", "timeout")
    assert len(demo) <= LEVEL.time_limit and demo.domain == "mario" and demo.n_dims == 6
    assert play_run(demonstrator, LEVEL, seed=4).demonstration == demo
    assert play_run(demonstrator, LEVEL, seed=5).demonstration != demo
    # the game is deterministic: replaying the actions gives the recorded states and the same points
    assert replay_points(demo, LEVEL).tolist() == [run.points]
    first = demo.states[0].astype(np.int64)
    assert first.tolist() == abstraction.abstract_features(engine.new_game(LEVEL), np.empty(6, np.int64)).tolist()


def test_the_hand_coded_agent_picks_right_right_jump_or_right_jump_run_uniformly():
    actions = np.concatenate([play_run(HandCodedMario(), LEVEL, seed=s).demonstration.actions for s in range(4)])
    assert set(actions.tolist()) == {8, 10, 11}
    assert [ACTION_MEANINGS[a] for a in (8, 10, 11)] == ["right", "right+jump", "right+jump+speed"]
    shares = np.bincount(actions, minlength=12)[[8, 10, 11]] / len(actions)
    assert np.all(np.abs(shares - 1 / 3) < 0.05), shares  # > 800 draws: 5 points is over 4 standard errors


def test_the_simulated_human_keeps_each_action_for_a_reaction_time_and_pauses_at_new_enemies():
    human = SimulatedHuman()
    runs = [play_run(human, LEVEL, seed=s) for s in range(6)]
    for run in runs:
        actions = run.demonstration.actions
        assert set(actions.tolist()) <= {4, 8, 9, 10, 11}  # it goes right, jumps, runs, or stops to look
        assert min(runs_of_equal_actions(actions)[:-1]) >= human.reaction_ticks[0]
    assert any(4 in run.demonstration.actions for run in runs)  # it pauses
    calm = SimulatedHuman(pause_prob=0.0)
    assert all(4 not in play_run(calm, LEVEL, seed=s).demonstration.actions for s in range(3))
    assert human.name == "simulated_human_mario" and human.random_move_prob == 0.0


def test_the_simulated_humans_intent_without_its_limits_is_competent():
    """Instant reactions, no pauses, always running: the intent alone clears the level nearly every time."""
    intent = SimulatedHuman(reaction_ticks=(1, 1), pause_prob=0.0, run_prob=1.0)
    outcomes = [play_run(intent, LEVEL, seed=s).outcome for s in range(10)]
    assert outcomes.count("win") >= 9, outcomes


HAZARDS = levels.level_from_text("""
.................
.M..P.......w....
#####...#########
""", start_mode="small")


def test_hazard_ahead_sees_walls_gaps_and_enemies_within_reach():
    game = engine.new_game(HAZARDS)  # Mario's front at x = 30; the pipe starts at x = 64
    assert not hazard_ahead(HAZARDS, game, ticks=0, margin=16)
    assert hazard_ahead(HAZARDS, game, ticks=0, margin=40)
    game.mario[engine.X] = 5 * engine.TILE  # past the pipe: the gap starts at x = 80, Mario's front at 92
    assert hazard_ahead(HAZARDS, game, ticks=0, margin=0)
    game.mario[engine.X] = 8 * engine.TILE + 2  # on the ground again, front at 142; the walker at x = 193
    assert not hazard_ahead(HAZARDS, game, ticks=25, margin=8)  # asleep, it stays 51 px away
    assert hazard_ahead(HAZARDS, game, ticks=25, margin=51)
    game.enemies[0, engine.E_STATUS] = engine.ACTIVE  # awake, it walks left at 2 px/tick: 50 px closer in 25 ticks
    assert hazard_ahead(HAZARDS, game, ticks=25, margin=8)
    assert not hazard_ahead(HAZARDS, game, ticks=20, margin=8)
    game.enemies[0, engine.E_STATUS] = engine.DEAD
    assert not hazard_ahead(HAZARDS, game, ticks=25, margin=8)


def test_the_greedy_tabular_demonstrator_acts_on_its_q_table():
    q = np.zeros((7072, 12))
    start = abstraction.abstract_index(engine.new_game(LEVEL))
    q[start, 11] = 1.0
    agent = GreedyTabularMario(q=q, random_move_prob=0.0)
    agent.reset(np.random.default_rng(0))
    assert agent.act(LEVEL, engine.new_game(LEVEL)) == 11
    undecided = GreedyTabularMario(q=np.zeros((7072, 12)))
    undecided.reset(np.random.default_rng(0))
    assert len({undecided.act(LEVEL, engine.new_game(LEVEL)) for _ in range(60)}) > 6  # ties broken at random


def test_rl_demonstrators_are_trained_deterministically_and_cached(tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    monkeypatch.setitem(md.RL_DEMONSTRATORS, "near_optimal", (300, 100, "near_optimal_rl_mario"))
    first = train_rl_demonstrator("near_optimal", seed=3)
    assert list(tmp_path.rglob("*.npz")), "the trained table is cached"
    again = train_rl_demonstrator("near_optimal", seed=3)
    np.testing.assert_array_equal(first.q, again.q)
    assert first.training == again.training and first.training["episodes"] in (100, 200, 300)
    assert first.random_move_prob == PAPER_RANDOM_MOVE_PROB and first.name == "near_optimal_rl_mario"
    other = train_rl_demonstrator("near_optimal", seed=4)
    assert not np.array_equal(first.q, other.q)
    suboptimal = train_rl_demonstrator("suboptimal", seed=3)
    assert suboptimal.training["episodes"] == 100 and suboptimal.name == "suboptimal_rl_mario"


def test_demonstrations_and_mean_points_are_seeded():
    runs = demonstrations(HandCodedMario(), LEVEL, 3, seed=1)
    assert len({len(run.demonstration) for run in runs} | {run.points for run in runs}) > 1  # distinct runs
    assert [run.points for run in runs] == [run.points for run in demonstrations(HandCodedMario(), LEVEL, 3, seed=1)]
    np.testing.assert_array_equal(mean_points(HandCodedMario(), LEVEL, 3, seed=1), [run.points for run in runs])


def test_replaying_on_another_level_is_refused():
    demo = play_run(HandCodedMario(), LEVEL, seed=0).demonstration
    with pytest.raises(ValueError, match="recorded on another level"):
        replay_points(demo, MarioSpec(level_seed=6).level())
    cartpole = Demonstration(states=np.zeros((2, 4)), actions=[0, 1], n_actions=2)
    with pytest.raises(ValueError, match="6 state variables and 12 actions"):
        replay_points(cartpole, LEVEL)


def test_bad_input():
    with pytest.raises(TypeError, match="MarioDemonstrator"):
        play_run(lambda level, game: 8, LEVEL, seed=0)
    with pytest.raises(TypeError, match="level must be a Level"):
        play_run(HandCodedMario(), SPEC, seed=0)
    with pytest.raises(ValueError, match="seed must be"):
        play_run(HandCodedMario(), LEVEL, seed=-1)
    with pytest.raises(ValueError, match="random_move_prob must be"):
        play_run(HandCodedMario(), LEVEL, seed=0, random_move_prob=2.0)
    with pytest.raises(ValueError, match=r"reaction_ticks\[0\]"):
        SimulatedHuman(reaction_ticks=(0, 3))
    with pytest.raises(ValueError, match=r"pause_ticks\[1\]"):
        SimulatedHuman(pause_ticks=(10, 5))
    with pytest.raises(ValueError, match="pause_prob"):
        SimulatedHuman(pause_prob=1.5)
    with pytest.raises(ValueError, match="kind must be one of"):
        train_rl_demonstrator("expert")
