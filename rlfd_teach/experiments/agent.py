"""What every domain's agent offers, and the one seeded trial they all run.

A domain's agent module (:mod:`.cartpole`, :mod:`.mario`) turns a
:class:`~rlfd_teach.experiments.trial.Trial` into an :class:`Agent` with ``make_agent(trial)``;
:func:`run_agent` is the trial itself, the same for every domain: learn for the trial's
episodes (LfD executes the tree's policy: no learning, no exploration), then measure the final
policy greedily and with the learner's ε.

An agent module reads the trial by its fields only (``trial.env``, ``trial.learner``,
``trial.method``, ``trial.prior_source``, ``trial.scale``) and does not import the trial module,
so the source a cached trial depends on is exactly its domain's agent module and what that imports
(:mod:`rlfd_teach.provenance`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

#: What a trial returns, and the shape of each entry for ``n_episodes`` learning episodes.
OUTCOME_SHAPES = {"curve": lambda n_episodes: (n_episodes,), "final": lambda n: (), "final_explore": lambda n: ()}


class Agent(Protocol):
    """A learner with its prior, ready to run episodes of its domain."""

    def episodes(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None) -> np.ndarray:
        """Run ``n_episodes`` (learning or not, with the learner's ε or ``epsilon``); the performance of each."""


def run_agent(agent: Agent, trial) -> dict:
    """One seeded trial: learn, then evaluate the final policy.

    Returns
    -------
    dict
        ``curve``, the performance of every learning episode (steps balanced, or points);
        ``final``, the mean of ``eval_episodes`` greedy episodes (ε = 0, no learning) after
        learning; ``final_explore``, the same with the learner's ε (how robust the final policy
        is to the exploratory moves it makes while learning); NaN without evaluation episodes.
    """
    scale, learns = trial.scale, trial.method.learn
    learn_seed, eval_seed, explore_seed = np.random.SeedSequence(scale.seed).generate_state(3)
    curve = agent.episodes(scale.n_episodes, learn_seed, epsilon=None if learns else 0.0)

    def evaluate(epsilon, kernel_seed):
        if not scale.eval_episodes:
            return np.nan
        return float(agent.episodes(scale.eval_episodes, kernel_seed, learn=False, epsilon=epsilon).mean())

    return {"curve": curve, "final": evaluate(0.0, eval_seed),
            "final_explore": evaluate(trial.learner.epsilon, explore_seed)}


class Memo:
    """``build()`` once per key in this process, the oldest entry dropped beyond ``size``.

    Building a prior can be costly (HAT fits a C4.5 tree) and the paper reuses each
    demonstration in 10 trials, so each worker process builds it once.
    """

    def __init__(self, size: int = 64):
        self.size, self._built = size, {}

    def __call__(self, key, build):
        """The value stored under ``key``, built by ``build()`` the first time."""
        if key not in self._built:
            if len(self._built) >= self.size:
                self._built.pop(next(iter(self._built)))
            self._built[key] = build()
        return self._built[key]
