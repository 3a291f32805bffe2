"""Gridworlds and exact value iteration: the ground truth the theory tests stand on.

The layouts are checked against outside truth (Gymnasium's own FrozenLake and
CliffWalking transition tables, a closed form on the corridor), value iteration
against its stated error bound and against an independent linear solve, and the
numba sampler against the transition probabilities it samples from.
"""

import gymnasium as gym
import numpy as np
import pytest

from rlfd_teach.domains.gridworld import (
    ACTIONS,
    LAYOUTS,
    Gridworld,
    build_gridworld,
    build_mdp,
    evaluate_policy,
    greedy_actions,
    greedy_path,
    make_gridworld,
    render_layout,
    render_policy,
    render_values,
    sample_start,
    sample_step,
    value_iteration,
)

# Gymnasium's action order: FrozenLake is (left, down, right, up); ours (and CliffWalking's) is (up, right, down, left).
FROZEN_LAKE_ACTION = {ACTIONS.index(name): i for i, name in enumerate(("left", "down", "right", "up"))}


def gymnasium_tables(env, world: Gridworld, action_index):
    """T[s, a, s'] and R[s, a, s'] of a Gymnasium toy-text env, in our state and action numbering."""
    n_cols = len(world.rows[0])
    ours = {int(r * n_cols + c): s for s, (r, c) in enumerate(world.cells)}
    transition = np.zeros_like(world.mdp.transition)
    reward = np.zeros_like(world.mdp.reward)
    for s, (r, c) in enumerate(world.cells):
        for a in range(4):
            for p, s_next, rew, _ in env.unwrapped.P[int(r * n_cols + c)][action_index(a)]:
                transition[s, a, ours[s_next]] += p
                reward[s, a, ours[s_next]] = rew
    return transition, reward


@pytest.mark.parametrize("slippery", [True, False])
def test_frozen_lake_has_gymnasiums_dynamics(slippery):
    world = make_gridworld("frozen_lake", slip=2 / 3 if slippery else 0.0)
    env = gym.make("FrozenLake-v1", map_name="4x4", is_slippery=slippery)
    desc = tuple(b"".join(row).decode() for row in env.unwrapped.desc)
    assert world.rows == tuple(row.replace("F", ".") for row in desc)
    transition, reward = gymnasium_tables(env, world, FROZEN_LAKE_ACTION.__getitem__)
    live = ~world.mdp.terminal  # Gymnasium's terminal rows are self-loops too, but we compare the live ones
    np.testing.assert_allclose(world.mdp.transition[live], transition[live], atol=1e-12)
    np.testing.assert_array_equal(world.mdp.reward[live] * (transition[live] > 0), reward[live])
    np.testing.assert_array_equal(world.mdp.terminal, [world.rows[r][c] in "GH" for r, c in world.cells])


def test_cliff_has_gymnasiums_cliff_walking_dynamics():
    world = make_gridworld("cliff")
    env = gym.make("CliffWalking-v1")
    transition, reward = gymnasium_tables(env, world, lambda a: a)
    live = ~world.mdp.terminal
    np.testing.assert_array_equal(world.mdp.transition[live], transition[live])
    np.testing.assert_array_equal(world.mdp.reward[live] * (transition[live] > 0), reward[live])
    assert world.mdp.start[world.state_at(3, 0)] == 1.0 and world.mdp.terminal[world.state_at(3, 11)]


def test_corridor_values_have_the_closed_form():
    """Reward 1 on entering G: Q*(s, right) = γ^(d − 1) and V*(s) = γ^(d − 1), d the distance to G."""
    world = make_gridworld("corridor", gamma=0.8)
    solution = value_iteration(world, tol=1e-12)
    distance = 9 - world.cells[:, 1]
    expected = np.where(distance > 0, 0.8 ** (distance - 1.0), 0.0)
    np.testing.assert_allclose(solution.v, expected, atol=1e-12)
    right = ACTIONS.index("right")
    np.testing.assert_allclose(solution.q[:, right], expected, atol=1e-12)
    np.testing.assert_array_equal(solution.greedy[:-1], np.eye(4, dtype=bool)[[right] * 9])


