"""Stage 03 tasks: potential-based shaping of an MDP's rewards, along an episode, and its Q* (paper, section 2.2).

The references are the library's :func:`~rlfd_teach.priors.shaping_reward`
(F = γΦ(s′) − Φ(s), or γΦ(s′, a′) − Φ(s, a), with Φ(terminal) = 0) applied to
every transition of a table or an episode, and
:func:`~rlfd_teach.domains.gridworld.value_iteration` of the shaped problem.
"""

from __future__ import annotations

import numpy as np

from ...domains.gridworld import build_mdp, value_iteration
from ...priors import shaping_reward
from ..compare import Tolerance
from ..task import Check, Mistake, Symptom, Task, different_shape

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "03_reward_shaping"

# -- shaped_rewards ----------------------------------------------------------------------------------------------------


def shaped_rewards_by_the_library(reward, potential, gamma, terminal):
    """R_F(s, a, s′) = R(s, a, s′) + γΦ(s′) − Φ(s) for every transition, Φ(terminal) = 0 (Ng et al. 1999).

    Each F is the library's :func:`~rlfd_teach.priors.shaping_reward`; a terminal
    s′ counts as potential 0, and so does a terminal s (its potential is 0 wherever
    it appears).
    """
    reward = np.array(reward, dtype=np.float64)
    terminal = np.asarray(terminal, dtype=bool)
    phi = np.where(terminal, 0.0, np.asarray(potential, dtype=np.float64))
    n_states, n_actions, _ = reward.shape
    for s in range(n_states):
        for a in range(n_actions):
            for s_next in range(n_states):
                reward[s, a, s_next] += shaping_reward(phi[s], phi[s_next], float(gamma), bool(terminal[s_next]))
    return reward


def _shaping_only(reward, potential, gamma, terminal):
    return shaped_rewards_by_the_library(reward, potential, gamma, terminal) - np.asarray(reward)


_TERMINAL_KEEPS_POTENTIAL = Mistake(
    lambda reward, potential, gamma, terminal: shaped_rewards_by_the_library(reward, potential, gamma,
                                                                             np.zeros_like(terminal)),
    "the potential of a terminal state is 0: F = γ·0 − Φ(s) on a transition into it. Otherwise an episode's "
    "shaping rewards no longer telescope to −Φ(s₀), and the optimal policy can change")
_SIGN_REVERSED = Mistake(lambda reward, *args: 2 * np.asarray(reward) - shaped_rewards_by_the_library(reward, *args),
                         "the sign is reversed: F = γΦ(s′) − Φ(s) rewards moving to higher potential")
_GAMMA_MISSING = Mistake(lambda reward, potential, gamma, terminal: shaped_rewards_by_the_library(reward, potential,
                                                                                                 1.0, terminal),
                         "γ multiplies the next potential: F = γΦ(s′) − Φ(s); without it the guarantee of Ng et al. "
                         "holds only for γ = 1")
_GAMMA_ON_BOTH = Mistake(lambda reward, potential, gamma, terminal: (
    np.asarray(reward) + gamma * _shaping_only(reward, potential, 1.0, terminal)),
    "only the next potential is discounted: F = γΦ(s′) − Φ(s), not γ(Φ(s′) − Φ(s))")
_NOT_ADDED = Mistake(_shaping_only, "the shaped reward is R + F: add the shaping reward to the environment's reward")
_STATES_SWAPPED = Mistake(lambda reward, *args: np.asarray(reward) + np.swapaxes(_shaping_only(reward, *args), 0, 2),
                          "reward[s, a, s′] has s on its first axis and s′ on its last: F = γΦ(s′) − Φ(s) is "
                          "γ·phi[np.newaxis, np.newaxis, :] − phi[:, np.newaxis, np.newaxis], not the other way round")


def _terminal_zero_only_as_next(reward, potential, gamma, terminal):
    """Φ(s′) = 0 for a terminal s′, but a terminal s keeps its potential in −Φ(s)."""
    terminal = np.asarray(terminal, dtype=bool)
    shaped = shaped_rewards_by_the_library(reward, potential, gamma, terminal)
    shaped[terminal] -= np.asarray(potential, dtype=np.float64)[terminal][:, None, None]
    return shaped


