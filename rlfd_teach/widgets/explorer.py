"""The σ and demonstration-length explorer: how Σ = σI and the demonstration shape Φᴰ and learning.

Two sliders -- σ (a variance, section 3: Σ = σI) and the demonstration length
(1 ... 4096 steps, the x axis of the paper's Figure 2) -- drive two views:

- the Φᴰ landscape on the (θ, θ̇) slice for both actions, with the demonstrated states
  (:func:`~rlfd_teach.widgets.landscape.explorer_figure`), redrawn at once;
- a quick learning curve of RLfD (shaping, initialise and shape with Φᴰ) against RL,
  a few trials of a few hundred episodes, cached per (σ, length)
  (:func:`quick_learning_curves`); the "look-ahead advice" box adds the same shaping with
  the agent acting on Q + Φᴰ (Wiewiora et al.'s look-ahead advice), the course's main finding.

>>> explorer = sigma_explorer()  # doctest: +SKIP
"""

from __future__ import annotations

import time
from functools import lru_cache

import ipywidgets as widgets

from ..domains.cartpole import CARTPOLE
from ..experiments.results import Results
from ..experiments.runner import run_trials
from ..methods import LOOK_AHEAD, Method, rl, rlfd_shaping
from ..validation import check_choice, check_int
from . import controls
from .curves import learning_curves_figure
from .demonstrations import DEFAULT_DEMONSTRATOR, DEMONSTRATORS, demonstration
from .landscape import DEFAULT_RESOLUTION, explorer_figure

QUICK_TRIALS = 5
QUICK_EPISODES = 200


@lru_cache(maxsize=512)
def _quick_results(method: Method, demonstrator: str, length: int, seed: int, n_trials: int,
                   n_episodes: int) -> Results:
    demos = demonstration(demonstrator, length, seed) if method.uses_demonstration else None
    return run_trials(CARTPOLE, method, n_trials, n_episodes, seed=seed, demonstrations=demos, progress=False)


LOOK_AHEAD_LABEL = LOOK_AHEAD


def quick_learning_curves(sigma: float, length: int, demonstrator: str = DEFAULT_DEMONSTRATOR, seed: int = 0,
                          n_trials: int = QUICK_TRIALS, n_episodes: int = QUICK_EPISODES,
                          look_ahead: bool = False) -> dict[str, Results]:
    """RL and RLfD (shaping with Φᴰ, Σ = σI) on Cart Pole, a few short trials; cached per argument.

    Every RLfD trial learns from the one demonstration the explorer draws,
    ``demonstration(demonstrator, length, seed)``; the paper's other parameters are
    unchanged (section 5.1).  RL does not depend on σ or the length and is run once.

    Parameters
    ----------
    sigma : float > 0
        σ of Σ = σI, a variance.
    length : int >= 1
        Demonstration length in steps.
    demonstrator : str
        A key of :data:`~rlfd_teach.widgets.demonstrations.DEMONSTRATORS`.
    seed : int >= 0
        Seeds the demonstration and the trials.
    n_trials, n_episodes : int >= 1
    look_ahead : bool, default False
        Also run RLfD (shaping) acting on Q(s, a) + Φᴰ(s, a), look-ahead advice (Wiewiora et al. 2003):
        the form of shaping whose policy invariance holds for a state-action potential.

    Returns
    -------
    dict
        ``{"RL": Results, "RLfD (shaping)": Results}`` (and ``"RLfD (shaping, look-ahead)"``), ready for
        :func:`rlfd_teach.plots.plot_learning_curves`.
    """
    check_choice("demonstrator", demonstrator, DEMONSTRATORS)
    args = (demonstrator, check_int("length", length, 1), check_int("seed", seed, 0),
            check_int("n_trials", n_trials, 1), check_int("n_episodes", n_episodes, 1))
    curves = {"RL": _quick_results(rl(), *args), "RLfD (shaping)": _quick_results(rlfd_shaping(sigma), *args)}
    if look_ahead:
        curves[LOOK_AHEAD_LABEL] = _quick_results(rlfd_shaping(sigma, look_ahead=True), *args)
    return curves


