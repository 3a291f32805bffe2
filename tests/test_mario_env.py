"""MiniMarioEnv: Gymnasium's checker, determinism, observations, info, rendering and bad input."""


import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from matplotlib.animation import FuncAnimation

import rlfd_teach  # noqa: F401  (registers the id)
from rlfd_teach.domains.mario import abstraction, engine, levels, render
from rlfd_teach.domains.mario.env import ACTION_MEANINGS, MiniMarioEnv

ENV_ID = "rlfd_teach/MiniMario-v0"


def rollout(env, seed, n_steps, actions_seed=0):
    """Observations, rewards, flags and infos of ``n_steps`` random actions (resetting at the end of episodes)."""
    actions = np.random.default_rng(actions_seed).integers(0, 12, n_steps)
    observation, info = env.reset(seed=seed)
    record = [(observation, info)]
    for action in actions:
        observation, reward, terminated, truncated, info = env.step(int(action))
        record.append((observation, reward, terminated, truncated, info))
        if terminated or truncated:
            record.append(env.reset())
    return record


def same(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return np.array_equal(a, b)


@pytest.mark.parametrize("kwargs", [
    dict(render_mode="rgb_array"),
    dict(observation="grid", render_mode="rgb_array"),
    dict(level_seed=None),
    dict(level_seed=None, observation="grid"),
])
def test_passes_gymnasiums_env_checker(kwargs):
    check_env(gym.make(ENV_ID, **kwargs).unwrapped, skip_render_check=False)


def test_spaces_and_action_names():
    env = gym.make(ENV_ID)
    assert env.action_space == gym.spaces.Discrete(12)
    assert env.observation_space.nvec.tolist() == [2, 2, 2, 2, 22, 22]
    assert env.observation_space.start.tolist() == [0, 0, 0, 0, -10, -10]
    assert ACTION_MEANINGS[0] == "left" and ACTION_MEANINGS[7] == "none+jump+speed"
    assert ACTION_MEANINGS[11] == "right+jump+speed" and len(set(ACTION_MEANINGS)) == 12


def test_same_seed_same_level_and_same_episode():
    one, two = gym.make(ENV_ID, difficulty=2), gym.make(ENV_ID, difficulty=2)
    assert same(rollout(one, 5, 900), rollout(two, 5, 900))
    fresh_levels = [gym.make(ENV_ID, level_seed=None) for _ in range(2)]
    a, b = (rollout(env, 11, 300) for env in fresh_levels)
    assert same(a, b) and np.array_equal(fresh_levels[0].unwrapped.level.tiles, fresh_levels[1].unwrapped.level.tiles)
    fresh_levels[1].reset(seed=12)
    assert not np.array_equal(fresh_levels[0].unwrapped.level.tiles, fresh_levels[1].unwrapped.level.tiles)


def test_a_fixed_level_seed_keeps_the_level_across_resets():
    env = gym.make(ENV_ID, level_seed=4)
    env.reset(seed=1)
    tiles = env.unwrapped.level.tiles
    env.reset(seed=2)
    assert env.unwrapped.level.tiles is tiles
    assert np.array_equal(tiles, levels.make_level(4, 1).tiles)


def test_observations_are_the_engines_abstraction_and_info_keeps_score():
    env = gym.make(ENV_ID, difficulty=3, start_mode="fire")
    observation, info = env.reset(seed=0)
    score = 0.0
    for action in np.random.default_rng(1).integers(0, 12, 400):
        state = env.unwrapped.state
        assert observation in env.observation_space
        assert abstraction.observation_index(observation) == abstraction.abstract_index(state)
        observation, reward, terminated, truncated, info = env.step(int(action))
        score += reward
        assert info["score"] == score and info["tick"] == state.game[engine.TICK]
        if terminated or truncated:
            assert info["outcome"] == ("timeout" if truncated else engine.outcome_name(state)) != "running"
            break
    else:
        assert info["outcome"] == "running"


def test_grid_observation_is_the_receptive_field_plus_mario():
    env = gym.make(ENV_ID, observation="grid", start_mode="fire")
    observation, _ = env.reset(seed=0)
    assert observation in env.observation_space
    state = env.unwrapped.state
    expected = abstraction.receptive_field(state, np.empty((21, 21), np.int8))
    assert np.array_equal(observation["receptive_field"], expected)
    assert observation["mario"].tolist() == [engine.FIRE, 1, 1, 1, 1]


def test_a_hand_drawn_level_can_be_played():
    level = levels.level_from_text("""
.......|..
.M.....|..
##########
""")
    env = gym.make(ENV_ID, level=level)
    env.reset(seed=0)
    for _ in range(40):
        *_, terminated, truncated, info = env.step(8)
        if terminated:
            break
    assert info["outcome"] == "win" and info["score"] > engine.WIN_POINTS


@pytest.mark.parametrize("action, error", [(12, ValueError), (-1, ValueError), (1.5, TypeError), ("jump", TypeError),
                                           (True, TypeError)])
def test_bad_actions_get_a_clear_error(action, error):
    env = gym.make(ENV_ID).unwrapped
    env.reset(seed=0)
    with pytest.raises(error, match="action"):
        env.step(action)


def test_numpy_integer_actions_are_accepted():
    taken = []
    for actions in ([8, 8], [np.int64(8), np.array(8)]):
        env = gym.make(ENV_ID).unwrapped
        env.reset(seed=0)
        taken.append([env.step(action) for action in actions])
    assert same(taken[1], taken[0]), "a NumPy integer action must act as the same Python int"


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(difficulty=5), ValueError, "difficulty"),
    (dict(difficulty="easy"), TypeError, "difficulty"),
    (dict(level_seed="0"), TypeError, "level_seed must be an integer"),
    (dict(level_seed=2.0), TypeError, "level_seed must be an integer"),
    (dict(level_seed=-3), ValueError, "level_seed"),
    (dict(observation="pixels"), ValueError, "observation must be one of"),
    (dict(render_mode="human"), ValueError, "render_mode"),
    (dict(level="...M..."), TypeError, "level must be a Level"),
])
def test_bad_settings_get_a_clear_error(kwargs, error, match):
    with pytest.raises(error, match=match):
        MiniMarioEnv(**kwargs)