_TERMINAL_AS_SOURCE = Mistake(_terminal_zero_only_as_next,
                              "the potential of a terminal state is 0 wherever it appears, also as s: the rows "
                              "reward[terminal, :, :] get F = γΦ(s′) − 0")
_SHAPING_MISTAKES = (_SIGN_REVERSED, _GAMMA_MISSING, _GAMMA_ON_BOTH, _NOT_ADDED, _STATES_SWAPPED)


def _reward_table(rng, n_states, n_actions):
    return np.round(rng.choice([0.0, 0.0, 1.0, -1.0], size=(n_states, n_actions, n_states)), 2)


def without_terminal_states(rng):
    """Random reward tables and potentials of 3 to 5 states, none terminal."""
    cases = []
    for n_states, gamma in ((3, 0.9), (4, 0.99), (5, 0.5)):
        potential = np.round(rng.uniform(-1.0, 1.0, n_states), 2)
        cases.append((_reward_table(rng, n_states, 2), potential, gamma, np.zeros(n_states, dtype=bool)))
    return cases


def with_terminal_states(rng):
    """The last state is terminal, and the potential function gives it a value that must be ignored."""
    cases = []
    for n_states, gamma in ((3, 0.9), (4, 0.9), (5, 0.95)):
        potential = np.round(rng.uniform(0.2, 1.0, n_states), 2)
        terminal = np.arange(n_states) == n_states - 1
        cases.append((_reward_table(rng, n_states, 2), potential, gamma, terminal))
    return cases


def _where_table(reward, potential, gamma, terminal):
    n_terminal = int(np.count_nonzero(terminal))
    return (f"for {np.shape(reward)[0]} states ({n_terminal} terminal) with Φ = "
            f"[{', '.join(f'{p:g}' for p in np.asarray(potential))}] and γ = {gamma:g}")


shaped_rewards = Task(
    name="shaped_rewards",
    reference=shaped_rewards_by_the_library,
    parameters=("reward", "potential", "gamma", "terminal"),
    quantity="shaped rewards",
    where=_where_table,
    checks=(
        Check("R_F = R + γΦ(s′) − Φ(s)", without_terminal_states, mistakes=_SHAPING_MISTAKES),
        Check("the potential of a terminal state is 0", with_terminal_states,
              mistakes=(_TERMINAL_KEEPS_POTENTIAL, _TERMINAL_AS_SOURCE, *_SHAPING_MISTAKES)),
    ),
)


# -- episode_shaping_rewards -------------------------------------------------------------------------------------------


def _episode_shaping(potential, states, actions, gamma, next_potential):
    """F_t = shaping_reward(Φ(s_t, a_t), next_potential(t), γ, s_{t+1} terminal) for t = 0 … T − 1."""
    n_steps = len(states) - 1
    return np.array([shaping_reward(float(potential[states[t], actions[t]]), float(next_potential(t)), float(gamma),
                                    t + 1 == n_steps) for t in range(n_steps)])


def episode_shaping_by_the_library(potential, states, actions, gamma):
    """Wiewiora's F_t = γΦ(s_{t+1}, a_{t+1}) − Φ(s_t, a_t) along an episode whose last state s_T is terminal."""
    return _episode_shaping(potential, states, actions, gamma, lambda t: potential[states[t + 1], actions[t + 1]])


def _state_action_ignored_at_terminal(potential, states, actions, gamma):
    n_steps = len(states) - 1
    return np.array([shaping_reward(float(potential[states[t], actions[t]]),
                                    float(potential[states[t + 1], actions[t + 1]]), float(gamma), False)
                     for t in range(n_steps)])


_EPISODE_TERMINAL = Mistake(_state_action_ignored_at_terminal,
                            "s_T is terminal, so Φ(s_T, ·) = 0 and the last shaping reward is −Φ(s_{T−1}, a_{T−1}), "
                            "whatever the potential table holds in row s_T")
_SAME_ACTION = Mistake(lambda potential, states, actions, gamma: _episode_shaping(
    potential, states, actions, gamma, lambda t: potential[states[t + 1], actions[t]]),
    "the next potential is that of the next pair: Φ(s_{t+1}, a_{t+1}), the action taken in s_{t+1}, not a_t")
_BEST_NEXT_ACTION = Mistake(lambda potential, states, actions, gamma: _episode_shaping(
    potential, states, actions, gamma, lambda t: np.max(potential[states[t + 1]])),
    "F uses the potential of the action actually taken next, Φ(s_{t+1}, a_{t+1}), not max_a Φ(s_{t+1}, a)")
