"""Stage 04 tasks: the similarity g, the demonstration potential Φᴰ (section 3), the shaping reward F.

The references are the library's: :class:`~rlfd_teach.priors.DemoPotential` (and
g(s, sᵈ, σI) is Φᴰ of a demonstration with the single pair (sᵈ, 0)), and
:func:`~rlfd_teach.priors.shaping_reward`.
"""

from __future__ import annotations

import numpy as np

from ...priors import DemoPotential
from ...priors import shaping_reward as library_shaping_reward
from ..task import Check, Mistake, Task

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "04_demo_potential"

SIGMA_IS_A_VARIANCE = ("Σ = σI makes σ the variance, not the standard deviation: "
                       "g = exp(−‖s − sᵈ‖² / (2σ)), with σ, not σ², under the square")


def similarity_by_the_library(s, s_d, sigma):
    """g(s, sᵈ, Σ = σI) = exp(−‖s − sᵈ‖² / (2σ)), computed by the library's Φᴰ."""
    return DemoPotential(states=[s_d], actions=[0], sigma=sigma, n_actions=1)(s, 0)


def potential_by_the_library(s, a, demo_states, demo_actions, sigma):
    """Φᴰ(s, a) = max over demonstrated (sᵈ, a) of g(s, sᵈ, σI), computed by the library."""
    n_actions = int(max(np.max(demo_actions), a)) + 1
    return DemoPotential(demo_states, demo_actions, sigma, n_actions)(s, a)


# -- gaussian_similarity ---------------------------------------------------------------------------

def identical_states(rng):
    """S = sᵈ in 1, 2 and 4 dimensions, with random σ: g = 1."""
    return [(state, state.copy(), round(rng.uniform(0.05, 1.0), 2)) for state in (rng.random(n) for n in (1, 2, 4))]


def several_distances(rng):
    """States s and sᵈ at distances 1, 0.4, 0.3 and 1.2 in a random direction, with Cart Pole's σ = 0.2 and a large one.

    At distance 1 alone ‖s − sᵈ‖ = ‖s − sᵈ‖², so an un-squared norm would pass; the pairs are chosen so that
    every mistake below gives its own value (σ = 0.5 would make σ² = σ/2, distance 0.5 make d/2 = d²).
    """
    pairs = []
    for n, distance, sigma in ((1, 1.0, 0.2), (2, 0.4, 0.2), (4, 0.3, 2.0), (4, 1.2, 0.2)):
        direction = rng.uniform(0.5, 1.0, n)  # positive, so both states stay in [0, 1]
        pairs.append((np.zeros(n), distance * direction / np.linalg.norm(direction), sigma))
    return pairs


def random_state_pairs(rng):
    """Random normalised 4-D states and σ."""
    return [(rng.random(4), rng.random(4), round(rng.uniform(0.05, 1.0), 2)) for _ in range(20)]


_SIGMA_AS_STANDARD_DEVIATION = Mistake(lambda s, s_d, sigma: similarity_by_the_library(s, s_d, sigma**2),
                                       SIGMA_IS_A_VARIANCE)
_NO_HALF = Mistake(lambda s, s_d, sigma: similarity_by_the_library(s, s_d, sigma / 2),
                   "the exponent is −½ (s − sᵈ)ᵀ Σ⁻¹ (s − sᵈ): divide ‖s − sᵈ‖² by 2σ, not by σ")
_POSITIVE_EXPONENT = Mistake(lambda s, s_d, sigma: 1.0 / similarity_by_the_library(s, s_d, sigma),
                             "the exponent is negative: similarity must fall as the states move apart")
_UNSQUARED_NORM = Mistake(lambda s, s_d, sigma: similarity_by_the_library(s, s_d, sigma * np.linalg.norm(s - s_d))
                          if np.any(s != s_d) else 1.0,
                          "the exponent holds the *squared* distance: g = exp(−‖s − sᵈ‖² / (2σ)), "
                          "e.g. np.sum((s - s_d) ** 2), not np.linalg.norm(s - s_d)")
def _square_of_the_sum(s, s_d, sigma):
    """exp(−(Σ_i (s_i − sᵈ_i))² / (2σ)): the library's g with σ rescaled by ‖s − sᵈ‖² / (Σ_i (s_i − sᵈ_i))²."""
    total = float(np.sum(np.asarray(s) - np.asarray(s_d)))
    if total == 0.0:
        return 1.0
    return similarity_by_the_library(s, s_d, sigma * float(np.sum((np.asarray(s) - np.asarray(s_d)) ** 2)) / total**2)


_SQUARE_OF_THE_SUM = Mistake(_square_of_the_sum,
                             "the squared distance is the sum of the squares, Σ_i (s_i − sᵈ_i)², not the square of "
                             "the sum: np.sum((s - s_d) ** 2), not np.sum(s - s_d) ** 2")
