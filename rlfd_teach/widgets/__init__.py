"""The course's interactive dashboards (ipywidgets), one line each in a notebook.

=========================================  ==================================================================
constructor                                what it shows
=========================================  ==================================================================
:func:`sigma_explorer`                     sliders for σ (Σ = σI, a variance) and the demonstration length;
                                           the Φᴰ landscape on the (θ, θ̇) slice with the demonstrated states,
                                           and a quick learning curve of RLfD (shaping) against RL (and, with
                                           its box ticked, shaping with look-ahead advice)
:func:`demonstration_recorder`             play Cart Pole move by move (buttons, keys a / d), save the
                                           recording as a Demonstration, see its Φᴰ
:func:`learning_curve_dashboard`           pick methods and a demonstration, run, see learning curves with
                                           95% confidence bands (the paper's Figure 1 in miniature, and
                                           shaping with look-ahead advice)
:func:`mario_player`                       play MiniMario tick by tick (12 action buttons), record a human
                                           Demonstration and save it
=========================================  ==================================================================

Each returns an object with ``.widget`` (the ipywidgets container) that displays
itself; :func:`static_picture` turns what it shows into a still PNG for the stored
notebook (show it in the cell before the live widget).  The widgets only wire controls
to plain functions, which you can call (and we test) without a browser:
:func:`potential_slice`, :func:`explorer_figure`,
:func:`quick_learning_curves`, :func:`recorder_start`, :func:`recorder_step`,
:func:`recorder_demonstration`, :func:`save_recording`, :func:`run_learning_curves`,
:func:`learning_curves_figure`.  Every control has a stable CSS class (``rlfd-sigma-slider``,
``rlfd-left-button``, ...) and the value the kernel received is echoed in a read-out.

>>> import rlfd_teach.widgets
>>> rlfd_teach.widgets.sigma_explorer()  # doctest: +SKIP
"""

from .cartpole_drawing import cartpole_figure, draw_cartpole
from .controls import DEFAULT_LENGTH, LENGTH_OPTIONS, SIGMA_OPTIONS, static_picture
from .curves import learning_curves_figure
from .dashboard import LearningCurveDashboard, learning_curve_dashboard, run_learning_curves
from .demonstrations import DEMONSTRATORS, demonstration
from .explorer import SigmaExplorer, quick_learning_curves, sigma_explorer
from .landscape import explorer_figure, potential_slice, potential_slices, slice_states
from .mario_player import (
    MarioPlayer,
    PlayerState,
    mario_player,
    player_demonstration,
    player_new_episode,
    player_start,
    player_step,
    save_player_recording,
)
from .recorder import (
    DemonstrationRecorder,
    RecorderState,
    demonstration_recorder,
    recorder_demonstration,
    recorder_new_episode,
    recorder_start,
    recorder_step,
    save_recording,
    typed_moves,
)

__all__ = [
    "DEFAULT_LENGTH",
    "DEMONSTRATORS",
    "LENGTH_OPTIONS",
    "SIGMA_OPTIONS",
    "DemonstrationRecorder",
    "LearningCurveDashboard",
    "MarioPlayer",
    "PlayerState",
    "RecorderState",
    "SigmaExplorer",
    "cartpole_figure",
    "demonstration",
    "demonstration_recorder",
    "draw_cartpole",
    "explorer_figure",
    "learning_curve_dashboard",
    "learning_curves_figure",
    "mario_player",
    "player_demonstration",
    "player_new_episode",
    "player_start",
    "player_step",
    "potential_slice",
    "potential_slices",
    "quick_learning_curves",
    "recorder_demonstration",
    "recorder_new_episode",
    "recorder_start",
    "recorder_step",
    "run_learning_curves",
    "save_player_recording",
    "save_recording",
    "sigma_explorer",
    "slice_states",
    "static_picture",
    "typed_moves",
]
