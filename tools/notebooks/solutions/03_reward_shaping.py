# ---
# jupyter:
#   jupytext:
#     formats: solutions///ipynb,tools/notebooks/solutions///py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.8
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# *Generated from `tools/notebooks/solutions/03_reward_shaping.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 03_reward_shaping`; edits made only in this notebook are lost.*

# %% [markdown]
# # 03 · Exercise: potential-based reward shaping
#
# Reward shaping adds a reward $F$ to the environment's reward $R$ to guide a learner (paper, section 2.2):
#
# $$R_F(s, a, s') = R(s, a, s') + F(s, a, s').$$
#
# Any $F$ would change the task; a **potential-based** $F = \gamma\Phi(s') - \Phi(s)$ provably does not (Ng et al.
# 1999), and neither does its state-action form $F = \gamma\Phi(s', a') - \Phi(s, a)$ (Wiewiora et al. 2003), which
# the paper's $\Phi^D$ uses. Lecture notebook [03](../notebooks/03_reward_shaping.ipynb) showed what goes wrong
# without it. Here you write:
#
# 1. `shaped_rewards`: the shaped reward table $R_F$ of an MDP, for a state potential $\Phi(s)$;
# 2. `episode_shaping_rewards`: the shaping rewards along an episode, for a state-action potential $\Phi(s, a)$;
# 3. `shaped_q_star`: the optimal values of the shaped problem, by value iteration, to see the guarantee at work.
#
# One convention runs through all three: **the potential of a terminal state is 0**.
#
# **Prerequisites:** lecture [03](../notebooks/03_reward_shaping.ipynb) sections 2 and 5 (potential-based shaping, state-action potentials). Terms are explained in the course's
# [glossary](../docs/glossary.md).
#
# **Study time:** about 45 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. A check calls your function on seeded inputs and edge cases and compares it with the library's own
# implementation: it says ✓, or shows the first input where your answer differs, both values, and a hint.

# %%
import numpy as np

from rlfd_teach import checks as check
from rlfd_teach.domains.gridworld import ACTIONS, make_gridworld, value_iteration

# %% [markdown]
# ## 1 · The shaped reward table
#
# With a potential $\Phi : S \to \mathbb{R}$ over states, Ng et al.'s shaping reward of a transition
# $s \xrightarrow{a} s'$ is
#
# $$F(s, a, s') = \gamma\,\Phi(s') - \Phi(s), \qquad \Phi(\text{terminal}) = 0 .$$
#
# Why the convention: along an episode $s_0, \dots, s_T$ the discounted shaping rewards telescope to
# $\gamma^T\Phi(s_T) - \Phi(s_0)$. With $\Phi(s_T) = 0$ every episode from $s_0$ gets the same total,
# $-\Phi(s_0)$, whatever the agent did, so no policy gains from the shaping; with $\Phi(s_T) \neq 0$, how (and when)
# an episode ends would earn potential, and the best policy can change.
#
# **Task 1.** Write `shaped_rewards(reward, potential, gamma, terminal)`: `reward[s, a, s']` is $R(s, a, s')$, shape
# `(n_states, n_actions, n_states)`; `potential` is $\Phi(s)$, shape `(n_states,)`; `terminal` a bool array of shape
# `(n_states,)`. Return the table $R_F(s, a, s') = R(s, a, s') + \gamma\Phi(s') - \Phi(s)$ of the same shape, with
# the potential of every terminal state taken as 0 (wherever it appears).

# %% nbgrader={"grade": false, "grade_id": "shaped_rewards", "locked": false, "schema_version": 3, "solution": true, "task": false}
def shaped_rewards(reward, potential, gamma, terminal):
    ### BEGIN SOLUTION
    phi = np.where(terminal, 0.0, potential)
    return np.asarray(reward) + gamma * phi[np.newaxis, np.newaxis, :] - phi[:, np.newaxis, np.newaxis]
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_shaped_rewards", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.shaped_rewards(shaped_rewards)
### BEGIN HIDDEN TESTS
check.shaped_rewards(shaped_rewards, seed=301)
### END HIDDEN TESTS

# %% [markdown]
# The guarantee, tested. On notebook 01's slippery `frozen_lake` (reward 1 at the goal `G`; the holes `H` end the
# episode with nothing), shape with a potential that has nothing to do with the task, random numbers, and solve both
# problems exactly by value iteration: the optimal actions are the same in every state. Then forget the convention
# and let the goal and the holes keep their random potentials:

