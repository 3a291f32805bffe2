"""Stage 05 tasks: Φᴰ inside Q(λ) on Cart Pole (paper, sections 2.2, 3 and 5.1).

- ``q_value_reuse``: Q(s, ·) = θᵀφ(s, ·) (+ Φᴰ(s, ·) when initialising), so that θ₀ = 0 gives Q₀ = Φᴰ;
  the reference is the Cart Pole kernel's own :func:`~rlfd_teach.learners.linear.linear_q_into`.
- ``shaped_td_target``: r + F + γ max_b Q(s′, b) with F = γΦ(s′, a′) − Φ(s, a) and Φ(terminal) = 0;
  the reference is the learners' one prior step, :func:`~rlfd_teach.priors.prior_step.shaped_target`.
- ``look_ahead_action``: Wiewiora's look-ahead advice, argmax_a Q(s, a) + Φ(s, a); the reference is the
  prior step's :func:`~rlfd_teach.priors.prior_step.acting_values_into` with ``look_ahead`` and
  :func:`~rlfd_teach.learners.policy.greedy_action`.
"""

from __future__ import annotations

import numpy as np

from ...learners.linear import linear_q_into
from ...learners.policy import greedy_action, target_action
from ...methods import prior_use
from ...priors.prior_step import acting_values_into, shaped_target
from ..task import Check, Mistake, Task

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "05_rlfd_shaping"

# -- q_value_reuse ------------------------------------------------------------------------------------


def q_values_by_the_library(weights, tiles, prior, initialise):
    """Q(s, a) = Σ_{i∈F(s)} θ[a, i] (+ Φᴰ(s, a) when initialising), by the Cart Pole kernel."""
    weights, tiles, prior = (np.ascontiguousarray(weights, dtype=np.float64),
                             np.ascontiguousarray(tiles, dtype=np.int64), np.ascontiguousarray(prior, dtype=np.float64))
    use = prior_use(initialise=bool(initialise), shape=False)
    return linear_q_into(weights, tiles, prior, use, np.empty(len(prior)))


def _tile_coded(rng, n_actions=2, n_features=40, n_tilings=4, zero=False):
    weights = np.zeros((n_actions, n_features)) if zero else np.round(rng.normal(0.0, 0.3, (n_actions, n_features)), 3)
    tiles = np.sort(rng.choice(n_features, n_tilings, replace=False)).astype(np.int64)
    prior = np.round(rng.random(n_actions), 3)
    return weights, tiles, prior


def untrained_agents(rng):
    """θ₀ = 0 and initialising: Q₀(s, ·) = Φᴰ(s, ·) exactly."""
    return [(*_tile_coded(rng, zero=True), True) for _ in range(3)]


def not_initialising(rng):
    """RL, or a method that only shapes: Q(s, ·) = θᵀφ(s, ·), the prior does not enter Q."""
    return [(*_tile_coded(rng), False) for _ in range(3)]


def trained_agents(rng):
    """Learned weights, 2 actions (Cart Pole) and 3; only the active tiles' weights count."""
    return [(*_tile_coded(rng, n_actions=n_actions), initialise)
            for n_actions in (2, 3) for initialise in (True, False)]


def _sum_everything(weights, tiles, prior, initialise):
    return np.asarray(weights).sum(axis=1) + (np.asarray(prior) if initialise else 0.0)


def _mean_of_tiles(weights, tiles, prior, initialise):
    return q_values_by_the_library(np.asarray(weights) / len(tiles), tiles, prior, initialise)


_PRIOR_FORGOTTEN = Mistake(lambda weights, tiles, prior, initialise: q_values_by_the_library(weights, tiles, prior,
                                                                                              False),
                           "initialising by Q-value reuse adds Φᴰ(s, a) to θᵀφ(s, a): with θ₀ = 0 that is "
                           "Q₀(s, a) = Φᴰ(s, a)")
_PRIOR_ALWAYS = Mistake(lambda weights, tiles, prior, initialise: q_values_by_the_library(weights, tiles, prior, True),
                        "the prior is part of Q only when the method initialises (initialise=True); RL and "
                        "shape-only methods have Q(s, a) = θᵀφ(s, a)")
_ALL_FEATURES = Mistake(_sum_everything,
                        "φ(s) is binary with one active tile per tiling: sum θ[a, i] over the active tiles i "
                        "only, weights[a, tiles].sum()")
_MEAN = Mistake(_mean_of_tiles, "Q is the sum of the active tiles' weights, not their mean (α = 0.25/16 already "
                                "divides the step among the 16 tilings)")

