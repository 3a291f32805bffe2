"""Record your own Cart Pole demonstration, one move at a time, and use it as Φᴰ.

Section 5 of the paper varies the demonstrator ("human, RL expert, etc."); here the
student is the demonstrator.  The recording is a plain value, :class:`RecorderState`,
and every button is a pure function of it:

- :func:`recorder_start` -- a fresh recording, the cart at a random start state;
- :func:`recorder_step` -- push left (0) or right (1): one recorded (s, a) pair and one
  step of Gymnasium's CartPole-v1 dynamics (:func:`~rlfd_teach.domains.cartpole.physics_step`);
  when the pole falls, the cart leaves the track or the 500-step cap is reached, the
  next move starts a new episode from a new start state, as :func:`rlfd_teach.demos.record` does;
- :func:`recorder_new_episode` -- give up on the current episode;
- :func:`recorder_demonstration` / :func:`save_recording` -- the recording as a
  :class:`~rlfd_teach.demos.Demonstration` (``demonstrator="human"``, no random moves), saved
  with ``Demonstration.save``.

>>> recorder = demonstration_recorder()  # buttons, keys a / d, the cart; displays itself
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import ipywidgets as widgets
import numpy as np

from ..demos import Demonstration
from ..domains.cartpole import CARTPOLE, N_ACTIONS, SPEC, START_HALF_WIDTH, STATE_DIM, X_THRESHOLD, physics_step
from ..methods import PAPER_SIGMA
from ..priors import DemoPotential
from ..validation import check_int
from . import controls
from .cartpole_drawing import cartpole_figure
from .landscape import demo_potential, explorer_figure

MOVE_NAMES = ("left", "right")
#: Keys typed into the recorder's key box, and the move each one makes.
KEY_MOVES = {"a": 0, "d": 1}
DEFAULT_PATH = "my_cartpole_demonstration.npz"


def reset_seed(seed: int, episode: int) -> int:
    """The seed of episode ``episode``'s start state: ``SeedSequence([seed, episode])``."""
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0])


def start_state(seed: int, episode: int) -> tuple[float, ...]:
    """Episode ``episode``'s start state, uniform in [−0.05, 0.05]⁴.

    Drawn exactly as Gymnasium's ``CartPoleEnv.reset(seed=reset_seed(seed, episode))`` draws it.
    """
    rng = np.random.default_rng(reset_seed(seed, episode))
    return tuple(rng.uniform(low=-START_HALF_WIDTH, high=START_HALF_WIDTH, size=(STATE_DIM,)).tolist())


@dataclass(frozen=True)
class RecorderState:
    """A recording in progress (immutable: each move returns a new one).

    Attributes
    ----------
    cart : tuple of 4 floats
        The raw state (x, ẋ, θ, θ̇) the next move is made in.
    states, actions : tuple
        The recorded pairs (sᵢ, aᵢ), one per move.
    episode_starts : tuple of int
        Index of the first move of each episode that has moves.
    episode : int
        The current episode, counted from 0.
    episode_step : int
        Moves made in the current episode.
    seed : int
        Seeds the start states.
    max_steps : int
        Step cap of an episode (the paper's 500).
    ended : tuple or None
        ``(final state, why)`` when the last move ended an episode, else ``None``.
    """

    cart: tuple
    states: tuple = ()
    actions: tuple = ()
    episode_starts: tuple = (0,)
    episode: int = 0
    episode_step: int = 0
    seed: int = 0
    max_steps: int = SPEC.max_steps
    ended: tuple | None = None

    @property
    def n_steps(self) -> int:
        """Moves recorded so far."""
        return len(self.actions)


def recorder_start(seed: int = 0, max_steps: int = SPEC.max_steps) -> RecorderState:
    """A new, empty recording; the cart at episode 0's start state.

    Examples
    --------
    >>> state = recorder_start(seed=0)
    >>> state.n_steps, state.episode
    (0, 0)
    """
    seed = check_int("seed", seed, 0)
    max_steps = check_int("max_steps", max_steps, 1)
    return RecorderState(cart=start_state(seed, 0), seed=seed, max_steps=max_steps)


