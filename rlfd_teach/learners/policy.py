"""ε-greedy action selection with random tie-breaking (numba kernels).

Sutton & Barto (2018), section 2.2: with probability ε pick an action uniformly at
random, otherwise pick a greedy action ``argmax_a Q(s, a)``, breaking ties
uniformly at random so that an all-zero Q does not always pick action 0.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def random_action(n_actions: int) -> int:
    """A uniformly random action in ``0 .. n_actions - 1``."""
    action = int(np.random.random() * n_actions)
    return min(action, n_actions - 1)


@njit(cache=True, inline="always")
def greedy_action(q_values: np.ndarray) -> int:
    """``argmax_a Q(s, a)``, ties broken uniformly at random."""
    best = q_values[0]
    n_best = 1
    for a in range(1, q_values.shape[0]):
        if q_values[a] > best:
            best = q_values[a]
            n_best = 1
        elif q_values[a] == best:
            n_best += 1
    if n_best == 1:
        for a in range(q_values.shape[0]):
            if q_values[a] == best:
                return a
    pick = random_action(n_best)
    for a in range(q_values.shape[0]):
        if q_values[a] == best:
            if pick == 0:
                return a
            pick -= 1
    return 0  # unreachable: q_values holds n_best maxima


@njit(cache=True, inline="always")
def epsilon_greedy(q_values: np.ndarray, epsilon: float) -> int:
    """With probability ε a random action, otherwise :func:`greedy_action`."""
    if np.random.random() < epsilon:
        return random_action(q_values.shape[0])
    return greedy_action(q_values)


@njit(cache=True, inline="always")
def is_greedy(q_values: np.ndarray, action: int) -> bool:
    """True when ``action`` attains ``max_a Q(s, a)`` (Watkins's Q(λ) keeps its traces)."""
    for a in range(q_values.shape[0]):  # a loop, not np.max: kernels compiled without numba's runtime call this
        if q_values[a] > q_values[action]:
            return False
    return True


@njit(cache=True, inline="always")
def target_action(q_values: np.ndarray, next_action: int) -> int:
    """Q-learning's a* = argmax_b Q(s', b), taking a* = a' when a' ties for the max (S&B Figure 7.14)."""
    if is_greedy(q_values, next_action):
        return next_action
    best = 0  # the first maximum, as np.argmax
    for a in range(1, q_values.shape[0]):
        if q_values[a] > q_values[best]:
            best = a
    return best
