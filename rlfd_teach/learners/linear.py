"""Watkins's Q(λ) with tile coding on Cart Pole, plus the paper's prior b(s, a).

Read it next to Sutton & Barto's boxed pseudo-code for Watkins's Q(λ) with binary
features (1st ed. Figure 8.9; 2nd ed. section 12.10).  One learning step::

    take A, observe R, S'                       (physics_step)
    e(i) ← 1 for i ∈ F(S, A)                    (replacing traces: visit)
    δ ← R + γ max_a Q(S', a) − Q(S, A)          (Q(S', ·) = 0 when S' is terminal)
    δ ← δ + γ b(S', A') − b(S, A)               (only when shaping; b(terminal, ·) = 0)
    θ ← θ + αδe                                 (apply_traces)
    A' ← ε-greedy(Q(S', ·));  e ← 0 if A' is not greedy, else e ← γλe

with the linear action value Q(s, a) = Σ_{i∈F(s)} θ[a, i] (+ b(s, a) when the
method *initialises* with the prior, i.e. Q₀ = b, realised as a fixed offset with
θ₀ = 0 -- the "Q-value reuse" the paper cites for function approximation).

The shaping term is Wiewiora's F(s, a, s', a') = γ b(s', a') − b(s, a) (paper,
section 2.2).  Q(λ) is off-policy, so the paper leaves open which a' enters F:
the action actually taken next, or the greedy one (``PriorUse.next_action_greedy``).
With state-action potentials, Wiewiora et al. (2003) keep the optimal policy
only if the agent acts on Q + b ("look-ahead advice", ``PriorUse.look_ahead``).
How b enters -- the offset, the values acted on, the shaped target -- is
:mod:`rlfd_teach.priors.prior_step`, shared with the tabular and MiniMario learners.
Reaching the step cap *truncates* the episode: the target still bootstraps from S'.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..domains.cartpole import N_ACTIONS, STATE_DIM, normalise_into, physics_step, random_start
from ..methods import PriorUse
from ..priors import PriorSpec, prior_values
from ..priors.prior_step import acting_values_into, shaped_target, value_with_prior
from ..tiles import TileCoder, active_tiles_into
from .policy import epsilon_greedy, is_greedy, target_action
from .traces import Traces, apply_traces, clear_traces, visit


@njit(cache=True, inline="always")
def linear_q(weights: np.ndarray, tiles: np.ndarray, prior: np.ndarray, use: PriorUse, action: int) -> float:
    """Q(s, a) = Σ_{i∈F(s)} θ[a, i], + b(s, a) when initialising (:func:`.prior_step.value_with_prior`)."""
    total = 0.0
    for i in tiles:
        total += weights[action, i]
    return value_with_prior(total, prior[action], use)


@njit(cache=True, inline="always")
def linear_q_into(weights: np.ndarray, tiles: np.ndarray, prior: np.ndarray, use: PriorUse,
                  out: np.ndarray) -> np.ndarray:
    """Q(s, ·) of every action into ``out`` (see :func:`linear_q`); returns ``out``."""
    for a in range(weights.shape[0]):
        out[a] = linear_q(weights, tiles, prior, use, a)
    return out


class StepBuffers(NamedTuple):
    """The arrays one learning step writes, allocated once per call of :func:`cartpole_q_lambda`."""

    state: np.ndarray  # (4,) the physical state (x, ẋ, θ, θ̇)
    features: np.ndarray  # (4,) the state normalised to [0, 1]
    tiles: np.ndarray  # (n_tilings,) int64, F(S)
    next_tiles: np.ndarray  # (n_tilings,) int64, F(S')
    b: np.ndarray  # (n_actions,) b(S, ·)
    next_b: np.ndarray  # (n_actions,) b(S', ·)
    next_q: np.ndarray  # (n_actions,) Q(S', ·)
    acting: np.ndarray  # (n_actions,) the values acted on
    nearest: np.ndarray  # (n_actions,) int64, the k-d search's memory (see prior_values)


@njit(cache=True)
def cartpole_q_lambda(
    weights: np.ndarray,
    traces: Traces,
    coder: TileCoder,
    prior: PriorSpec,
    use: PriorUse,
    learn: bool,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
    seed: int,
    steps_out: np.ndarray,
    step_reward: float = 0.0,
    failure_reward: float = -1.0,
) -> None:
    """Run ``n_episodes`` of Watkins's Q(λ) on Cart Pole, updating ``weights`` in place.

    ``steps_out[e]`` receives the number of steps the pole stayed up in episode e
    (``max_steps`` when it never fell).  ``use`` says how the prior enters (see
    :class:`rlfd_teach.methods.PriorUse`).  The agent acts ε-greedily on its
    acting values Q(s, ·) (+ b(s, ·) with look-ahead advice), and Q-learning's
    target follows the greedy action of those same values.  With ``learn=False``
    the agent only acts (how the LfD policy and greedy evaluations are run).
    λ lives in ``traces`` (their decay is (γλ)^k).  The reward is ``failure_reward`` on the
    step the pole falls and ``step_reward`` on every other step (the paper's sparse signal:
    0 and −1; see :data:`rlfd_teach.domains.cartpole.REWARDS`).
    """
    buffers = StepBuffers(
        np.empty(STATE_DIM), np.empty(STATE_DIM), np.empty(coder.n_tilings, dtype=np.int64),
        np.empty(coder.n_tilings, dtype=np.int64), np.empty(N_ACTIONS), np.empty(N_ACTIONS), np.empty(N_ACTIONS),
        np.empty(N_ACTIONS), np.full(N_ACTIONS, -1, dtype=np.int64),
    )
    run_episodes(weights, traces, coder, prior, use, learn, alpha, gamma, epsilon, n_episodes, max_steps, seed,
                 steps_out, step_reward, failure_reward, buffers)


@njit(cache=True, _nrt=False)
def run_episodes(weights, traces, coder, prior, use, learn, alpha, gamma, epsilon, n_episodes, max_steps, seed,
                 steps_out, step_reward, failure_reward, buffers: StepBuffers) -> None:
    """The loop of :func:`cartpole_q_lambda`, in ``buffers``; compiled without numba's reference counting.

    Every helper it calls is inlined, so the step runs with no call and no reference-count
    update (numba refuses to compile an allocation here, which keeps it that way).
    """
    np.random.seed(seed)
    state, features, tiles, next_tiles = buffers.state, buffers.features, buffers.tiles, buffers.next_tiles
    b, next_b, next_q, acting, nearest = buffers.b, buffers.next_b, buffers.next_q, buffers.acting, buffers.nearest
    for episode in range(n_episodes):
        clear_traces(traces)
        random_start(state)
        normalise_into(state, features)
        active_tiles_into(coder, features, tiles)
        prior_values(prior, features, b, nearest)
        acting_values_into(linear_q_into(weights, tiles, b, use, next_q), b, use, acting)
        action = epsilon_greedy(acting, epsilon)
        steps = max_steps
        for t in range(max_steps):
            terminated = physics_step(state, action)
            reward = failure_reward if terminated else step_reward
            next_action = best = 0
            if not terminated:
                normalise_into(state, features)
                active_tiles_into(coder, features, next_tiles)
                prior_values(prior, features, next_b, nearest)
                acting_values_into(linear_q_into(weights, next_tiles, next_b, use, next_q), next_b, use, acting)
                next_action = epsilon_greedy(acting, epsilon)
                best = target_action(acting, next_action)
            if learn:
                target = shaped_target(reward, gamma, terminated, next_q, b[action], next_b, next_action, best, use)
                visit(traces, tiles, action)
                q_sa = linear_q(weights, tiles, b, use, action)
                apply_traces(traces, weights, alpha * (target - q_sa))
            if terminated:
                steps = t + 1
                break
            if not is_greedy(acting, next_action):
                clear_traces(traces)
            for i in range(tiles.shape[0]):  # S ← S' (element by element: no runtime here)
                tiles[i] = next_tiles[i]
            for a in range(b.shape[0]):
                b[a] = next_b[a]
            action = next_action
        steps_out[episode] = steps
