"""MiniMario trials: the prior as a Q-table, tabular Q(λ) on the level, then the final policy's points.

Section 5.2 of the paper: tabular Q(λ) (α = 0.01, γ = 0.9, ε = 0.05, λ = 0.5);
RLfD (shaping) *initialises* Q with Φᴰ (σ = 0.5) and does not shape; RLfD (HAT)
initialises with B = 1 for the tree's action and C = 0 for the others; LfD executes
the C4.5 tree (ε = 0, no learning).  Performance is the game's points per episode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..domains.mario.params import MARIO, MarioParams, normalise
from ..learners.mario import mario_q_lambda
from ..learners.traces import make_traces
from ..methods import Method
from ..priors import build_prior
from ..priors.prior_step import initial_q_table


@dataclass
class MarioAgent:
    """A tabular Q(λ) agent on one level, and the prior b(s, a) its method gives it (as a table)."""

    method: Method
    params: MarioParams
    prior: np.ndarray
    q: np.ndarray

    def episodes(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None):
        """Play ``n_episodes`` (learning or not); returns each episode's points and ticks."""
        params, method, level = self.params, self.method, self.params.level()
        traces = make_traces(MARIO.n_actions, MARIO.n_states, 1, params.gamma * params.lam, level.time_limit)
        points = np.zeros(n_episodes)
        ticks = np.zeros(n_episodes, dtype=np.int64)
        mario_q_lambda(level, self.q, self.prior, traces, method.prior_use, learn and method.learn, params.alpha,
                       params.gamma, params.epsilon if epsilon is None else epsilon, n_episodes, int(seed),
                       points, ticks)
        return points, ticks


#: Prior tables already built in this process, by (method, demonstration digest); see :func:`prior_table`.
_PRIORS: dict[tuple, np.ndarray] = {}
_MAX_PRIORS = 64


def prior_table(method: Method, demonstration) -> np.ndarray:
    """b(s, a) of the method's prior on every tabular state, shape (7072, 12) (read only); memoised.

    Row s is the prior at the [0, 1]⁶ vector of state s (``MARIO.state_vectors()``).  Zeros for
    plain RL.  HAT fits a C4.5 tree, and the paper reuses each demonstration in 10 trials, so
    each worker process builds a table once.
    """
    from .runner import demonstration_digest

    key = (method, demonstration_digest(demonstration) if method.prior is not None else None)
    if key not in _PRIORS:
        if len(_PRIORS) >= _MAX_PRIORS:
            _PRIORS.pop(next(iter(_PRIORS)))
        if method.prior is None:
            table = np.zeros((MARIO.n_states, MARIO.n_actions))
        else:
            table = build_prior(method, demonstration, normalise).table(MARIO.state_vectors())
        table.flags.writeable = False
        _PRIORS[key] = table
    return _PRIORS[key]


def make_agent(method: Method, demonstration, params: MarioParams) -> MarioAgent:
    """A fresh agent: Q₀ = b when the method initialises (LfD: Q = b, the tree's policy), else Q₀ = 0."""
    prior = prior_table(method, demonstration)
    return MarioAgent(method, params, prior, initial_q_table(prior, method.prior_use))


def run_trial(method: Method, demonstration, params: MarioParams, n_episodes: int, eval_episodes: int,
              seed: int) -> dict:
    """Learn for ``n_episodes`` (LfD: execute the tree's policy), then evaluate the final policy.

    Returns ``curve``, the points of every learning episode; ``final``, the mean points
    of ``eval_episodes`` greedy episodes (ε = 0, no learning) after learning; and
    ``final_explore``, the same with the learner's ε.
    """
    agent = make_agent(method, demonstration, params)
    learn_seed, eval_seed, explore_seed = np.random.SeedSequence(seed).generate_state(3)
    curve, _ = agent.episodes(n_episodes, learn_seed, epsilon=None if method.learn else 0.0)

    def evaluate(epsilon, kernel_seed):
        if not eval_episodes:
            return np.nan
        return float(agent.episodes(eval_episodes, kernel_seed, learn=False, epsilon=epsilon)[0].mean())

    return {"curve": curve, "final": evaluate(0.0, eval_seed), "final_explore": evaluate(params.epsilon, explore_seed)}
