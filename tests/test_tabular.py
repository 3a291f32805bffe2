"""Tabular Q-learning and Watkins's Q(λ): convergence to value iteration's Q*, the box, the cut, determinism.

Outside truth: Q* from exact value iteration (not from another learner), and Sutton &
Barto's Figure 7.14 written out densely ("for all s, a") in this file.
"""

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from numba import njit

from rlfd_teach.domains.gridworld import ACTIONS, make_gridworld, sample_start, sample_step, value_iteration
from rlfd_teach.learners.policy import epsilon_greedy
from rlfd_teach.learners.tabular import (
    TabularParams, acting_values, bootstrap_action, q_lambda_update, run_q_lambda, run_q_learning, td_error,
)
from rlfd_teach.methods import NO_PRIOR_USE, prior_use
from rlfd_teach.learners.traces import clear_traces, make_traces

RIGHT = ACTIONS.index("right")


# --------------------------------------------------------------------------- convergence to Q*


def test_q_learning_with_decaying_step_sizes_reaches_q_star_on_the_slippery_lake():
    """‖Q − Q*‖∞ < 0.05 after 40 000 episodes, for each of 5 seeds; Q* from value iteration.

    Slippery FrozenLake (moves succeed with probability 1/3), γ = 0.9, exploring starts and a
    uniformly random behaviour (ε = 1: Q-learning is off-policy, so it still learns Q*), step
    size α_n = 1/n(s, a)^0.8 (ω ∈ (0.5, 1] meets Σα = ∞, Σα² < ∞).  max Q* = 0.64, so the
    bound is 8 % of the value scale.  Measured on 20 seeds: median error 0.016, worst 0.029
    (so the bound has a margin of ~1.7 over the worst of 20 seeds, it is not tuned to one).
    With 16× less experience the errors are 0.03-0.13: the bound separates converged from not.
    """
    world = make_gridworld("frozen_lake", gamma=0.9, exploring_starts=True)
    q_star = value_iteration(world, tol=1e-12).q

    def errors(n_episodes):
        return np.array([np.max(np.abs(run_q_learning(world, alpha=1.0, alpha_decay=0.8, epsilon=1.0,
                                                      n_episodes=n_episodes, seed=seed).q - q_star))
                         for seed in range(5)])

    converged, early = errors(40_000), errors(2_500)
    assert np.all(converged < 0.05), converged
    assert converged.mean() < 0.5 * early.mean()  # the error keeps shrinking with experience


# --------------------------------------------------------------------------- Q(λ) = Q-learning at λ = 0


@pytest.mark.parametrize("name", ["corridor", "room", "frozen_lake", "cliff"])
@pytest.mark.parametrize("seed", [0, 7])
def test_q_lambda_with_lambda_zero_is_bit_identical_to_q_learning(name, seed):
    """Same seed, same steps, same updates: identical Q, returns and episode lengths, also with a prior."""
    world = make_gridworld(name)
    prior = np.random.default_rng(seed).uniform(-1, 1, (world.n_states, world.n_actions))
    settings = [dict(), dict(prior=prior, initialise=True, shape=True, next_action="taken"),
                dict(prior=prior, shape=True, next_action="greedy")]
    for extra in settings:
        common = dict(alpha=0.3, epsilon=0.2, n_episodes=300, seed=seed, max_steps=300, **extra)
        one_step = run_q_learning(world, **common)
        q_lambda = run_q_lambda(world, lam=0.0, **common)
        np.testing.assert_array_equal(q_lambda.q, one_step.q)
        np.testing.assert_array_equal(q_lambda.returns, one_step.returns)
        np.testing.assert_array_equal(q_lambda.steps, one_step.steps)
        assert np.any(one_step.q != 0)
    # and λ > 0 really is a different learner on the same seed
    assert not np.array_equal(run_q_lambda(world, lam=0.9, **common).q, one_step.q)


# --------------------------------------------------------------------------- Q(λ) is Figure 7.14


def figure_7_14_step(q, e, alpha, gamma, lam, s, a, r, s_next, a_next, terminal):
    """Sutton & Barto (1998), Figure 7.14, one step, with replacing traces and dense "for all s, a" loops."""
    if terminal:
        delta = r - q[s, a]
        a_star = None
    else:
        a_star = a_next if q[s_next, a_next] == q[s_next].max() else int(np.argmax(q[s_next]))
        delta = r + gamma * q[s_next, a_star] - q[s, a]
    e[s, a] = 1.0
    for x in range(q.shape[0]):
        for y in range(q.shape[1]):
            q[x, y] += alpha * delta * e[x, y]
            e[x, y] = gamma * lam * e[x, y] if a_next == a_star else 0.0


