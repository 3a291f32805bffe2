"""Replacing eligibility traces for binary features, kept sparsely.

With binary features and *replacing* traces (Singh & Sutton 1996), the trace of
a weight is (γλ)^k, where k is the number of steps since its feature was last
active, and 0 after a cut.  So instead of decaying a dense trace vector every
step we remember, for every weight, the step ("stamp") of its latest visit, and
keep the list of weights whose trace is still alive.  Consecutive Cart Pole
states share most of their tiles, so that list is short: updating it costs a
few dozen additions a step instead of one per weight.

A trace is dropped once it is K steps old, K being the smallest integer with
(γλ)^K < ``tolerance`` (default 1e-8), capped by the episode length (with
γλ = 1 nothing ever decays, and an episode never has more than ``max_steps``
visits).  For the paper's Cart Pole setting γλ = 0.25, so K = 14: a dropped
trace is below 4·10⁻⁹, far below anything α = 0.0156 times a TD error can move.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit


class Traces(NamedTuple):
    """The live replacing traces of an ``n_actions × n_features`` weight array."""

    decay: np.ndarray  # (K,) float64: (γλ)^k for a trace of age k
    last_visit: np.ndarray  # (n_actions, n_features) int64: stamp of each weight's latest visit
    live_actions: np.ndarray  # ((K + 1) · n_active,) int64: the weights whose trace is alive ...
    live_features: np.ndarray  # ... as (action, feature) pairs, the first cursor[0] of them
    cursor: np.ndarray  # (3,) int64: number of live traces, clock, stamp of the last cut


def trace_length(gamma_lambda: float, max_steps: int, tolerance: float = 1e-8) -> int:
    """The smallest K with (γλ)^K < tolerance, at most ``max_steps`` (at least 1)."""
    if gamma_lambda <= 0.0:
        return 1
    if gamma_lambda >= 1.0:
        return max(1, max_steps)
    return max(1, min(max_steps, math.ceil(math.log(tolerance) / math.log(gamma_lambda))))


def make_traces(n_actions: int, n_features: int, n_active: int, gamma_lambda: float, max_steps: int,
                tolerance: float = 1e-8) -> Traces:
    """Empty traces for ``n_actions × n_features`` weights with ``n_active`` features per state."""
    k = trace_length(gamma_lambda, max_steps, tolerance)
    # Between a visit and the next apply the list holds K + 1 generations of visits (ages 0..K).
    capacity = (k + 1) * n_active
    return Traces(
        decay=gamma_lambda ** np.arange(k, dtype=np.float64),
        last_visit=np.full((n_actions, n_features), -1, dtype=np.int64),
        live_actions=np.zeros(capacity, dtype=np.int64),
        live_features=np.zeros(capacity, dtype=np.int64),
        cursor=np.zeros(3, dtype=np.int64),
    )


@njit(cache=True, inline="always")
def clear_traces(traces: Traces) -> None:
    """E ← 0 (a cut after a non-greedy action, or a new episode)."""
    traces.cursor[0] = 0
    traces.cursor[2] = traces.cursor[1]


@njit(cache=True, inline="always")
def visit(traces: Traces, features: np.ndarray, action: int) -> None:
    """e(i) ← 1 for every feature i of (s, a): replacing traces.  Call once per step, before :func:`apply_traces`."""
    traces.cursor[1] += 1
    clock = traces.cursor[1]
    horizon = traces.decay.shape[0]
    for i in features:
        stamp = traces.last_visit[action, i]
        alive = stamp > traces.cursor[2] and clock - stamp <= horizon
        if not alive:
            n = traces.cursor[0]
            traces.live_actions[n] = action
            traces.live_features[n] = i
            traces.cursor[0] = n + 1
        traces.last_visit[action, i] = clock


@njit(cache=True, inline="always")
def apply_traces(traces: Traces, weights: np.ndarray, step: float) -> None:
    """θ ← θ + step · e, with step = αδ and e = (γλ)^age; traces K steps old are dropped."""
    clock = traces.cursor[1]
    horizon = traces.decay.shape[0]
    n = traces.cursor[0]
    j = 0
    while j < n:
        action = traces.live_actions[j]
        feature = traces.live_features[j]
        age = clock - traces.last_visit[action, feature]
        if age >= horizon:
            n -= 1
            traces.live_actions[j] = traces.live_actions[n]
            traces.live_features[j] = traces.live_features[n]
        else:
            weights[action, feature] += step * traces.decay[age]
            j += 1
    traces.cursor[0] = n
