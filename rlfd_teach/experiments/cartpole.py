"""Cart Pole trials: build the prior from the demonstration, learn with Q(λ), evaluate greedily."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..domains.cartpole import N_ACTIONS, REWARDS, STATE_DIM, CartPoleParams, initial_value, normalise
from ..learners.linear import cartpole_q_lambda
from ..learners.traces import make_traces
from ..methods import Method
from ..priors import PriorSpec, build_prior, no_prior_spec
from ..priors.prior_step import fitted_weights_into
from ..tiles import TileCoder, make_tile_coder


@dataclass
class CartPoleAgent:
    """A tile-coded Q(λ) agent and the prior its method gives it."""

    method: Method
    params: CartPoleParams
    coder: TileCoder
    prior: PriorSpec
    weights: np.ndarray

    def episodes(self, n_episodes: int, seed: int, *, learn: bool = True, epsilon: float | None = None) -> np.ndarray:
        """Run ``n_episodes`` (learning or not); returns the steps balanced in each."""
        params, method = self.params, self.method
        traces = make_traces(N_ACTIONS, self.coder.n_features, self.coder.n_tilings, params.gamma * params.lam,
                             params.max_steps)
        steps = np.zeros(n_episodes, dtype=np.int64)
        use = method.prior_use
        if method.fits_initial_weights:  # Q₀ = b is in the fitted θ₀ (make_agent), not in an offset
            use = use._replace(initialise=False)
        cartpole_q_lambda(
            self.weights, traces, self.coder, self.prior, use, learn and method.learn,
            params.alpha, params.gamma, params.epsilon if epsilon is None else epsilon,
            n_episodes, params.max_steps, int(seed), steps, *REWARDS[params.reward],
        )
        return steps


#: Priors (and fitted initial weights) already built in this process; see :func:`_memoised`.
_BUILT: dict[tuple, object] = {}
_MAX_BUILT = 64


def _memoised(key: tuple, build):
    """``build()``, once per key in this process (the oldest entry goes first beyond 64)."""
    if key not in _BUILT:
        if len(_BUILT) >= _MAX_BUILT:
            _BUILT.pop(next(iter(_BUILT)))
        _BUILT[key] = build()
    return _BUILT[key]


def prior_for(method: Method, demonstration) -> PriorSpec:
    """The kernel form of the method's prior, memoised per (method, demonstration).

    Building a prior can be costly (HAT fits a C4.5 tree) and the paper reuses each
    demonstration in 10 trials, so each worker process builds it once.
    """
    from .runner import demonstration_digest

    if method.prior is None:
        return no_prior_spec(N_ACTIONS, STATE_DIM)
    return _memoised(("prior", method, demonstration_digest(demonstration)),
                     lambda: build_prior(method, demonstration, normalise).spec())


def fitted_weights(method: Method, demonstration, coder: TileCoder) -> np.ndarray:
    """θ₀ with θ₀ᵀφ(s, a) ≈ b(s, a) (read only), memoised.

    See :func:`~rlfd_teach.priors.prior_step.fitted_weights_into`.
    """
    from .runner import demonstration_digest

    def fit():
        weights = np.zeros((N_ACTIONS, coder.n_features))
        fitted_weights_into(coder, prior_for(method, demonstration), weights)
        weights.flags.writeable = False
        return weights

    return _memoised(("fitted", method, demonstration_digest(demonstration), coder.n_tilings, coder.tiles_per_dim),
                     fit)


def make_agent(method: Method, demonstration, params: CartPoleParams) -> CartPoleAgent:
    """A fresh agent with the method's prior built from ``demonstration``.

    θ₀ = Q₀ / n_tilings in every weight, Q₀ the domain's initial value (0 by default, see
    :func:`~rlfd_teach.domains.cartpole.initial_value`); a method that initialises by fitting
    (``initialise_as="fitted"``) adds the fitted weights of its prior.
    """
    coder = make_tile_coder(STATE_DIM, params.n_tilings, params.tiles_per_dim)
    weights = np.full((N_ACTIONS, coder.n_features), initial_value(params) / params.n_tilings)
    if method.fits_initial_weights:
        weights += fitted_weights(method, demonstration, coder)
    return CartPoleAgent(method, params, coder, prior_for(method, demonstration), weights)


def run_trial(method: Method, demonstration, params: CartPoleParams, n_episodes: int, eval_episodes: int,
              seed: int) -> dict:
    """Learn for ``n_episodes`` (LfD: execute the tree's policy), then evaluate the final policy.

    Returns ``curve``, the steps balanced in every learning episode; ``final``, the
    mean steps of ``eval_episodes`` greedy episodes (ε = 0, no learning) after
    learning; and ``final_explore``, the same with the learner's ε (how robust the
    final policy is to the exploratory moves it makes while learning).
    """
    agent = make_agent(method, demonstration, params)
    learn_seed, eval_seed, explore_seed = np.random.SeedSequence(seed).generate_state(3)
    # LfD executes the classifier's policy as it is: no learning and no exploration.
    curve = agent.episodes(n_episodes, learn_seed, epsilon=None if method.learn else 0.0)

    def evaluate(epsilon, kernel_seed):
        if not eval_episodes:
            return np.nan
        return float(agent.episodes(eval_episodes, kernel_seed, learn=False, epsilon=epsilon).mean())

    return {"curve": curve, "final": evaluate(0.0, eval_seed), "final_explore": evaluate(params.epsilon, explore_seed)}