@pytest.mark.parametrize("name", list(LAYOUTS))
@pytest.mark.parametrize("tol", [1e-2, 1e-5])
def test_value_iteration_meets_its_stopping_bound(name, tol):
    """‖Q − Q*‖∞ < tol for the rule ‖Q_{k+1} − Q_k‖∞ < tol (1 − γ)/γ; Q* from a run with tol = 1e-12."""
    world = make_gridworld(name)
    reference = value_iteration(world, tol=1e-12).q
    assert np.max(np.abs(value_iteration(world, tol=tol).q - reference)) < tol


def test_the_naive_stopping_rule_would_not_meet_the_bound():
    """Stopping at ‖Q_{k+1} − Q_k‖∞ < tol (without (1 − γ)/γ) leaves an error far above tol at γ = 0.99.

    This is why the bound above is a real test: on the slippery lake the values creep up
    slowly, and the rule's factor is what turns a small change into a small error.
    """
    world = make_gridworld("frozen_lake", gamma=0.99)
    mdp, tol = world.mdp, 1e-4
    reference = value_iteration(world, tol=1e-12).q
    q, change = np.zeros_like(reference), np.inf
    while change >= tol:
        v = np.where(mdp.terminal, 0.0, q.max(axis=1))
        q_next = np.einsum("sat,sat->sa", mdp.transition, mdp.reward + mdp.gamma * v)
        change, q = np.max(np.abs(q_next - q)), q_next
    assert np.max(np.abs(q - reference)) > 10 * tol
    assert np.max(np.abs(value_iteration(world, tol=tol).q - reference)) < tol


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_value_iteration_agrees_with_an_exact_linear_solve(name):
    """Q* = Q^{π*}: evaluate the greedy policy of value iteration by solving (I − γ P_π) q = r."""
    world = make_gridworld(name)
    solution = value_iteration(world, tol=1e-10)
    policy = np.eye(world.n_actions)[np.argmax(solution.q, axis=1)]
    np.testing.assert_allclose(evaluate_policy(world, policy), solution.q, atol=1e-9)


def test_policy_evaluation_of_a_random_walk_solves_bellmans_equation():
    world = make_gridworld("frozen_lake")
    mdp = world.mdp
    policy = np.full((world.n_states, world.n_actions), 0.25)
    q = evaluate_policy(world, policy)
    v_next = (policy * q).sum(axis=1) * ~mdp.terminal
    bellman = np.einsum("sat,sat->sa", mdp.transition, mdp.reward + mdp.gamma * v_next[None, None, :])
    np.testing.assert_allclose(q[~mdp.terminal], bellman[~mdp.terminal], atol=1e-12)
    assert np.all(q[mdp.terminal] == 0)


def test_sample_step_draws_from_the_transition_table():
    """Frequencies of 40 000 slippery moves per (s, a) match T within 5 binomial standard deviations."""
    world = make_gridworld("frozen_lake")
    mdp = world.mdp
    n = 40_000
    np.random.seed(3)
    for s in np.flatnonzero(~mdp.terminal)[:4]:
        for a in range(world.n_actions):
            counts = np.bincount([sample_step(mdp, s, a)[0] for _ in range(n)], minlength=world.n_states)
            p = mdp.transition[s, a]
            assert np.all(np.abs(counts / n - p) <= 5 * np.sqrt(p * (1 - p) / n) + 1e-12)
    next_state, reward, terminal = sample_step(mdp, world.state_at(3, 2), ACTIONS.index("right"))
    assert mdp.transition[world.state_at(3, 2), ACTIONS.index("right"), next_state] > 0
    assert reward == mdp.reward[world.state_at(3, 2), ACTIONS.index("right"), next_state]
    assert terminal == mdp.terminal[next_state]


