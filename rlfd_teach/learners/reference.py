"""The textbook loop in plain Python: Watkins's Q(λ) with tile coding on Gymnasium's CartPole-v1.

This is what one writes first: a Gymnasium environment, NumPy for the tiles,
a dict of replacing traces.  It is the same algorithm as
:func:`rlfd_teach.learners.linear.cartpole_q_lambda` (same tile coder, same
replacing traces cut after non-greedy actions) but steps the real Gymnasium
env, so ``rlfd-teach bench`` uses it as the honest baseline for the kernel's speed.
"""

from __future__ import annotations

import numpy as np

from ..domains.cartpole import SPEC, CartPoleSpec, make_env, normalise
from .config import PAPER_LEARNER, TileCodedQLambda


def tile_indices(x: np.ndarray, offsets: np.ndarray, tiles_per_dim: int) -> list[int]:
    """The active tiles of a normalised state (see :mod:`rlfd_teach.tiles` for the layout)."""
    side = tiles_per_dim + 1
    coords = np.floor(np.clip(x, 0.0, 1.0) * tiles_per_dim + offsets).astype(np.int64)  # (n_tilings, d)
    strides = side ** np.arange(x.shape[0])
    return list(np.arange(offsets.shape[0]) * side ** x.shape[0] + coords @ strides)


def run_reference_q_lambda(n_episodes: int, learner: TileCodedQLambda = PAPER_LEARNER["cartpole"],
                           env_spec: CartPoleSpec = SPEC, seed: int = 0) -> np.ndarray:
    """Learn Cart Pole for ``n_episodes``; returns the steps balanced per episode."""
    from ..tiles import asymmetric_offsets

    rng = np.random.default_rng(seed)
    env = make_env(env_spec.max_steps)
    offsets = asymmetric_offsets(learner.n_tilings, 4)
    weights = np.zeros((2, learner.n_tilings * (learner.tiles_per_dim + 1) ** 4))
    decay = learner.gamma * learner.lam

    def q_values(tiles):
        return weights[:, tiles].sum(axis=1)

    def choose(q):
        if rng.random() < learner.epsilon:
            return int(rng.integers(2))
        return int(rng.choice(np.flatnonzero(q == q.max())))

    steps = np.zeros(n_episodes, dtype=np.int64)
    for episode in range(n_episodes):
        observation, _ = env.reset(seed=int(rng.integers(2**31)))
        tiles = tile_indices(normalise(observation), offsets, learner.tiles_per_dim)
        action = choose(q_values(tiles))
        traces: dict[tuple[int, int], float] = {}
        for t in range(env_spec.max_steps):
            observation, reward, terminated, truncated, _ = env.step(action)
            for i in tiles:
                traces[(action, i)] = 1.0  # replacing traces
            delta = reward - q_values(tiles)[action]
            if not terminated:
                next_tiles = tile_indices(normalise(observation), offsets, learner.tiles_per_dim)
                next_q = q_values(next_tiles)
                next_action = choose(next_q)
                delta += learner.gamma * next_q.max()
            for (a, i), e in traces.items():
                weights[a, i] += learner.alpha * delta * e
            if terminated or truncated:
                steps[episode] = t + 1
                break
            if next_q[next_action] < next_q.max():
                traces.clear()  # Watkins: cut after a non-greedy action
            else:
                traces = {k: e * decay for k, e in traces.items() if e * decay > 1e-8}
            tiles, action = next_tiles, next_action
    env.close()
    return steps