@pytest.mark.parametrize("lam", [0.0, 0.5, 1.0])
def test_q_lambda_update_follows_figure_7_14(lam):
    """Fed the same experience, q_lambda_update and the dense box give the same Q at every step.

    The behaviour is ε-greedy (ε = 0.3) on the box's Q, so traces both survive greedy
    actions and are cut by exploratory ones.  The kernel drops traces below 1e-8
    (see ``rlfd_teach.learners.traces``), hence the 1e-9 tolerance.
    """
    world = make_gridworld("frozen_lake")
    mdp, alpha, gamma = world.mdp, 0.4, world.mdp.gamma
    rng = np.random.default_rng(1)
    q_box, e_box = rng.uniform(0, 1, (world.n_states, world.n_actions)), np.zeros((world.n_states, world.n_actions))
    q_box[mdp.terminal] = 0.0
    q = q_box.copy()
    traces = make_traces(world.n_actions, world.n_states, 1, gamma * lam, 500)
    params = TabularParams(alpha=alpha, alpha_decay=0.0, gamma=gamma, epsilon=0.3)
    prior = np.zeros_like(q)

    def behave(state):
        return int(rng.integers(4)) if rng.random() < 0.3 else int(np.argmax(q_box[state]))

    n_cuts = n_kept = 0
    for episode in range(200):
        e_box[:] = 0.0
        clear_traces(traces)
        state = int(np.flatnonzero(mdp.start)[0])
        action = behave(state)
        for _ in range(100):
            next_state = int(rng.choice(world.n_states, p=mdp.transition[state, action]))
            reward, terminal = mdp.reward[state, action, next_state], bool(mdp.terminal[next_state])
            next_action = -1 if terminal else behave(next_state)
            if not terminal:
                greedy = q_box[next_state, next_action] == q_box[next_state].max()
                n_kept, n_cuts = n_kept + greedy, n_cuts + (not greedy)
            q_lambda_update(q, traces, prior, params, NO_PRIOR_USE, state, action, reward, next_state, next_action,
                            terminal)
            figure_7_14_step(q_box, e_box, alpha, gamma, lam, state, action, reward, next_state, next_action, terminal)
            np.testing.assert_allclose(q, q_box, rtol=0, atol=1e-9)
            if terminal:
                break
            state, action = next_state, next_action
    assert n_cuts > 50 and n_kept > 200


def test_td_error_and_look_ahead_advice():
    """δ = r + F + γ max Q(s', ·) − Q(s, a) and F = γ b(s', a') − b(s, a), b(terminal) = 0, by hand."""
    q = np.array([[0.5, 0.2], [1.0, 3.0], [0.0, 0.0]])
    prior = np.array([[0.1, 0.7], [2.0, 5.0], [9.0, 9.0]])
    params = TabularParams(alpha=0.1, alpha_decay=0.0, gamma=0.9, epsilon=0.0)
    taken = prior_use(initialise=False, shape=True, next_action="taken")
    greedy = prior_use(initialise=False, shape=True, next_action="greedy")
    # s = 0, a = 1, r = 0.25, s' = 1, a' = 0 (not greedy: a* = 1)
    assert td_error(q, prior, params, NO_PRIOR_USE, 0, 1, 0.25, 1, 0, False) == pytest.approx(0.25 + 0.9 * 3.0 - 0.2)
    assert td_error(q, prior, params, taken, 0, 1, 0.25, 1, 0, False) == pytest.approx(
        0.25 + 0.9 * 3.0 - 0.2 + (0.9 * 2.0 - 0.7))
    assert td_error(q, prior, params, greedy, 0, 1, 0.25, 1, 0, False) == pytest.approx(
        0.25 + 0.9 * 3.0 - 0.2 + (0.9 * 5.0 - 0.7))
    # a terminal s': no bootstrap, b(terminal) = 0
    assert td_error(q, prior, params, greedy, 0, 1, 0.25, 2, -1, True) == pytest.approx(0.25 - 0.2 - 0.7)