_NORMALISED = Mistake(lambda s, s_d, sigma: (similarity_by_the_library(s, s_d, sigma)
                                             * (2 * np.pi * sigma) ** (-len(s) / 2)),
                      "the paper's Gaussian is not normalised: drop the factor (2πσ)^(−n/2), so that g = 1 at s = sᵈ")

gaussian_similarity = Task(
    name="gaussian_similarity",
    reference=similarity_by_the_library,
    parameters=("s", "s_d", "sigma"),
    quantity="similarity",
    where=lambda s, s_d, sigma: f"at distance {np.linalg.norm(s - s_d):.3g} with σ = {sigma:g}",
    checks=(
        Check("identical states have similarity 1", identical_states, mistakes=(_NORMALISED,)),
        Check("σ is the variance of Σ = σI (states at several distances)", several_distances,
              mistakes=(_SIGMA_AS_STANDARD_DEVIATION, _UNSQUARED_NORM, _NO_HALF, _POSITIVE_EXPONENT, _NORMALISED,
                        _SQUARE_OF_THE_SUM)),
        Check("random normalised states in [0, 1]⁴", random_state_pairs,
              mistakes=(_SIGMA_AS_STANDARD_DEVIATION, _UNSQUARED_NORM, _NO_HALF, _POSITIVE_EXPONENT, _NORMALISED,
                        _SQUARE_OF_THE_SUM)),
    ),
)


# -- demo_potential ----------------------------------------------------------------------------------

def _demonstration(rng, n_samples=8, n_dims=2, n_actions=2):
    return rng.random((n_samples, n_dims)), rng.integers(0, n_actions, n_samples)


def demonstrated_pairs(rng):
    """Each query is a demonstrated pair itself: Φᴰ = 1."""
    cases = []
    for _ in range(3):
        states, actions = _demonstration(rng)
        i = rng.integers(len(states))
        cases.append((states[i].copy(), int(actions[i]), states, actions, 0.2))
    return cases


def other_action_pairs(rng):
    """A demonstrated state queried with the other action, whose one sample lies far away.

    With a single sample of the queried action, its max, sum and mean agree, so only a potential that
    counts the other action's samples fails here (a sum instead of the max is the next check's).
    """
    cases = []
    for _ in range(3):
        states = np.vstack([rng.uniform(0.0, 0.2, (4, 2)), rng.uniform(0.8, 1.0, (1, 2))])
        actions = np.array([0, 0, 0, 0, 1])
        cases.append((states[rng.integers(4)].copy(), 1, states, actions, 0.05))
    return cases


def between_same_action_samples(rng):
    """Queries with several same-action samples nearby, where max, sum and mean differ."""
    cases = []
    for _ in range(3):
        states, actions = _demonstration(rng, n_samples=6)
        actions[:3] = 0
        cases.append((rng.random(2), 0, states, actions, 0.5))
    return cases


def never_demonstrated_action(rng):
    """Action 1 appears nowhere in the demonstration: Φᴰ(s, 1) = 0."""
    states, _ = _demonstration(rng, n_samples=5)
    return [(rng.random(2), 1, states, np.zeros(5, dtype=np.int64), sigma) for sigma in (0.2, 0.5)]


def random_cartpole_like(rng):
    """Four state variables, two actions and the paper's Cart Pole σ = 0.2."""
    cases = []
    for _ in range(12):
        states, actions = _demonstration(rng, n_samples=int(rng.integers(5, 30)), n_dims=4)
        cases.append((rng.random(4), int(rng.integers(2)), states, actions, 0.2))
    return cases


def _ignoring_the_action(s, a, demo_states, demo_actions, sigma):
    return potential_by_the_library(s, a, demo_states, np.full(len(demo_actions), a), sigma)


def _each_sample(s, a, demo_states, demo_actions, sigma):
    return [potential_by_the_library(s, a, demo_states[i:i + 1], demo_actions[i:i + 1], sigma)
            for i in range(len(demo_states)) if demo_actions[i] == a]


_IGNORES_ACTION = Mistake(_ignoring_the_action,
                          "only samples demonstrated with the same action a count: the similarity of "
                          "state-action pairs that differ in the action is zero")
_SUM = Mistake(lambda *args: float(np.sum(_each_sample(*args))),
               "Φᴰ(s, a) is the max over the same-action samples, not their sum")
_MEAN = Mistake(lambda *args: float(np.mean(_each_sample(*args))) if _each_sample(*args) else 0.0,
                "Φᴰ(s, a) is the max over the same-action samples, not their mean")


def _unsquared(s, a, demo_states, demo_actions, sigma):
    """The max over the same-action samples of exp(−‖s − sᵈ‖ / (2σ)): the library's g with σ·‖s − sᵈ‖ for σ."""
    return max((similarity_by_the_library(s, s_d, sigma * max(np.linalg.norm(s - s_d), 1e-300))
                for s_d, a_d in zip(demo_states, demo_actions) if a_d == a), default=0.0)


