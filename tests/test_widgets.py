"""The σ/length explorer and the learning-curve dashboard: exact slider values, Φᴰ images, cached curves."""

import base64
import doctest

import numpy as np
import pytest

import rlfd_teach.widgets as widgets
from rlfd_teach.demos import PAPER_RANDOM_MOVE_PROB, Demonstration
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.experiments import run_trials
from rlfd_teach.methods import PAPER_SIGMA, lfd, rl, rlfd_hat, rlfd_shaping
from rlfd_teach.widgets import controls, curves, dashboard, demonstrations, explorer, landscape

HAND_CODED = "hand-coded controller"


@pytest.fixture
def fresh_results(tmp_path, monkeypatch):
    """Trial results go to an empty cache folder, and the in-process memo starts empty."""
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    explorer._quick_results.cache_clear()
    yield
    explorer._quick_results.cache_clear()


def brute_force_potential(demo, sigma, states, action):
    """Φᴰ(s, a) = max over demonstrated (sᵈ, a) of exp(−‖s − sᵈ‖² / (2σ)), straight from section 3."""
    demonstrated = CARTPOLE.normalise(demo.states)[demo.actions == action]
    if len(demonstrated) == 0:
        return np.zeros(len(states))
    distances = ((states[:, None, :] - demonstrated[None, :, :]) ** 2).sum(axis=2)
    return np.exp(-distances / (2 * sigma)).max(axis=1)


# --- sliders: the kernel receives exactly the option ------------------------------------------------


def test_the_sigma_slider_offers_exactly_the_papers_sigma_and_starts_there():
    slider = controls.sigma_slider()
    values = [value for _, value in slider.options]
    assert 0.2 in values and PAPER_SIGMA["cartpole"] in values
    assert slider.value == PAPER_SIGMA["cartpole"] == 0.2 and type(slider.value) is float
    assert tuple(values) == controls.SIGMA_OPTIONS
    assert [label for label, _ in slider.options] == [repr(v) for v in values]  # the label is the exact float
    assert 0.5 in values  # Mario's σ
    assert "rlfd-sigma-slider" in slider._dom_classes and slider.description.startswith("σ")


def test_the_length_slider_is_the_powers_of_two_from_1_to_4096_starting_at_128():
    slider = controls.length_slider()
    values = [value for _, value in slider.options]
    assert values == [1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096]
    assert all(type(v) is int for v in values)
    assert slider.value == 128
    assert "rlfd-length-slider" in slider._dom_classes


def test_the_browser_sends_an_index_and_the_kernel_receives_the_exact_option(fresh_results):
    explorer_ = widgets.sigma_explorer(HAND_CODED, learning_curve=False)
    assert explorer_.sigma_value.value == "σ = 0.2" and explorer_.length_value.value == "length = 128"
    slider = controls.sigma_slider()
    for index, expected in enumerate(controls.SIGMA_OPTIONS):
        slider.index = index  # what a drag of the slider in JupyterLab syncs
        assert slider.value == expected and slider.label == repr(expected)  # shown label = value received
    for expected in (0.05, 1.0, 0.001):
        explorer_.sigma.index = controls.SIGMA_OPTIONS.index(expected)
        assert explorer_.sigma.value == expected
        assert explorer_.sigma_value.value == f"σ = {expected!r}" == f"σ = {explorer_.sigma.label}"
    explorer_.sigma.index = controls.SIGMA_OPTIONS.index(0.2)
    assert explorer_.sigma_value.value == "σ = 0.2"
    explorer_.length.index = 0
    assert explorer_.length_value.value == "length = 1"


# --- Φᴰ on the (θ, θ̇) slice ----------------------------------------------------------------------


def test_the_slice_equals_section_3s_formula_evaluated_by_brute_force():
    demo = demonstrations.demonstration(HAND_CODED, 64, seed=3)
    states = landscape.slice_states(21)
    assert np.all(states[:, :2] == 0.5)
    for sigma in (0.002, 0.2, 2.0):
        for action in (0, 1):
            image = widgets.potential_slice(demo, sigma, action, resolution=21)
            expected = brute_force_potential(demo, sigma, states, action).reshape(21, 21)
            np.testing.assert_allclose(image, expected, rtol=1e-12, atol=1e-300)