# %%
lake = make_gridworld("frozen_lake")
terminal = lake.mdp.terminal
random_potential = np.random.default_rng(3).uniform(0.0, 1.0, lake.n_states)

def optimal_actions(reward):
    return value_iteration(lake.mdp._replace(reward=reward)).greedy

unshaped = optimal_actions(lake.mdp.reward)
live = ~terminal
for name, counted_as_terminal in (("Φ(terminal) = 0", terminal), ("Φ(terminal) kept", np.zeros_like(terminal))):
    shaped = optimal_actions(shaped_rewards(lake.mdp.reward, random_potential, lake.mdp.gamma, counted_as_terminal))
    same = np.all(shaped == unshaped, axis=1)[live].sum()
    print(f"{name}: the same optimal actions in {same} of {live.sum()} states")


# %% [markdown]
# (Here `lake.mdp._replace(reward=...)` is the same MDP with another reward table.) With the terminal potentials
# kept, falling into a hole pays a bonus $\gamma\Phi(H)$ that has nothing to do with the task, and ending the episode
# there can become worth more than walking on towards the goal.
#
# ## 2 · Shaping along an episode, with actions
#
# The paper's potential $\Phi^D(s, a)$ rates state-*action* pairs. Wiewiora et al.'s shaping reward then looks one
# action ahead,
#
# $$F(s_t, a_t, s_{t+1}, a_{t+1}) = \gamma\,\Phi(s_{t+1}, a_{t+1}) - \Phi(s_t, a_t),$$
#
# where $a_{t+1}$ is the action the agent takes next. On the last transition $s_{T-1} \to s_T$, with $s_T$
# terminal, $\Phi(s_T, \cdot) = 0$ and $F = -\Phi(s_{T-1}, a_{T-1})$.
#
# **Task 2.** Write `episode_shaping_rewards(potential, states, actions, gamma)`: `potential[s, a]` is
# $\Phi(s, a)$, shape `(n_states, n_actions)`; `states` $= s_0, \dots, s_T$ and `actions` $= a_0, \dots, a_T$ are
# integer arrays of length $T + 1$ ($s_T$ is terminal, so $a_T$ never matters). Return the $T$ shaping rewards
# $F_0, \dots, F_{T-1}$ as an array.

# %% nbgrader={"grade": false, "grade_id": "episode_shaping_rewards", "locked": false, "schema_version": 3, "solution": true, "task": false}
def episode_shaping_rewards(potential, states, actions, gamma):
    ### BEGIN SOLUTION
    phi = np.asarray(potential)[states, actions]  # Φ(s_t, a_t) for t = 0 … T
    phi[-1] = 0.0  # s_T is terminal
    return gamma * phi[1:] - phi[:-1]
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_episode_shaping_rewards", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.episode_shaping_rewards(episode_shaping_rewards)

# %% [markdown]
# The telescoping sum, on a random episode (`n_steps` random steps, then the terminal state): the discounted shaping
# rewards add up to $-\Phi(s_0, a_0)$, whatever the episode did in between.

# %%
rng = np.random.default_rng(5)
n_steps = 20
potential = rng.random((6, 3))
states, actions = np.append(rng.integers(0, 5, n_steps), 5), rng.integers(0, 3, n_steps + 1)
for gamma in (1.0, 0.9):
    shaping = episode_shaping_rewards(potential, states, actions, gamma)
    total = np.sum(gamma ** np.arange(len(shaping)) * shaping)
    print(f"γ = {gamma}:  Σ γᵗ F_t = {total:.6f},   −Φ(s₀, a₀) = {-potential[states[0], actions[0]]:.6f}")


# %% [markdown]
# ## 3 · The optimal values of the shaped problem
#
# How does shaping leave the optimal policy alone? Solve the shaped problem exactly. Its Bellman optimality equation
# has the shaping reward inside, and because $F$ depends on the next action $a'$, so does the choice of $a'$:
#
# $$Q^*_\Phi(s, a) = \sum_{s'} T(s' \mid s, a)\Big[R(s, a, s') - \Phi(s, a)
#   + \gamma \max_{a'} \big(\Phi(s', a') + Q^*_\Phi(s', a')\big)\Big],$$
#
# with $\Phi(\text{terminal}, \cdot) = 0$ and $Q^*_\Phi(\text{terminal}, \cdot) = 0$. Its solution is
# $Q^*_\Phi = Q^* - \Phi$ (Ng et al. 1999 for $\Phi(s)$, Wiewiora et al. 2003 for $\Phi(s, a)$): for a state
# potential, $-\Phi(s)$ is the same for every action, so the best action is unchanged.
#
# **Task 3.** Write `shaped_q_star(transition, reward, gamma, terminal, potential)` by value iteration on the
# equation above, as in exercise 01: the arguments are those of exercise 01's `value_iteration` plus `potential`,
# $\Phi(s, a)$ of shape `(n_states, n_actions)`. Start from $Q = 0$, iterate until the largest change of a sweep is
# below $10^{-10}$, and return $Q^*_\Phi$ of shape `(n_states, n_actions)`.