_EPISODE_SIGN = Mistake(lambda *args: -episode_shaping_by_the_library(*args),
                        "the sign is reversed: F = γΦ(s′, a′) − Φ(s, a)")
_EPISODE_GAMMA_ON_BOTH = Mistake(lambda potential, states, actions, gamma: (
    gamma * episode_shaping_by_the_library(potential, states, actions, 1.0)),
    "only the next potential is discounted: F = γΦ(s′, a′) − Φ(s, a)")
_EPISODE_MISTAKES = (_SAME_ACTION, _BEST_NEXT_ACTION, _EPISODE_SIGN, _EPISODE_GAMMA_ON_BOTH)


def _walk(rng, n_states, n_actions, n_steps):
    """A random episode s₀ … s_T (s_T = the terminal state n_states − 1) and a₀ … a_T."""
    states = np.append(rng.integers(0, n_states - 1, n_steps), n_states - 1)
    return states, rng.integers(0, n_actions, n_steps + 1)


def random_episodes(rng):
    """Random episodes of 4 to 8 steps with γ from 0.5 to 1."""
    cases = []
    for n_steps, gamma in ((4, 0.9), (6, 1.0), (8, 0.99), (5, 0.5)):
        potential = np.round(rng.uniform(0.0, 1.0, (5, 3)), 2)
        cases.append((potential, *_walk(rng, 5, 3, n_steps), gamma))
    return cases


def _where_episode(potential, states, actions, gamma):
    return f"for s = {list(map(int, states))}, a = {list(map(int, actions))} (s_T terminal) with γ = {gamma:g}"


episode_shaping_rewards = Task(
    name="episode_shaping_rewards",
    reference=episode_shaping_by_the_library,
    parameters=("potential", "states", "actions", "gamma"),
    quantity="shaping rewards",
    where=_where_episode,
    checks=(
        Check("F_t = γΦ(s_{t+1}, a_{t+1}) − Φ(s_t, a_t), Φ(s_T, ·) = 0", random_episodes,
              mistakes=(_EPISODE_TERMINAL, *_EPISODE_MISTAKES),
              symptoms=(Symptom(different_shape, "return one shaping reward per transition: T numbers for an "
                                                 "episode of T + 1 states"),)),
    ),
)


# -- shaped_q_star -----------------------------------------------------------------------------------------------------


def _mdp(transition, reward, gamma, terminal):
    terminal = np.asarray(terminal, dtype=bool)
    start = np.where(terminal, 0.0, 1.0)
    return build_mdp(transition, reward, gamma, terminal, start / start.sum())


def shaped_q_star_by_the_library(transition, reward, gamma, terminal, potential):
    """Q*_Φ of the problem shaped with F = γΦ(s′, a′) − Φ(s, a), by the library's value iteration.

    Q(s, a) = Σ_s′ T(s′ | s, a) [R(s, a, s′) − Φ(s, a) + γ max_a′ (Φ(s′, a′) + Q(s′, a′))],
    Φ(terminal, ·) = 0; its fixed point is Q* − Φ (Ng et al. 1999; Wiewiora et al. 2003).
    """
    return value_iteration(_mdp(transition, reward, gamma, terminal), potential=potential).q


def _terminal_potential_counted(transition, reward, gamma, terminal, potential):
    """As if Φ(s′, ·) of a terminal s′ still counted: the max of its row is added to rewards that enter it."""
    bonus = gamma * np.where(terminal, np.max(potential, axis=1), 0.0)
    return shaped_q_star_by_the_library(transition, np.asarray(reward) + bonus[None, None, :], gamma, terminal,
                                        potential)


def _shaping_in_the_reward(transition, reward, gamma, terminal, potential, next_potential):
    """Q* of the problem whose rewards hold R + γ·next_potential(s′) − Φ(s, a) (0 after a terminal s′)."""
    terminal = np.asarray(terminal, dtype=bool)
    phi = np.asarray(potential, dtype=np.float64)
    following = gamma * np.where(terminal[None, None, :], 0.0, next_potential(phi))
    shaped = np.asarray(reward, dtype=np.float64) + following - phi[:, :, None]
    return value_iteration(_mdp(transition, shaped, gamma, terminal)).q