def test_exploring_starts_spread_the_start_over_non_terminal_states():
    world = make_gridworld("frozen_lake", exploring_starts=True)
    np.random.seed(0)
    starts = {int(sample_start(world.mdp)) for _ in range(2000)}
    assert starts == set(np.flatnonzero(~world.mdp.terminal).tolist())
    np.random.seed(0)
    assert {int(sample_start(make_gridworld("frozen_lake").mdp)) for _ in range(50)} == {0}


def test_cliff_sends_the_agent_back_to_the_start():
    world = make_gridworld("cliff")
    above_cliff = world.state_at(2, 5)
    down = ACTIONS.index("down")
    assert world.mdp.transition[above_cliff, down, world.state_at(3, 0)] == 1.0
    assert world.mdp.reward[above_cliff, down, world.state_at(3, 0)] == -100.0


def test_a_slippery_cliff_keeps_the_expected_reward_exact():
    """From S, 'right' slips off the cliff (−100, back to S) with 0.8 or bumps the edge (−1, S) with 0.1:
    both outcomes land on S, so R(S, right, S) is their mean and Σ T R is the exact expected reward."""
    world = make_gridworld("cliff", slip=0.2)
    start, right = world.state_at(3, 0), ACTIONS.index("right")
    mdp = world.mdp
    assert mdp.transition[start, right, start] == pytest.approx(0.9)
    assert mdp.reward[start, right, start] == pytest.approx((0.8 * -100 + 0.1 * -1) / 0.9)
    assert mdp.transition[start, right] @ mdp.reward[start, right] == pytest.approx(0.8 * -100 + 0.2 * -1)


def test_greedy_path_follows_the_optimal_policy_and_needs_determinism():
    world = make_gridworld("corridor")
    path = greedy_path(world, value_iteration(world).q)
    np.testing.assert_array_equal(path, np.arange(10))
    assert render_layout(world, path) == "S********G"
    with pytest.raises(ValueError, match="deterministic"):
        greedy_path(make_gridworld("frozen_lake"), np.zeros((16, 4)))


def test_rendering():
    world = make_gridworld("room")
    assert render_layout(world) == "\n".join(LAYOUTS["room"].rows) == str(world)
    solution = value_iteration(world)
    values = render_values(world, solution.v).splitlines()
    assert values[4].split()[-1] == "0.00" and values[0].split()[5] == "####"
    policy = render_policy(world, solution.greedy).splitlines()
    assert policy[2].split()[:6] == ["→"] * 6  # through the door
    assert policy[0].split()[0] == "→↓" and policy[4].split()[-1] == "G"  # ties shown as several arrows
    cliff = render_policy(make_gridworld("cliff"), value_iteration(make_gridworld("cliff")).greedy)
    assert cliff.splitlines()[3].split() == ["↑"] + ["C"] * 10 + ["G"]


def test_greedy_actions_with_ties():
    q = np.array([[1.0, 1.0, 0.0], [0.0, 0.5, 0.5 - 1e-9]])
    np.testing.assert_array_equal(greedy_actions(q), [[True, True, False], [False, True, False]])
    np.testing.assert_array_equal(greedy_actions(q, atol=1e-8), [[True, True, False], [False, True, True]])


# --------------------------------------------------------------------------- bad input


def test_unknown_layout_lists_the_names():
    with pytest.raises(ValueError, match="'corridor', 'room', 'frozen_lake', 'cliff'.*got 'maze'"):
        make_gridworld("maze")


@pytest.mark.parametrize("kwargs, error, match", [
    ({"gamma": 0.0}, ValueError, r"gamma must be in \(0, 1\] \(got 0\)"),
    ({"gamma": 1.5}, ValueError, r"gamma must be in \(0, 1\] \(got 1.5\)"),
    ({"slip": 1.0}, ValueError, r"slip must be in \[0, 1\) \(got 1\)"),
    ({"slip": -0.1}, ValueError, r"slip must be in \[0, 1\) \(got -0.1\)"),
    ({"rewards": {"#": 1.0}}, ValueError, r"rewards key must be one of .* \(got '#'\)"),
    ({"rewards": {"G": "ten"}}, TypeError, r"rewards\['G'\] must be a real number"),
])
def test_bad_gridworld_parameters(kwargs, error, match):
    with pytest.raises(error, match=match):
        make_gridworld("corridor", **kwargs)