q_value_reuse = Task(
    name="q_value_reuse",
    reference=q_values_by_the_library,
    parameters=("weights", "tiles", "prior", "initialise"),
    quantity="Q(s, ·)",
    where=lambda weights, tiles, prior, initialise: (f"for {len(prior)} actions, {len(tiles)} active tiles, "
                                                     f"initialise={bool(initialise)}"),
    checks=(
        Check("θ₀ = 0 gives Q₀(s, ·) = Φᴰ(s, ·)", untrained_agents, mistakes=(_PRIOR_FORGOTTEN,)),
        Check("without initialising, the prior is not part of Q", not_initialising,
              mistakes=(_PRIOR_ALWAYS, _ALL_FEATURES, _MEAN)),
        Check("learned weights: the active tiles' weights (+ Φᴰ)", trained_agents,
              mistakes=(_PRIOR_FORGOTTEN, _PRIOR_ALWAYS, _ALL_FEATURES, _MEAN)),
    ),
)


# -- shaped_td_target -----------------------------------------------------------------------------------

N_STATES = 5


def target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma, greedy_shaping=False):
    """The target r + F + γ max_b Q(s′, b): the learners' shaped target (section 2.1 and 2.2)."""
    q, phi = np.ascontiguousarray(q, dtype=np.float64), np.ascontiguousarray(phi, dtype=np.float64)
    use = prior_use(initialise=False, shape=True, next_action="greedy" if greedy_shaping else "taken")
    best = 0 if terminal else target_action(q[s_next], int(a_next))
    return shaped_target(float(r), float(gamma), bool(terminal), q[s_next], phi[s, a], phi[s_next], int(a_next), best,
                         use)


def _transition(rng, terminal, gamma, n_actions=2):
    """Random tables and one transition s, a → s′, a′ in which a′ is not the greedy action of Q(s′, ·)."""
    q = np.round(rng.uniform(-1.0, 0.0, (N_STATES, n_actions)), 3)
    phi = np.round(rng.random((N_STATES, n_actions)), 3)
    s, s_next = (int(x) for x in rng.choice(N_STATES, 2, replace=False))
    a = int(rng.integers(n_actions))
    a_next = int(np.argmin(q[s_next]))  # exploratory: a′ ≠ argmax_b Q(s′, b)
    r = -1.0 if terminal else 0.0
    return q, phi, s, a, r, s_next, a_next, terminal, gamma


def non_terminal_transitions(rng):
    """Cart Pole's γ = 1, Mario's γ = 0.9, 2 and 12 actions."""
    return [_transition(rng, False, gamma, n_actions) for gamma, n_actions in ((1.0, 2), (0.9, 2), (1.0, 2), (0.9, 12))]


def terminal_transitions(rng):
    """s′ ends the episode (the pole fell): Q(s′, ·) = 0 and Φ(s′, ·) = 0, whatever the tables say."""
    return [_transition(rng, True, gamma) for gamma in (1.0, 0.9, 1.0)]


def _forgot_terminal_potential(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma) + (
        gamma * phi[s_next][a_next] if terminal else 0.0)


def _bootstraps_from_terminal(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma) + (
        gamma * np.max(q[s_next]) if terminal else 0.0)


def _sarsa(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma) + (
        0.0 if terminal else gamma * (q[s_next][a_next] - np.max(q[s_next])))