def test_rows_are_theta_dot_and_columns_theta():
    # θ = 0.105 rad and θ̇ = −1.75 rad/s normalise to 0.75 and 0.25 (bounds ±0.21, ±3.5)
    demo = Demonstration(states=[[0.0, 0.0, 0.105, -1.75]], actions=[1], n_actions=2)
    image = widgets.potential_slice(demo, 0.2, action=1, resolution=5)
    assert image[1, 3] == 1.0 and np.unravel_index(image.argmax(), image.shape) == (1, 3)
    assert np.all(widgets.potential_slice(demo, 0.2, action=0, resolution=5) == 0.0)  # "flat plains"


def test_the_explorer_figure_draws_both_actions_the_samples_and_a_colour_bar():
    demo = demonstrations.demonstration(HAND_CODED, 32, seed=0)
    figure = widgets.explorer_figure(demo, 0.2, resolution=11)
    panels, colour_bar = figure.axes[:2], figure.axes[2]
    normalised = CARTPOLE.normalise(demo.states)
    for action, ax in enumerate(panels):
        np.testing.assert_array_equal(ax.images[0].get_array(), widgets.potential_slice(demo, 0.2, action, 11))
        np.testing.assert_array_equal(ax.collections[0].get_offsets(), normalised[demo.actions == action][:, [2, 3]])
        assert ax.get_title().startswith(f"Φᴰ(s, a = {action}")
        assert "θ" in ax.get_xlabel() and "θ̇" in ax.get_ylabel()
    assert colour_bar.get_ylabel() == "Φᴰ(s, a)"
    assert "σ = 0.2" in figure._suptitle.get_text()


def test_changing_sigma_changes_the_figure_and_what_the_widget_shows(fresh_results):
    explorer_ = widgets.sigma_explorer(HAND_CODED, learning_curve=False)
    before = explorer_.landscape_figure.axes[0].images[0].get_array().copy()
    png_before = explorer_.landscape.outputs[0]["data"]["image/png"]
    explorer_.sigma.value = 0.02
    after = explorer_.landscape_figure.axes[0].images[0].get_array()
    assert not np.array_equal(before, after)
    assert after.sum() < before.sum()  # a narrower Gaussian: lower plains between the samples
    assert explorer_.landscape.outputs[0]["data"]["image/png"] != png_before
    assert "σ = 0.02" in explorer_.landscape.outputs[0]["data"]["text/plain"]
    explorer_.length.value = 4096
    assert len(explorer_.landscape_figure.axes[0].collections[0].get_offsets()) + len(
        explorer_.landscape_figure.axes[1].collections[0].get_offsets()) == 4096


def test_figures_reach_the_output_as_one_png():
    output = controls.figure_output("rlfd-test-output")
    figure = widgets.cartpole_figure([0.0, 0.0, 0.05, 0.0])
    controls.show_figure(output, figure, "a cart")
    controls.show_figure(output, figure, "a cart again")
    assert len(output.outputs) == 1  # replaced, not appended
    (shown,) = output.outputs
    assert base64.b64decode(shown["data"]["image/png"])[:8] == b"\x89PNG\r\n\x1a\n"
    assert shown["data"]["text/plain"] == "a cart again"


def test_the_landscape_of_the_longest_demonstration_is_drawn():
    # how fast it redraws is a speed target: it belongs in `rlfd-teach bench`, not in a timed unit test
    explorer_ = explorer.SigmaExplorer(HAND_CODED, learning_curve=False)
    explorer_.update_landscape(0.05, 4096)
    assert explorer_.landscape.outputs[0]["data"]["text/plain"] == (
        "Φᴰ landscape on (θ, θ̇), σ = 0.05, 4096 demonstrated steps")


# --- quick learning curves -------------------------------------------------------------------------