def test_look_ahead_acts_and_bootstraps_on_q_plus_prior():
    """With look-ahead advice the acting values are Q + b, and a* is their argmax (Wiewiora et al. 2003)."""
    q = np.array([[0.5, 0.2], [1.0, 3.0]])
    prior = np.array([[0.1, 0.7], [5.0, 0.0]])
    look_ahead = prior_use(initialise=False, shape=True, next_action="greedy", look_ahead=True)
    np.testing.assert_array_equal(acting_values(q, prior, look_ahead, 1), [6.0, 3.0])
    np.testing.assert_array_equal(acting_values(q, prior, NO_PRIOR_USE, 1), [1.0, 3.0])
    assert bootstrap_action(q, prior, look_ahead, 1, 1) == 0 and bootstrap_action(q, prior, NO_PRIOR_USE, 1, 0) == 1
    params = TabularParams(alpha=0.1, alpha_decay=0.0, gamma=0.9, epsilon=0.0)
    # a* = 0 on Q + b: the target bootstraps from Q(s', 0) = 1 and F uses b(s', 0) = 5
    assert td_error(q, prior, params, look_ahead, 0, 1, 0.0, 1, 1, False) == pytest.approx(
        0.9 * 1.0 + (0.9 * 5.0 - 0.7) - 0.2)


def test_look_ahead_learner_differs_from_acting_on_q_and_needs_shaping():
    world = make_gridworld("frozen_lake")
    prior = np.random.default_rng(0).uniform(0, 1, (world.n_states, world.n_actions))
    common = dict(alpha=0.2, epsilon=0.1, lam=0.5, n_episodes=50, seed=1, prior=prior, shape=True,
                  next_action="greedy")
    plain, ahead = run_q_lambda(world, **common), run_q_lambda(world, **common, look_ahead=True)
    assert not np.array_equal(plain.q, ahead.q)
    with pytest.raises(ValueError, match="look_ahead=True without shape=True"):
        run_q_lambda(world, **{**common, "shape": False, "initialise": True}, look_ahead=True)


def test_greedy_shaping_uses_the_taken_action_when_it_ties_for_the_max():
    """a* ← a' when a' ties for the max (Figure 7.14), so 'greedy' and 'taken' agree on greedy a'."""
    q = np.array([[0.0, 0.0], [1.0, 1.0]])
    prior = np.array([[0.0, 0.0], [2.0, 5.0]])
    params = TabularParams(alpha=0.1, alpha_decay=0.0, gamma=1.0, epsilon=0.0)
    greedy = prior_use(initialise=False, shape=True, next_action="greedy")
    assert td_error(q, prior, params, greedy, 0, 0, 0.0, 1, 0, False) == 1.0 + 2.0
    assert td_error(q, prior, params, greedy, 0, 0, 0.0, 1, 1, False) == 1.0 + 5.0


# --------------------------------------------------------------------------- traces speed up sparse rewards


def test_one_episode_with_traces_carries_the_goal_reward_back_to_the_start():
    """On the sparse corridor, after the first episode:

    - λ = 0: exactly one pair has learned, (cell before G, right), Q = α -- the reward moved one step;
    - γ = λ = 1: every pair visited in the episode has Q = α (δ = 1 at the goal, e = 1 on all
      of them, no cut since all actions tie at Q = 0), so every cell, the start included,
      already has a positive value.

    Both follow from Q = 0 until the goal is reached (every earlier δ is 0), for any seed.
    """
    world = make_gridworld("corridor")
    alpha = 0.1
    for seed in range(5):
        one_step = run_q_lambda(world, alpha=alpha, epsilon=0.1, lam=0.0, n_episodes=1, seed=seed, max_steps=10**6)
        assert np.flatnonzero(one_step.q).tolist() == [8 * 4 + RIGHT] and one_step.q[8, RIGHT] == alpha
        traced = run_q_lambda(world, alpha=alpha, epsilon=0.1, lam=1.0, gamma=1.0, n_episodes=1, seed=seed,
                              max_steps=10**6)
        assert traced.steps[0] == one_step.steps[0]  # Q = 0 all along: the same random walk
        assert set(np.unique(traced.q)) == {0.0, alpha}
        assert np.all(traced.q[:9].max(axis=1) == alpha)


def test_traces_shorten_the_early_episodes_on_the_sparse_corridor():
    """Mean length of episodes 1-10 over 20 seeds: λ = 0.9 below λ = 0 (measured: 26 vs 68 steps)."""
    world = make_gridworld("corridor")

    def mean_early_steps(lam):
        return np.mean([run_q_lambda(world, alpha=0.1, epsilon=0.1, lam=lam, n_episodes=10, seed=seed,
                                     max_steps=10**5).steps for seed in range(20)])

    assert mean_early_steps(0.9) < mean_early_steps(0.0)


# --------------------------------------------------------------------------- composing the primitives


