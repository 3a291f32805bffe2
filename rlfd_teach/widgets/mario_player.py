"""Play MiniMario tick by tick and record yourself as the paper's human demonstrator (section 5.2).

The paper's human demonstrations are "very inconsistent": humans "are less responsive,
and often take time to asses the situation".  Here the game waits for you: each press
of one of the 12 action buttons plays ``ticks per press`` ticks with that action, so
reaction time does not matter, and every tick is one recorded (s, a) pair (s the six
abstract features the learner sees).  The recording is a plain value, :class:`PlayerState`,
and every button is a pure function of it:

- :func:`player_start` -- a fresh recording at the start of the level;
- :func:`player_step` -- play one tick with an action 0 .. 11 (``ACTION_MEANINGS``);
  a win, a death or the time-out ends the episode, and the next press starts the level again;
- :func:`player_new_episode` -- give up on the current episode;
- :func:`player_demonstration` / :func:`save_player_recording` -- the recording as a
  :class:`~rlfd_teach.demos.Demonstration` (``demonstrator="human"``, no random moves), saved
  with ``Demonstration.save``.  :func:`rlfd_teach.demonstrators.mario.replay_points`
  scores it, and ``rlfd_teach.reproduce.mario.figure4(..., human_demonstrations=[...])``
  puts it in the place of the simulated human.

>>> player = mario_player()  # 12 action buttons, the screen, save; displays itself
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from ..demos import Demonstration
from ..domains.mario import abstraction, engine, render
from ..domains.mario.domain import MARIO, SPEC, MarioSpec
from ..domains.mario.env import ACTION_MEANINGS
from ..domains.mario.levels import Level
from ..validation import check_int
from . import controls

DEFAULT_PATH = "my_mario_demonstration.npz"
#: How many ticks one press of an action button plays.
TICKS_PER_PRESS_OPTIONS = (1, 2, 4, 8)
ARROWS = {"left": "◀", "none": "·", "right": "▶"}


def action_label(action: int) -> str:
    """A button's text, e.g. ``"▶ jump run"`` for action 11 (``ACTION_MEANINGS[11]`` = right+jump+speed)."""
    direction, *keys = ACTION_MEANINGS[action].split("+")
    return " ".join([ARROWS[direction]] + ["run" if key == "speed" else key for key in keys])


def copy_game(game: engine.GameState) -> engine.GameState:
    """A copy of ``game`` whose arrays share no memory with it, so stepping it leaves ``game`` as it was."""
    return engine.GameState(*(array.copy() for array in game))


@dataclass(frozen=True)
class PlayerState:
    """A recording in progress (immutable: each tick returns a new one).

    Attributes
    ----------
    level : Level
        The level being played.
    game : GameState
        The game as it is now (a private copy; never changed in place).
    states, actions : tuple
        The recorded pairs: the abstract features (6 ints) before each tick, and the action.
    episode_starts : tuple of int
        Index of the first tick of each episode that has ticks.
    episode, episode_step : int
        The current episode (from 0) and the ticks played in it.
    ended : tuple or None
        ``(final game, outcome, points)`` when the last tick ended an episode, else ``None``.
    """

    level: Level
    game: engine.GameState
    states: tuple = ()
    actions: tuple = ()
    episode_starts: tuple = (0,)
    episode: int = 0
    episode_step: int = 0
    ended: tuple | None = None

    @property
    def n_steps(self) -> int:
        """Ticks recorded so far."""
        return len(self.actions)

    @property
    def points(self) -> int:
        """Points of the current episode so far."""
        return int(self.game.game[engine.SCORE])


def player_start(spec: MarioSpec = SPEC) -> PlayerState:
    """A new, empty recording, Mario at the start of the level of ``spec`` (the paper's by default).

    Examples
    --------
    >>> state = player_start()
    >>> state.n_steps, state.points
    (0, 0)
    """
    if not isinstance(spec, MarioSpec):
        raise TypeError(f"spec must be a MarioSpec (got {type(spec).__name__}), e.g. MarioSpec(level_seed=3)")
    level = spec.level()
    return PlayerState(level=level, game=engine.new_game(level))