def test_quick_curves_are_rl_and_shaping_on_the_drawn_demonstration_and_are_cached(fresh_results):
    first = widgets.quick_learning_curves(0.2, 16, HAND_CODED, seed=0, n_trials=2, n_episodes=15)
    assert list(first) == ["RL", "RLfD (shaping)"]
    demo = demonstrations.demonstration(HAND_CODED, 16, seed=0)
    direct = run_trials(CARTPOLE, rlfd_shaping(0.2), 2, 15, seed=0, demonstrations=demo, progress=False, cache=False)
    np.testing.assert_array_equal(first["RLfD (shaping)"].curves, direct.curves)
    np.testing.assert_array_equal(first["RL"].curves, run_trials(CARTPOLE, rl(), 2, 15, seed=0, progress=False,
                                                                 cache=False).curves)
    again = widgets.quick_learning_curves(0.2, 16, HAND_CODED, seed=0, n_trials=2, n_episodes=15)
    assert again["RLfD (shaping)"] is first["RLfD (shaping)"]  # the memo: no trial runs again
    other_sigma = widgets.quick_learning_curves(0.5, 16, HAND_CODED, seed=0, n_trials=2, n_episodes=15)
    assert other_sigma["RL"] is first["RL"]  # RL depends on neither σ nor the demonstration
    assert other_sigma["RLfD (shaping)"] is not first["RLfD (shaping)"]


def test_the_explorer_reports_progress_and_shows_the_curves(fresh_results):
    explorer_ = widgets.sigma_explorer(HAND_CODED, n_trials=2, n_episodes=15)
    assert explorer_.status.value.startswith("learning curves ready (")
    assert [line.get_label() for line in explorer_.curves_figure.axes[0].get_lines()] == ["RL", "RLfD (shaping)"]
    assert len(explorer_.curves.outputs) == 1
    messages = []
    explorer_.status.observe(lambda change: messages.append(change["new"]), names="value")
    explorer_.sigma.value = 0.5
    assert messages[0].startswith("learning: 2 trials × 15 episodes of RL and RLfD (shaping), σ = 0.5")
    assert messages[-1].startswith("learning curves ready")


def test_the_explorer_carries_the_css_classes_and_displays_itself(monkeypatch):
    explorer_ = widgets.sigma_explorer(HAND_CODED, learning_curve=False)
    classes = {"sigma": "rlfd-sigma-slider", "length": "rlfd-length-slider", "sigma_value": "rlfd-sigma-value",
               "length_value": "rlfd-length-value", "landscape": "rlfd-landscape-output",
               "curves": "rlfd-curves-output", "status": "rlfd-status", "widget": "rlfd-sigma-explorer"}
    for attribute, css_class in classes.items():
        assert css_class in getattr(explorer_, attribute)._dom_classes, attribute
    shown = []
    monkeypatch.setattr(controls, "display", shown.append)
    explorer_._ipython_display_()
    assert shown == [explorer_.widget]


def test_demonstrations_are_recorded_with_the_papers_random_moves_and_kept():
    demo = demonstrations.demonstration(HAND_CODED, 100, seed=4)
    assert len(demo) == 100 and demo.random_move_prob == PAPER_RANDOM_MOVE_PROB and demo.seed == 4
    assert demonstrations.demonstration(HAND_CODED, 100, seed=4) is demo
    assert demonstrations.demonstration(HAND_CODED, 100, seed=5) != demo
    with pytest.raises(ValueError, match="demonstrator must be one of"):
        demonstrations.demonstration("expert", 10)


# --- learning-curve dashboard ----------------------------------------------------------------------


def test_trials_learn_from_up_to_ten_distinct_demonstrations_or_your_own():
    demos = dashboard.trial_demonstrations(HAND_CODED, 8, n_trials=3, seed=2)
    assert [d.seed for d in demos] == [2, 3, 4] and all(len(d) == 8 for d in demos)
    assert len(dashboard.trial_demonstrations(HAND_CODED, 8, n_trials=25)) == 10
    mine = demonstrations.demonstration("random moves", 5, seed=0)
    assert dashboard.trial_demonstrations("mine", 8, n_trials=25, recorded={"mine": mine}) == [mine]