def _no_shaping(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return target_by_the_library(q, np.zeros_like(phi), s, a, r, s_next, a_next, terminal, gamma)


def _swapped(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    shaped, plain = (target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma),
                     _no_shaping(q, phi, s, a, r, s_next, a_next, terminal, gamma))
    return plain - (shaped - plain)


def _undiscounted_potential(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return target_by_the_library(q, phi, s, a, r, s_next, a_next, terminal, gamma) + (
        0.0 if terminal else (1.0 - gamma) * phi[s_next][a_next])


_TERMINAL_POTENTIAL = Mistake(_forgot_terminal_potential,
                              "the potential of a terminal state is 0: on the last step F = −Φ(s, a), otherwise "
                              "how an episode ends earns potential and the optimal policy can change")
_TERMINAL_BOOTSTRAP = Mistake(_bootstraps_from_terminal,
                              "a terminal s′ has no future: Q(s′, ·) = 0, so the target does not add "
                              "γ max_b Q(s′, b) when terminal is True")
_TERMINAL_IGNORED = Mistake(lambda *args: _bootstraps_from_terminal(*args) + _forgot_terminal_potential(*args)
                            - target_by_the_library(*args),
                            "a terminal s′ is not like other states: Q(s′, ·) = 0 and Φ(s′, ·) = 0, so the target is "
                            "r − Φ(s, a)")
_GREEDY_ADVICE = Mistake(lambda *args: target_by_the_library(*args, greedy_shaping=True),
                         "F uses Φ(s′, a′) of the action a′ actually taken next (the library's default), not of the "
                         "greedy action argmax_b Q(s′, b)")
_SARSA = Mistake(_sarsa, "Q-learning bootstraps from max_b Q(s′, b), not from Q(s′, a′) of the action taken next "
                         "(that would be Sarsa)")
_NO_SHAPING = Mistake(_no_shaping, "the shaped target adds F = γΦ(s′, a′) − Φ(s, a) to the reward")
_SWAPPED = Mistake(_swapped, "the sign of F is reversed: F = γΦ(s′, a′) − Φ(s, a) rewards moving to higher potential")
_GAMMA_FORGOTTEN = Mistake(_undiscounted_potential, "γ multiplies the next potential: F = γΦ(s′, a′) − Φ(s, a)")


def _where_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    ending = "terminal" if terminal else "not terminal"
    return f"for s = {s}, a = {a}, r = {r:g}, s′ = {s_next} ({ending}), a′ = {a_next}, γ = {gamma:g}"


shaped_td_target = Task(
    name="shaped_td_target",
    reference=target_by_the_library,
    parameters=("q", "phi", "s", "a", "r", "s_next", "a_next", "terminal", "gamma"),
    quantity="target",
    where=_where_target,
    checks=(
        Check("r + γΦ(s′, a′) − Φ(s, a) + γ max_b Q(s′, b) for a non-terminal s′", non_terminal_transitions,
              mistakes=(_NO_SHAPING, _SWAPPED, _GREEDY_ADVICE, _SARSA, _GAMMA_FORGOTTEN), weight=2.0),
        Check("a terminal s′: Q(s′, ·) = 0 and Φ(s′, ·) = 0", terminal_transitions,
              mistakes=(_TERMINAL_POTENTIAL, _TERMINAL_BOOTSTRAP, _TERMINAL_IGNORED, _NO_SHAPING, _SWAPPED)),
    ),
)


# -- look_ahead_action -------------------------------------------------------------------------------------


def look_ahead_by_the_library(q_s, phi_s):
    """argmax_a Q(s, a) + Φ(s, a): the learners' acting values with look-ahead advice, then the greedy action."""
    q_s, phi_s = np.ascontiguousarray(q_s, dtype=np.float64), np.ascontiguousarray(phi_s, dtype=np.float64)
    use = prior_use(initialise=False, shape=True, next_action="greedy", look_ahead=True)
    acting = acting_values_into(q_s, phi_s, use, np.empty(len(q_s)))
    return greedy_action(acting)  # the inputs have no ties, so no random tie-break is drawn


def advice_overturns_q(rng):
    """Q(s, ·) prefers one action by a little, Φ(s, ·) the other by a lot (the Cart Pole situation)."""
    cases = []
    for _ in range(3):
        q_s = np.round(-rng.uniform(0.0, 0.05, 2), 4)
        phi_s = np.round(rng.uniform(0.0, 0.2, 2), 4)
        worse = int(np.argmin(q_s))
        phi_s[worse] += 0.7
        cases.append((q_s, phi_s))
    return cases


def q_overturns_advice(rng):
    """Near failure the true values differ by more than the advice: Q(s, ·) decides."""
    cases = []
    for _ in range(3):
        phi_s = np.round(rng.uniform(0.3, 0.6, 2), 4)
        q_s = np.round(-rng.uniform(0.0, 0.05, 2), 4)
        q_s[int(np.argmax(phi_s))] -= 0.8
        cases.append((q_s, phi_s))
    return cases


def random_values(rng):
    """Random Q and Φ for Cart Pole's 2 actions and Mario's 12."""
    return [(np.round(rng.uniform(-1.0, 0.0, n), 4), np.round(rng.random(n), 4)) for n in (2, 2, 2, 2, 12, 12, 12)]


_Q_ALONE = Mistake(lambda q_s, phi_s: look_ahead_by_the_library(q_s, np.zeros_like(phi_s)),
                   "look-ahead advice acts on Q(s, a) + Φ(s, a): acting on Q alone follows Q* − Φ and avoids the "
                   "advised actions")
_PHI_ALONE = Mistake(lambda q_s, phi_s: look_ahead_by_the_library(np.zeros_like(q_s), phi_s),
                     "the advice is added to Q, it does not replace it: argmax_a Q(s, a) + Φ(s, a)")
_MINUS = Mistake(lambda q_s, phi_s: look_ahead_by_the_library(q_s, -np.asarray(phi_s)),
                 "add the potential, don't subtract it: the shaped Q tends to Q* − Φ, so Q* = Q + Φ")
_VALUE = Mistake(lambda q_s, phi_s: float(np.max(np.asarray(q_s) + np.asarray(phi_s))),
                 "return the action (an index, np.argmax), not the largest value")

look_ahead_action = Task(
    name="look_ahead_action",
    reference=look_ahead_by_the_library,
    parameters=("q_s", "phi_s"),
    quantity="action",
    where=lambda q_s, phi_s: f"with {len(q_s)} actions",
    checks=(
        Check("the advice can overturn a small difference in Q", advice_overturns_q,
              mistakes=(_Q_ALONE, _MINUS, _VALUE)),
        Check("a large difference in Q overturns the advice", q_overturns_advice, mistakes=(_PHI_ALONE, _VALUE)),
        Check("random Q and Φ (2 and 12 actions)", random_values, mistakes=(_Q_ALONE, _PHI_ALONE, _MINUS, _VALUE)),
    ),
)
