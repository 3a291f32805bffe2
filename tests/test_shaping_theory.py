"""Shaping theory against exact ground truth (paper, section 2.2 and section 3).

What is checked, with Q* from value iteration or exact linear solves, never from a learner:

1. Ng et al. (1999): with F = γΦ(s') − Φ(s) and Φ(terminal) = 0, the shaped MDP has
   Q*_F = Q* − Φ(s), so the optimal policies are the same.
2. Wiewiora et al. (2003), look-ahead advice F = γΦ(s', a') − Φ(s, a): for every policy π
   the shaped return telescopes, Q^π_F = Q^π − Φ(s, a); the best achievable is
   Q*_F = Q* − Φ, and the optimal action is argmax_a Q*_F(s, a) + Φ(s, a) -- acting greedily
   on Q*_F alone is *not* optimal (the advice has to be added back).
3. A bonus that is not potential-based (reward progress towards the goal, no penalty for
   moving away) makes the optimal agent go round in circles (Randløv & Alstrøm 1998).
4. A terminal state with Φ ≠ 0 changes the optimal policy too: hence Φ(terminal) = 0.
5. Wiewiora (2003): a Q-learner shaped with Φ(s) and one initialised with Q₀ = Φ, fed the same
   experience, differ by exactly Φ(s) at all times and so choose the same greedy actions.
6. The catch of point 2 for a learner: Q-learning shaped with a state-action potential and
   acting greedily on its own Q (as the paper's agents do) can learn a sub-optimal policy;
   with a state potential it cannot.
"""

import numpy as np
import pytest

from rlfd_teach.domains.gridworld import (
    LAYOUTS, build_mdp, evaluate_policy, greedy_actions, greedy_path, make_gridworld, render_layout, value_iteration,
)
from rlfd_teach.learners.tabular import TabularParams, q_lambda_update, q_learning_update, run_q_lambda, run_q_learning
from rlfd_teach.methods import NO_PRIOR_USE, prior_use
from rlfd_teach.learners.traces import clear_traces, make_traces

TOL = 1e-10  # value iteration's ‖Q − Q*‖∞ bound
TIES = 1e-8  # two values closer than this are ties (≫ 4·TOL, ≪ any real gap in these worlds)


def random_potential(world, rng, *shape, scale=1.0):
    """Φ uniform in [−scale, scale] with Φ(terminal) = 0."""
    phi = rng.uniform(-scale, scale, (world.n_states, *shape))
    phi[world.mdp.terminal] = 0.0
    return phi


def with_state_shaping(mdp, phi):
    """The MDP with reward R(s, a, s') + γΦ(s') − Φ(s): an ordinary MDP again (Ng's construction)."""
    shaped = mdp.reward + mdp.gamma * phi[None, None, :] - phi[:, None, None]
    return build_mdp(mdp.transition, shaped, mdp.gamma, mdp.terminal, mdp.start)


# --------------------------------------------------------------------------- 1. Ng et al. (1999)


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_state_potential_shaping_keeps_the_optimal_policy(name):
    """Random Φ(s), three draws per layout: Q*_F = Q* − Φ(s) and the optimal action sets are equal."""
    world = make_gridworld(name)
    q_star = value_iteration(world, tol=TOL).q
    rng = np.random.default_rng(0)
    for _ in range(3):
        phi = random_potential(world, rng, scale=5.0)
        shaped = value_iteration(with_state_shaping(world.mdp, phi), tol=TOL)
        np.testing.assert_allclose(shaped.q, q_star - phi[:, None], atol=2 * TOL)
        np.testing.assert_array_equal(greedy_actions(shaped.q, TIES), greedy_actions(q_star, TIES))
        # value_iteration's own shaped operator (the look-ahead form, with Φ(s, a) = Φ(s)) agrees
        np.testing.assert_allclose(value_iteration(world, tol=TOL, potential=phi).q, shaped.q, atol=2 * TOL)


