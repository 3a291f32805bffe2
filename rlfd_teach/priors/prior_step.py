"""How a prior b(s, a) enters learning: the one place, for every learner.

Brys et al. (2015) use a prior b(s, a) -- Φᴰ (section 3) or HAT's value bonus (section
5.1) -- in two ways, and Wiewiora et al. (2003) add a third:

- **initialise**: Q₀(s, a) = b(s, a) ("Q₀(s,a) = Φᴰ(s,a)", section 3).  A table starts
  as a copy of b (:func:`initial_q_table`); a linear learner keeps θ₀ = 0 and adds b to
  θᵀφ(s, a) (:func:`value_with_prior`, the Q-value reuse the paper cites), which is the
  same thing in the tabular case -- or, the other reading under function approximation,
  starts from weights fitted so that θ₀ᵀφ ≈ b (:func:`fitted_weights_into`), which
  learning can then unlearn;
- **shape**: add Wiewiora's look-ahead advice F(s, a, s', a') = γ b(s', a') − b(s, a) to
  the reward (section 2.2, F^D with b = Φᴰ), with b(terminal, ·) = 0 so that an
  episode's shaping rewards telescope and the optimal policy is kept
  (:func:`shaping_reward`, :func:`shaped_target`);
- **look ahead**: act (and pick Q-learning's greedy a*) on Q(s, ·) + b(s, ·) instead of
  Q(s, ·) (:func:`acting_values_into`): with a state-action potential, shaping keeps the
  optimal policy only for an agent that acts on Q + b (Wiewiora et al. 2003).

Which of these a learner does is a :class:`~rlfd_teach.methods.PriorUse`.  The tabular,
linear (Cart Pole) and MiniMario learners all call these kernels, and so do the
student checks' references, so a change of how Φ enters learning is made here once.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .kernel import prior_values


@njit(cache=True, inline="always")
def shaping_reward(potential: float, next_potential: float, gamma: float, next_is_terminal: bool) -> float:
    """F = γΦ(s′, a′) − Φ(s, a), or γΦ(s′) − Φ(s); Φ of a terminal s′ counts as 0.

    Paper, section 2.2: Ng et al. (1999) F(s, a, s') = γΦ(s') − Φ(s) for a potential over
    states, Wiewiora et al. (2003) F(s, a, s', a') = γΦ(s', a') − Φ(s, a) over states and
    actions; section 3 uses F^D = γΦᴰ(s', a') − Φᴰ(s, a).

    Parameters
    ----------
    potential : float
        Φ(s, a) (or Φ(s)) of the state the transition leaves.
    next_potential : float
        Φ(s′, a′) (or Φ(s′)); ignored when ``next_is_terminal``.
    gamma : float
        The discount factor γ.
    next_is_terminal : bool
        s′ ends the episode by failure or success (not by a time limit).

    Returns
    -------
    float
        The shaping reward F.

    Examples
    --------
    >>> shaping_reward(0.25, 0.75, 1.0, False)  # towards the demonstration: a bonus
    0.5
    >>> shaping_reward(0.25, 0.75, 1.0, True)  # into a terminal state: Φ(s') = 0
    -0.25
    """
    if next_is_terminal:
        return -potential
    return gamma * next_potential - potential


@njit(cache=True)
def initial_q_table(prior: np.ndarray, use) -> np.ndarray:
    """Q₀(s, a) = b(s, a) when ``use.initialise`` (paper, section 3), else Q₀ = 0, as a new table.

    Examples
    --------
    >>> from rlfd_teach.methods import PriorUse
    >>> b = np.array([[0.5, 1.0]])
    >>> initial_q_table(b, PriorUse(initialise=True, shape=False, next_action_greedy=False, look_ahead=False))
    array([[0.5, 1. ]])
    >>> initial_q_table(b, PriorUse(initialise=False, shape=True, next_action_greedy=False, look_ahead=False))
    array([[0., 0.]])
    """
    return prior.copy() if use.initialise else np.zeros_like(prior)


@njit(cache=True, inline="always")
def value_with_prior(learned: float, prior_value: float, use) -> float:
    """Q(s, a) = θᵀφ(s, a) + b(s, a) when ``use.initialise`` (θ₀ = 0 gives Q₀ = b), else θᵀφ(s, a).

    The initialisation of a learner with function approximation: the paper points to the
    Q-value reuse of Taylor et al. (2007) for it.

    Examples
    --------
    >>> from rlfd_teach.methods import PriorUse
    >>> value_with_prior(0.25, 0.5, PriorUse(initialise=True, shape=False, next_action_greedy=False, look_ahead=False))
    0.75
    """
    return learned + prior_value if use.initialise else learned


@njit(cache=True, inline="always")
def acting_values_into(q_values: np.ndarray, prior_values: np.ndarray, use, out: np.ndarray) -> np.ndarray:
    """The values the agent acts on, into ``out``: Q(s, ·) + b(s, ·) with ``use.look_ahead``, else Q(s, ·).

    Wiewiora et al. (2003)'s look-ahead advice: ε-greedy and Q-learning's a* both use
    these values.  Returns ``out``.

    Examples
    --------
    >>> from rlfd_teach.methods import PriorUse
    >>> use = PriorUse(initialise=False, shape=True, next_action_greedy=True, look_ahead=True)
    >>> acting_values_into(np.array([-0.01, 0.0]), np.array([0.2, 0.1]), use, np.empty(2))
    array([0.19, 0.1 ])
    """
    for a in range(out.shape[0]):
        out[a] = q_values[a] + prior_values[a] if use.look_ahead else q_values[a]
    return out


@njit(cache=True, inline="always")
def shaped_target(reward: float, gamma: float, terminal: bool, next_q: np.ndarray, potential: float,
                  next_potentials: np.ndarray, next_action: int, best: int, use) -> float:
    """Q-learning's target r + F + γ Q(s′, a*), with Q(s′, ·) = 0 and b(s′, ·) = 0 when s′ is terminal.

    Paper, sections 2.1 and 2.2: δ = r + F + γ max_b Q(s′, b) − Q(s, a), where
    F = γ b(s′, a′) − b(s, a) (:func:`shaping_reward`) only when ``use.shape``.  a′ in F
    is ``best`` (a*, the greedy action of the acting values) when ``use.next_action_greedy``,
    else ``next_action``, the action taken next.

    Parameters
    ----------
    reward : float
        r, the environment's reward.
    gamma : float
        The discount factor γ.
    terminal : bool
        s′ ends the episode (failure or success; a time-out is not terminal).
    next_q : ndarray (n_actions,)
        Q(s′, ·); not read when ``terminal``.
    potential : float
        b(s, a).
    next_potentials : ndarray (n_actions,)
        b(s′, ·); not read when ``terminal``.
    next_action, best : int
        a′ (the action taken next) and a* (the action the target bootstraps from).
    use : PriorUse
        Whether to shape, and with which a′.

    Returns
    -------
    float

    Examples
    --------
    >>> from rlfd_teach.methods import PriorUse
    >>> use = PriorUse(initialise=False, shape=True, next_action_greedy=False, look_ahead=False)
    >>> shaped_target(0.0, 0.9, False, np.array([1.0, 2.0]), 0.5, np.array([1.0, 0.0]), 0, 1, use)
    2.2
    """
    target = reward
    if not terminal:
        target += gamma * next_q[best]
    if use.shape:
        advised = best if use.next_action_greedy else next_action
        next_potential = 0.0 if terminal else next_potentials[advised]
        target += shaping_reward(potential, next_potential, gamma, terminal)
    return target


@njit(cache=True)
def fitted_weights_into(coder, prior, weights: np.ndarray) -> None:
    """Add to ``weights`` a θ₀ with θ₀ᵀφ(s, a) ≈ b(s, a): each tile holds b at its centre / n_tilings.

    The second way to read "Q₀(s, a) = Φᴰ(s, a)" (section 3) under tile coding: instead of
    the fixed offset of :func:`value_with_prior`, the weights start at a fit of the prior,

        θ₀[a, i] = b(c_i, a) / n_tilings,    c_i the centre of tile i (clipped to [0, 1]ᵈ),

    so Q₀(s, a) = Σ_{i∈F(s)} θ₀[a, i] is the mean of b over the n_tilings tile centres
    around s: b smoothed at the tiles' scale, exact where b is flat.  Tile c of tiling t
    covers [(c − offset) / T, (c + 1 − offset) / T) in each dimension (T tiles per
    dimension, see :mod:`rlfd_teach.tiles`).

    Parameters
    ----------
    coder : rlfd_teach.tiles.TileCoder
    prior : rlfd_teach.priors.PriorSpec
        b(s, a) on states normalised to [0, 1]ᵈ.
    weights : ndarray of shape (n_actions, coder.n_features)
        Receives the fit (added in place).
    """
    n_dims = coder.offsets.shape[1]
    side = coder.tiles_per_dim + 1
    centre = np.empty(n_dims)
    values = np.empty(weights.shape[0])
    for t in range(coder.n_tilings):
        for local in range(coder.tiles_per_tiling):
            rest = local
            for i in range(n_dims):
                c = rest % side
                rest //= side
                x = (c + 0.5 - coder.offsets[t, i]) / coder.tiles_per_dim
                centre[i] = min(max(x, 0.0), 1.0)
            prior_values(prior, centre, values)
            for a in range(weights.shape[0]):
                weights[a, t * coder.tiles_per_tiling + local] += values[a] / coder.n_tilings