@njit
def hand_written_episodes(env, q, prior, params, use, traces, n_episodes, max_steps, seed):
    """The loop of the tabular module's docstring, as another domain (MiniMario) would write it."""
    np.random.seed(seed)
    for episode in range(n_episodes):
        clear_traces(traces)
        state = sample_start(env)
        action = epsilon_greedy(acting_values(q, prior, use, state), params.epsilon)
        for t in range(max_steps):
            next_state, reward, terminal = sample_step(env, state, action)
            next_action = -1 if terminal else epsilon_greedy(acting_values(q, prior, use, next_state),
                                                             params.epsilon)
            q_lambda_update(q, traces, prior, params, use, state, action, reward, next_state, next_action,
                            terminal)
            if terminal:
                break
            state, action = next_state, next_action


def test_a_loop_composed_from_the_primitives_reproduces_run_q_lambda():
    world = make_gridworld("frozen_lake")
    prior = np.random.default_rng(0).uniform(0, 1, (world.n_states, world.n_actions))
    prior[world.mdp.terminal] = 0.0
    q = prior.copy()
    params = TabularParams(alpha=0.2, alpha_decay=0.0, gamma=world.mdp.gamma, epsilon=0.1)
    use = prior_use(initialise=True, shape=True)
    traces = make_traces(world.n_actions, world.n_states, 1, world.mdp.gamma * 0.7, 1000)
    hand_written_episodes(world.mdp, q, prior, params, use, traces, 200, 1000, 3)
    reference = run_q_lambda(world, alpha=0.2, epsilon=0.1, lam=0.7, n_episodes=200, seed=3, prior=prior,
                             initialise=True, shape=True, max_steps=1000)
    np.testing.assert_array_equal(q, reference.q)


# --------------------------------------------------------------------------- initialisation, truncation


def test_initialise_starts_from_the_prior():
    """Q₀ = b: a greedy agent (ε = 0) with a prior on 'right' walks the corridor in 9 steps at once."""
    world = make_gridworld("corridor")
    prior = np.zeros((world.n_states, world.n_actions))
    prior[:, RIGHT] = 1.0
    result = run_q_lambda(world, alpha=0.1, epsilon=0.0, lam=0.9, n_episodes=3, seed=0, prior=prior,
                          initialise=True)
    np.testing.assert_array_equal(result.steps, [9, 9, 9])
    assert np.all(result.q[9] == 0)  # b(terminal, ·) = 0
    np.testing.assert_array_equal(result.q[:, [0, 2, 3]], 0.0)  # untouched pairs keep Q₀ = b
    without = run_q_lambda(world, alpha=0.1, epsilon=0.0, lam=0.9, n_episodes=1, seed=0)
    assert without.steps[0] > 9


def test_truncated_episodes_bootstrap():
    """max_steps = 1: the only update is Q(s₀, a₀) += α (γ max_b Q(s₁, b) − Q(s₀, a₀)), s₁ not being terminal."""
    world = make_gridworld("corridor")
    prior = np.tile(np.arange(1.0, 11.0)[:, None], (1, 4))
    result = run_q_learning(world, alpha=0.5, epsilon=0.0, n_episodes=1, seed=0, prior=prior, initialise=True,
                            max_steps=1)
    changed = np.argwhere(result.q != np.where(world.mdp.terminal[:, None], 0.0, prior))
    assert result.steps.tolist() == [1] and len(changed) == 1
    state, action = changed[0]
    next_state = min(state + 1, 9) if action == RIGHT else max(state - 1, 0) if action == 3 else state
    assert result.q[state, action] == pytest.approx(prior[state, action]
                                                   + 0.5 * (0.9 * prior[next_state, 0] - prior[state, action]))


# --------------------------------------------------------------------------- determinism


def test_same_seed_same_run_other_seed_other_run():
    world = make_gridworld("frozen_lake")
    kwargs = dict(alpha=0.2, epsilon=0.1, lam=0.5, n_episodes=200)
    first, again, other = (run_q_lambda(world, seed=s, **kwargs) for s in (5, 5, 6))
    np.testing.assert_array_equal(first.q, again.q)
    np.testing.assert_array_equal(first.steps, again.steps)
    assert not np.array_equal(first.steps, other.steps)


RUNS = textwrap.dedent("""
    import numpy as np
    from rlfd_teach.domains.gridworld import make_gridworld
    from rlfd_teach.learners.tabular import run_q_lambda, run_q_learning

    def runs():
        lake = make_gridworld("frozen_lake")
        prior = np.random.default_rng(0).uniform(0, 1, (lake.n_states, lake.n_actions))
        results = [
            run_q_lambda(lake, alpha=0.2, epsilon=0.1, lam=0.7, n_episodes=60, seed=3, prior=prior,
                         initialise=True, shape=True),
            run_q_learning(lake, alpha=1.0, alpha_decay=0.8, epsilon=0.5, n_episodes=60, seed=4, prior=prior,
                           shape=True, next_action="greedy"),
            run_q_lambda(make_gridworld("corridor"), alpha=0.3, epsilon=0.05, lam=0.9, n_episodes=10, seed=5),
        ]
        return [[r.q.tolist(), r.returns.tolist(), r.steps.tolist()] for r in results]
""")