# --------------------------------------------------------------------------- 2. Wiewiora et al. (2003)


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_look_ahead_advice_telescopes_for_every_policy(name):
    """Q^π_F = Q^π − Φ(s, a) for random stochastic π, by exact linear solves (no value iteration)."""
    world = make_gridworld(name)
    rng = np.random.default_rng(1)
    for _ in range(3):
        phi = random_potential(world, rng, world.n_actions, scale=3.0)
        policy = rng.dirichlet(np.ones(world.n_actions), size=world.n_states)
        np.testing.assert_allclose(evaluate_policy(world, policy, potential=phi),
                                   evaluate_policy(world, policy) - phi, atol=1e-8)


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_look_ahead_advice_keeps_the_optimal_policy_once_the_advice_is_added_back(name):
    """argmax_a Q*_F(s, a) + Φ(s, a) = argmax_a Q*(s, a), while argmax_a Q*_F(s, a) alone is not optimal.

    Q*_F is the fixed point of the shaped Bellman optimality equation (value_iteration with a
    state-action potential); it is attained by that policy and no random policy beats it.
    """
    world = make_gridworld(name)
    q_star = value_iteration(world, tol=TOL).q
    rng = np.random.default_rng(2)
    for _ in range(3):
        phi = random_potential(world, rng, world.n_actions, scale=3.0)
        q_shaped = value_iteration(world, tol=TOL, potential=phi).q
        np.testing.assert_allclose(q_shaped, q_star - phi, atol=2 * TOL)
        advised = greedy_actions(q_shaped + phi, TIES)
        np.testing.assert_array_equal(advised, greedy_actions(q_star, TIES))
        assert np.any(greedy_actions(q_shaped, TIES)[~world.mdp.terminal] != advised[~world.mdp.terminal])
        # Q*_F is what the advised policy achieves under shaping, and an upper bound for any policy
        advised_policy = np.eye(world.n_actions)[np.argmax(q_shaped + phi, axis=1)]
        np.testing.assert_allclose(evaluate_policy(world, advised_policy, potential=phi), q_shaped, atol=1e-8)
        for policy in rng.dirichlet(np.ones(world.n_actions), size=(5, world.n_states)):
            assert np.all(evaluate_policy(world, policy, potential=phi) <= q_shaped + 1e-8)


# --------------------------------------------------------------------------- 3. and 4. counter-examples


def distance_to_goal(world):
    """Fewest moves from each state to a terminal state (deterministic world)."""
    successor = world.mdp.transition.argmax(axis=2)
    distance = np.where(world.mdp.terminal, 0.0, np.inf)
    for _ in range(world.n_states):
        distance = np.where(world.mdp.terminal, 0.0, 1.0 + distance[successor].min(axis=1))
    return distance


def test_a_progress_bonus_that_is_not_a_potential_makes_the_agent_circle_forever():
    """Reward c = 0.5 for every step that gets closer to G, nothing for stepping away.

    Stepping away and back earns c every two steps forever, γc/(1 − γ²) = 2.4, which beats
    the 1 + c of finishing; so the optimal agent of the shaped MDP walks up to the goal and
    then paces next to it for ever, like Randløv & Alstrøm's bicycle riding in circles::

        S****#....
        ....*#....
        ....******      (the path; in its last cell the agent steps up and down, forever)
        .....#...*
        .....#...G

    The potential-based version of the same advice, Φ(s) = −c·d(s), also rewards progress
    (F = c(d(s) − γ d(s')) > 0 when d(s') = d(s) − 1) but charges for stepping away, and the
    agent takes a shortest path, as without shaping.
    """
    world = make_gridworld("room")
    mdp, c = world.mdp, 0.5
    d = distance_to_goal(world)
    start = int(np.argmax(mdp.start))

    unshaped = greedy_path(world, value_iteration(world, tol=TOL).q)
    assert mdp.terminal[unshaped[-1]] and len(unshaped) - 1 == d[start]

    progress_bonus = c * (d[None, None, :] < d[:, None, None])
    circling = build_mdp(mdp.transition, mdp.reward + progress_bonus, mdp.gamma, mdp.terminal, mdp.start)
    path = greedy_path(circling, value_iteration(circling, tol=TOL).q, max_steps=500)
    picture = render_layout(world, path)
    assert len(path) == 501 and not mdp.terminal[path[-1]], picture  # never arrives
    cycle = path[-2:]
    assert cycle[0] != cycle[1] and np.all(path[-100:].reshape(-1, 2) == cycle), picture  # a 2-cycle
    assert min(d[cycle]) == 1  # ... right next to the goal

    potential = with_state_shaping(mdp, -c * d)
    fixed = greedy_path(potential, value_iteration(potential, tol=TOL).q)
    assert mdp.terminal[fixed[-1]] and len(fixed) - 1 == d[start]