def _separate_maxes(transition, reward, gamma, terminal, potential):
    return _shaping_in_the_reward(transition, reward, gamma, terminal, potential,
                                  lambda phi: np.max(phi, axis=1)[None, None, :])


def _same_action_potential(transition, reward, gamma, terminal, potential):
    return _shaping_in_the_reward(transition, reward, gamma, terminal, potential,
                                  lambda phi: np.swapaxes(phi, 0, 1)[None, :, :])


_SEPARATE_MAXES = Mistake(_separate_maxes,
                          "max_a′ Φ(s′, a′) + max_a′ Q(s′, a′) takes two maxes over different a′: the best "
                          "continuation is the *one* a′ that maximises Φ(s′, a′) + Q(s′, a′)")
_SAME_ACTION_POTENTIAL = Mistake(_same_action_potential,
                                 "Φ(s′, a) uses this step's action at s′: the next potential is that of the a′ the "
                                 "continuation takes, max_a′ (Φ(s′, a′) + Q(s′, a′))")
_UNSHAPED = Mistake(lambda transition, reward, gamma, terminal, potential: value_iteration(
    _mdp(transition, reward, gamma, terminal)).q,
    "this is Q* of the unshaped problem: add F = γΦ(s′, a′) − Φ(s, a) to every reward (the shaped values are Q* − Φ)")
_POTENTIAL_SIGN = Mistake(lambda transition, reward, gamma, terminal, potential: shaped_q_star_by_the_library(
    transition, reward, gamma, terminal, -np.asarray(potential)),
    "the sign of F is reversed: the shaped reward is R + γΦ(s′, a′) − Φ(s, a), and the shaped values are Q* − Φ")
_TERMINAL_COUNTED = Mistake(_terminal_potential_counted,
                            "Φ(terminal, ·) = 0: nothing, not even a potential, follows a terminal state")


def _shaped_problem(rng, n_states, n_actions, n_terminal, state_potential):
    transition = rng.dirichlet(np.ones(n_states) * 0.7, size=(n_states, n_actions))
    reward = np.round(rng.uniform(-1.0, 1.0, (n_states, n_actions, n_states)), 2)
    terminal = np.arange(n_states) >= n_states - n_terminal
    if state_potential:
        potential = np.repeat(np.round(rng.uniform(0.0, 2.0, (n_states, 1)), 2), n_actions, axis=1)
    else:
        potential = np.round(rng.uniform(0.0, 2.0, (n_states, n_actions)), 2)
    return transition, reward, float(rng.choice([0.5, 0.8, 0.9])), terminal, potential


def state_potentials(rng):
    """Φ(s, a) = Φ(s), Ng's case: the shaped values are exactly Q* − Φ."""
    return [_shaped_problem(rng, int(rng.integers(3, 6)), 2, 1, True) for _ in range(3)]


def state_action_potentials(rng):
    """Φ(s, a) that differs between actions: the max picks a′ to maximise Φ(s′, a′) + Q(s′, a′)."""
    return [_shaped_problem(rng, int(rng.integers(3, 6)), int(rng.integers(2, 4)), 1, False) for _ in range(4)]


def _where_shaped(transition, reward, gamma, terminal, potential):
    n_states, n_actions = np.shape(transition)[:2]
    return (f"for an MDP of {n_states} states ({int(np.count_nonzero(terminal))} terminal), {n_actions} actions "
            f"and γ = {gamma:g}")


_Q_TOLERANCE = Tolerance(rtol=1e-6, atol=1e-7)

shaped_q_star = Task(
    name="shaped_q_star",
    reference=shaped_q_star_by_the_library,
    parameters=("transition", "reward", "gamma", "terminal", "potential"),
    quantity="shaped Q*",
    where=_where_shaped,
    checks=(
        Check("a state potential Φ(s): Q*_Φ = Q* − Φ", state_potentials,
              mistakes=(_UNSHAPED, _POTENTIAL_SIGN, _TERMINAL_COUNTED), tolerance=_Q_TOLERANCE),
        Check("a state-action potential Φ(s, a)", state_action_potentials,
              mistakes=(_UNSHAPED, _POTENTIAL_SIGN, _TERMINAL_COUNTED, _SEPARATE_MAXES, _SAME_ACTION_POTENTIAL),
              tolerance=_Q_TOLERANCE),
    ),
)