def test_run_learning_curves_is_run_trials_for_each_method(fresh_results):
    progress = []
    results = widgets.run_learning_curves(["RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"], HAND_CODED, length=16,
                                          sigma=0.5, n_trials=2, n_episodes=12, seed=1, on_progress=progress.append)
    assert list(results) == ["RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"]
    assert progress[1] == "running RLfD (shaping): 2 trials × 12 episodes ..."
    demos = dashboard.trial_demonstrations(HAND_CODED, 16, 2, seed=1)
    for label, method in [("RL", rl()), ("RLfD (shaping)", rlfd_shaping(0.5)), ("RLfD (HAT)", rlfd_hat()),
                          ("LfD", lfd())]:
        direct = run_trials(CARTPOLE, method, 2, 12, seed=1, demonstrations=demos, progress=False, cache=False)
        np.testing.assert_array_equal(results[label].curves, direct.curves, err_msg=label)
        assert results[label].config["method"] == method


def test_bad_dashboard_input_is_refused_with_a_clear_message():
    with pytest.raises(ValueError, match="methods is empty; pick at least one of RL"):
        widgets.run_learning_curves([])
    with pytest.raises(ValueError, match="method must be one of .* \\(got 'SARSA'\\)"):
        widgets.run_learning_curves(["SARSA"])
    with pytest.raises(ValueError, match="is already a demonstrator"):
        widgets.learning_curve_dashboard(recorded={HAND_CODED: demonstrations.demonstration(HAND_CODED, 4)})
    not_cartpole = Demonstration(states=[[0.1, 0.2]], actions=[0], n_actions=2)
    with pytest.raises(ValueError, match="has 2 state variables and 2 actions; a Cart Pole demonstration has 4"):
        widgets.learning_curve_dashboard(recorded={"mine": not_cartpole})


def test_lfd_is_drawn_as_a_level_and_the_learners_as_curves_with_bands(fresh_results):
    results = widgets.run_learning_curves(["RL", "LfD"], HAND_CODED, 16, n_trials=3, n_episodes=12)
    ax = widgets.learning_curves_figure(results, "title").axes[0]
    rl_line, lfd_line = ax.get_lines()
    assert rl_line.get_label() == "RL" and len(rl_line.get_xdata()) == 12
    assert lfd_line.get_label() == "LfD" and lfd_line.get_linestyle() == "--"
    assert np.ptp(lfd_line.get_ydata()) == 0  # a level
    assert len(ax.collections) == 1 and len(ax.patches) == 1  # RL's CI band, LfD's CI span
    assert ax.get_title() == "title"


def test_the_dashboard_runs_what_its_controls_say(fresh_results):
    mine = demonstrations.demonstration("random moves", 20, seed=0)
    board = widgets.learning_curve_dashboard(recorded={"my recording": mine})
    assert board.selected_methods() == ["RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"]
    for label in ("RLfD (HAT)", "LfD"):
        board.method_boxes[label].value = False
    board.demonstrator.value = HAND_CODED
    board.length.value = 32
    board.sigma.value = 0.5
    board.trials.value = 2
    board.episodes.value = 100
    board.run_button.click()
    assert list(board.results) == ["RL", "RLfD (shaping)"]
    assert board.results["RLfD (shaping)"].curves.shape == (2, 100)
    assert board.results["RLfD (shaping)"].config["method"] == rlfd_shaping(0.5)
    assert board.settings.value == ("ran: RL, RLfD (shaping); hand-coded controller, length = 32; σ = 0.5; "
                                    "2 trials × 100 episodes")
    assert board.status.value.startswith("done in ") and len(board.curves.outputs) == 1
    board.demonstrator.value = "my recording"
    assert board.length.disabled
    for box in board.method_boxes.values():
        box.value = False
    assert board.run() == {} and board.status.value == "tick at least one method"


def test_the_dashboard_carries_the_css_classes():
    board = widgets.learning_curve_dashboard()
    classes = {"demonstrator": "rlfd-demonstrator-dropdown", "length": "rlfd-length-slider",
               "sigma": "rlfd-sigma-slider", "trials": "rlfd-trials-slider", "episodes": "rlfd-episodes-slider",
               "run_button": "rlfd-run-button", "status": "rlfd-status", "settings": "rlfd-run-settings",
               "curves": "rlfd-curves-output", "widget": "rlfd-dashboard"}
    for attribute, css_class in classes.items():
        assert css_class in getattr(board, attribute)._dom_classes, attribute
    assert [box._dom_classes for box in board.method_boxes.values()] == [
        ("rlfd-method-rl",), ("rlfd-method-rlfd-shaping",), ("rlfd-method-rlfd-hat",), ("rlfd-method-lfd",),
        ("rlfd-method-rlfd-shaping-look-ahead",)]


