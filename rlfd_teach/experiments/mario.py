"""MiniMario trials: the prior as a Q-table, tabular Q(λ) on the level, the seeded trial.

Section 5.2 of the paper: tabular Q(λ) (α = 0.01, γ = 0.9, ε = 0.05, λ = 0.5);
RLfD (shaping) *initialises* Q with Φᴰ (σ = 0.5) and does not shape; RLfD (HAT)
initialises with B = 1 for the tree's action and C = 0 for the others; LfD executes
the C4.5 tree (ε = 0, no learning).  Performance is the game's points per episode.
``make_agent(trial)`` reads a :class:`~rlfd_teach.experiments.trial.Trial` whose ``env`` is a
:class:`~rlfd_teach.domains.mario.MarioSpec` and whose ``learner`` is a
:class:`~rlfd_teach.learners.config.TabularQLambda`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..demos.demonstration import Demonstration
from ..domains.mario.domain import MARIO, MarioSpec, normalise
from ..learners.config import TabularQLambda
from ..learners.mario import mario_q_lambda
from ..learners.traces import make_traces
from ..methods import Method
from ..priors import build_prior
from ..priors.base import Prior
from ..priors.prior_step import initial_q_table
from .agent import Memo, run_agent

#: Prior tables already built in this process, by (prior, demonstration digest).
_TABLES = Memo()


@dataclass
class MarioAgent:
    """A tabular Q(λ) agent on one level, and the prior b(s, a) its method gives it (as a table)."""

    method: Method
    env: MarioSpec
    learner: TabularQLambda
    prior: np.ndarray
    q: np.ndarray

    def play(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None):
        """Play ``n_episodes`` (learning or not); returns each episode's points and ticks."""
        learner, method, level = self.learner, self.method, self.env.level()
        traces = make_traces(MARIO.n_actions, MARIO.n_states, 1, learner.gamma * learner.lam, level.time_limit)
        points = np.zeros(n_episodes)
        ticks = np.zeros(n_episodes, dtype=np.int64)
        mario_q_lambda(level, self.q, self.prior, traces, method.prior_use, learn and method.learn, learner.alpha,
                       learner.gamma, learner.epsilon if epsilon is None else epsilon, n_episodes, int(seed),
                       points, ticks)
        return points, ticks

    def episodes(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None) -> np.ndarray:
        """The points of ``n_episodes`` (see :meth:`play`, which also returns their ticks)."""
        return self.play(n_episodes, seed, learn=learn, epsilon=epsilon)[0]


def _read_only(table: np.ndarray) -> np.ndarray:
    table.flags.writeable = False
    return table


def prior_table(method: Method, source) -> np.ndarray:
    """b(s, a) of the method's prior on every tabular state, shape (7072, 12) (read only).

    Row s is the prior at the [0, 1]⁶ vector of state s (``MARIO.state_vectors()``).  Zeros for
    plain RL.  ``source`` is a Demonstration (the method's prior is built from it, memoised: HAT
    fits a C4.5 tree and the paper reuses each demonstration in 10 trials), a Prior object, or a
    table itself (any (7072, 12) array: a scaled Φᴰ, an ensemble, ...).
    """
    shape = (MARIO.n_states, MARIO.n_actions)
    if method.prior is None:
        return _TABLES(("none",), lambda: _read_only(np.zeros(shape)))
    if isinstance(source, np.ndarray):
        if source.shape != shape:
            raise ValueError(f"a MiniMario prior table has shape {shape} (states × actions), got {source.shape}")
        return source
    if isinstance(source, Prior):
        return _read_only(source.table(MARIO.state_vectors()))
    if isinstance(source, Demonstration):
        return _TABLES((method.prior, method.prior_params, source.digest),
                       lambda: _read_only(build_prior(method, source, normalise).table(MARIO.state_vectors())))
    raise TypeError(f"a MiniMario prior comes from a Demonstration, a Prior object or a (7072, 12) table "
                    f"(got {type(source).__name__})")


def make_agent(trial) -> MarioAgent:
    """A fresh agent: Q₀ = b when the method initialises (LfD: Q = b, the tree's policy), else Q₀ = 0."""
    prior = prior_table(trial.method, trial.prior_source)
    return MarioAgent(trial.method, trial.env, trial.learner, prior, initial_q_table(prior, trial.method.prior_use))


def run_trial(trial) -> dict:
    """Learn for the trial's episodes, then evaluate the final policy (:func:`~.agent.run_agent`)."""
    return run_agent(make_agent(trial), trial)