def _end_episode(state: RecorderState, final_state: tuple, why: str) -> RecorderState:
    episode = state.episode + 1
    return replace(state, cart=start_state(state.seed, episode), episode=episode, episode_step=0,
                   ended=(final_state, why))


def recorder_step(state: RecorderState, action: int) -> RecorderState:
    """Record the pair (s, a) for the current state s and advance the cart by one step.

    Parameters
    ----------
    state : RecorderState
    action : int
        0 pushes the cart left, 1 pushes it right (force ∓10 N for τ = 0.02 s).

    Returns
    -------
    RecorderState
        With one more recorded pair.  If the step fails the episode (|θ| > 12° or
        |x| > 2.4) or reaches the step cap, the cart is put at the next episode's start
        state and ``ended`` says why.

    Examples
    --------
    >>> state = recorder_step(recorder_step(recorder_start(), 1), 0)
    >>> state.n_steps, state.actions
    (2, (1, 0))
    """
    if not isinstance(state, RecorderState):
        raise TypeError(f"state must be a RecorderState (got {type(state).__name__}); start with recorder_start()")
    action = check_int("action", action, 0, N_ACTIONS - 1, hint="0 pushes left, 1 pushes right")
    starts_episode = state.episode_step == 0 and state.n_steps > 0
    cart = np.array(state.cart, dtype=np.float64)
    terminated = physics_step(cart, action)
    moved = replace(
        state,
        cart=tuple(cart.tolist()),
        states=state.states + (state.cart,),
        actions=state.actions + (action,),
        episode_starts=state.episode_starts + ((state.n_steps,) if starts_episode else ()),
        episode_step=state.episode_step + 1,
        ended=None,
    )
    if terminated:
        why = "the cart left the track" if abs(cart[0]) > X_THRESHOLD else "the pole fell (|θ| > 12°)"
        return _end_episode(moved, moved.cart, why)
    if moved.episode_step >= state.max_steps:
        return _end_episode(moved, moved.cart, f"the {state.max_steps}-step cap was reached")
    return moved


def recorder_new_episode(state: RecorderState) -> RecorderState:
    """End the current episode now (no-op if it has no moves yet); the next move starts a new one."""
    if state.episode_step == 0:
        return state
    return _end_episode(state, state.cart, "you started a new episode")


def recorder_demonstration(state: RecorderState) -> Demonstration:
    """The recording as a :class:`~rlfd_teach.demos.Demonstration` of ``state.n_steps`` pairs.

    Its metadata: ``domain="cartpole"``, ``demonstrator="human"``, the recorder's seed and
    ``random_move_prob=0`` (every move is yours).
    """
    if state.n_steps == 0:
        raise ValueError("the recording is empty; make at least one move (left or right) before using it")
    return Demonstration(
        states=np.array(state.states, dtype=np.float64),
        actions=np.array(state.actions, dtype=np.int64),
        n_actions=N_ACTIONS,
        episode_starts=np.array(state.episode_starts, dtype=np.int64),
        domain=CARTPOLE.name,
        demonstrator="human",
        seed=state.seed,
        random_move_prob=0.0,
    )


def save_recording(state: RecorderState, path=DEFAULT_PATH) -> Path:
    """Save the recording with ``Demonstration.save`` (atomically); returns the file's path.

    Read it back with ``rlfd_teach.demos.Demonstration.load(path)``.
    """
    path = Path(path)
    recorder_demonstration(state).save(path)
    return path


def typed_moves(before: str, after: str) -> tuple[int, ...]:
    """The moves typed into the key box when its text changed from ``before`` to ``after``.

    Only the characters after the part both texts share count, so a text that grows
    by one key makes one move, and deleting text makes none.  Keys are
    :data:`KEY_MOVES` (``a``: left, ``d``: right, either case); others are ignored.

    Examples
    --------
    >>> typed_moves("ad", "adda")
    (1, 0)
    >>> typed_moves("add", "ad")
    ()
    """
    shared = 0
    while shared < min(len(before), len(after)) and before[shared] == after[shared]:
        shared += 1
    return tuple(KEY_MOVES[key] for key in after[shared:].lower() if key in KEY_MOVES)