@pytest.mark.parametrize("rows, match", [
    ((), "non-empty sequence of equally long strings"),
    (("S..", ".."), "non-empty sequence of equally long strings"),
    (("S.x",), r"unknown symbols \['x'\]"),
    (("...G",), "at least one start cell 'S'"),
])
def test_bad_maps(rows, match):
    with pytest.raises(ValueError, match=match):
        build_gridworld(rows, gamma=0.9)


def valid_mdp_arrays():
    transition = np.array([[[0.0, 1.0], [1.0, 0.0]], [[0.0, 1.0], [0.0, 1.0]]])
    return dict(transition=transition, reward=np.zeros((2, 2)), gamma=0.9, terminal=[False, True], start=[1.0, 0.0])


@pytest.mark.parametrize("change, match", [
    ({"transition": np.ones((2, 2, 3)) / 3}, r"shape \(n_states, n_actions, n_states\)"),
    ({"transition": np.full((2, 2, 2), 0.4)}, "probability distribution over next states"),
    ({"transition": np.array([[[1.5, -0.5], [1.0, 0.0]], [[0.0, 1.0], [0.0, 1.0]]])}, "probability distribution"),
    ({"reward": np.zeros(3)}, r"reward must have shape \(2, 2, 2\).*or \(2, 2\)"),
    ({"reward": np.full((2, 2), np.nan)}, "reward contains NaN"),
    ({"terminal": [True]}, r"terminal must have shape \(2,\)"),
    ({"start": [0.5, 0.4]}, "start must be a probability distribution"),
    ({"start": [0.0, 1.0]}, "zero on terminal states"),
    ({"gamma": -1}, r"gamma must be in \(0, 1\]"),
])
def test_bad_mdp_arrays(change, match):
    with pytest.raises(ValueError, match=match):
        build_mdp(**{**valid_mdp_arrays(), **change})


def test_build_mdp_makes_terminal_states_absorbing():
    arrays = valid_mdp_arrays()
    arrays["transition"][1] = [[1.0, 0.0], [1.0, 0.0]]
    arrays["reward"] = np.ones((2, 2))
    mdp = build_mdp(**arrays)
    np.testing.assert_array_equal(mdp.transition[1], [[0.0, 1.0], [0.0, 1.0]])
    assert np.all(mdp.reward[1] == 0) and np.all(mdp.reward[0] == 1)
    np.testing.assert_array_equal(mdp.cumulative_transition[..., -1], 1.0)


def test_bad_solver_arguments():
    world = make_gridworld("corridor")
    with pytest.raises(ValueError, match="value_iteration needs γ < 1 .*gamma=0.99"):
        value_iteration(make_gridworld("corridor", gamma=1.0))
    with pytest.raises(ValueError, match=r"tol must be in \(0, inf\) \(got 0\)"):
        value_iteration(world, tol=0.0)
    with pytest.raises(ValueError, match=r"potential must have shape \(10,\) for Φ\(s\) or \(10, 4\)"):
        value_iteration(world, potential=np.zeros(3))
    with pytest.raises(TypeError, match="mdp must be a TabularMDP or a Gridworld"):
        value_iteration("corridor")
    with pytest.raises(RuntimeError, match="did not reach tol"):
        value_iteration(world, tol=1e-12, max_iterations=3)
    with pytest.raises(ValueError, match="policy.*probability distribution over actions"):
        evaluate_policy(world, np.ones((10, 4)))
    with pytest.raises(ValueError, match=r"policy must have shape \(10, 4\)"):
        evaluate_policy(world, np.ones((4, 10)))
    with pytest.raises(ValueError, match=r"values must have shape \(10,\)"):
        render_values(world, np.zeros(9))
    with pytest.raises(ValueError, match=r"cell \(1, 0\) of gridworld 'corridor' is not a state"):
        world.state_at(1, 0)
