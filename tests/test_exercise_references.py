"""The references of the stage 01, 02, 03 and 06 tasks (and mistakes written as loops), against outside truth.

Where a reference wraps library code in a few lines of its own (ε-greedy's
distribution, a Q(λ) replay, shaping a whole reward table, C4.5 on a label vector),
the wrapper is checked here against something else: the library's sampler, the
theorem of Ng et al., scikit-learn's tree, and Quinlan's published numbers.  The
generic task tests (tests/test_checks.py) cover each task's checks and mistakes.
"""

import numpy as np
import pytest
from numba import njit
from sklearn.tree import DecisionTreeClassifier

from rlfd_teach import checks as check
from rlfd_teach.checks.tasks.c45 import choose_split, golf_data
from rlfd_teach.domains.gridworld import build_mdp, value_iteration
from rlfd_teach.learners.policy import epsilon_greedy


@njit(cache=True)
def _draw_actions(q_values, epsilon, n_draws, seed):
    np.random.seed(seed)
    counts = np.zeros(q_values.shape[0])
    for _ in range(n_draws):
        counts[epsilon_greedy(q_values, epsilon)] += 1
    return counts


@pytest.mark.parametrize("q_values, epsilon", [(np.zeros(4), 0.1), (np.array([0.5, 0.2, 0.5]), 0.3),
                                                (np.array([-1.0, 2.0]), 0.05)])
def test_epsilon_greedy_probabilities_are_the_library_samplers_frequencies(q_values, epsilon):
    n_draws = 200_000
    frequencies = _draw_actions(q_values, epsilon, n_draws, 7) / n_draws
    probabilities = check.epsilon_greedy_policy.reference(q_values, epsilon)
    assert probabilities.sum() == pytest.approx(1.0)
    np.testing.assert_allclose(frequencies, probabilities, atol=4 * np.sqrt(0.25 / n_draws))


def test_q_lambda_episode_with_lambda_zero_is_a_sequence_of_q_learning_updates():
    rng = np.random.default_rng(3)
    q = np.round(rng.uniform(-1, 1, (5, 2)), 2)
    q[-1] = 0.0
    states, actions, rewards = np.array([0, 1, 1, 3, 2, 4]), np.array([1, 0, 1, 1, 0]), rng.uniform(-1, 1, 5)
    expected = q.copy()
    for t in range(5):
        expected = check.q_learning_update.reference(expected, states[t], actions[t], rewards[t], states[t + 1],
                                                     t == 4, 0.5, 0.9)
    np.testing.assert_allclose(check.q_lambda_episode.reference(q, states, actions, rewards, 0.5, 0.9, 0.0), expected)


def test_q_lambda_episode_passes_the_final_reward_back_by_gamma_lambda_per_step():
    # A straight walk 0 → 1 → 2 → 3 → 4 (terminal), reward 1 at the end, Q₀ = 0, α = 1: only the last δ is non-zero
    # (δ = 1), and the pair k steps before the end has trace (γλ)^k.
    gamma, lam = 0.9, 0.8
    q = check.q_lambda_episode.reference(np.zeros((5, 2)), np.arange(5), np.zeros(4, dtype=int),
                                         np.array([0, 0, 0, 1.0]), 1.0, gamma, lam)
    np.testing.assert_allclose(q[:4, 0], (gamma * lam) ** np.arange(3, -1, -1))
    assert not q[:, 1].any()


def random_problem(seed, n_states=5, n_actions=3):
    rng = np.random.default_rng(seed)
    transition = rng.dirichlet(np.ones(n_states), size=(n_states, n_actions))
    reward = rng.uniform(-1, 1, (n_states, n_actions, n_states))
    terminal = np.arange(n_states) == n_states - 1
    return transition, reward, 0.9, terminal, rng.uniform(0, 2, n_states)


@pytest.mark.parametrize("seed", [0, 1])
def test_shaping_the_reward_table_gives_q_star_minus_phi_as_ng_et_al_prove(seed):
    transition, reward, gamma, terminal, phi = random_problem(seed)
    start = np.where(terminal, 0.0, 1.0 / np.count_nonzero(~terminal))
    shaped = check.shaped_rewards.reference(reward, phi, gamma, terminal)
    q_star = value_iteration(build_mdp(transition, reward, gamma, terminal, start)).q
    q_shaped = value_iteration(build_mdp(transition, shaped, gamma, terminal, start)).q
    expected = np.where(terminal[:, None], 0.0, q_star - phi[:, None])
    np.testing.assert_allclose(q_shaped, expected, atol=1e-8)
    state_action_phi = np.repeat(phi[:, None], 3, axis=1)
    np.testing.assert_allclose(check.shaped_q_star.reference(transition, reward, gamma, terminal, state_action_phi),
                               expected, atol=1e-8)