# %% nbgrader={"grade": false, "grade_id": "shaped_q_star", "locked": false, "schema_version": 3, "solution": true, "task": false}
def shaped_q_star(transition, reward, gamma, terminal, potential):
    ### BEGIN SOLUTION
    terminal = np.asarray(terminal, dtype=bool)
    phi = np.where(terminal[:, np.newaxis], 0.0, potential)
    q = np.zeros_like(phi)
    while True:
        continuation = np.where(terminal, 0.0, np.max(phi + q, axis=1))
        q_next = np.einsum("sat,sat->sa", transition, reward + gamma * continuation) - phi
        q_next[terminal] = 0.0
        if np.max(np.abs(q_next - q)) < 1e-10:
            return q_next
        q = q_next
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_shaped_q_star", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.shaped_q_star(shaped_q_star)
### BEGIN HIDDEN TESTS
check.shaped_q_star(shaped_q_star, seed=303)
### END HIDDEN TESTS

# %% [markdown]
# Now a state-action potential that gives advice: "always go right", $\Phi(s, \text{right}) = 1$ and 0 for the other
# moves, in the `room`. The shaped values are exactly $Q^* - \Phi$; an agent that acts greedily on them alone avoids
# the advised action, while one that acts on $Q^*_\Phi + \Phi$ (Wiewiora's *look-ahead advice*, exercise 05) is
# optimal everywhere:

# %%
room = make_gridworld("room")
advice = np.zeros((room.n_states, room.n_actions))
advice[:, ACTIONS.index("right")] = 1.0
solution = value_iteration(room)
q_shaped = shaped_q_star(room.mdp.transition, room.mdp.reward, room.mdp.gamma, room.mdp.terminal, advice)
live = ~room.mdp.terminal
print(f"max |Q*_Φ − (Q* − Φ)| over the non-terminal states: {np.abs(q_shaped - (solution.q - advice))[live].max():.1e}")

for name, values in (("Q*_Φ", q_shaped), ("Q*_Φ + Φ", q_shaped + advice)):
    chosen = np.argmax(values, axis=1)
    optimal = solution.greedy[np.arange(room.n_states), chosen]
    print(f"acting on {name:9s}: an optimal action in {optimal[live].sum()} of {live.sum()} states")
assert not np.any(np.argmax(q_shaped, axis=1)[live] == ACTIONS.index("right"))  # acting on Q*_Φ alone never goes right

# %% [markdown]
# ## Summary
#
# * $F = \gamma\Phi(s') - \Phi(s)$, or $\gamma\Phi(s', a') - \Phi(s, a)$, with the potential of a terminal state 0;
#   then the shaping rewards of an episode telescope to $-\Phi(s_0, a_0)$, and the optimal policy is unchanged.
# * The shaped problem's optimal values are $Q^* - \Phi$: a state potential shifts every action of a state alike,
#   a state-action potential does not, and the agent must then act on $Q + \Phi$.
#
# The library's versions: `rlfd_teach.priors.shaping_reward` and
# `rlfd_teach.domains.gridworld.value_iteration(mdp, potential=Φ)`.
# **Concept question.** On the lake of section 1, why did the optimal actions change when the goal and the holes
# kept their random potentials, and why not when their potential was 0?
#
# <details><summary>Answer</summary>
#
# The discounted shaping rewards of an episode add up to $\gamma^T\Phi(s_T) - \Phi(s_0)$. With $\Phi(s_T) = 0$ that
# is $-\Phi(s_0)$ for every episode from $s_0$, so the shaping cannot make one way of acting better than another.
# With the terminal potentials kept, the total depends on *where* (and when) the episode ends: a hole with a large
# potential pays a bonus for falling in, and a policy that heads for it can become optimal.
#
# </details>
#
# Next: [exercises/04_demo_potential](04_demo_potential.ipynb), where $\Phi$ comes from demonstrations.
