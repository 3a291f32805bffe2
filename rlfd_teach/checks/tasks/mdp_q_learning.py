"""Stage 01 tasks: ε-greedy action probabilities, the Q-learning update, value iteration (paper, section 2.1).

The references are the library's: the greedy set of
:func:`~rlfd_teach.domains.gridworld.greedy_actions` (the distribution of the
sampler :func:`~rlfd_teach.learners.policy.epsilon_greedy`, see
:func:`epsilon_greedy_by_the_library`), the kernel
:func:`~rlfd_teach.learners.tabular.q_learning_update`, and
:func:`~rlfd_teach.domains.gridworld.value_iteration`.
"""

from __future__ import annotations

import numpy as np

from ...domains.gridworld import build_mdp, evaluate_policy, greedy_actions, make_gridworld, value_iteration
from ...learners.tabular import TabularParams
from ...learners.tabular import q_learning_update as library_q_learning_update
from ...methods import NO_PRIOR_USE
from ..compare import Tolerance
from ..task import Check, Mistake, Symptom, Task

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "01_mdps_and_q_learning"

# -- epsilon_greedy_policy ---------------------------------------------------------------------------------------------


def epsilon_greedy_by_the_library(q_values, epsilon):
    """π(a | s) of the library's ε-greedy sampler: ε/|A| + (1 − ε)·[a ∈ G]/|G|, G the greedy set.

    :func:`rlfd_teach.learners.policy.epsilon_greedy` draws a uniformly random action
    with probability ε and otherwise a greedy one, ties broken uniformly at random;
    this is the distribution of its draws (the library has the sampler only, so the
    reference wraps its greedy set, :func:`~rlfd_teach.domains.gridworld.greedy_actions`).
    """
    q_values = np.asarray(q_values, dtype=np.float64)
    greedy = greedy_actions(q_values[None, :])[0]
    return epsilon / len(q_values) + (1.0 - epsilon) * greedy / np.count_nonzero(greedy)


def _first_argmax_only(q_values, epsilon):
    ties_broken = np.zeros(len(q_values))
    ties_broken[np.argmax(q_values)] = 1.0
    return epsilon_greedy_by_the_library(ties_broken, epsilon)


def _random_move_among_others(q_values, epsilon):
    best = int(np.argmax(q_values))
    probabilities = np.full(len(q_values), epsilon / (len(q_values) - 1))
    probabilities[best] = 1.0 - epsilon
    return probabilities


def _greedy_keeps_only_one_minus_epsilon(q_values, epsilon):
    return epsilon_greedy_by_the_library(q_values, epsilon) - epsilon / len(q_values) * greedy_actions(
        np.asarray(q_values, dtype=np.float64)[None, :])[0]


_TIES_TO_FIRST = Mistake(_first_argmax_only,
                         "all greedy actions tie here, and `np.argmax` gives the whole 1 − ε to the first of "
                         "them; break ties uniformly: each of the |G| greedy actions gets (1 − ε)/|G|")
_OTHERS_ONLY = Mistake(_random_move_among_others,
                       "the random move is uniform over *all* actions, the greedy one included: every action gets "
                       "ε/|A|, and the greedy action (1 − ε) on top")
_GREEDY_WITHOUT_ITS_SHARE = Mistake(_greedy_keeps_only_one_minus_epsilon,
                                    "the greedy action also gets its share ε/|A| of the random move: "
                                    "π(a*) = 1 − ε + ε/|A|, and the probabilities sum to 1")
_EPSILON_MISTAKES = (_TIES_TO_FIRST, _OTHERS_ONLY, _GREEDY_WITHOUT_ITS_SHARE)


def all_tied(rng):
    """Q₀ = 0 (every action ties), as at the start of learning."""
    return [(np.zeros(n), eps) for n, eps in ((2, 0.1), (4, 0.1), (4, 0.3))]