def test_a_terminal_state_with_nonzero_potential_changes_the_optimal_policy():
    """With Φ(G) = −20 instead of 0, entering G costs γ·20: the agent of the shaped MDP avoids the goal.

    (F = γΦ(s') − Φ(s) telescopes to −Φ(s₀) only if the potential where the episode ends is 0.)
    """
    world = make_gridworld("corridor")
    phi = random_potential(world, np.random.default_rng(4))
    for goal_potential, reaches_goal in ((0.0, True), (-20.0, False)):
        phi[world.mdp.terminal] = goal_potential
        shaped = with_state_shaping(world.mdp, phi)
        path = greedy_path(shaped, value_iteration(shaped, tol=TOL).q, max_steps=50)
        assert world.mdp.terminal[path[-1]] == reaches_goal, render_layout(world, path)


# --------------------------------------------------------------------------- 5. shaping = initialisation


@pytest.mark.parametrize("name", ["room", "frozen_lake"])
@pytest.mark.parametrize("lam", [None, 0.0, 0.8])
@pytest.mark.parametrize("next_action", ["taken", "greedy"])
def test_shaping_with_a_state_potential_equals_initialising_with_it(name, lam, next_action):
    """Same experience ⇒ Q_init(s, a) − Q_shaped(s, a) = Φ(s) after every update, and equal greedy sets.

    Wiewiora (2003): δ_init = r + γ max Q_init(s') − Q_init(s, a) equals δ_shaped = r + γΦ(s') − Φ(s)
    + γ max Q_shaped(s') − Q_shaped(s, a) whenever the difference is Φ(s), so it stays Φ(s).
    The experience is a fixed stream from a uniformly random behaviour; ``lam=None`` is
    one-step Q-learning, otherwise Watkins's Q(λ), whose cuts also agree (they depend on
    argmax_a Q(s', a), which a state-wise offset does not change).
    """
    world = make_gridworld(name)
    mdp, n_states, n_actions = world.mdp, world.n_states, world.n_actions
    rng = np.random.default_rng(3)
    phi = random_potential(world, rng, scale=2.0)
    prior = np.repeat(phi[:, None], n_actions, axis=1)
    params = TabularParams(alpha=0.3, alpha_decay=0.0, gamma=mdp.gamma, epsilon=0.0)
    shaped = prior_use(initialise=False, shape=True, next_action=next_action)
    learners = [(np.zeros((n_states, n_actions)), shaped), (prior.copy(), NO_PRIOR_USE)]
    gamma_lambda = mdp.gamma * (lam or 0.0)
    memory = [(np.zeros((n_states, n_actions), np.int64), make_traces(n_actions, n_states, 1, gamma_lambda, 100))
              for _ in learners]
    n_updates = 0
    for episode in range(60):
        for _, traces in memory:
            clear_traces(traces)
        state = int(np.argmax(mdp.start))
        action = int(rng.integers(n_actions))
        for _ in range(100):
            next_state = int(np.searchsorted(mdp.cumulative_transition[state, action], rng.random(), side="right"))
            reward, terminal = mdp.reward[state, action, next_state], bool(mdp.terminal[next_state])
            next_action = -1 if terminal else int(rng.integers(n_actions))
            for (q, use), (visits, traces) in zip(learners, memory):
                if lam is None:
                    q_learning_update(q, visits, prior, params, use, state, action, reward, next_state, next_action,
                                      terminal)
                else:
                    q_lambda_update(q, traces, prior, params, use, state, action, reward, next_state, next_action,
                                    terminal)
            (q_shaped, _), (q_init, _) = learners
            assert np.max(np.abs(q_init - q_shaped - prior)) < 1e-12
            assert np.array_equal(greedy_actions(q_init, TIES), greedy_actions(q_shaped, TIES))
            n_updates += 1
            if terminal:
                break
            state, action = next_state, next_action
    assert n_updates > 300 and np.any(q_shaped != 0)