# --- look-ahead advice: the course's main finding, in both dashboards ---------------------------------


def test_the_dashboard_offers_look_ahead_advice_unticked_at_first(fresh_results):
    board = widgets.learning_curve_dashboard()
    assert not board.method_boxes["RLfD (shaping, look-ahead)"].value
    for label, box in board.method_boxes.items():
        box.value = label in ("RLfD (shaping)", "RLfD (shaping, look-ahead)")
    board.demonstrator.value, board.length.value, board.trials.value, board.episodes.value = HAND_CODED, 16, 2, 100
    results = board.run()
    assert results["RLfD (shaping, look-ahead)"].config["method"] == rlfd_shaping(0.2, look_ahead=True)
    assert results["RLfD (shaping)"].config["method"] == rlfd_shaping(0.2)
    assert [line.get_label() for line in board.figure.axes[0].get_lines()] == list(results)


def test_quick_curves_add_look_ahead_advice_when_asked(fresh_results):
    plain = widgets.quick_learning_curves(0.2, 16, HAND_CODED, seed=0, n_trials=2, n_episodes=15)
    advised = widgets.quick_learning_curves(0.2, 16, HAND_CODED, seed=0, n_trials=2, n_episodes=15, look_ahead=True)
    assert list(advised) == ["RL", "RLfD (shaping)", "RLfD (shaping, look-ahead)"]
    assert advised["RLfD (shaping)"] is plain["RLfD (shaping)"]
    demo = demonstrations.demonstration(HAND_CODED, 16, seed=0)
    direct = run_trials(CARTPOLE, rlfd_shaping(0.2, look_ahead=True), 2, 15, seed=0, demonstrations=demo,
                        progress=False, cache=False)
    np.testing.assert_array_equal(advised["RLfD (shaping, look-ahead)"].curves, direct.curves)


def test_the_explorers_look_ahead_box_redraws_the_curves_with_the_advice(fresh_results):
    explorer_ = widgets.sigma_explorer(HAND_CODED, n_trials=2, n_episodes=15)
    assert "rlfd-look-ahead-toggle" in explorer_.look_ahead._dom_classes and not explorer_.look_ahead.value
    explorer_.look_ahead.value = True
    assert [line.get_label() for line in explorer_.curves_figure.axes[0].get_lines()] == [
        "RL", "RLfD (shaping)", "RLfD (shaping, look-ahead)"]


# --- a still picture of each widget, for the stored notebook ---------------------------------------


def _png_size(image):
    data = image.data
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")  # IHDR: width, height


def test_the_static_picture_stacks_what_the_explorer_shows(fresh_results):
    explorer_ = widgets.sigma_explorer(HAND_CODED, n_trials=2, n_episodes=15)
    picture = widgets.static_picture(explorer_)
    landscape_png = controls.figure_png(explorer_.landscape_figure)
    curves_png = controls.figure_png(explorer_.curves_figure)
    widths, heights = zip(*(_png_size(type(picture)(data=png, format="png")) for png in (landscape_png, curves_png)))
    assert _png_size(picture) == (max(widths), sum(heights))
    assert widgets.static_picture(explorer_).data == picture.data  # the same state gives the same picture
    explorer_.sigma.value = 0.5
    assert widgets.static_picture(explorer_).data != picture.data


def test_the_static_picture_of_a_dashboard_before_its_first_run_is_refused():
    with pytest.raises(ValueError, match="shows no figure yet.*dashboard.run"):
        widgets.static_picture(widgets.learning_curve_dashboard())


def test_docstring_examples():
    for module in (controls, curves, dashboard, demonstrations, explorer, landscape, widgets):
        assert doctest.testmod(module).failed == 0, module.__name__