def episode_text(state: RecorderState) -> str:
    """The episode read-out: which episode, how many steps it has, and how the last one ended."""
    steps = "1 step" if state.episode_step == 1 else f"{state.episode_step} steps"
    text = f"episode {state.episode + 1}: {steps} in it"
    if state.ended is not None:
        text += f"; the last episode ended: {state.ended[1]}, a new one starts from a new start state"
    return text


def recorder_figure(state: RecorderState):
    """The cart as it is now; right after an episode ended, as it was when it ended (pole in red)."""
    if state.ended is not None:
        final_state, why = state.ended
        return cartpole_figure(final_state, f"episode {state.episode} ended: {why}", fallen=True)
    return cartpole_figure(state.cart, f"episode {state.episode + 1}, step {state.episode_step}")


class DemonstrationRecorder(controls.Dashboard):
    """The Cart Pole demonstration recorder; build it with :func:`demonstration_recorder`.

    Attributes
    ----------
    widget : ipywidgets.VBox
        CSS class ``rlfd-recorder``.
    left, right : ipywidgets.Button
        ``rlfd-left-button``, ``rlfd-right-button``.
    new_episode_button, start_over_button : ipywidgets.Button
        ``rlfd-new-episode-button``, ``rlfd-start-over-button``.
    keys : ipywidgets.Text
        ``rlfd-keys-input``: click it, then type ``a`` (left) and ``d`` (right); each
        character typed is one move (:func:`typed_moves`).  A text box needs no
        front-end extension, so keys work wherever the buttons do.
    step_count, episode_count, last_move : ipywidgets.Label
        ``rlfd-step-count`` ("steps recorded: 12"), ``rlfd-episode-count``,
        ``rlfd-last-move`` (the move the kernel received last).
    cart : ipywidgets.Output
        ``rlfd-cart-output``, the drawing (:attr:`figure`, redrawn after every move).
    path, save_button, save_status
        ``rlfd-path-input``, ``rlfd-save-button``, ``rlfd-save-status``.
    potential_button, potential : ipywidgets.Button, ipywidgets.Output
        ``rlfd-potential-button``, ``rlfd-potential-output``: Φᴰ of the recording (σ = 0.2).
    state : RecorderState
        The recording so far.
    """

    def __init__(self, seed: int = 0, max_steps: int = SPEC.max_steps, path=DEFAULT_PATH):
        self.state = recorder_start(seed, max_steps)
        self.left = controls.button("◀ push left", "rlfd-left-button", "push the cart left (key a)")
        self.right = controls.button("push right ▶", "rlfd-right-button", "push the cart right (key d)")
        self.new_episode_button = controls.button("new episode", "rlfd-new-episode-button")
        self.start_over_button = controls.button("start over", "rlfd-start-over-button", "discard the recording")
        self.keys = widgets.Text(description="keys", placeholder="click here, then type a (left) / d (right)",
                                          continuous_update=True)
        self.keys.add_class("rlfd-keys-input")
        self.step_count = controls.label("rlfd-step-count")
        self.episode_count = controls.label("rlfd-episode-count")
        self.last_move = controls.label("rlfd-last-move", "last move received: none")
        self.cart = controls.figure_output("rlfd-cart-output")
        self.path = widgets.Text(value=str(path), description="file")
        self.path.add_class("rlfd-path-input")
        self.save_button = controls.button("save demonstration", "rlfd-save-button")
        self.save_status = controls.label("rlfd-save-status")
        self.potential_button = controls.button("show Φᴰ of my demonstration", "rlfd-potential-button")
        self.potential = controls.figure_output("rlfd-potential-output")
        self.potential_figure = None
        self.widget = widgets.VBox([
            widgets.HBox([self.left, self.right, self.new_episode_button, self.start_over_button]),
            widgets.HBox([self.keys, self.last_move]),
            widgets.HBox([self.step_count, self.episode_count]),
            self.cart,
            widgets.HBox([self.path, self.save_button, self.save_status]),
            self.potential_button,
            self.potential,
        ])
        self.widget.add_class("rlfd-recorder")
        self.left.on_click(lambda _: self.move(0))
        self.right.on_click(lambda _: self.move(1))
        self.new_episode_button.on_click(lambda _: self.new_episode())
        self.start_over_button.on_click(lambda _: self.start_over())
        self.save_button.on_click(lambda _: self.save())
        self.potential_button.on_click(lambda _: self.show_potential())
        self.keys.observe(self.on_keys, names="value")
        self.show()

    def figures(self) -> list:
        """The cart as it is now, then Φᴰ of the recording (None until it is asked for)."""
        return [self.figure, self.potential_figure]

    def show(self) -> None:
        """Refresh the step and episode counts and the drawing from :attr:`state`."""
        self.step_count.value = controls.step_count_text(self.state)
        self.episode_count.value = episode_text(self.state)
        self.figure = recorder_figure(self.state)
        controls.show_figure(self.cart, self.figure, f"cart pole, {controls.step_count_text(self.state)}")

    def move(self, action: int) -> None:
        """A push button or key: record one step pushing left (0) or right (1), echo the move, redraw."""
        self.state = recorder_step(self.state, action)
        self.last_move.value = f"last move received: {MOVE_NAMES[action]} ({action})"
        self.show()

    def on_keys(self, change) -> None:
        """The key box changed: make one move per ``a`` or ``d`` typed (:func:`typed_moves`)."""
        for action in typed_moves(change["old"], change["new"]):
            self.move(action)

    def new_episode(self) -> None:
        """The "new episode" button: end this episode now (its steps stay recorded); the next move starts a new one."""
        self.state = recorder_new_episode(self.state)
        self.show()

    def start_over(self) -> None:
        """The "start over" button: discard the whole recording and start again from the first start state."""
        self.state = recorder_start(self.state.seed, self.state.max_steps)
        self.last_move.value = "last move received: none"
        self.save_status.value = ""
        self.show()

    def demonstration(self) -> Demonstration:
        """The recording so far as a Demonstration (see :func:`recorder_demonstration`)."""
        return recorder_demonstration(self.state)

    def potential_function(self, sigma: float = PAPER_SIGMA["cartpole"]) -> DemoPotential:
        """Φᴰ built from the recording, Σ = σI (states normalised with ``CARTPOLE.normalise``)."""
        return demo_potential(self.demonstration(), sigma)

    def save(self, path=None) -> Path | None:
        """Save to ``path`` (default: the file box); the status line says where, or what went wrong."""
        try:
            saved = save_recording(self.state, self.path.value if path is None else path)
        except (OSError, ValueError) as error:
            self.save_status.value = f"not saved: {error}"
            return None
        self.save_status.value = f"saved {self.state.n_steps} steps to {saved}"
        return saved

    def show_potential(self, sigma: float = PAPER_SIGMA["cartpole"]) -> None:
        """Draw Φᴰ of the recording on the (θ, θ̇) slice (or say why not)."""
        if self.state.n_steps == 0:
            self.save_status.value = "make some moves first: Φᴰ needs at least one demonstrated pair"
            return
        self.potential_figure = explorer_figure(self.demonstration(), sigma)
        controls.show_figure(self.potential, self.potential_figure,
                             f"Φᴰ of your {self.state.n_steps}-step demonstration, σ = {sigma!r}")


def demonstration_recorder(seed: int = 0, max_steps: int = SPEC.max_steps, path=DEFAULT_PATH) -> DemonstrationRecorder:
    """The Cart Pole demonstration recorder, ready to display.

    Parameters
    ----------
    seed : int, default 0
        Seeds the episodes' start states.
    max_steps : int, default 500
        Step cap of an episode.
    path : str or Path
        Where "save demonstration" writes (editable in the widget).

    Returns
    -------
    DemonstrationRecorder
        ``.widget`` is the ipywidgets container; ``.demonstration()`` the recording so far.

    Examples
    --------
    >>> recorder = demonstration_recorder()
    >>> recorder.move(1); recorder.move(0)
    >>> recorder.step_count.value, len(recorder.demonstration())
    ('steps recorded: 2', 2)
    """
    return DemonstrationRecorder(seed, max_steps, path)
