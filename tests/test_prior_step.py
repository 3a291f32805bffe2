"""The one prior step (rlfd_teach.priors.prior_step): by hand, compiled = interpreted, and what it implies."""

import numpy as np
import pytest

from rlfd_teach.domains.gridworld import make_gridworld
from rlfd_teach.learners.tabular import run_q_lambda, run_q_learning
from rlfd_teach.methods import NO_PRIOR_USE, prior_use
from rlfd_teach.priors.prior_step import (
    acting_values_into, initial_q_table, shaped_target, shaping_reward, value_with_prior,
)

TAKEN = prior_use(initialise=False, shape=True, next_action="taken")
GREEDY = prior_use(initialise=False, shape=True, next_action="greedy")
LOOK_AHEAD = prior_use(initialise=False, shape=True, next_action="greedy", look_ahead=True)
INITIALISE = prior_use(initialise=True, shape=False)


def test_the_shaped_target_by_hand():
    """r + γ Q(s', a*) + γ b(s', a') − b(s, a), with a' taken or a*; Q and b of a terminal s' are 0."""
    next_q, next_b = np.array([1.0, 3.0]), np.array([2.0, 5.0])
    args = (0.25, 0.9, False, next_q, 0.7, next_b, 0, 1)  # r, γ, terminal, Q(s', ·), b(s, a), b(s', ·), a', a*
    assert shaped_target(*args, NO_PRIOR_USE) == pytest.approx(0.25 + 0.9 * 3.0)
    assert shaped_target(*args, TAKEN) == pytest.approx(0.25 + 0.9 * 3.0 + 0.9 * 2.0 - 0.7)
    assert shaped_target(*args, GREEDY) == pytest.approx(0.25 + 0.9 * 3.0 + 0.9 * 5.0 - 0.7)
    terminal = (-1.0, 0.9, True, np.full(2, 99.0), 0.7, np.full(2, 99.0), 0, 0)
    assert shaped_target(*terminal, NO_PRIOR_USE) == -1.0
    assert shaped_target(*terminal, GREEDY) == -1.0 - 0.7


def test_acting_values_and_initialisation_by_hand():
    q, b = np.array([-0.01, 0.0]), np.array([0.2, 0.1])
    np.testing.assert_array_equal(acting_values_into(q, b, LOOK_AHEAD, np.empty(2)), q + b)
    np.testing.assert_array_equal(acting_values_into(q, b, GREEDY, np.empty(2)), q)
    table = np.array([[0.5, 1.0], [2.0, 3.0]])
    start = initial_q_table(table, INITIALISE)
    np.testing.assert_array_equal(start, table)
    start[0, 0] = 9.0
    assert table[0, 0] == 0.5  # a copy: learning does not overwrite the prior
    np.testing.assert_array_equal(initial_q_table(table, TAKEN), np.zeros((2, 2)))
    assert value_with_prior(0.25, 0.5, INITIALISE) == 0.75 and value_with_prior(0.25, 0.5, TAKEN) == 0.25


def test_compiled_and_interpreted_prior_steps_agree_bit_for_bit():
    rng = np.random.default_rng(0)
    for use in (NO_PRIOR_USE, TAKEN, GREEDY, LOOK_AHEAD, INITIALISE):
        for _ in range(20):
            next_q, next_b = rng.normal(size=3), rng.random(3)
            args = (float(rng.normal()), float(rng.uniform(0.5, 1.0)), bool(rng.random() < 0.3), next_q,
                    float(rng.random()), next_b, int(rng.integers(3)), int(rng.integers(3)), use)
            assert shaped_target(*args) == shaped_target.py_func(*args)
            assert np.array_equal(acting_values_into(next_q, next_b, use, np.empty(3)),
                                  acting_values_into.py_func(next_q, next_b, use, np.empty(3)))
            assert value_with_prior(*args[3][:2], use) == value_with_prior.py_func(*args[3][:2], use)
        assert shaping_reward(0.3, 0.7, 0.9, False) == shaping_reward.py_func(0.3, 0.7, 0.9, False)


@pytest.mark.parametrize("learner", [run_q_lambda, run_q_learning])
def test_look_ahead_advice_is_initialisation_in_the_tabular_learner(learner):
    """Wiewiora (2003): shaping with look-ahead advice (a' = a*, acting on Q + b) and Q₀ = b are one algorithm.

    The shaped learner's Q + b equals the initialised learner's Q up to rounding, and both
    make the same choices, so their episodes are identical.
    """
    world = make_gridworld("frozen_lake")
    prior = np.random.default_rng(2).uniform(0.0, 1.0, (world.n_states, world.n_actions))
    prior[world.mdp.terminal] = 0.0
    common = dict(alpha=0.2, epsilon=0.1, n_episodes=200, seed=5, prior=prior, max_steps=200,
                  **({"lam": 0.6} if learner is run_q_lambda else {}))
    initialised = learner(world, initialise=True, **common)
    shaped = learner(world, shape=True, next_action="greedy", look_ahead=True, **common)
    np.testing.assert_array_equal(shaped.steps, initialised.steps)
    np.testing.assert_allclose(shaped.q + prior, initialised.q, rtol=0, atol=1e-12)
    assert np.any(shaped.q != 0.0)
