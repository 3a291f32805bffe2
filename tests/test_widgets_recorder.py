"""The Cart Pole demonstration recorder: Gymnasium's dynamics move by move, exact demonstrations, saving."""

import doctest

import gymnasium
import numpy as np
import pytest
from matplotlib.figure import Figure

import rlfd_teach.widgets.recorder as recorder_module
from rlfd_teach.demos import Demonstration
from rlfd_teach.domains.cartpole import HALF_POLE_LENGTH
from rlfd_teach.widgets import cartpole_drawing
from rlfd_teach.widgets.recorder import (
    demonstration_recorder,
    recorder_demonstration,
    recorder_figure,
    recorder_new_episode,
    recorder_start,
    recorder_step,
    reset_seed,
    save_recording,
    start_state,
    typed_moves,
)


def play(moves, seed=0, max_steps=500):
    state = recorder_start(seed, max_steps)
    for action in moves:
        state = recorder_step(state, action)
    return state


def gymnasium_episodes(moves, seed=0, max_steps=500):
    """Replay ``moves`` in Gymnasium's CartPole-v1: (state before each move, episode starts)."""
    env = gymnasium.make("CartPole-v1", sutton_barto_reward=True, max_episode_steps=max_steps)
    episode = 0
    env.reset(seed=reset_seed(seed, episode))
    states, starts = [], [0]
    for index, action in enumerate(moves):
        states.append(np.array(env.unwrapped.state, dtype=np.float64))
        _, _, terminated, truncated, _ = env.step(action)
        if (terminated or truncated) and index + 1 < len(moves):
            episode += 1
            env.reset(seed=reset_seed(seed, episode))
            starts.append(index + 1)
    env.close()
    return np.array(states), starts


def test_start_states_are_gymnasiums_reset_states():
    env = gymnasium.make("CartPole-v1")
    for seed, episode in [(0, 0), (0, 1), (7, 3)]:
        env.reset(seed=reset_seed(seed, episode))
        assert start_state(seed, episode) == tuple(np.asarray(env.unwrapped.state, dtype=np.float64).tolist())
    assert start_state(0, 0) != start_state(0, 1)
    env.close()


def test_moves_follow_gymnasium_bit_for_bit_across_episode_resets():
    rng = np.random.default_rng(1)
    moves = [1] * 12 + [0] * 15 + rng.integers(0, 2, 40).tolist()  # falls right, then left, then random
    state = play(moves)
    expected_states, expected_starts = gymnasium_episodes(moves)
    demo = recorder_demonstration(state)
    np.testing.assert_array_equal(demo.states, expected_states)
    assert demo.episode_starts.tolist() == expected_starts
    assert len(expected_starts) >= 3  # the moves did end episodes
    assert demo.actions.tolist() == moves


def test_the_demonstration_has_exactly_as_many_steps_as_moves():
    for n_moves in (1, 2, 13, 50):
        state = play([k % 2 for k in range(n_moves)])
        demo = recorder_demonstration(state)
        assert len(demo) == n_moves == state.n_steps
    assert demo.metadata == {"n_actions": 2, "domain": "cartpole", "demonstrator": "human", "seed": 0,
                             "random_move_prob": 0.0}


def test_an_episode_ends_at_the_step_cap_and_the_next_move_starts_a_new_one():
    state = play([0, 1] * 3, max_steps=4)  # alternating keeps the pole up for these few steps
    assert state.episode == 1 and state.episode_step == 2
    assert recorder_demonstration(state).episode_starts.tolist() == [0, 4]
    capped = play([0, 1, 0, 1], max_steps=4)
    assert capped.ended[1] == "the 4-step cap was reached"
    assert capped.cart == start_state(0, 1)


def test_a_fall_is_reported_and_the_cart_restarts():
    state = play([1] * 60)  # pushing right all the time drops the pole within a few dozen steps
    first_end = recorder_demonstration(state).episode_starts[1]
    fallen = play([1] * first_end)
    assert fallen.ended is not None and "pole fell" in fallen.ended[1]
    assert abs(fallen.ended[0][2]) > 12 * 2 * np.pi / 360
    assert fallen.cart == start_state(0, 1) and fallen.episode_step == 0
    assert recorder_step(fallen, 0).ended is None


def test_new_episode_ends_the_current_episode_only_if_it_has_moves():
    fresh = recorder_start()
    assert recorder_new_episode(fresh) is fresh
    state = recorder_new_episode(play([0, 1, 0]))
    assert state.episode == 1 and state.ended[1] == "you started a new episode"
    state = recorder_step(state, 1)
    assert recorder_demonstration(state).episode_starts.tolist() == [0, 3]


def test_saving_writes_a_file_that_loads_back_equal(tmp_path):
    state = play([1, 1, 0, 1, 0, 0, 1] * 5)
    path = save_recording(state, tmp_path / "mine.npz")
    assert path == tmp_path / "mine.npz"
    loaded = Demonstration.load(path)
    assert loaded == recorder_demonstration(state)
    assert len(loaded) == 35
    assert list(tmp_path.iterdir()) == [path]  # written atomically, nothing else left behind


def test_bad_input_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="recording is empty; make at least one move"):
        recorder_demonstration(recorder_start())
    with pytest.raises(ValueError, match=r"action must be an integer in \[0, 1\] \(got 2\); 0 pushes left"):
        recorder_step(recorder_start(), 2)
    with pytest.raises(TypeError, match="state must be a RecorderState"):
        recorder_step((0.0, 0.0, 0.0, 0.0), 1)


