"""The MiniMario player: the Gymnasium env tick by tick, exact human demonstrations, saving, the widget's wiring."""

import doctest
import importlib

import gymnasium
import numpy as np
import pytest

from rlfd_teach.demonstrators.mario import replay_points
from rlfd_teach.demos import Demonstration
from rlfd_teach.domains.mario import engine, render
from rlfd_teach.domains.mario.domain import SPEC, MarioSpec
from rlfd_teach.domains.mario.env import ACTION_MEANINGS
from rlfd_teach.widgets.mario_player import (
    action_label,
    mario_player,
    player_demonstration,
    player_frame,
    player_new_episode,
    player_start,
    player_step,
    save_player_recording,
)

RIGHT, RIGHT_JUMP, NONE, LEFT = 8, 10, 4, 0


def play(actions, spec=SPEC):
    state = player_start(spec)
    for action in actions:
        state = player_step(state, action)
    return state


def gymnasium_episodes(actions, spec=SPEC):
    """The same actions through ``gym.make("rlfd_teach/MiniMario-v0")``: observations, episode starts, scores."""
    env = gymnasium.make("rlfd_teach/MiniMario-v0", level_seed=spec.level_seed, difficulty=spec.difficulty)
    observation, info = env.reset(seed=0)
    observations, starts, scores = [], [0], []
    for index, action in enumerate(actions):
        observations.append(observation)
        observation, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            scores.append(info["score"])
            observation, info = env.reset()
            if index + 1 < len(actions):
                starts.append(index + 1)
    env.close()
    return np.array(observations), starts, scores, info["score"]


def test_ticks_follow_the_gymnasium_env_across_episodes():
    rng = np.random.default_rng(3)
    # stand still until the time-out (a whole episode), then random play
    actions = [NONE] * SPEC.level().time_limit + rng.integers(0, 12, 300).tolist()
    state = play(actions)
    observations, starts, scores, score_now = gymnasium_episodes(actions)
    demo = player_demonstration(state)
    np.testing.assert_array_equal(demo.states, observations)
    assert demo.episode_starts.tolist() == starts and len(starts) >= 2
    assert demo.actions.tolist() == actions and len(demo) == state.n_steps == len(actions)
    assert state.points == score_now
    assert replay_points(demo, SPEC.level()).tolist() == [float(s) for s in scores] + (
        [float(score_now)] if state.episode_step else [])


def test_the_end_of_an_episode_is_reported_and_the_level_starts_again():
    state = play([NONE] * SPEC.level().time_limit)
    final_game, outcome, points = state.ended
    assert outcome == "timeout" and points == SPEC.level().time_limit * engine.TIME_POINTS
    assert state.episode == 1 and state.episode_step == 0 and state.points == 0
    np.testing.assert_array_equal(player_frame(state), render.draw_frame(state.level, final_game))
    moved = player_step(state, RIGHT)
    assert moved.ended is None and moved.episode_starts == (0, SPEC.level().time_limit)
    assert player_new_episode(moved).ended[1] == "you started a new episode"
    fresh = player_start()
    assert player_new_episode(fresh) is fresh  # nothing to end


def test_a_tick_never_changes_the_state_it_was_given():
    start = player_start()
    before = [array.copy() for array in start.game]
    player_step(start, RIGHT_JUMP)
    assert all(np.array_equal(a, b) for a, b in zip(start.game, before))


def test_the_demonstration_is_a_human_one_and_survives_saving(tmp_path):
    state = play([RIGHT] * 20 + [RIGHT_JUMP] * 6 + [LEFT] * 3)
    demo = player_demonstration(state)
    assert demo.metadata == {"n_actions": 12, "domain": "mario", "demonstrator": "human", "seed": None,
                             "random_move_prob": 0.0}
    path = save_player_recording(state, tmp_path / "me.npz")
    assert Demonstration.load(path) == demo
    with pytest.raises(ValueError, match="recording is empty"):
        player_demonstration(player_start())


def test_buttons_play_their_action_and_the_readouts_follow(tmp_path):
    player = mario_player(path=tmp_path / "mine.npz")
    classes = [button._dom_classes for button in player.action_buttons]
    assert classes == [(f"rlfd-mario-action-{a}",) for a in range(12)]
    assert [b.description for b in player.action_buttons[8:]] == ["▶", "▶ run", "▶ jump", "▶ jump run"]
    assert [button.tooltip for button in player.action_buttons] == list(ACTION_MEANINGS)
    player.action_buttons[RIGHT].click()
    player.ticks_per_press.value = 4
    player.action_buttons[RIGHT_JUMP].click()
    assert player.state.actions == (RIGHT,) + (RIGHT_JUMP,) * 4
    assert player.step_count.value == "steps recorded: 5"
    assert player.last_move.value == "last move received: right+jump (10)"
    assert "episode 1, tick 5" in player.status.value
    assert player.screen.outputs[0]["data"]["image/png"]  # the frame after the press
    player.save_button.click()
    assert player.save_status.value == f"saved 5 steps to {tmp_path / 'mine.npz'}"
    assert Demonstration.load(tmp_path / "mine.npz") == player.demonstration()
    player.start_over_button.click()
    assert player.state.n_steps == 0 and player.last_move.value == "last move received: none"
    player.save_button.click()
    assert player.save_status.value.startswith("not saved: the recording is empty")
    assert "rlfd-mario-player" in player.widget._dom_classes
    for css in ("rlfd-step-count", "rlfd-save-button", "rlfd-mario-screen", "rlfd-mario-ticks-per-press"):
        assert any(css in w._dom_classes for w in walk(player.widget)), css


def walk(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from walk(child)


def test_a_press_stops_at_the_end_of_the_episode():
    player = mario_player(MarioSpec(time_limit=6))
    player.press(NONE, ticks=8)
    assert player.state.n_steps == 6 and player.state.ended[1] == "timeout"
    assert "ended: timeout" in player.status.value


def test_action_labels_name_direction_jump_and_run():
    assert [action_label(a) for a in (0, 3, 4, 7, 11)] == ["◀", "◀ jump run", "·", "· jump run", "▶ jump run"]


def test_bad_input():
    with pytest.raises(ValueError, match="action must be"):
        player_step(player_start(), 12)
    with pytest.raises(TypeError, match="PlayerState"):
        player_step("state", 8)
    with pytest.raises(TypeError, match="MarioSpec"):
        player_start({"level_seed": 1})
    with pytest.raises(ValueError, match="ticks must be"):
        mario_player().press(8, ticks=0)


def test_docstring_examples():
    # the module by its import path: the package may re-export the function under the same name
    player_module = importlib.import_module("rlfd_teach.widgets.mario_player")
    assert doctest.testmod(player_module, optionflags=doctest.ELLIPSIS).failed == 0


def test_the_static_picture_is_the_game_as_it_starts(tmp_path):
    from rlfd_teach.widgets import controls, static_picture

    player = mario_player(path=tmp_path / "mine.npz")
    picture = static_picture(player)
    assert picture.data[16:24] == controls.figure_png(player.figure)[16:24]  # PNG IHDR: the figure's size
    assert picture.data == static_picture(mario_player(path=tmp_path / "other.npz")).data