def some_tied(rng):
    """Two or three best actions with exactly equal values."""
    cases = []
    for n, n_best in ((3, 2), (4, 2), (5, 3)):
        q = np.round(rng.uniform(-1.0, 0.0, n), 2)
        q[rng.choice(n, n_best, replace=False)] = 0.5
        cases.append((q, round(float(rng.uniform(0.05, 0.5)), 2)))
    return cases


def distinct_values(rng):
    """One greedy action, including the extremes ε = 0 (greedy) and ε = 1 (uniformly random)."""
    return [(np.round(rng.normal(size=n), 3), eps) for n, eps in ((2, 0.05), (4, 0.1), (3, 0.0), (5, 1.0), (6, 0.2))]


def _where_epsilon(q_values, epsilon):
    n_best = int(np.count_nonzero(greedy_actions(np.asarray(q_values, dtype=np.float64)[None, :])[0]))
    ties = "a single greedy action" if n_best == 1 else f"{n_best} greedy actions tied"
    return f"for {len(q_values)} actions with {ties} and ε = {epsilon:g}"


epsilon_greedy_policy = Task(
    name="epsilon_greedy_policy",
    reference=epsilon_greedy_by_the_library,
    parameters=("q_values", "epsilon"),
    quantity="action probabilities",
    where=_where_epsilon,
    checks=(
        Check("distinct values: one greedy action", distinct_values,
              mistakes=(_OTHERS_ONLY, _GREEDY_WITHOUT_ITS_SHARE)),
        Check("Q₀ = 0: every action ties, so all are equally likely", all_tied, mistakes=_EPSILON_MISTAKES),
        Check("ties among the best actions share 1 − ε", some_tied, mistakes=_EPSILON_MISTAKES),
    ),
)


# -- q_learning_update -------------------------------------------------------------------------------------------------


