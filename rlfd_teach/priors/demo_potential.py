"""Φᴰ, the demonstration potential of section 3.

"we use a non-normalized multi-variate Gaussian to calculate similarity between
state-action pairs. [...] if two state-action pairs differ in the action, their
similarity is zero, otherwise":

    g(s, sᵈ, Σ) = exp(−½ (s − sᵈ)ᵀ Σ⁻¹ (s − sᵈ)),        Σ = σI,

so g = exp(−‖s − sᵈ‖² / (2σ)): σ is a *variance* (at distance 1, g = exp(−1/(2σ)),
0.3679 for σ = 0.5).  "we look through the set of demonstrations, and find the sample
with the same action that yields the highest similarity":

    Φᴰ(s, a) = max_{(sᵈ, a)} g(s, sᵈ, Σ).

"the potential function is piecewise Gaussian, a landscape with mountain ranges along
the demonstrated trajectories, and flat plains where no demonstrations were provided".
"""

from __future__ import annotations

import math
import sys

import numpy as np

from ..demos.demonstration import check_actions
from ..validation import check_array, check_int, check_positive
from .base import Prior
from .kdtree import build_kd_forest
from .spec import KIND_DEMO_POTENTIAL, PriorSpec, make_spec

#: At most this many floats in one block of pairwise differences in :meth:`DemoPotential.values`.
BLOCK_SIZE = 1 << 20
#: σ must lie between about these bounds for 1/(2σ) to be a finite, non-zero float: below,
#: 0 · 1/(2σ) would be NaN at sᵈ itself; above, ∞ · 1/(2σ) would be NaN for an undemonstrated action.
SMALLEST_SIGMA, LARGEST_SIGMA = 0.5 / sys.float_info.max, sys.float_info.max / 2
SIGMA_HINT = "sigma is the variance of Σ = σI (the paper uses 0.2 in Cart Pole, 0.5 in Mario)"


class DemoPotential(Prior):
    """Φᴰ(s, a) = max over demonstrated (sᵈ, a) of exp(−‖s − sᵈ‖² / (2σ)).

    Parameters
    ----------
    states : array_like of shape (n, d)
        Demonstrated states, already normalised to [0, 1] (``domain.normalise``).
    actions : array_like of int, shape (n,)
        The demonstrated action in each state.
    sigma : float > 0
        σ of Σ = σI, a **variance** (the paper: 0.2 in Cart Pole, 0.5 in Mario).
    n_actions : int
        Size of the action set; Φᴰ(s, a) = 0 for an action a never demonstrated.

    Notes
    -----
    :meth:`values` evaluates the paper's formula as written (every demonstrated
    sample); :meth:`spec` hands the learners' kernel a k-d tree per action, which
    finds the same maximum with one nearest-neighbour search (section 6).  Calling
    the potential, ``phi(s, a)``, and :meth:`table` use that kernel too.  Both paths
    compute exp(−‖s − sᵈ‖² · 1/(2σ)) with the same 1/(2σ), so σ must leave 1/(2σ) a
    finite, non-zero float (σ between about 2.8e-309 and 9e307).

    References
    ----------
    Brys et al., "Reinforcement Learning from Demonstration through Shaping",
    IJCAI 2015, section 3 (Φᴰ) and section 6 (k-d tree).

    Examples
    --------
    >>> phi = DemoPotential(states=[[0.0, 0.0]], actions=[1], sigma=0.5, n_actions=2)
    >>> phi([0.0, 0.0], 1)  # a demonstrated state-action pair
    1.0
    >>> round(phi([1.0, 0.0], 1), 4)  # distance 1: exp(-1 / (2 * 0.5))
    0.3679
    >>> phi([0.0, 0.0], 0)  # action 0 was never demonstrated
    0.0
    """

    def __init__(self, states, actions, sigma, n_actions):
        self.sigma = check_positive("sigma", sigma, hint=SIGMA_HINT)
        self.inv_two_sigma = 1.0 / (2.0 * self.sigma)
        if not (math.isfinite(self.inv_two_sigma) and self.inv_two_sigma > 0.0):
            raise ValueError(
                f"sigma must lie between about {SMALLEST_SIGMA:.3g} and {LARGEST_SIGMA:.3g}, where 1/(2σ) is a "
                f"finite, non-zero float (got {self.sigma:g}); {SIGMA_HINT}"
            )
        self.n_actions = check_int("n_actions", n_actions, 1)
        states = check_array("states", states, ndim=2, hint="one row per demonstrated state")
        if len(states) == 0:
            raise ValueError("the demonstration is empty (states has no rows); Φᴰ needs at least one demonstrated pair")
        if states.shape[1] == 0:
            raise ValueError(
                f"states must have at least one column (got shape {states.shape}); one column per state variable"
            )
        self.n_dims = states.shape[1]
        self.states = self.check_states(states).copy()
        self.actions = check_actions(actions, self.n_actions, len(states)).copy()
        self.states.flags.writeable = False
        self.actions.flags.writeable = False
        self._spec = make_spec(
            KIND_DEMO_POTENTIAL,
            self.n_actions,
            self.n_dims,
            forest=build_kd_forest(self.states, self.actions, self.n_actions),
            inv_two_sigma=self.inv_two_sigma,
        )

    def values(self, states) -> np.ndarray:
        """Φᴰ(s, a) for a batch of normalised states and every action: shape (n, n_actions)."""
        states = self.check_states(states)
        potential = np.zeros((len(states), self.n_actions))
        for action in range(self.n_actions):
            demonstrated = self.states[self.actions == action]  # the pairs (sᵈ, a) with this action
            if len(demonstrated) == 0:
                continue  # "flat plains": Φᴰ(s, a) = 0
            rows_per_block = max(1, BLOCK_SIZE // demonstrated.size)
            for first in range(0, len(states), rows_per_block):
                block = states[first : first + rows_per_block]
                squared_distance = sum(  # ‖s − sᵈ‖², summed coordinate by coordinate as the kernel does
                    (block[:, np.newaxis, k] - demonstrated[np.newaxis, :, k]) ** 2 for k in range(self.n_dims))
                with np.errstate(over="ignore"):  # a product beyond the largest float is +inf: g = 0, as it should be
                    similarity = np.exp(-squared_distance * self.inv_two_sigma)  # g(s, sᵈ, σI) = exp(−‖s − sᵈ‖² / 2σ)
                potential[first : first + rows_per_block, action] = similarity.max(axis=1)
        return potential

    def spec(self) -> PriorSpec:
        """Kind 1: the k-d forest of demonstrated states (one tree per action) and 1/(2σ)."""
        return self._spec

    def __repr__(self) -> str:
        return (f"DemoPotential(n_samples={len(self.states)}, n_dims={self.n_dims}, sigma={self.sigma}, "
                f"n_actions={self.n_actions})")