@pytest.mark.parametrize("seed", range(3))
def test_shaped_and_initialised_agents_behave_identically(seed):
    """End to end: the same seed gives the two agents the same choices, episodes and returns.

    ε-greedy on Q_init(s, ·) = Q_shaped(s, ·) + Φ(s) picks the same actions (same greedy set,
    same random draws), so the experience is the same and (by the test above) so is the
    difference Φ(s).
    """
    world = make_gridworld("frozen_lake")
    phi = random_potential(world, np.random.default_rng(seed), scale=2.0)
    prior = np.repeat(phi[:, None], world.n_actions, axis=1)
    common = dict(alpha=0.2, epsilon=0.1, lam=0.6, n_episodes=300, seed=seed, prior=prior)
    shaped = run_q_lambda(world, shape=True, **common)
    initialised = run_q_lambda(world, initialise=True, **common)
    np.testing.assert_array_equal(shaped.steps, initialised.steps)
    np.testing.assert_array_equal(shaped.returns, initialised.returns)
    np.testing.assert_allclose(initialised.q - shaped.q, prior, rtol=0, atol=1e-12)
    assert shaped.returns.sum() > 0  # the agents did reach the goal


# --------------------------------------------------------------------------- 6. the learner's catch


def test_q_learning_shaped_with_state_action_advice_can_learn_a_suboptimal_policy():
    """Same experience budget, deterministic 4×4 lake, exploring starts, uniform behaviour (ε = 1), α = 1/n^0.8:

    - unshaped, and shaped with a random state potential b(s, a) = Φ(s): the greedy policy on Q is
      optimal in every state (Ng: Q → Q* − Φ(s), same argmax);
    - shaped (and initialised) with a random state-action prior b(s, a) ∈ [0, 1], with either
      a' rule: the greedy policy on Q is sub-optimal in some states (measured: optimal in only
      18-64 % of them).  The shaped optimum is Q* − b, whose argmax is not argmax Q* (point 2),
      and the off-policy target max_a' Q(s', a') with F's a' does not even converge to it.
      Wiewiora's guarantee needs the agent to act on Q + b.
    """
    world = make_gridworld("frozen_lake", slip=0.0, gamma=0.9, exploring_starts=True)
    optimal = value_iteration(world, tol=TOL).greedy
    live = np.flatnonzero(~world.mdp.terminal)

    def optimal_everywhere(q):
        return all(optimal[s, np.argmax(q[s])] for s in live)

    common = dict(alpha=1.0, alpha_decay=0.8, epsilon=1.0, n_episodes=20_000)
    for seed in range(4):
        rng = np.random.default_rng(seed)
        assert optimal_everywhere(run_q_learning(world, seed=seed, **common).q)
        state_potential = np.repeat(random_potential(world, rng)[:, None], world.n_actions, axis=1)
        assert optimal_everywhere(run_q_learning(world, seed=seed, prior=state_potential, shape=True, **common).q)
        prior = 0.5 + random_potential(world, rng, world.n_actions, scale=0.5)  # b ∈ [0, 1], like Φᴰ
        prior[world.mdp.terminal] = 0.0
        for next_action in ("taken", "greedy"):
            shaped = run_q_learning(world, seed=seed, prior=prior, initialise=True, shape=True,
                                    next_action=next_action, **common)
            assert not optimal_everywhere(shaped.q)
