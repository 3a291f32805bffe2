"""The learning-curve dashboard: pick methods and a demonstration, run, see the curves with 95% CI.

The paper's Figure 1 in miniature (section 5.1): RL, RLfD (shaping), RLfD (HAT) and
LfD on Cart Pole, learning from demonstrations of a chosen length by a chosen
demonstrator.  As in the paper, trial i learns from demonstration i mod k, with k =
min(n_trials, 10) distinct demonstrations of the same type (section 5: "10 distinct
demonstrations, each of which is used in 10 distinct trials"); a demonstration you
recorded yourself is used in every trial.  Results are cached on disk by
:func:`rlfd_teach.experiments.run_trials`, so running the same settings again is instant.

>>> dashboard = learning_curve_dashboard()  # press "run" to draw the curves
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping

import ipywidgets as widgets

from ..demos import Demonstration
from ..domains.cartpole import CARTPOLE
from ..experiments.results import Results
from ..experiments.runner import run_trials
from ..methods import PAPER_SIGMA, paper_methods
from ..validation import check_choice, check_int
from . import controls
from .curves import learning_curves_figure
from .demonstrations import DEFAULT_DEMONSTRATOR, DEMONSTRATORS, demonstration

#: The paper's four methods (section 5), by the labels of its figures, and the course's main finding: shaping
#: with look-ahead advice (acting on Q + Φᴰ, Wiewiora et al. 2003); σ only matters for shaping.
#: The labels, from the one catalogue of methods (:func:`rlfd_teach.methods.paper_methods`).
METHODS = tuple(paper_methods("cartpole", with_look_ahead=True))
#: The methods ticked when the dashboard opens: the paper's Figure 1.
PAPER_METHODS = ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD")
MAX_DISTINCT_DEMONSTRATIONS = 10
EPISODE_OPTIONS = (100, 200, 300, 500, 1000)
DEFAULT_TRIALS, DEFAULT_EPISODES = 5, 300


def method_css_class(label: str) -> str:
    """``"RLfD (HAT)"`` -> ``"rlfd-method-rlfd-hat"``."""
    slug = "".join(char if char.isalnum() else "-" for char in label.lower())
    return "rlfd-method-" + "-".join(part for part in slug.split("-") if part)


def check_recorded(recorded: Mapping[str, Demonstration] | None) -> dict[str, Demonstration]:
    """``recorded`` as a dict of Cart Pole demonstrations whose names do not hide a demonstrator."""
    recorded = dict(recorded or {})
    for name, demo in recorded.items():
        if name in DEMONSTRATORS:
            raise ValueError(f"recorded demonstration name {name!r} is already a demonstrator; pick another name")
        if not isinstance(demo, Demonstration):
            raise TypeError(f"recorded[{name!r}] must be a rlfd_teach.demos.Demonstration (got {type(demo).__name__})")
        if (demo.n_dims, demo.n_actions) != (CARTPOLE.state_dim, CARTPOLE.n_actions):
            raise ValueError(f"recorded[{name!r}] has {demo.n_dims} state variables and {demo.n_actions} actions; "
                             f"a Cart Pole demonstration has {CARTPOLE.state_dim} and {CARTPOLE.n_actions} "
                             "(record one with demonstration_recorder())")
    return recorded


def trial_demonstrations(demonstrator, length: int, n_trials: int, seed: int = 0,
                         recorded: Mapping[str, Demonstration] | None = None) -> list[Demonstration]:
    """The demonstrations the trials learn from.

    A named demonstrator of :data:`~rlfd_teach.widgets.demonstrations.DEMONSTRATORS`
    gives min(n_trials, 10) distinct demonstrations of ``length`` steps (seeds
    ``seed``, ``seed + 1``, ...); a key of ``recorded`` gives that one demonstration.
    """
    recorded = check_recorded(recorded)
    check_choice("demonstrator", demonstrator, [*DEMONSTRATORS, *recorded])
    if demonstrator in recorded:
        return [recorded[demonstrator]]
    n_distinct = min(check_int("n_trials", n_trials, 1), MAX_DISTINCT_DEMONSTRATIONS)
    return [demonstration(demonstrator, length, seed + k) for k in range(n_distinct)]


def run_learning_curves(methods, demonstrator=DEFAULT_DEMONSTRATOR, length: int = controls.DEFAULT_LENGTH,
                        sigma: float = PAPER_SIGMA["cartpole"], n_trials: int = DEFAULT_TRIALS,
                        n_episodes: int = DEFAULT_EPISODES, seed: int = 0,
                        recorded: Mapping[str, Demonstration] | None = None,
                        on_progress: Callable[[str], None] | None = None) -> dict[str, Results]:
    """Run ``n_trials`` trials of each method of ``methods`` on Cart Pole.

    Parameters
    ----------
    methods : sequence of str
        Keys of :data:`METHODS`.
    demonstrator : str
        A key of ``DEMONSTRATORS`` or of ``recorded``.
    length : int
        Demonstration length (ignored for a recorded demonstration).
    sigma : float > 0
        σ of Σ = σI for RLfD (shaping).
    n_trials, n_episodes : int >= 1
    seed : int >= 0
        Root seed of the trials and of the demonstrations.
    recorded : mapping of str to Demonstration, optional
        Your own demonstrations, by name.
    on_progress : callable, optional
        Called with a line of text before each method runs.

    Returns
    -------
    dict of str to Results
        In the order of ``methods``.
    """
    methods = list(methods)
    if not methods:
        raise ValueError("methods is empty; pick at least one of " + ", ".join(METHODS))
    for label in methods:
        check_choice("method", label, METHODS)
    demos = trial_demonstrations(demonstrator, length, n_trials, seed, recorded)
    results = {}
    for label in methods:
        if on_progress is not None:
            on_progress(f"running {label}: {n_trials} trials × {n_episodes} episodes ...")
        method = paper_methods("cartpole", sigma=sigma, with_look_ahead=True)[label]
        results[label] = run_trials(CARTPOLE, method, n_trials, n_episodes, seed=seed,
                                    demonstrations=demos, progress=False)
    return results


class LearningCurveDashboard(controls.Dashboard):
    """The learning-curve dashboard; build it with :func:`learning_curve_dashboard`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        CSS class ``rlfd-dashboard``.
    method_boxes : dict of str to ipywidgets.Checkbox
        One per method, CSS class from :func:`method_css_class` (``rlfd-method-rl``,
        ``rlfd-method-rlfd-shaping``, ``rlfd-method-rlfd-hat``, ``rlfd-method-lfd``,
        ``rlfd-method-rlfd-shaping-look-ahead``); the paper's four are ticked at the start.
    demonstrator : ipywidgets.Dropdown
        ``rlfd-demonstrator-dropdown``.
    length, sigma : ipywidgets.SelectionSlider
        ``rlfd-length-slider``, ``rlfd-sigma-slider``.
    trials : ipywidgets.IntSlider
        ``rlfd-trials-slider``.
    episodes : ipywidgets.SelectionSlider
        ``rlfd-episodes-slider``.
    run_button : ipywidgets.Button
        ``rlfd-run-button``.
    status, settings : ipywidgets.Label
        ``rlfd-status`` (progress), ``rlfd-run-settings`` (the settings the kernel ran with).
    curves : ipywidgets.Output
        ``rlfd-curves-output``.
    results : dict of str to Results
        The last run.
    """

    def __init__(self, recorded: Mapping[str, Demonstration] | None = None, seed: int = 0):
        self.recorded = check_recorded(recorded)
        self.seed = check_int("seed", seed, 0)
        self.method_boxes = {}
        for label in METHODS:
            box = widgets.Checkbox(value=label in PAPER_METHODS, description=label, indent=False,
                                   layout=widgets.Layout(width="auto"))
            box.add_class(method_css_class(label))
            self.method_boxes[label] = box
        self.demonstrator = widgets.Dropdown(options=[*DEMONSTRATORS, *self.recorded], value=DEFAULT_DEMONSTRATOR,
                                             description="demonstrator", style={"description_width": "initial"})
        self.demonstrator.add_class("rlfd-demonstrator-dropdown")
        self.length = controls.length_slider()
        self.sigma = controls.sigma_slider()
        self.trials = widgets.IntSlider(value=DEFAULT_TRIALS, min=2, max=30, description="trials",
                                        continuous_update=False)
        self.trials.add_class("rlfd-trials-slider")
        self.episodes = controls.selection_slider("episodes", EPISODE_OPTIONS, DEFAULT_EPISODES, "rlfd-episodes-slider")
        self.run_button = controls.button("run", "rlfd-run-button", "run the trials and draw the learning curves",
                                          button_style="primary")
        self.status = controls.label("rlfd-status", "press run")
        self.settings = controls.label("rlfd-run-settings")
        self.curves = controls.figure_output("rlfd-curves-output")
        self.results = {}
        self.figure = None
        self.widget = widgets.VBox([
            widgets.HBox(list(self.method_boxes.values())),
            self.demonstrator, self.length, self.sigma,
            widgets.HBox([self.trials, self.episodes]),
            widgets.HBox([self.run_button, self.status]),
            self.settings,
            self.curves,
        ])
        self.widget.add_class("rlfd-dashboard")
        self.demonstrator.observe(self.on_demonstrator, names="value")
        self.run_button.on_click(lambda _: self.run())

    def figures(self) -> list:
        """The learning-curve figure of the last run (None before the first)."""
        return [self.figure]

    def on_demonstrator(self, change=None) -> None:
        """A recorded demonstration has its own length: the length slider is off while it is chosen."""
        self.length.disabled = self.demonstrator.value in self.recorded

    def selected_methods(self) -> list[str]:
        """The labels of the ticked method boxes, in the order they are shown."""
        return [label for label, box in self.method_boxes.items() if box.value]

    def run(self) -> dict[str, Results]:
        """Run the trials with the current settings and draw them; returns the results."""
        methods = self.selected_methods()
        if not methods:
            self.status.value = "tick at least one method"
            return {}
        demonstrator, sigma = self.demonstrator.value, self.sigma.value
        length = len(self.recorded[demonstrator]) if demonstrator in self.recorded else self.length.value
        n_trials, n_episodes = self.trials.value, self.episodes.value
        self.settings.value = (f"ran: {', '.join(methods)}; {demonstrator}, length = {length}; "
                               f"σ = {controls.format_value(sigma)}; {n_trials} trials × {n_episodes} episodes")
        started = time.perf_counter()
        self.results = run_learning_curves(methods, demonstrator, length, sigma, n_trials, n_episodes, self.seed,
                                           self.recorded, on_progress=self.set_status)
        title = f"{n_trials} trials, 95% CI; {length}-step demonstration ({demonstrator})"
        self.figure = learning_curves_figure(self.results, title)
        controls.show_figure(self.curves, self.figure, f"learning curves: {title}")
        self.set_status(f"done in {time.perf_counter() - started:.1f} s")
        return self.results

    def set_status(self, text: str) -> None:
        """Show ``text`` in the status line (the progress of a run, then its duration)."""
        self.status.value = text


def learning_curve_dashboard(recorded: Mapping[str, Demonstration] | None = None,
                             seed: int = 0) -> LearningCurveDashboard:
    """The learning-curve dashboard, ready to display; press "run" to draw.

    Parameters
    ----------
    recorded : mapping of str to Demonstration, optional
        Your own demonstrations, offered in the demonstrator menu by name, e.g.
        ``{"my recording": recorder.demonstration()}``.
    seed : int, default 0
        Root seed of the trials and of the demonstrations.

    Returns
    -------
    LearningCurveDashboard

    Examples
    --------
    >>> dashboard = learning_curve_dashboard()
    >>> dashboard.selected_methods()
    ['RL', 'RLfD (shaping)', 'RLfD (HAT)', 'LfD']
    """
    return LearningCurveDashboard(recorded, seed)