def player_step(state: PlayerState, action: int) -> PlayerState:
    """Record the pair (s, a) for the game as it is and play one tick with ``action``.

    Parameters
    ----------
    state : PlayerState
    action : int
        0 .. 11: ``4 (direction + 1) + 2 jump + speed`` (see ``ACTION_MEANINGS``).

    Returns
    -------
    PlayerState
        With one more recorded pair.  If the tick ends the episode (a win, a death or the
        time-out), the game is back at the start of the level and ``ended`` says how it ended.

    Examples
    --------
    >>> state = player_step(player_step(player_start(), 8), 8)   # right, right
    >>> state.n_steps, state.actions
    (2, (8, 8))
    """
    if not isinstance(state, PlayerState):
        raise TypeError(f"state must be a PlayerState (got {type(state).__name__}); start with player_start()")
    action = check_int("action", action, 0, engine.N_ACTIONS - 1, hint="actions are 0..11, see ACTION_MEANINGS")
    features = abstraction.abstract_features(state.game, np.empty(abstraction.N_FEATURES, np.int64))
    game = copy_game(state.game)
    _, terminated, truncated = engine.step(state.level, game, action)
    starts_episode = state.episode_step == 0 and state.n_steps > 0
    moved = replace(
        state,
        game=game,
        states=state.states + (tuple(features.tolist()),),
        actions=state.actions + (action,),
        episode_starts=state.episode_starts + ((state.n_steps,) if starts_episode else ()),
        episode_step=state.episode_step + 1,
        ended=None,
    )
    return _end_episode(moved, engine.outcome_name(game)) if terminated or truncated else moved


def _end_episode(state: PlayerState, outcome: str) -> PlayerState:
    return replace(state, game=engine.new_game(state.level), episode=state.episode + 1, episode_step=0,
                   ended=(state.game, outcome, state.points))


def player_new_episode(state: PlayerState) -> PlayerState:
    """End the current episode now (no-op if it has no ticks yet); the next press starts the level again."""
    if state.episode_step == 0:
        return state
    return _end_episode(state, "you started a new episode")


def player_demonstration(state: PlayerState) -> Demonstration:
    """The recording as a :class:`~rlfd_teach.demos.Demonstration` of ``state.n_steps`` pairs.

    Its metadata: ``domain="mario"``, ``demonstrator="human"``, ``seed=None`` (a person is not
    seeded) and ``random_move_prob=0``.
    """
    if state.n_steps == 0:
        raise ValueError("the recording is empty; press an action button at least once before using it")
    return Demonstration(states=np.array(state.states, dtype=np.float64), actions=np.array(state.actions, np.int64),
                         n_actions=engine.N_ACTIONS, episode_starts=np.array(state.episode_starts, np.int64),
                         domain=MARIO.name, demonstrator="human", seed=None, random_move_prob=0.0)


def save_player_recording(state: PlayerState, path=DEFAULT_PATH) -> Path:
    """Save the recording with ``Demonstration.save`` (atomically); returns the file's path."""
    path = Path(path)
    player_demonstration(state).save(path)
    return path


def player_frame(state: PlayerState) -> np.ndarray:
    """The screen (240 × 256 RGB); right after an episode ended, its last frame."""
    game = state.game if state.ended is None else state.ended[0]
    return render.draw_frame(state.level, game)


def player_figure(state: PlayerState) -> Figure:
    """The screen, pixels kept sharp, with the episode and its points as the title."""
    figure = Figure(figsize=(5.8, 5.6))
    ax = figure.add_subplot()
    ax.imshow(player_frame(state), interpolation="nearest")
    ax.set_axis_off()
    ax.set_title(status_text(state), fontsize=9)
    figure.tight_layout()
    return figure


def status_text(state: PlayerState) -> str:
    """The status line: the episode, tick and points so far, or how the episode just ended."""
    if state.ended is not None:
        _, outcome, points = state.ended
        return f"episode {state.episode} ended: {outcome}, {points} points; the next press starts the level again"
    return f"episode {state.episode + 1}, tick {state.episode_step}, {state.points} points"