class SigmaExplorer(controls.Dashboard):
    """The σ and demonstration-length explorer; build it with :func:`sigma_explorer`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        The whole explorer (CSS class ``rlfd-sigma-explorer``).
    sigma, length : ipywidgets.SelectionSlider
        ``rlfd-sigma-slider`` (options :data:`~rlfd_teach.widgets.controls.SIGMA_OPTIONS`),
        ``rlfd-length-slider`` (1, 2, 4, ..., 4096).
    sigma_value, length_value : ipywidgets.Label
        What the kernel last received: ``rlfd-sigma-value`` ("σ = 0.2"),
        ``rlfd-length-value`` ("length = 128").
    look_ahead : ipywidgets.Checkbox
        ``rlfd-look-ahead-toggle``: also draw RLfD (shaping) with look-ahead advice.
    landscape, curves : ipywidgets.Output
        ``rlfd-landscape-output`` and ``rlfd-curves-output``.
    status : ipywidgets.Label
        ``rlfd-status``: what the learning curves are doing.
    landscape_figure, curves_figure : matplotlib.figure.Figure
        The figures shown last.
    """

    def __init__(self, demonstrator: str = DEFAULT_DEMONSTRATOR, seed: int = 0, learning_curve: bool = True,
                 n_trials: int = QUICK_TRIALS, n_episodes: int = QUICK_EPISODES,
                 resolution: int = DEFAULT_RESOLUTION):
        self.demonstrator = check_choice("demonstrator", demonstrator, DEMONSTRATORS)
        self.seed = check_int("seed", seed, 0)
        self.learning_curve = bool(learning_curve)
        self.n_trials = check_int("n_trials", n_trials, 1)
        self.n_episodes = check_int("n_episodes", n_episodes, 1)
        self.resolution = check_int("resolution", resolution, 2)
        self.sigma = controls.sigma_slider()
        self.length = controls.length_slider()
        self.look_ahead = widgets.Checkbox(value=False, description="look-ahead advice (act on Q + Φᴰ)",
                                           indent=False, layout=widgets.Layout(width="auto"))
        self.look_ahead.add_class("rlfd-look-ahead-toggle")
        self.sigma_value = controls.label("rlfd-sigma-value")
        self.length_value = controls.label("rlfd-length-value")
        self.landscape = controls.figure_output("rlfd-landscape-output")
        self.curves = controls.figure_output("rlfd-curves-output")
        self.status = controls.label("rlfd-status")
        self.landscape_figure = self.curves_figure = None
        views = [self.landscape, self.look_ahead, self.status, self.curves] if self.learning_curve \
            else [self.landscape]
        self.widget = widgets.VBox([
            widgets.HBox([self.sigma, self.sigma_value]),
            widgets.HBox([self.length, self.length_value]),
            *views,
        ])
        self.widget.add_class("rlfd-sigma-explorer")
        self.sigma.observe(self.on_change, names="value")
        self.length.observe(self.on_change, names="value")
        self.look_ahead.observe(self.on_change, names="value")
        self.on_change()

    def figures(self) -> list:
        """The Φᴰ landscape, then the learning curves (None when the explorer draws none)."""
        return [self.landscape_figure, self.curves_figure]

    def on_change(self, change=None) -> None:
        """Slider moved: echo the values received, redraw Φᴰ, then the learning curves."""
        sigma, length = self.sigma.value, self.length.value
        self.sigma_value.value = f"σ = {controls.format_value(sigma)}"
        self.length_value.value = f"length = {length}"
        self.update_landscape(sigma, length)
        if self.learning_curve:
            self.update_curves(sigma, length)

    def update_landscape(self, sigma: float, length: int) -> None:
        """Draw Φᴰ of the ``length``-step demonstration with Σ = σI (a fraction of a second)."""
        demo = demonstration(self.demonstrator, length, self.seed)
        self.landscape_figure = explorer_figure(demo, sigma, resolution=self.resolution)
        controls.show_figure(self.landscape, self.landscape_figure,
                             f"Φᴰ landscape on (θ, θ̇), σ = {sigma!r}, {length} demonstrated steps")

    def update_curves(self, sigma: float, length: int) -> None:
        """Run (or fetch from the cache) the quick learning curves and draw them, saying so in the status."""
        self.status.value = (f"learning: {self.n_trials} trials × {self.n_episodes} episodes of RL and "
                             f"RLfD (shaping), σ = {sigma!r}, {length} steps ...")
        started = time.perf_counter()
        results = quick_learning_curves(sigma, length, self.demonstrator, self.seed, self.n_trials, self.n_episodes,
                                        look_ahead=self.look_ahead.value)
        title = f"{self.n_trials} trials, 95% CI; σ = {sigma!r}, {length}-step demonstration"
        self.curves_figure = learning_curves_figure(results, title)
        controls.show_figure(self.curves, self.curves_figure, f"learning curves of RL and RLfD (shaping), {title}")
        self.status.value = f"learning curves ready ({time.perf_counter() - started:.1f} s; kept for this σ and length)"


def sigma_explorer(demonstrator: str = DEFAULT_DEMONSTRATOR, seed: int = 0, learning_curve: bool = True,
                   n_trials: int = QUICK_TRIALS, n_episodes: int = QUICK_EPISODES) -> SigmaExplorer:
    """The σ and demonstration-length explorer, ready to display.

    Parameters
    ----------
    demonstrator : str, default the paper's near-optimal RL agent
        A key of :data:`~rlfd_teach.widgets.demonstrations.DEMONSTRATORS`.
    seed : int, default 0
        Seeds the demonstration and the trials.
    learning_curve : bool, default True
        Also show the quick learning curve of RLfD (shaping) against RL.
    n_trials, n_episodes : int
        Size of the quick learning curve (default 5 trials of 200 episodes: seconds).

    Returns
    -------
    SigmaExplorer
        ``.widget`` is the ipywidgets container; the object displays itself.

    Notes
    -----
    The first call trains the paper's RL demonstrator if it is not cached yet (seconds,
    once); each new (σ, length) runs the quick learning curves (seconds), then keeps them.

    Examples
    --------
    >>> explorer = sigma_explorer("hand-coded controller", learning_curve=False)
    >>> explorer.sigma.value, explorer.length.value, explorer.sigma_value.value
    (0.2, 128, 'σ = 0.2')
    """
    return SigmaExplorer(demonstrator, seed, learning_curve, n_trials, n_episodes)
