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
# *Generated from `tools/notebooks/solutions/01_mdps_and_q_learning.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 01_mdps_and_q_learning`; edits made only in this notebook are lost.*

# %% [markdown]
# # 01 · Exercise: ε-greedy, the Q-learning update and value iteration
#
# The paper's learner is Q-learning (section 2.1): an agent that improves its estimates $Q(s, a)$ of how good each
# action is from the rewards it experiences, and explores with ε-greedy action selection. Lecture notebook
# [01](../notebooks/01_mdps_and_q_learning.ipynb) showed it at work and computed the ground truth $Q^*$ by value
# iteration. Here you write the three pieces yourself:
#
# 1. `epsilon_greedy_policy`: the probability of each action under ε-greedy, ties included;
# 2. `q_learning_update`: one step of Q-learning, $Q(s, a) \leftarrow Q(s, a) + \alpha\delta$;
# 3. `value_iteration`: $Q^*$ of an MDP whose dynamics you know.
#
# **Prerequisites:** lecture [01](../notebooks/01_mdps_and_q_learning.ipynb) sections 2 and 3 (the Bellman optimality equation, the TD error, ε-greedy with random tie-breaking). Terms are explained in the course's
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
from rlfd_teach.domains.gridworld import greedy_actions, make_gridworld, render_policy, render_values

# %% [markdown]
# ## 1 · ε-greedy, as probabilities
#
# An agent that only ever takes the action it currently rates best never learns about the others. ε-greedy
# exploration (Sutton & Barto 2018, section 2.2) takes, with probability $\varepsilon$, a uniformly random action
# (any of the $|A|$ actions, the greedy ones included), and otherwise a greedy one,
# $\arg\max_a Q(s, a)$. When several actions tie for the maximum, as every action does at the start of learning with
# $Q_0 = 0$, the tie is broken **uniformly at random**. So with $G$ the set of greedy actions,
#
# $$\pi(a \mid s) = \frac{\varepsilon}{|A|} + (1 - \varepsilon)\,\frac{[a \in G]}{|G|},
#   \qquad G = \{a : Q(s, a) = \max_b Q(s, b)\}.$$
#
# The library's agents *sample* from this distribution (`rlfd_teach.learners.policy.epsilon_greedy`); you write the
# distribution itself.
#
# **Task 1.** Write `epsilon_greedy_policy(q_values, epsilon)`: `q_values` is the array $Q(s, \cdot)$ of shape
# `(n_actions,)`, `epsilon` a number in $[0, 1]$. Return the array $\pi(\cdot \mid s)$ of shape `(n_actions,)`.
# Ties are exact equalities (`q_values == q_values.max()`).

# %% nbgrader={"grade": false, "grade_id": "epsilon_greedy_policy", "locked": false, "schema_version": 3, "solution": true, "task": false}
def epsilon_greedy_policy(q_values, epsilon):
    ### BEGIN SOLUTION
    q_values = np.asarray(q_values, dtype=float)
    greedy = q_values == q_values.max()
    return epsilon / len(q_values) + (1.0 - epsilon) * greedy / greedy.sum()
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_epsilon_greedy_policy", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.epsilon_greedy_policy(epsilon_greedy_policy)

# %% [markdown]
# With $Q_0 = 0$ all four moves of a gridworld tie, so ε-greedy is a uniform random walk, whatever ε is. Once one
# action stands out, ε decides how often the agent still explores:

# %%
for q_values in (np.zeros(4), np.array([0.0, 0.3, 0.3, -1.0]), np.array([0.0, 0.3, 0.1, -1.0])):
    print(f"Q(s, ·) = {q_values}  →  π(· | s) = {epsilon_greedy_policy(q_values, 0.1)}")


