"""Watkins's Q(λ) with tile coding on Cart Pole, checked against independent re-implementations.

The references below are written in plain NumPy from Sutton & Barto's boxed
pseudo-code, with dense traces and NumPy's own global Mersenne Twister; the
kernel is compiled by numba with sparse, truncated traces.  Same seed, same
numbers.
"""

import numpy as np
import pytest

from rlfd_teach.domains.cartpole import normalise, physics_step
from rlfd_teach.learners.config import PAPER_LEARNER
from rlfd_teach.learners.linear import cartpole_q_lambda
from rlfd_teach.learners.traces import make_traces, trace_length
from rlfd_teach.methods import PriorUse
from rlfd_teach.priors import no_prior_spec
from rlfd_teach.tiles import active_tiles, make_tile_coder

PAPER = PAPER_LEARNER["cartpole"]
CODER = make_tile_coder(4)
N_FEATURES = CODER.n_features


def kernel_run(seed, n_episodes, lam, alpha=PAPER.alpha, epsilon=PAPER.epsilon, max_steps=500, gamma=1.0):
    weights = np.zeros((2, N_FEATURES))
    traces = make_traces(2, N_FEATURES, 16, gamma * lam, max_steps)
    steps = np.zeros(n_episodes, dtype=np.int64)
    cartpole_q_lambda(weights, traces, CODER, no_prior_spec(2, 4), PriorUse(False, False, False, False), True,
                      alpha, gamma, epsilon, n_episodes, max_steps, seed, steps)
    return weights, steps


def q_of(weights, tiles):
    """Q(s, ·) = Σ_{i∈F(s)} θ[·, i], summed left to right as the kernel does (NumPy's sum is pairwise)."""
    q = np.zeros(weights.shape[0])
    for i in tiles:
        q += weights[:, i]
    return q


def reference_epsilon_greedy(q, epsilon):
    """ε-greedy with uniform tie-breaking, drawing from NumPy's global generator in the kernel's order."""
    if np.random.random() < epsilon:
        return min(int(np.random.random() * len(q)), len(q) - 1)
    best = np.flatnonzero(q == q.max())
    if len(best) == 1:
        return int(best[0])
    return int(best[min(int(np.random.random() * len(best)), len(best) - 1)])


def reference_episodes(seed, n_episodes, lam, alpha=PAPER.alpha, epsilon=PAPER.epsilon, max_steps=500, gamma=1.0):
    """Watkins's Q(λ), dense replacing traces, S&B 2nd ed. section 12.10.

    Like the kernel, a trace is dropped once it is K steps old (K = ``trace_length``):
    otherwise a dense trace never reaches exactly 0 and unvisited weights would get
    1e-60-sized updates that change how exact ties at Q = 0 are broken.
    """
    np.random.seed(seed)
    horizon = trace_length(gamma * lam, max_steps)
    negligible = (gamma * lam) ** (horizon - 0.5)  # between the values at ages K − 1 and K
    weights = np.zeros((2, N_FEATURES))
    steps = np.zeros(n_episodes, dtype=np.int64)
    for episode in range(n_episodes):
        traces = np.zeros_like(weights)
        state = np.array([-0.05 + 0.1 * np.random.random() for _ in range(4)])
        tiles = active_tiles(CODER, normalise(state))
        action = reference_epsilon_greedy(q_of(weights, tiles), epsilon)
        steps[episode] = max_steps
        for t in range(max_steps):
            terminated = physics_step(state, action)
            target = -1.0 if terminated else 0.0
            if not terminated:
                next_tiles = active_tiles(CODER, normalise(state))
                next_q = q_of(weights, next_tiles)
                next_action = reference_epsilon_greedy(next_q, epsilon)
                target += gamma * next_q.max()
            traces *= gamma * lam
            traces[traces < negligible] = 0.0
            traces[action, tiles] = 1.0  # replacing traces
            delta = target - q_of(weights, tiles)[action]
            weights += alpha * delta * traces
            if terminated:
                steps[episode] = t + 1
                break
            if next_q[next_action] < next_q.max():
                traces[:] = 0.0  # Watkins: cut after a non-greedy action
            tiles, action = next_tiles, next_action
    return weights, steps


def reference_q_learning(seed, n_episodes, alpha=PAPER.alpha, epsilon=PAPER.epsilon, max_steps=500, gamma=1.0):
    """One-step semi-gradient Q-learning: θ[a, F(s)] += α (r + γ max_a' Q(s', a') − Q(s, a))."""
    np.random.seed(seed)
    weights = np.zeros((2, N_FEATURES))
    steps = np.zeros(n_episodes, dtype=np.int64)
    for episode in range(n_episodes):
        state = np.array([-0.05 + 0.1 * np.random.random() for _ in range(4)])
        tiles = active_tiles(CODER, normalise(state))
        action = reference_epsilon_greedy(q_of(weights, tiles), epsilon)
        steps[episode] = max_steps
        for t in range(max_steps):
            terminated = physics_step(state, action)
            if terminated:
                weights[action, tiles] += alpha * (-1.0 - q_of(weights, tiles)[action])
                steps[episode] = t + 1
                break
            next_tiles = active_tiles(CODER, normalise(state))
            next_q = q_of(weights, next_tiles)
            next_action = reference_epsilon_greedy(next_q, epsilon)
            weights[action, tiles] += alpha * (gamma * next_q.max() - q_of(weights, tiles)[action])
            tiles, action = next_tiles, next_action
    return weights, steps


@pytest.mark.parametrize("seed", [0, 7])
def test_lambda_zero_is_exactly_q_learning(seed):
    kernel_weights, kernel_steps = kernel_run(seed, 30, lam=0.0)
    reference_weights, reference_steps = reference_q_learning(seed, 30)
    np.testing.assert_array_equal(kernel_steps, reference_steps)
    np.testing.assert_array_equal(kernel_weights, reference_weights)
    assert kernel_steps.sum() > 500  # a real workload, with thousands of updates


@pytest.mark.parametrize("lam, gamma", [(0.25, 1.0), (0.9, 0.99)])
def test_sparse_truncated_traces_equal_dense_traces(lam, gamma):
    kernel_weights, kernel_steps = kernel_run(3, 15, lam=lam, gamma=gamma)
    reference_weights, reference_steps = reference_episodes(3, 15, lam=lam, gamma=gamma)
    np.testing.assert_array_equal(kernel_steps, reference_steps)
    np.testing.assert_allclose(kernel_weights, reference_weights, rtol=1e-12, atol=1e-15)
    assert np.count_nonzero(kernel_weights) > 100


def test_trace_length_makes_the_dropped_tail_negligible():
    assert trace_length(0.25, 500) == 14 and 0.25**14 < 1e-8 <= 0.25**13
    assert trace_length(0.0, 500) == 1
    assert trace_length(1.0, 500) == 500  # nothing decays: keep the whole episode
    assert trace_length(0.999, 200) == 200


def test_plain_q_lambda_learns_cart_pole():
    """Over 10 seeded trials with the paper's parameters, the last 100 episodes average far above the first 50.

    Bounds: the late mean must exceed 450 of the 500 possible steps (a near-balanced pole,
    not a tuned number: every one of the 10 trials must beat its own first 50 episodes
    too), and exceed the early mean by at least 100 steps.
    """
    early, late = [], []
    for seed in range(10):
        _, steps = kernel_run(1000 + seed, 1000, lam=PAPER.lam)
        early.append(steps[:50].mean())
        late.append(steps[900:].mean())
    early, late = np.array(early), np.array(late)
    assert np.all(late > early)
    assert late.mean() > 450
    assert late.mean() - early.mean() > 100