def test_episode_shaping_rewards_telescope_to_minus_the_first_potential():
    rng = np.random.default_rng(5)
    potential, gamma = rng.random((6, 3)), 0.9
    states, actions = np.array([0, 3, 2, 2, 1, 5]), np.array([2, 0, 1, 1, 0, 2])
    shaping = check.episode_shaping_rewards.reference(potential, states, actions, gamma)
    assert np.sum(gamma ** np.arange(5) * shaping) == pytest.approx(-potential[0, 2])


def test_c45_criteria_on_golf_are_quinlans_numbers():
    X, y = golf_data()
    outlook, windy = X[:, 0].astype(int), X[:, 3].astype(int)
    assert check.entropy.reference(y) == pytest.approx(0.940, abs=5e-4)
    assert check.information_gain.reference(outlook, y) == pytest.approx(0.246, abs=1e-3)  # 0.940 − 0.694
    assert check.information_gain.reference(windy, y) == pytest.approx(0.048, abs=5e-4)
    assert check.gain_ratio.reference(outlook, y) == pytest.approx(0.156, abs=5e-4)
    assert check.pessimistic_error.reference(6, 0, 0.25) == pytest.approx(0.206, abs=5e-4)
    subtree, _ = check.pruning_errors.reference(np.array([[6, 0], [9, 0], [0, 1]]), 0.25)
    assert subtree == pytest.approx(3.273, abs=5e-4)


def test_best_threshold_is_the_data_value_below_scikit_learns_entropy_midpoint():
    """On every input of the task, a depth-1 entropy tree with 2 cases per leaf cuts at the same place."""
    for _, (values, labels) in check.best_threshold.prepare().cases:
        stump = DecisionTreeClassifier(criterion="entropy", max_depth=1, min_samples_leaf=2).fit(values[:, None],
                                                                                                 labels)
        midpoint = stump.tree_.threshold[0]
        assert check.best_threshold.reference(values, labels) == values[values <= midpoint].max()


def test_choose_split_matches_the_root_of_the_grown_tree():
    X, y = np.random.default_rng(0).uniform(0, 10, (40, 2)), np.repeat([0, 1], 20)
    X[20:, 1] += 4.0
    rows = np.arange(40)
    tree = check.grow_tree.reference(X, y, rows)
    feature, threshold = choose_split(X, y, rows)
    assert (tree[0, 0], tree[0, 1]) == (feature, threshold)
    assert feature == 1


def test_q_lambda_mistakes_written_from_scratch_agree_with_the_reference_where_they_should():
    """The accumulating-trace variant is its own loop: without revisits it is Q(λ) itself, with one it is not;
    bootstrapping through s_T differs from the reference only when the table's row of s_T is not zero."""
    from rlfd_teach.checks.tasks.tile_coding import _ACCUMULATING, _THROUGH_THE_TERMINAL

    q = np.zeros((5, 2))
    q[-1] = [0.7, 1.3]
    straight = (q, np.arange(5), np.array([0, 1, 0, 1]), np.array([0.2, -0.1, 0.0, 1.0]), 0.5, 0.9, 0.8)
    revisit = (q, np.array([0, 1, 0, 2, 4]), np.array([0, 1, 0, 1]), np.array([0.2, -0.1, 0.0, 1.0]), 0.5, 0.9, 0.8)
    reference = check.q_lambda_episode.reference
    np.testing.assert_allclose(_ACCUMULATING.variant(*straight), reference(*straight))
    assert not np.allclose(_ACCUMULATING.variant(*revisit), reference(*revisit))
    zero_row = (np.zeros((5, 2)), *straight[1:])
    np.testing.assert_allclose(_THROUGH_THE_TERMINAL.variant(*zero_row), reference(*zero_row))
    assert not np.allclose(_THROUGH_THE_TERMINAL.variant(*straight), reference(*straight))