# %% [markdown]
# ## 2 · One step of Q-learning
#
# "Temporal difference algorithms, such as Q-learning [Watkins, 1989], approximate the true Q-function by
# iteratively updating their estimates" (paper, section 2.1):
#
# $$Q(s, a) \leftarrow Q(s, a) + \alpha\,\delta, \qquad
#   \delta = R(s, a, s') + \gamma \max_{a'} Q(s', a') - Q(s, a).$$
#
# $\alpha$ is the learning rate and $\delta$ the temporal-difference error: the target $r + \gamma\max_{a'}
# Q(s', a')$ minus the current estimate. When $s'$ is **terminal** nothing follows it, and the target is $r$ alone.
# In a table the row of a terminal state holds whatever it was initialised with, and with function approximation
# (notebook 02) $Q(s', \cdot)$ of a terminal state is rarely 0, so the update must not read it.
#
# **Task 2.** Write `q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma)`: `q` is
# the table of shape `(n_states, n_actions)`, the states and the action are integers, `reward`, `alpha` and `gamma`
# numbers and `next_is_terminal` a bool. Return the table after the update (a copy, or `q` itself updated).

# %% nbgrader={"grade": false, "grade_id": "q_learning_update", "locked": false, "schema_version": 3, "solution": true, "task": false}
def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    ### BEGIN SOLUTION
    q = np.array(q, dtype=float)
    target = reward if next_is_terminal else reward + gamma * np.max(q[next_state])
    q[state, action] += alpha * (target - q[state, action])
    return q
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_q_learning_update", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.q_learning_update(q_learning_update)
### BEGIN HIDDEN TESTS
check.q_learning_update(q_learning_update, seed=101)
### END HIDDEN TESTS

# %% [markdown]
# Your two functions make a complete learner. Here it learns the `corridor` of notebook 01 (ten cells, reward 1 only
# for reaching `G`, γ = 0.9) with α = 0.5 and ε = 0.1, for the episodes the cell's first line sets; the environment
# is the MDP's transition table, sampled with a seeded generator:

# %%
corridor = make_gridworld("corridor")
mdp = corridor.mdp
n_episodes, max_steps = 30, 1000
rng = np.random.default_rng(0)
q = np.zeros((corridor.n_states, corridor.n_actions))
steps = []
for episode in range(n_episodes):
    state = corridor.state_at(0, 0)
    for t in range(1, max_steps + 1):
        action = rng.choice(corridor.n_actions, p=epsilon_greedy_policy(q[state], 0.1))
        next_state = rng.choice(corridor.n_states, p=mdp.transition[state, action])
        reward, done = mdp.reward[state, action, next_state], mdp.terminal[next_state]
        q = q_learning_update(q, state, action, reward, next_state, done, 0.5, mdp.gamma)
        state = next_state
        if done:
            break
    steps.append(t)
print("steps to reach G in episodes 1-10: ", steps[:10])
print(f"steps to reach G in episodes {n_episodes - 9}-{n_episodes}:", steps[-10:])
print(f"\ngreedy actions after {n_episodes} episodes:")
print(render_policy(corridor, greedy_actions(q)))


# %% [markdown]
# In {{ n_episodes }} episodes: the first is a long random walk (every action ties at 0); the single reward at its end
# then flows back at least one cell per episode, until the agent walks straight to `G` in {{ min(steps) }} steps plus
# the odd exploratory one.
#
# ## 3 · Value iteration: the ground truth
#
# When the dynamics $T(s' \mid s, a)$ and the rewards $R(s, a, s')$ are known we need not learn: the optimal action
# values solve the Bellman optimality equation (Sutton & Barto 2018, eq. 3.20),
#
# $$Q^*(s, a) = \sum_{s'} T(s' \mid s, a)\left[R(s, a, s') + \gamma \max_{a'} Q^*(s', a')\right],
#   \qquad Q^*(\text{terminal}, \cdot) = 0.$$
#
# Value iteration starts from $Q_0 = 0$ and applies the right-hand side to every $(s, a)$ at once, sweep after
# sweep. For $\gamma < 1$ each sweep shrinks the error by at least a factor γ, so it converges to $Q^*$.
#
# **Task 3.** Write `value_iteration(transition, reward, gamma, terminal)`: `transition[s, a, s']` is
# $T(s' \mid s, a)$ and `reward[s, a, s']` is $R(s, a, s')$, both of shape `(n_states, n_actions, n_states)`;
# `gamma` is in $(0, 1)$; `terminal` is a bool array of shape `(n_states,)`. A terminal state has value 0: use
# $V(s') = 0$ for a terminal $s'$ and return $Q(\text{terminal}, \cdot) = 0$, whatever its rows of `transition`
# and `reward` hold. Iterate until the largest change of a sweep is below $10^{-10}$ and return $Q^*$, shape
# `(n_states, n_actions)`. (`np.einsum("sat,sat->sa", transition, x)` sums over $s'$.)