class MarioPlayer(controls.Dashboard):
    """The MiniMario player and recorder; build it with :func:`mario_player`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        CSS class ``rlfd-mario-player``.
    action_buttons : list of ipywidgets.Button
        Button i plays action i (CSS class ``rlfd-mario-action-<i>``), laid out as a grid:
        one row per direction (left, none, right), columns plain, run, jump, jump + run.
    ticks_per_press : ipywidgets.Dropdown
        ``rlfd-mario-ticks-per-press``: ticks one press plays (1, 2, 4 or 8), each recorded.
    new_episode_button, start_over_button : ipywidgets.Button
        ``rlfd-new-episode-button``, ``rlfd-start-over-button``.
    step_count, status, last_move : ipywidgets.Label
        ``rlfd-step-count`` ("steps recorded: 12"), ``rlfd-mario-status``, ``rlfd-last-move``.
    screen : ipywidgets.Output
        ``rlfd-mario-screen``: the rendered frame after each press (:attr:`figure`).
    path, save_button, save_status
        ``rlfd-path-input``, ``rlfd-save-button``, ``rlfd-save-status``.
    state : PlayerState
    """

    def __init__(self, spec: MarioSpec = SPEC, path=DEFAULT_PATH):
        self.spec = spec
        self.state = player_start(spec)
        self.action_buttons = [controls.button(action_label(a), f"rlfd-mario-action-{a}", ACTION_MEANINGS[a],
                                               layout=widgets.Layout(width="110px"))
                               for a in range(engine.N_ACTIONS)]
        for action, control in enumerate(self.action_buttons):
            control.on_click(lambda _, action=action: self.press(action))
        self.ticks_per_press = widgets.Dropdown(options=TICKS_PER_PRESS_OPTIONS, value=1, description="ticks per press")
        self.ticks_per_press.add_class("rlfd-mario-ticks-per-press")
        self.new_episode_button = controls.button("new episode", "rlfd-new-episode-button")
        self.start_over_button = controls.button("start over", "rlfd-start-over-button", "discard the recording")
        self.step_count = controls.label("rlfd-step-count")
        self.status = controls.label("rlfd-mario-status")
        self.last_move = controls.label("rlfd-last-move", "last move received: none")
        self.screen = controls.figure_output("rlfd-mario-screen")
        self.path = widgets.Text(value=str(path), description="file")
        self.path.add_class("rlfd-path-input")
        self.save_button = controls.button("save demonstration", "rlfd-save-button")
        self.save_status = controls.label("rlfd-save-status")
        grid = widgets.VBox([widgets.HBox(self.action_buttons[row * 4:row * 4 + 4]) for row in range(3)])
        self.widget = widgets.VBox([
            self.screen,
            grid,
            widgets.HBox([self.ticks_per_press, self.new_episode_button, self.start_over_button]),
            widgets.HBox([self.step_count, self.status, self.last_move]),
            widgets.HBox([self.path, self.save_button, self.save_status]),
        ])
        self.widget.add_class("rlfd-mario-player")
        self.new_episode_button.on_click(lambda _: self.new_episode())
        self.start_over_button.on_click(lambda _: self.start_over())
        self.save_button.on_click(lambda _: self.save())
        self.show()

    def figures(self) -> list:
        """The game screen as it is now."""
        return [self.figure]

    def show(self) -> None:
        """Refresh the counts and the screen from :attr:`state`."""
        self.step_count.value = controls.step_count_text(self.state)
        self.status.value = status_text(self.state)
        self.figure = player_figure(self.state)
        controls.show_figure(self.screen, self.figure, f"MiniMario, {status_text(self.state)}")

    def press(self, action: int, ticks: int | None = None) -> None:
        """Play ``ticks`` ticks (default: the dropdown's) with ``action``; stop early when the episode ends."""
        ticks = self.ticks_per_press.value if ticks is None else check_int("ticks", ticks, 1)
        for _ in range(ticks):
            self.state = player_step(self.state, action)
            if self.state.ended is not None:
                break
        self.last_move.value = f"last move received: {ACTION_MEANINGS[action]} ({action})"
        self.show()

    def new_episode(self) -> None:
        """The "new episode" button: end this episode now (its ticks stay recorded); the next press restarts."""
        self.state = player_new_episode(self.state)
        self.show()

    def start_over(self) -> None:
        """The "start over" button: discard the whole recording and start the level afresh."""
        self.state = player_start(self.spec)
        self.last_move.value = "last move received: none"
        self.save_status.value = ""
        self.show()

    def demonstration(self) -> Demonstration:
        """The recording so far as a Demonstration (see :func:`player_demonstration`)."""
        return player_demonstration(self.state)

    def save(self, path=None) -> Path | None:
        """Save to ``path`` (default: the file box); the status line says where, or what went wrong."""
        try:
            saved = save_player_recording(self.state, self.path.value if path is None else path)
        except (OSError, ValueError) as error:
            self.save_status.value = f"not saved: {error}"
            return None
        self.save_status.value = f"saved {self.state.n_steps} steps to {saved}"
        return saved


def mario_player(spec: MarioSpec = SPEC, path=DEFAULT_PATH) -> MarioPlayer:
    """The MiniMario player: play tick by tick, see the screen, save yourself as a human demonstration.

    Parameters
    ----------
    spec : MarioSpec
        Which level (default: the paper's, level seed 0 at difficulty 1).
    path : str or Path
        Where "save demonstration" writes (editable in the widget).

    Returns
    -------
    MarioPlayer
        ``.widget`` is the ipywidgets container; ``.demonstration()`` the recording so far.

    Examples
    --------
    >>> player = mario_player()
    >>> player.press(8, ticks=3)            # right, for three ticks
    >>> player.step_count.value, len(player.demonstration())
    ('steps recorded: 3', 3)
    """
    return MarioPlayer(spec, path)