def test_compiled_and_interpreted_runs_are_bit_identical():
    """The same kernels under NUMBA_DISABLE_JIT=1 (a subprocess) give the very same numbers."""
    namespace = {}
    exec(RUNS, namespace)
    compiled = namespace["runs"]()
    script = RUNS + "\nimport json, numba\nassert numba.config.DISABLE_JIT\nprint(json.dumps(runs()))\n"
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, check=True,
                         timeout=120)
    assert json.loads(out.stdout) == compiled  # JSON floats round-trip exactly


# --------------------------------------------------------------------------- bad input


GOOD = dict(alpha=0.1, epsilon=0.1, lam=0.5, n_episodes=2, seed=0)


@pytest.mark.parametrize("change, error, match", [
    ({"alpha": 0.0}, ValueError, r"alpha must be in \(0, inf\) \(got 0\); alpha is the step size"),
    ({"alpha": -0.5}, ValueError, r"alpha must be in \(0, inf\) \(got -0.5\)"),
    ({"epsilon": -0.1}, ValueError, r"epsilon must be in \[0, 1\] \(got -0.1\)"),
    ({"epsilon": 1.5}, ValueError, r"epsilon must be in \[0, 1\] \(got 1.5\)"),
    ({"lam": -0.01}, ValueError, r"lam must be in \[0, 1\] \(got -0.01\); lam is λ"),
    ({"lam": 2.0}, ValueError, r"lam must be in \[0, 1\] \(got 2\)"),
    ({"gamma": 0.0}, ValueError, r"gamma must be in \(0, 1\] \(got 0\)"),
    ({"gamma": 1.01}, ValueError, r"gamma must be in \(0, 1\] \(got 1.01\)"),
    ({"alpha": "big"}, TypeError, r"alpha must be a real number \(got 'big'"),
    ({"n_episodes": 0}, ValueError, r"n_episodes must be an integer in \[1, inf\] \(got 0\)"),
    ({"n_episodes": 2.5}, TypeError, r"n_episodes must be an integer \(got 2.5"),
    ({"seed": -1}, ValueError, r"seed must be an integer in \[0, 4294967295\] \(got -1\)"),
    ({"seed": 2**32}, ValueError, r"seed must be an integer in \[0, 4294967295\]"),
    ({"max_steps": 0}, ValueError, r"max_steps must be an integer in \[1, inf\] \(got 0\)"),
    ({"next_action": "best"}, ValueError, r"next_action must be one of 'taken', 'greedy' \(got 'best'\)"),
    ({"shape": "yes"}, TypeError, r"shape must be True or False \(got 'yes'"),
    ({"initialise": 1}, TypeError, r"initialise must be True or False \(got 1"),
    ({"shape": True}, ValueError, r"shape=True needs a prior b\(s, a\); pass prior=<array of shape \(10, 4\)>"),
    ({"prior": np.zeros((10, 4))}, ValueError, "a prior was given but initialise=shape=False"),
    ({"prior": np.zeros((4, 10)), "shape": True}, ValueError, r"prior must have shape \(10, 4\) \(got \(4, 10\)\)"),
    ({"prior": np.full((10, 4), np.nan), "initialise": True}, ValueError, "prior contains NaN"),
])
def test_bad_learner_arguments(change, error, match):
    with pytest.raises(error, match=match):
        run_q_lambda(make_gridworld("corridor"), **{**GOOD, **change})


@pytest.mark.parametrize("change, error, match", [
    ({"alpha_decay": 1.5}, ValueError, r"alpha_decay must be in \[0, 1\] \(got 1.5\); alpha_decay is ω"),
    ({"alpha_decay": -0.2}, ValueError, r"alpha_decay must be in \[0, 1\] \(got -0.2\)"),
    ({"epsilon": 2.0}, ValueError, r"epsilon must be in \[0, 1\] \(got 2\)"),
])
def test_bad_q_learning_arguments(change, error, match):
    good = {k: v for k, v in GOOD.items() if k != "lam"}
    with pytest.raises(error, match=match):
        run_q_learning(make_gridworld("corridor"), **{**good, **change})


def test_mdp_must_be_a_tabular_mdp():
    with pytest.raises(TypeError, match="mdp must be a TabularMDP or a Gridworld .*make_gridworld"):
        run_q_learning("corridor", alpha=0.1, epsilon=0.1, n_episodes=1, seed=0)
