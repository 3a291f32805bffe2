"""Demonstrators: policies ``policy(observation) -> action`` that :func:`~rlfd_teach.demos.record` can record.

- :func:`hand_coded_cartpole`, a fixed linear controller for Cart Pole;
- :class:`RandomPolicy`, uniformly random actions (the weakest possible teacher).

The paper's Cart Pole demonstrator, "an RL agent that learned a near-optimal policy
with the same setup as the RL baseline agent" (section 5.1, footnote 3), lives in
:mod:`rlfd_teach.demonstrators.cartpole`.
"""

from __future__ import annotations

import numpy as np

from ..validation import check_int

#: Gains of :func:`hand_coded_cartpole` on (x, ẋ, θ, θ̇).
CARTPOLE_GAINS = np.array([0.05, 0.2, 1.0, 0.3])


def hand_coded_cartpole(observation) -> int:
    """Push the cart under the falling pole: action 1 (right) when w · (x, ẋ, θ, θ̇) > 0.

    The θ and θ̇ terms push towards the side the pole leans and falls to.  The small
    x and ẋ terms keep the cart on the track: to come back from the right, the cart
    must first push further right so that the pole leans left, hence the same sign.
    It balances for the whole 500-step episode, also with 5% random moves.

    Parameters
    ----------
    observation : array_like of shape (4,)
        A raw Cart Pole state (x, ẋ, θ, θ̇).

    Returns
    -------
    int
        0 (push left) or 1 (push right).

    Examples
    --------
    >>> hand_coded_cartpole([0.0, 0.0, 0.05, 0.0])  # the pole leans right
    1
    """
    return int(np.dot(CARTPOLE_GAINS, observation) > 0.0)


class RandomPolicy:
    """Uniformly random actions, drawn from a seeded generator.

    Parameters
    ----------
    n_actions : int
    seed : int

    Examples
    --------
    >>> policy = RandomPolicy(n_actions=2, seed=0)
    >>> [policy(None) for _ in range(5)]
    [1, 1, 1, 0, 0]
    """

    name = "random"

    def __init__(self, n_actions: int, seed: int):
        self.n_actions = check_int("n_actions", n_actions, 1)
        self.seed = check_int("seed", seed, 0)
        self._rng = np.random.default_rng(self.seed)

    def __call__(self, observation) -> int:
        """The action for ``observation``: uniformly random."""
        return int(self._rng.integers(self.n_actions))

    def __repr__(self) -> str:
        return f"RandomPolicy(n_actions={self.n_actions}, seed={self.seed})"