# %% nbgrader={"grade": false, "grade_id": "value_iteration", "locked": false, "schema_version": 3, "solution": true, "task": false}
def value_iteration(transition, reward, gamma, terminal):
    ### BEGIN SOLUTION
    terminal = np.asarray(terminal, dtype=bool)
    q = np.zeros(np.shape(transition)[:2])
    while True:
        v = np.where(terminal, 0.0, q.max(axis=1))  # V(s') = max_a' Q(s', a'), 0 when s' is terminal
        q_next = np.einsum("sat,sat->sa", transition, reward + gamma * v)
        q_next[terminal] = 0.0
        if np.max(np.abs(q_next - q)) < 1e-10:
            return q_next
        q = q_next
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_value_iteration", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.value_iteration(value_iteration)
### BEGIN HIDDEN TESTS
check.value_iteration(value_iteration, seed=102)
### END HIDDEN TESTS

# %% [markdown]
# On notebook 01's `room`, $V^*(s) = \max_a Q^*(s, a)$ is $\gamma^{k-1}$ for a cell $k$ moves from the goal, and
# the optimal actions point along the shortest paths (ties show several arrows):

# %%
room = make_gridworld("room")
q_star = value_iteration(room.mdp.transition, room.mdp.reward, room.mdp.gamma, room.mdp.terminal)
print(render_values(room, q_star.max(axis=1)))
print()
print(render_policy(room, greedy_actions(q_star, atol=1e-9)))

# %% [markdown]
# ## Summary
#
# * ε-greedy gives every action $\varepsilon/|A|$ and shares $1 - \varepsilon$ among the greedy actions; breaking
#   ties at random is what makes the first episodes of a sparse task random walks.
# * Q-learning moves $Q(s, a)$ by $\alpha\delta$ towards $r + \gamma \max_{a'} Q(s', a')$, and towards $r$ alone when
#   $s'$ is terminal.
# * Value iteration computes $Q^*$ when $T$ and $R$ are known; the course uses it as ground truth, for instance to
#   show that shaping leaves the optimal policy alone (exercise [03](03_reward_shaping.ipynb)).
#
# The library's versions: `rlfd_teach.learners.policy.epsilon_greedy` (the sampler),
# `rlfd_teach.learners.tabular.q_learning_update` and `rlfd_teach.domains.gridworld.value_iteration`.
# **Concept question.** In the corridor above every action starts at $Q_0 = 0$ and the only reward is at `G`. Why is
# the first episode a random walk, whatever ε is, and what ends that?
#
# <details><summary>Answer</summary>
#
# Every action ties at 0 and ties are broken at random, so the greedy choice is itself a uniformly random move, and
# nothing changes a value until the walk first reaches `G`: every earlier update has $r = 0$ and bootstraps from
# zeros. The reward at the end makes the pair that entered `G` the best of its state, and from the next episode on
# its value flows back along the path.
#
# </details>
#
# Next: [exercises/02_tile_coding_and_q_lambda](02_tile_coding_and_q_lambda.ipynb).