def q_learning_by_the_library(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    """The table after one step of the library's :func:`~rlfd_teach.learners.tabular.q_learning_update`.

    Q(s, a) ← Q(s, a) + α δ,  δ = r + γ max_a′ Q(s′, a′) − Q(s, a)  (paper, section 2.1),
    with nothing to bootstrap from when s′ is terminal.
    """
    q = np.array(q, dtype=np.float64)
    params = TabularParams(alpha=float(alpha), alpha_decay=0.0, gamma=float(gamma), epsilon=0.0)
    visits, prior = np.zeros(q.shape, dtype=np.int64), np.zeros_like(q)
    library_q_learning_update(q, visits, prior, params, NO_PRIOR_USE, int(state), int(action), float(reward),
                              int(next_state), -1, bool(next_is_terminal))
    return q


def _moved_back(q, state, action, *args):
    """Q(s, a) − α δ: the step taken against the TD error."""
    moved = q_learning_by_the_library(q, state, action, *args)
    moved[state, action] = 2 * q[state, action] - moved[state, action]
    return moved


_BOOTSTRAPS_FROM_TERMINAL = Mistake(
    lambda q, s, a, r, s_next, terminal, alpha, gamma: q_learning_by_the_library(q, s, a, r, s_next, False, alpha,
                                                                                 gamma),
    "s′ is terminal, so the target is r alone: nothing follows a terminal state, whatever the table holds in "
    "its row (with function approximation Q(s′, ·) of a terminal s′ is rarely 0)")
_NO_STEP_SIZE = Mistake(
    lambda q, s, a, r, s_next, terminal, alpha, gamma: q_learning_by_the_library(q, s, a, r, s_next, terminal, 1.0,
                                                                                 gamma),
    "Q(s, a) moved all the way to the target: move it by α δ only, Q(s, a) ← Q(s, a) + α δ")
_NO_DISCOUNT = Mistake(
    lambda q, s, a, r, s_next, terminal, alpha, gamma: q_learning_by_the_library(q, s, a, r, s_next, terminal, alpha,
                                                                                 1.0),
    "the next state's value is discounted: δ = r + γ max_a′ Q(s′, a′) − Q(s, a)")
_MAX_OVER_THIS_STATE = Mistake(
    lambda q, s, a, r, s_next, terminal, alpha, gamma: q_learning_by_the_library(q, s, a, r, s, terminal, alpha,
                                                                                 gamma),
    "the target bootstraps from the *next* state: max_a′ Q(s′, a′), not max_a Q(s, a)")
def _forgets_the_estimate(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    """Q(s, a) + α (r + γ max_a′ Q(s′, a′)): δ without its − Q(s, a)."""
    moved = q_learning_by_the_library(q, state, action, reward, next_state, next_is_terminal, alpha, gamma)
    moved[state, action] += alpha * np.asarray(q, dtype=np.float64)[state, action]
    return moved


def _other_entries_changed(received, expected, q, state, action, *args):
    """Whether the received table differs from Q outside the entry (s, a)."""
    received, q = np.asarray(received, dtype=np.float64), np.asarray(q, dtype=np.float64)
    others = np.ones(q.shape, dtype=bool)
    others[state, action] = False
    return received.shape == q.shape and not np.allclose(received[others], q[others])


_FORGETS_THE_ESTIMATE = Mistake(
    _forgets_the_estimate,
    "δ subtracts the current estimate: δ = r + γ max_a′ Q(s′, a′) − Q(s, a); without − Q(s, a) the entry grows "
    "by α Q(s, a) too much at every step")
_OTHER_ENTRIES = Symptom(_other_entries_changed,
                         "entries other than Q(s, a) changed: only the entry Q(s, a) is updated, every other entry "
                         "of the table stays as it was (update a copy of q, or q itself, at [state, action] only)")
_WRONG_SIGN = Mistake(_moved_back, "δ is target − estimate, δ = r + γ max_a′ Q(s′, a′) − Q(s, a), and Q(s, a) "
                                   "moves towards the target: Q(s, a) + α δ")
_UPDATE_MISTAKES = (_NO_STEP_SIZE, _NO_DISCOUNT, _MAX_OVER_THIS_STATE, _WRONG_SIGN, _FORGETS_THE_ESTIMATE)


def _transition(rng, n_states=4, n_actions=2, terminal=False):
    q = np.round(rng.uniform(-1.0, 1.0, (n_states, n_actions)), 2)
    state, next_state = (int(x) for x in rng.choice(n_states, 2, replace=False))
    reward = float(rng.choice([0.0, 1.0, -1.0, round(float(rng.uniform(-1, 1)), 2)]))
    alpha, gamma = float(rng.choice([0.1, 0.25, 0.5])), float(rng.choice([0.9, 0.95, 0.5]))
    return q, state, int(rng.integers(n_actions)), reward, next_state, terminal, alpha, gamma


def non_terminal_steps(rng):
    """Random tables of 3 to 5 states and 2 or 3 actions, a transition s → s′ ≠ s that does not end the episode."""
    return [_transition(rng, n_states=int(rng.integers(3, 6)), n_actions=int(rng.integers(2, 4))) for _ in range(8)]


def terminal_steps(rng):
    """s′ ends the episode; its row of the table holds non-zero numbers that must not be used."""
    return [_transition(rng, terminal=True) for _ in range(4)]


def self_loops(rng):
    """s′ = s (an agent walking into a wall): the max is over Q(s, ·) before the update."""
    cases = []
    for _ in range(3):
        q, state, action, reward, _, terminal, alpha, gamma = _transition(rng)
        cases.append((q, state, action, reward, state, terminal, alpha, gamma))
    return cases


def _where_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    ending = " (terminal)" if next_is_terminal else ""
    return f"for s = {state}, a = {action}, r = {reward:g}, s′ = {next_state}{ending}, α = {alpha:g}, γ = {gamma:g}"


q_learning_update = Task(
    name="q_learning_update",
    reference=q_learning_by_the_library,
    parameters=("q", "state", "action", "reward", "next_state", "next_is_terminal", "alpha", "gamma"),
    quantity="updated Q table",
    where=_where_update,
    may_change=("q",),  # "Return the table after the update (a copy, or `q` itself updated)"
    checks=(
        Check("Q(s, a) ← Q(s, a) + α δ for a non-terminal s′", non_terminal_steps, mistakes=_UPDATE_MISTAKES,
              symptoms=(_OTHER_ENTRIES,)),
        Check("no bootstrapping from a terminal s′", terminal_steps,
              mistakes=(_BOOTSTRAPS_FROM_TERMINAL, _NO_STEP_SIZE, _WRONG_SIGN, _FORGETS_THE_ESTIMATE),
              symptoms=(_OTHER_ENTRIES,)),
        Check("s′ = s: the target uses Q before the update", self_loops,
              mistakes=(_NO_STEP_SIZE, _NO_DISCOUNT, _WRONG_SIGN, _FORGETS_THE_ESTIMATE), symptoms=(_OTHER_ENTRIES,)),
    ),
)


# -- value_iteration ---------------------------------------------------------------------------------------------------


def _mdp(transition, reward, gamma, terminal):
    terminal = np.asarray(terminal, dtype=bool)
    start = np.where(terminal, 0.0, 1.0)
    return build_mdp(transition, reward, gamma, terminal, start / start.sum())


def value_iteration_by_the_library(transition, reward, gamma, terminal):
    """Q* of the MDP by the library's :func:`~rlfd_teach.domains.gridworld.value_iteration` (‖Q − Q*‖∞ < 1e-10).

    Q(s, a) = Σ_s′ T(s′ | s, a) [R(s, a, s′) + γ max_a′ Q(s′, a′)],  Q(terminal, ·) = 0.
    """
    return value_iteration(_mdp(transition, reward, gamma, terminal)).q


def _ignoring_terminal(transition, reward, gamma, terminal):
    return value_iteration_by_the_library(transition, reward, gamma, np.zeros(len(terminal), dtype=bool))


def _terminal_zeroed_at_the_end(transition, reward, gamma, terminal):
    q = _ignoring_terminal(transition, reward, gamma, terminal)
    q[np.asarray(terminal, dtype=bool)] = 0.0
    return q


def _reward_not_weighted(transition, reward, gamma, terminal):
    return value_iteration_by_the_library(transition, np.asarray(reward).mean(axis=2), gamma, terminal)


def _uniform_policy_values(transition, reward, gamma, terminal):
    mdp = _mdp(transition, reward, gamma, terminal)
    n_actions = mdp.transition.shape[1]
    return evaluate_policy(mdp, np.full(mdp.transition.shape[:2], 1.0 / n_actions))


_TERMINAL_HAS_VALUE = Mistake(_ignoring_terminal,
                              "a terminal state has no future: Q(terminal, ·) = 0 and V(terminal) = 0, whatever "
                              "transition[terminal] and reward[terminal] hold")
_TERMINAL_ZEROED_LATE = Mistake(_terminal_zeroed_at_the_end,
                                "a terminal state has no future in the sweeps too: use V(s′) = 0 for a terminal s′ "
                                "in every backup, not only Q(terminal, ·) = 0 in the table you return")
_REWARD_UNWEIGHTED = Mistake(_reward_not_weighted,
                             "weight each reward by the probability of its transition: "
                             "Σ_s′ T(s′ | s, a) [R(s, a, s′) + γ V(s′)], not the plain mean of R(s, a, ·)")
_MEAN_NOT_MAX = Mistake(_uniform_policy_values,
                        "these are the values of the uniformly random policy: the backup takes the best next "
                        "action, V(s′) = max_a′ Q(s′, a′), not the mean over a′")
_VALUE_MISTAKES = (_TERMINAL_HAS_VALUE, _TERMINAL_ZEROED_LATE, _REWARD_UNWEIGHTED, _MEAN_NOT_MAX)


def _random_mdp(rng, n_states, n_actions, n_terminal):
    """A random MDP whose terminal states still have outgoing transitions and rewards (to be ignored)."""
    transition = rng.dirichlet(np.ones(n_states) * 0.7, size=(n_states, n_actions))
    reward = np.round(rng.uniform(-1.0, 1.0, (n_states, n_actions, n_states)), 2)
    terminal = np.zeros(n_states, dtype=bool)
    terminal[n_states - n_terminal:] = True
    return transition, reward, float(rng.choice([0.5, 0.8, 0.9])), terminal


def random_mdps(rng):
    """Random MDPs of 3 to 5 states and 2 or 3 actions without terminal states."""
    return [_random_mdp(rng, int(rng.integers(3, 6)), int(rng.integers(2, 4)), 0) for _ in range(4)]


def mdps_with_terminal_states(rng):
    """Random MDPs with 1 or 2 terminal states whose rows of T and R are not empty."""
    return [_random_mdp(rng, int(rng.integers(3, 6)), 2, int(rng.integers(1, 3))) for _ in range(4)]


def gridworlds(rng):
    """The corridor (V*(S) = γ⁸) and the slippery FrozenLake of notebook 01."""
    cases = []
    for name in ("corridor", "frozen_lake"):
        mdp = make_gridworld(name).mdp
        cases.append((mdp.transition, mdp.reward, mdp.gamma, mdp.terminal))
    return cases


_Q_TOLERANCE = Tolerance(1e-6, 1e-7)


def _not_a_fixed_point(received, expected, transition, reward, gamma, terminal):
    """Whether one more sweep of the Bellman optimality backup moves the received table (beyond the tolerance)."""
    q, terminal = np.asarray(received, dtype=np.float64), np.asarray(terminal, dtype=bool)
    v = np.where(terminal, 0.0, q.max(axis=1))
    swept = np.einsum("sat,sat->sa", transition, np.asarray(reward) + gamma * v)
    swept[terminal] = 0.0
    return q.shape == swept.shape and not _Q_TOLERANCE.matches(swept, q)


_NOT_A_FIXED_POINT = Symptom(_not_a_fixed_point,
                             "one more sweep of the backup Q(s, a) ← Σ_s′ T[s, a, s′] (R[s, a, s′] + γ max_a′ "
                             "Q(s′, a′)) changes your table, so it is not yet its fixed point Q*: sweep until the "
                             "largest change is below 1e-10")


def _where_mdp(transition, reward, gamma, terminal):
    n_states, n_actions = np.shape(transition)[:2]
    n_terminal = int(np.count_nonzero(terminal))
    ending = f", {n_terminal} terminal" if n_terminal else ", none terminal"
    return f"for an MDP of {n_states} states{ending}, {n_actions} actions and γ = {gamma:g}"


value_iteration_task = Task(
    name="value_iteration",
    reference=value_iteration_by_the_library,
    parameters=("transition", "reward", "gamma", "terminal"),
    quantity="Q*",
    where=_where_mdp,
    checks=(
        Check("random MDPs", random_mdps, mistakes=(_REWARD_UNWEIGHTED, _MEAN_NOT_MAX), tolerance=_Q_TOLERANCE,
              symptoms=(_NOT_A_FIXED_POINT,)),
        Check("terminal states have value 0", mdps_with_terminal_states, mistakes=_VALUE_MISTAKES,
              tolerance=_Q_TOLERANCE, symptoms=(_NOT_A_FIXED_POINT,)),
        Check("gridworlds: the corridor and FrozenLake", gridworlds, mistakes=(_REWARD_UNWEIGHTED, _MEAN_NOT_MAX),
              tolerance=_Q_TOLERANCE, symptoms=(_NOT_A_FIXED_POINT,)),
    ),
)