def test_typed_keys_become_moves_once_each():
    assert typed_moves("", "a") == (0,)
    assert typed_moves("a", "ad") == (1,)
    assert typed_moves("ad", "adDA") == (1, 0)  # either case
    assert typed_moves("ad", "a") == ()  # deleting makes no move
    assert typed_moves("ad", "ax d") == (1,)  # other keys are ignored; only the changed tail counts


def test_the_drawing_puts_the_pole_where_the_state_says():
    ax = Figure().subplots()
    pole = cartpole_drawing.draw_cartpole(ax, [1.0, 0.0, np.pi / 2, 0.0])
    xs, ys = pole.get_data()
    hinge = cartpole_drawing.PIVOT_HEIGHT
    np.testing.assert_allclose(xs, [1.0, 1.0 + 2 * HALF_POLE_LENGTH])  # θ = 90°: lying flat to the right
    np.testing.assert_allclose(ys, [hinge, hinge], atol=1e-12)
    upright = cartpole_drawing.draw_cartpole(ax, [-0.5, 0.0, 0.0, 0.0]).get_data()
    np.testing.assert_allclose(upright, [[-0.5, -0.5], [hinge, hinge + 2 * HALF_POLE_LENGTH]])


def test_the_figure_shows_the_fall_in_red_right_after_it():
    state = play([1] * 60)
    fallen = play([1] * recorder_demonstration(state).episode_starts[1])
    figure = recorder_figure(fallen)
    ax = figure.axes[0]
    assert ax.get_title().startswith("episode 1 ended: the pole fell")
    assert any(line.get_color() == "tab:red" and line.get_linewidth() == 6 for line in ax.get_lines())
    assert recorder_figure(recorder_step(fallen, 0)).axes[0].get_title() == "episode 2, step 1"


def test_the_widget_counts_button_presses_and_keys(tmp_path):
    recorder = demonstration_recorder(path=tmp_path / "demo.npz")
    assert recorder.step_count.value == "steps recorded: 0"
    recorder.right.click()
    recorder.left.click()
    recorder.keys.value = "d"
    recorder.keys.value = "dda"
    assert recorder.step_count.value == "steps recorded: 5"
    assert recorder.last_move.value == "last move received: left (0)"
    assert recorder.demonstration().actions.tolist() == [1, 0, 1, 1, 0]
    png_before = recorder.cart.outputs[0]["data"]["image/png"]
    recorder.right.click()
    assert recorder.cart.outputs[0]["data"]["image/png"] != png_before  # the drawing follows the moves
    recorder.new_episode_button.click()
    assert recorder.episode_count.value.startswith("episode 2: 0 steps in it; the last episode ended")
    recorder.save_button.click()
    assert recorder.save_status.value == f"saved 6 steps to {tmp_path / 'demo.npz'}"
    assert Demonstration.load(tmp_path / "demo.npz") == recorder.demonstration()
    recorder.potential_button.click()
    assert recorder.potential_figure is not None and len(recorder.potential.outputs) == 1
    assert recorder.potential_function()([0.5] * 4, 1) > 0.0
    recorder.start_over_button.click()
    assert recorder.step_count.value == "steps recorded: 0" and recorder.state.episode == 0


def test_the_widget_reports_what_went_wrong_instead_of_raising(tmp_path):
    recorder = demonstration_recorder(path=tmp_path / "missing-folder" / "demo.npz")
    recorder.save_button.click()
    assert recorder.save_status.value.startswith("not saved: the recording is empty")
    recorder.right.click()
    recorder.save_button.click()
    assert recorder.save_status.value.startswith("not saved: ") and "missing-folder" in recorder.save_status.value
    fresh = demonstration_recorder()
    fresh.potential_button.click()
    assert fresh.save_status.value.startswith("make some moves first")


def test_the_widget_carries_the_css_classes_the_browser_tests_use():
    recorder = demonstration_recorder()
    expected = {
        "left": "rlfd-left-button", "right": "rlfd-right-button", "new_episode_button": "rlfd-new-episode-button",
        "start_over_button": "rlfd-start-over-button", "keys": "rlfd-keys-input", "step_count": "rlfd-step-count",
        "episode_count": "rlfd-episode-count", "last_move": "rlfd-last-move", "cart": "rlfd-cart-output",
        "path": "rlfd-path-input", "save_button": "rlfd-save-button", "save_status": "rlfd-save-status",
        "potential_button": "rlfd-potential-button", "potential": "rlfd-potential-output", "widget": "rlfd-recorder",
    }
    for attribute, css_class in expected.items():
        assert css_class in getattr(recorder, attribute)._dom_classes, attribute
    assert recorder.left.description == "◀ push left" and recorder.right.description == "push right ▶"


def test_docstring_examples():
    for module in (recorder_module, cartpole_drawing):
        result = doctest.testmod(module)
        assert result.failed == 0
    assert doctest.testmod(recorder_module).attempted > 0


def test_the_static_picture_shows_the_cart_and_after_a_recording_its_potential(tmp_path):
    from rlfd_teach.widgets import controls, static_picture

    recorder = demonstration_recorder(path=tmp_path / "demo.npz")
    first = static_picture(recorder)
    assert first.data == static_picture(demonstration_recorder(path=tmp_path / "other.npz")).data  # the start state
    size = (first.data[16:24], controls.figure_png(recorder.figure)[16:24])  # PNG IHDR: width and height
    assert size[0] == size[1], "one figure: the picture is that figure"
    recorder.move(1)
    recorder.show_potential()
    assert len(recorder.figures()) == 2 and static_picture(recorder).data != first.data