_POTENTIAL_UNSQUARED = Mistake(_unsquared, "the exponent holds the *squared* distance: g = exp(−‖s − sᵈ‖² / (2σ)), "
                                           "e.g. np.sum((s - s_d) ** 2), not np.linalg.norm(s - s_d)")
_POTENTIAL_SIGMA = Mistake(lambda s, a, states, actions, sigma: potential_by_the_library(s, a, states, actions,
                                                                                     sigma**2),
                           SIGMA_IS_A_VARIANCE)
_NEVER_DEMONSTRATED_HINT = ("when no sample was demonstrated with action a, there is nothing to take the max over "
                            "and Φᴰ(s, a) = 0: the paper's 'flat plains where no demonstrations were provided'")


def _where_potential(s, a, demo_states, demo_actions, sigma):
    same = int(np.sum(np.asarray(demo_actions) == a))
    return f"for action {a} with σ = {sigma:g}, where {same} of {len(demo_actions)} samples have action {a}"


demo_potential = Task(
    name="demo_potential",
    reference=potential_by_the_library,
    parameters=("s", "a", "demo_states", "demo_actions", "sigma"),
    quantity="potential",
    where=_where_potential,
    checks=(
        Check("a demonstrated pair has potential 1", demonstrated_pairs, mistakes=(_SUM, _MEAN)),
        Check("only samples with the same action count", other_action_pairs,
              mistakes=(_IGNORES_ACTION, _POTENTIAL_SIGMA)),
        Check("Φᴰ is the max over same-action samples", between_same_action_samples,
              mistakes=(_SUM, _MEAN, _IGNORES_ACTION, _POTENTIAL_SIGMA, _POTENTIAL_UNSQUARED)),
        Check("an action never demonstrated has potential 0", never_demonstrated_action,
              mistakes=(_IGNORES_ACTION,), hint=_NEVER_DEMONSTRATED_HINT),
        Check("random Cart Pole-like demonstrations (σ = 0.2)", random_cartpole_like,
              mistakes=(_POTENTIAL_SIGMA, _POTENTIAL_UNSQUARED, _IGNORES_ACTION, _SUM, _MEAN)),
    ),
)


# -- shaping_reward ----------------------------------------------------------------------------------

def _potentials(rng):
    return round(float(rng.random()), 3), round(float(rng.random()), 3)


def non_terminal_transitions(rng):
    """Random potentials, with Cart Pole's γ = 1, Mario's γ = 0.9 and a random γ."""
    return [(*_potentials(rng), gamma, False) for gamma in (1.0, 0.9, 0.99, round(float(rng.uniform(0.5, 1)), 2))]


def terminal_transitions(rng):
    """s′ ends the episode, so Φ(s′, a′) counts as 0 whatever the potential function says."""
    return [(*_potentials(rng), gamma, True) for gamma in (1.0, 0.9)]


def _where_shaping(potential, next_potential, gamma, next_is_terminal):
    ending = ", s′ terminal" if next_is_terminal else ""
    return f"for Φ(s, a) = {potential:g}, Φ(s′, a′) = {next_potential:g}, γ = {gamma:g}{ending}"


_SWAPPED = Mistake(lambda *args: -library_shaping_reward(*args),
                   "the sign is reversed: F = γΦ(s′, a′) − Φ(s, a) rewards moving to higher potential")
_NO_GAMMA = Mistake(lambda p, q, gamma, terminal: library_shaping_reward(p, q, 1.0, terminal),
                    "γ multiplies the next potential: F = γΦ(s′, a′) − Φ(s, a)")
_GAMMA_ON_BOTH = Mistake(lambda p, q, gamma, terminal: library_shaping_reward(gamma * p, q, gamma, terminal),
                         "only the next potential is discounted: F = γΦ(s′, a′) − Φ(s, a), not γ(Φ(s′, a′) − Φ(s, a))")
_TERMINAL_IGNORED = Mistake(lambda p, q, gamma, terminal: library_shaping_reward(p, q, gamma, False),
                            "the potential of a terminal state is 0, so F = −Φ(s, a) on the last step; otherwise "
                            "the shaping rewards of an episode no longer sum to −Φ(s₀, a₀) and the optimal policy "
                            "can change")

shaping_reward = Task(
    name="shaping_reward",
    reference=library_shaping_reward,
    parameters=("potential", "next_potential", "gamma", "next_is_terminal"),
    quantity="shaping reward",
    where=_where_shaping,
    checks=(
        Check("F = γΦ(s′, a′) − Φ(s, a) for a non-terminal s′", non_terminal_transitions,
              mistakes=(_SWAPPED, _NO_GAMMA, _GAMMA_ON_BOTH)),
        Check("the potential of a terminal state is 0", terminal_transitions,
              mistakes=(_TERMINAL_IGNORED, _SWAPPED)),
    ),
)
