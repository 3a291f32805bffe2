"""MiniMario as the paper's second domain (section 5.2): its parameters, level and state space in one object.

The paper: "In the experiments involving RL, we use tabular Q(λ)-learning. [...]
Learning parameters are α = 0.01, γ = 0.9, ε = 0.05, and λ = 0.5. For RLfD
(shaping), σ = 0.5, and we initialize the Q-function with the potential function.
For HAT, B = 1 and C = 0."  The agent learns one level (Mario AI's ``-ls`` level
seed and ``-ld`` difficulty); we fix level seed 0 at difficulty 1.

A demonstration stores the six abstract features of each visited state
(``(can_jump, on_ground, facing_right, can_shoot, dx, dy)``, see
:mod:`~rlfd_teach.domains.mario.abstraction`); :meth:`MarioDomain.normalise` maps
them to the [0, 1]⁶ vectors Φᴰ and C4.5 work on, and :meth:`MarioDomain.state_vectors`
lists the vector of every one of the 7072 tabular states, so that a prior b(s, a)
becomes a Q-table with ``prior.table(MARIO.state_vectors())``.

Examples
--------
>>> from rlfd_teach.domains.mario.domain import MARIO
>>> MARIO.spec.level_seed, MARIO.spec.difficulty
(0, 1)
>>> MARIO.state_vectors().shape
(7072, 6)
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import gymnasium
import numpy as np

from ...validation import check_array, check_choice
from . import abstraction, engine, levels

NAME = "mario"


@dataclass(frozen=True)
class MarioSpec:
    """What a MiniMario episode is: the level the agent plays, nothing of the learner or the experiment.

    The paper's learner (tabular Q(λ), α = 0.01, γ = 0.9, ε = 0.05, λ = 0.5) is a
    :class:`~rlfd_teach.learners.config.TabularQLambda`; the episodes and seed of a trial its
    :class:`~rlfd_teach.experiments.trial.TrialScale`.

    Parameters
    ----------
    level_seed, difficulty, length : int
        The level: ``make_level(level_seed, difficulty, length)``.
    time_limit : int or None
        Ticks per episode (default 5 per tile); a time-out *truncates* the episode.
    start_mode : {"small", "big", "fire"}
        Mario's mode at the start.

    Attributes
    ----------
    semantics : int
        The version of what these fields mean (the engine's rules, the reward table).  It enters
        every trial's cache key; raise it whenever the same fields come to describe another game.
    """

    level_seed: int = 0
    difficulty: int = 1
    length: int = 80
    time_limit: int | None = None
    start_mode: str = "big"
    semantics = 1  # a class attribute, not a field: the same for every spec of this version
    domain = NAME

    def __post_init__(self):
        check_choice("start_mode", self.start_mode, engine.MODE_NAMES)
        self.level()  # make_level checks the level's settings

    def level(self) -> levels.Level:
        """The level this spec describes (built once per process)."""
        return _level(self.level_seed, self.difficulty, self.length, self.time_limit, self.start_mode)


@functools.lru_cache(maxsize=16)
def _level(level_seed, difficulty, length, time_limit, start_mode) -> levels.Level:
    return levels.make_level(level_seed, difficulty, length, time_limit, start_mode)


#: The paper's MiniMario episode: level seed 0 at difficulty 1.
SPEC = MarioSpec()


def abstract_features_of_index(index: np.ndarray) -> np.ndarray:
    """The six features ``(can_jump, on_ground, facing_right, can_shoot, dx, dy)`` of tabular states.

    The inverse of ``index = 442 (8 can_jump + 4 on_ground + 2 facing_right + can_shoot) + position``
    with ``position = 21 (dy + 10) + (dx + 10)``, or 441 for "no enemy" (dx = dy = 11).
    """
    index = np.asarray(index, dtype=np.int64)
    booleans, position = np.divmod(index, abstraction.N_POSITIONS)
    no_enemy = position == abstraction.N_POSITIONS - 1
    row, col = np.divmod(position, abstraction.WINDOW)
    features = np.empty(index.shape + (abstraction.N_FEATURES,), np.int64)
    for i, weight in enumerate((8, 4, 2, 1)):
        features[..., i] = (booleans // weight) % 2
    features[..., 4] = np.where(no_enemy, abstraction.NO_ENEMY, col - abstraction.RADIUS)
    features[..., 5] = np.where(no_enemy, abstraction.NO_ENEMY, row - abstraction.RADIUS)
    return features


def normalise(states) -> np.ndarray:
    """Map abstract features (one (6,) state or a batch (n, 6)) to the [0, 1]⁶ vectors of Φᴰ.

    ``(can_jump, on_ground, facing_right, can_shoot, (dx + 10)/21, (dy + 10)/21)``, with
    "no enemy" (11, 11) at 1 (see :mod:`~rlfd_teach.domains.mario.abstraction`).

    Examples
    --------
    >>> normalise([1, 1, 1, 0, 11, 11]).tolist()
    [1.0, 1.0, 1.0, 0.0, 1.0, 1.0]
    """
    states = check_array("states", states, hint="pass MiniMario's abstract observations "
                         "(can_jump, on_ground, facing_right, can_shoot, dx, dy)")
    if states.shape[-1:] != (abstraction.N_FEATURES,) or states.ndim > 2:
        raise ValueError(f"states must have shape (6,) or (n, 6) (got {states.shape}); a MiniMario state is "
                         "(can_jump, on_ground, facing_right, can_shoot, dx, dy)")
    features = states.reshape(-1, abstraction.N_FEATURES)
    valid = (np.all(features == np.round(features), axis=1)
             & np.all((features >= abstraction.FEATURE_LOW) & (features <= abstraction.FEATURE_HIGH), axis=1)
             & ((features[:, 4] == abstraction.NO_ENEMY) == (features[:, 5] == abstraction.NO_ENEMY)))
    if not valid.all():
        bad = features[np.flatnonzero(~valid)[0]]
        raise ValueError(f"state {bad.tolist()} is not an abstract MiniMario state: booleans in {{0, 1}}, "
                         "(dx, dy) whole numbers in -10..10, or (11, 11) for no enemy")
    vectors = features.copy()
    offsets = features[:, abstraction.N_BOOLEANS:]
    vectors[:, abstraction.N_BOOLEANS:] = (offsets + abstraction.RADIUS) / abstraction.WINDOW
    return vectors.reshape(states.shape)


@functools.lru_cache(maxsize=1)
def _state_vectors() -> np.ndarray:
    vectors = normalise(abstract_features_of_index(np.arange(abstraction.N_ABSTRACT_STATES)).astype(np.float64))
    vectors.flags.writeable = False
    return vectors


def make_env(spec: MarioSpec = SPEC, render_mode: str | None = None, observation: str = "abstract"):
    """``gymnasium.make("rlfd_teach/MiniMario-v0")`` on the level of ``spec``."""
    return gymnasium.make("rlfd_teach/MiniMario-v0", render_mode=render_mode, difficulty=spec.difficulty,
                          level_seed=spec.level_seed, length=spec.length, time_limit=spec.time_limit,
                          start_mode=spec.start_mode, observation=observation)


@dataclass(frozen=True)
class MarioDomain:
    """The MiniMario domain as one object: env factory, normaliser, state space and the paper's level."""

    name: str = NAME
    n_actions: int = engine.N_ACTIONS
    state_dim: int = abstraction.N_FEATURES
    state_names: tuple = abstraction.FEATURE_NAMES
    n_states: int = abstraction.N_ABSTRACT_STATES
    spec: MarioSpec = SPEC

    def make_env(self, render_mode: str | None = None, observation: str = "abstract") -> gymnasium.Env:
        """The Gymnasium MiniMario env on the paper's level (``observation``: ``abstract`` or ``game``)."""
        return make_env(self.spec, render_mode, observation)

    @staticmethod
    def normalise(states) -> np.ndarray:
        """Abstract states to the [0, 1]⁶ vectors Φᴰ and C4.5 work on (see :func:`normalise`)."""
        return normalise(states)

    @staticmethod
    def state_vectors() -> np.ndarray:
        """Row i: the [0, 1]⁶ vector of tabular state i (read only), for ``prior.table(...)``."""
        return _state_vectors()


MARIO = MarioDomain()
