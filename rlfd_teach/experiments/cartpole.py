"""Cart Pole trials: the prior from its source, Q(λ) with tile coding, the seeded trial.

``make_agent(trial)`` reads a :class:`~rlfd_teach.experiments.trial.Trial` whose ``env`` is a
:class:`~rlfd_teach.domains.cartpole.CartPoleSpec` and whose ``learner`` is a
:class:`~rlfd_teach.learners.config.TileCodedQLambda`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..demos.demonstration import Demonstration
from ..domains.cartpole import N_ACTIONS, REWARDS, STATE_DIM, CartPoleSpec, normalise
from ..learners.config import TileCodedQLambda
from ..learners.linear import cartpole_q_lambda
from ..learners.traces import make_traces
from ..methods import Method
from ..priors import PriorSpec, build_prior, no_prior_spec
from ..priors.base import Prior
from ..priors.prior_step import fitted_weights_into
from ..tiles import TileCoder, make_tile_coder
from .agent import Memo, run_agent

#: Priors (and fitted initial weights) already built in this process.
_BUILT = Memo()


@dataclass
class CartPoleAgent:
    """A tile-coded Q(λ) agent and the prior its method gives it."""

    method: Method
    env: CartPoleSpec
    learner: TileCodedQLambda
    coder: TileCoder
    prior: PriorSpec
    weights: np.ndarray

    def episodes(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None) -> np.ndarray:
        """Run ``n_episodes`` (learning or not); returns the steps balanced in each."""
        learner, method = self.learner, self.method
        traces = make_traces(N_ACTIONS, self.coder.n_features, self.coder.n_tilings, learner.gamma * learner.lam,
                             self.env.max_steps)
        steps = np.zeros(n_episodes, dtype=np.int64)
        use = method.prior_use
        if method.fits_initial_weights:  # Q₀ = b is in the fitted θ₀ (make_agent), not in an offset
            use = use._replace(initialise=False)
        cartpole_q_lambda(
            self.weights, traces, self.coder, self.prior, use, learn and method.learn,
            learner.alpha, learner.gamma, learner.epsilon if epsilon is None else epsilon,
            n_episodes, self.env.max_steps, int(seed), steps, *REWARDS[self.env.reward],
        )
        return steps


def prior_spec(method: Method, source) -> PriorSpec:
    """The kernel form of the prior: built from a demonstration (memoised), or a prior object's own.

    Parameters
    ----------
    method : Method
        Says which prior a demonstration builds (Φᴰ with its σ, or HAT's tree with B and C).
    source : Demonstration, Prior or None
        None for a method without a prior.
    """
    if method.prior is None:
        return no_prior_spec(N_ACTIONS, STATE_DIM)
    if isinstance(source, Prior):
        return source.spec()
    if isinstance(source, Demonstration):
        return _BUILT(("prior", method.prior, method.prior_params, source.digest),
                      lambda: build_prior(method, source, normalise).spec())
    raise TypeError(f"a Cart Pole prior comes from a Demonstration or a Prior object (got {type(source).__name__}); "
                    "a table of values is a prior for a tabular domain such as MiniMario")


def fitted_weights(method: Method, source, coder: TileCoder) -> np.ndarray:
    """θ₀ with θ₀ᵀφ(s, a) ≈ b(s, a) (read only), memoised.

    See :func:`~rlfd_teach.priors.prior_step.fitted_weights_into`.
    """
    def fit():
        weights = np.zeros((N_ACTIONS, coder.n_features))
        fitted_weights_into(coder, prior_spec(method, source), weights)
        weights.flags.writeable = False
        return weights

    if not isinstance(source, Demonstration):
        return fit()
    return _BUILT(("fitted", method.prior, method.prior_params, source.digest, coder.n_tilings, coder.tiles_per_dim),
                  fit)


def make_agent(trial) -> CartPoleAgent:
    """A fresh agent with the method's prior built from the trial's prior source.

    θ₀ = Q₀ / n_tilings in every weight, Q₀ the learner's initial value (0 by default, see
    :meth:`~rlfd_teach.learners.config.TileCodedQLambda.initial_value`); a method that initialises
    by fitting (``initialise_as="fitted"``) adds the fitted weights of its prior.
    """
    learner, method = trial.learner, trial.method
    coder = make_tile_coder(STATE_DIM, learner.n_tilings, learner.tiles_per_dim)
    weights = np.full((N_ACTIONS, coder.n_features), learner.initial_value(trial.env) / learner.n_tilings)
    if method.fits_initial_weights:
        weights += fitted_weights(method, trial.prior_source, coder)
    return CartPoleAgent(method, trial.env, learner, coder, prior_spec(method, trial.prior_source), weights)


def run_trial(trial) -> dict:
    """Learn for the trial's episodes, then evaluate the final policy (:func:`~.agent.run_agent`)."""
    return run_agent(make_agent(trial), trial)