def test_stepping_out_of_order_is_refused():
    env = MiniMarioEnv(level=levels.level_from_text(".M.\n#.#\n"))
    with pytest.raises(RuntimeError, match="reset"):
        env.step(4)
    env.reset(seed=0)
    while not env.step(4)[2]:
        pass
    with pytest.raises(RuntimeError, match="episode is over \\(death\\)"):
        env.step(4)


def test_render_draws_the_screen_around_mario():
    level = levels.level_from_text("""
..................
..................
.....B?...........
..................
..................
.M....w......s...|
##################
""", start_mode="small")
    env = gym.make(ENV_ID, level=level, render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (240, 256, 3) and frame.dtype == np.uint8
    bottom = render.SCREEN_HEIGHT - level.tiles.shape[0] * engine.TILE  # a short level sits on the screen's bottom
    hat = np.array(render.PALETTE["r"])
    mario_box = frame[bottom + 5 * 16:bottom + 6 * 16, level.start_x - 2:level.start_x + 14]
    assert (mario_box == hat).all(axis=-1).any()
    ground = frame[bottom + 6 * 16:bottom + 7 * 16, :16 * 18]
    assert (ground == np.array(render.PALETTE["b"])).all(axis=-1).mean() > 0.5
    rows = slice(bottom + 2 * 16, bottom + 3 * 16)
    brick, question = frame[rows, 5 * 16:6 * 16], frame[rows, 6 * 16:7 * 16]
    assert (brick == np.array(render.PALETTE["o"])).all(axis=-1).mean() > 0.4
    assert (question == np.array(render.PALETTE["y"])).all(axis=-1).mean() > 0.4
    sky = frame[bottom + 16:bottom + 2 * 16, :16 * 16]
    assert (sky == np.array(render.SKY)).all()
    with pytest.warns(UserWarning, match="render_mode='rgb_array'"):
        assert gym.make(ENV_ID).unwrapped.render() is None  # no render_mode: a warning, no frame


def test_the_camera_follows_mario_and_stays_in_the_level():
    level = levels.make_level(0, 0)
    state = engine.new_game(level)
    assert render.camera_x(level, state) == 0
    state.mario[engine.X] = 40 * engine.TILE
    assert render.camera_x(level, state) == (40 - render.MARIO_SCREEN_COLUMN) * engine.TILE
    state.mario[engine.X] = 79 * engine.TILE
    assert render.camera_x(level, state) == 80 * engine.TILE - render.SCREEN_WIDTH
    assert render.draw_frame(level, state).shape == (240, 256, 3)


def test_frames_play_back_as_an_animation():
    env = gym.make(ENV_ID, render_mode="rgb_array")
    env.reset(seed=0)
    frames = [env.render()]
    for _ in range(3):
        env.step(11)
        frames.append(env.render())
    animation = render.animate(frames, fps=10)
    assert isinstance(animation, FuncAnimation)
    assert animation.to_jshtml().count("data:image/png;base64") == len(frames)
    assert render.animation_html(frames).data.count("data:image/png;base64") == len(frames)
    with pytest.raises(ValueError, match="frames is empty"):
        render.animate([])
