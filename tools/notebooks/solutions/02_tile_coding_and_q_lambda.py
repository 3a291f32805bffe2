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
# *Generated from `tools/notebooks/solutions/02_tile_coding_and_q_lambda.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 02_tile_coding_and_q_lambda`; edits made only in this notebook are lost.*

# %% [markdown]
# # 02 · Exercise: tile coding and Watkins's Q(λ)
#
# "To learn the task with RL, we use Q(λ)-learning with tile-coding function approximation [...] with 16
# 10 × 10 × 10 × 10 tilings" (paper, section 5.1). Lecture notebook
# [02](../notebooks/02_tile_coding_and_q_lambda.ipynb) explained both halves of that sentence. Here you write them:
#
# 1. `asymmetric_offsets`: how far each tiling is shifted, in each dimension;
# 2. `tile_indices`: the features a state switches on, one tile per tiling;
# 3. `q_lambda_episode`: what Watkins's Q(λ) learns from one recorded episode, eligibility traces and all.
#
# **Prerequisites:** lecture [02](../notebooks/02_tile_coding_and_q_lambda.ipynb) sections 2 and 3 (tile coding, replacing traces, Watkins's cut). Terms are explained in the course's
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
from rlfd_teach.domains.gridworld import make_gridworld, render_values

# %% [markdown]
# ## 1 · Asymmetric offsets
#
# A tile coder lays $n$ grids, the *tilings*, over the state space normalised to $[0, 1]^d$, each shifted by a
# fraction of a tile. Shifting tiling $t$ by $t/n$ of a tile in every dimension (*uniform* offsets) lines all
# tilings up along the diagonal, and generalisation favours that direction. Sutton's *asymmetric* offsets
# (Sutton & Barto 2018, section 9.5.4) shift dimension $i$ by the displacement $2i + 1$ (1, 3, 5, 7, ...) instead:
#
# $$\text{offset}[t, i] = \frac{\big(t\,(2i + 1)\big) \bmod n}{n} \quad\text{(in units of one tile, in } [0, 1)\text{)}.$$
#
# **Task 1.** Write `asymmetric_offsets(n_tilings, n_dims)`, returning the array of shape `(n_tilings, n_dims)`.

# %% nbgrader={"grade": false, "grade_id": "asymmetric_offsets", "locked": false, "schema_version": 3, "solution": true, "task": false}
def asymmetric_offsets(n_tilings, n_dims):
    ### BEGIN SOLUTION
    t = np.arange(n_tilings)[:, np.newaxis]
    i = np.arange(n_dims)[np.newaxis, :]
    return (t * (2 * i + 1) % n_tilings) / n_tilings
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_asymmetric_offsets", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.asymmetric_offsets(asymmetric_offsets)


# %% [markdown]
# ## 2 · The active tiles of a state
#
# Each tiling has $\text{tiles\_per\_dim}$ tiles of width $1/\text{tiles\_per\_dim}$ per dimension; shifted by its
# offset, it needs **one extra tile** per dimension to cover $[0, 1]$, so $k = \text{tiles\_per\_dim} + 1$ tiles per
# dimension and $k^d$ per tiling. In tiling $t$ the state $x$ lies in tile column
#
# $$c_{t,i} = \big\lfloor x_i \cdot \text{tiles\_per\_dim} + \text{offset}[t, i] \big\rfloor$$
#
# of dimension $i$, and that tile's feature index is
#
# $$\text{index}_t = t\,k^d + \sum_{i=0}^{d-1} c_{t,i}\, k^i ,$$
#
# each tiling owning its own block of $k^d$ indices. First clip each $x_i$ to $[0, 1]$: a state beyond the tiling
# bounds (a cart beyond the track, say) falls in an edge tile. The paper's coder has $n = 16$ tilings, 10 tiles per
# dimension and $d = 4$, so $16 \cdot 11^4 = 234\,256$ features, 16 of them active in any state.
#
# **Task 2.** Write `tile_indices(x, n_tilings, tiles_per_dim)`: `x` is a state of shape `(d,)`; return the
# integer array of its `n_tilings` active feature indices, tiling 0 first. Use your `asymmetric_offsets`.

# %% nbgrader={"grade": false, "grade_id": "tile_indices", "locked": false, "schema_version": 3, "solution": true, "task": false}
def tile_indices(x, n_tilings, tiles_per_dim):
    ### BEGIN SOLUTION
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    n_dims, side = len(x), tiles_per_dim + 1
    columns = np.floor(x * tiles_per_dim + asymmetric_offsets(n_tilings, n_dims)).astype(int)
    return np.arange(n_tilings) * side**n_dims + columns @ side ** np.arange(n_dims)
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_tile_indices", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.tile_indices(tile_indices)
### BEGIN HIDDEN TESTS
check.tile_indices(tile_indices, seed=202)
### END HIDDEN TESTS

# %% [markdown]
# Tile coding generalises: a state shares most of its tiles with the states close to it, and so most of its
# weights, $Q(s, a) = \sum_{i \in F(s)} \theta[a, i]$. How many of the 16 tiles does a Cart Pole state share with a
# state moved by a distance $\Delta$ along one axis, and along the diagonal?

# %%
state = np.array([0.43, 0.51, 0.48, 0.56])
print(" Δ      one axis   diagonal   (tiles shared, of 16)")
for delta in (0.0, 0.005, 0.02, 0.05, 0.1, 0.2):
    tiles = tile_indices(state, 16, 10)
    along_axis = np.intersect1d(tiles, tile_indices(state + [delta, 0, 0, 0], 16, 10)).size
    diagonal = np.intersect1d(tiles, tile_indices(state + delta / 2, 16, 10)).size
    print(f"{delta:5.3f}   {along_axis:6d}   {diagonal:8d}")


# %% [markdown]
# A tile is 0.1 wide, so beyond a distance of 0.1 along an axis no tile is shared, and closer states share a number
# of tiles that falls about linearly with the distance. Along the diagonal the same distance is spread over four
# dimensions, each of which can cross a tile boundary: the count falls faster at first, yet a few tiles are still
# shared at 0.1. Either way, what the agent learns in one state carries over to its neighbourhood.
#
# ## 3 · An episode of Watkins's Q(λ)
#
# A sparse reward reaches only the last state-action pair with one-step Q-learning. **Eligibility traces** remember
# the pairs that led to it: every pair has a trace $e(s, a)$, set to 1 when the pair is visited (*replacing*
# traces), decaying by $\gamma\lambda$ a step, and every TD error updates every pair in proportion to its trace.
# Watkins's Q(λ) learns about the *greedy* policy, so after an exploratory action the earlier pairs are no longer on
# the greedy path and their traces are **cut** to 0. One step, as in Sutton & Barto's boxed algorithm (1998,
# Figure 7.14) with the replacing trace:
#
# $$\begin{aligned}
# &\text{take } a \text{ in } s, \text{ observe } r, s'; \text{ the next action } a' \text{ is given} \\
# &\delta \leftarrow r + \gamma \max_b Q(s', b) - Q(s, a) \quad (\delta \leftarrow r - Q(s, a) \text{ if } s' \text{ is terminal}) \\
# &e(s, a) \leftarrow 1 \\
# &Q \leftarrow Q + \alpha\,\delta\, e \quad \text{(every pair)} \\
# &e \leftarrow \gamma\lambda\, e \;\text{ if } a' \text{ is greedy, } Q(s', a') = \max_b Q(s', b) \text{, else } e \leftarrow 0
# \end{aligned}$$
#
# Whether $a'$ is greedy is decided on $Q$ *before* this step's update (that is when $a'$ was chosen), and an $a'$
# that *ties* for the maximum is greedy. The episode starts with $e = 0$.
#
# **Task 3.** Write `q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam)`: `q` is the initial table of
# shape `(n_states, n_actions)`; the episode is `states` $= s_0, \dots, s_T$ (integers, $s_T$ terminal),
# `actions` $= a_0, \dots, a_{T-1}$ and `rewards` $= r_1, \dots, r_T$ (step $t$ takes $a_t$ in $s_t$, receives
# $r_{t+1}$ and lands in $s_{t+1}$; the next action of step $t$ is $a_{t+1}$). Return $Q$ after the episode.

# %% nbgrader={"grade": false, "grade_id": "q_lambda_episode", "locked": false, "schema_version": 3, "solution": true, "task": false}
def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    ### BEGIN SOLUTION
    q = np.array(q, dtype=float)
    traces = np.zeros_like(q)
    n_steps = len(actions)
    for t in range(n_steps):
        s, a, r, s_next = states[t], actions[t], rewards[t], states[t + 1]
        if t == n_steps - 1:  # s' is terminal: no bootstrapping, and the episode ends
            delta, keep_traces = r - q[s, a], False
        else:
            a_next = actions[t + 1]
            keep_traces = q[s_next, a_next] == q[s_next].max()  # a' greedy, on Q before the update
            delta = r + gamma * q[s_next].max() - q[s, a]
        traces[s, a] = 1.0
        q += alpha * delta * traces
        traces = gamma * lam * traces if keep_traces else np.zeros_like(traces)
    return q
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_q_lambda_episode", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.q_lambda_episode(q_lambda_episode)
### BEGIN HIDDEN TESTS
check.q_lambda_episode(q_lambda_episode, seed=203)
### END HIDDEN TESTS

# %% [markdown]
# What one episode teaches. Here is the first episode of an agent in notebook 01's `corridor`, a random walk from
# `S` (every action ties at $Q_0 = 0$) that ends when it first reaches `G`. With λ = 0 (one-step Q-learning) only the
# pair that entered `G` learns anything; with λ = 0.9 the reward flows back along the walk, to every pair visited
# $k$ steps before the end with $\alpha\,(\gamma\lambda)^k$:

# %%
corridor = make_gridworld("corridor")
rng = np.random.default_rng(4)
states, actions = [corridor.state_at(0, 0)], []
while not corridor.mdp.terminal[states[-1]]:
    actions.append(int(rng.integers(corridor.n_actions)))
    states.append(int(np.argmax(corridor.mdp.transition[states[-1], actions[-1]])))
rewards = [corridor.mdp.reward[s, a, s_next] for s, a, s_next in zip(states, actions, states[1:])]
print(f"a random walk of {len(actions)} steps from S to G\n")
for lam in (0.0, 0.9):
    q = q_lambda_episode(np.zeros((corridor.n_states, corridor.n_actions)), states, actions, rewards, 0.5, 0.9, lam)
    print(f"max_a Q(s, a) after the episode, λ = {lam}:")
    print(render_values(corridor, q.max(axis=1)), "\n")

# %% [markdown]
# ## Summary
#
# * Tile coding turns a normalised state into `n_tilings` active binary features; asymmetric offsets
#   $((t(2i + 1)) \bmod n)/n$ spread the tilings evenly, and each tiling needs one extra tile per dimension.
# * Watkins's Q(λ) updates every pair in proportion to its trace; replacing traces are set to 1 on a visit, decay by
#   γλ, and are cut after a non-greedy action, which is decided before the update and counts ties as greedy.
#
# The library's versions: `rlfd_teach.tiles.asymmetric_offsets`, `rlfd_teach.tiles.active_tiles` and
# `rlfd_teach.learners.tabular.q_lambda_update` (sparse traces in `rlfd_teach.learners.traces`); the Cart Pole
# learner `rlfd_teach.learners.linear.cartpole_q_lambda` is the same loop over tile features.
# **Concept question.** Why does Watkins's Q(λ) cut the traces after an exploratory action, and why does an
# action that ties for the maximum not cut them?
#
# <details><summary>Answer</summary>
#
# It learns the values of the greedy policy. After a non-greedy action, what follows is not what the greedy policy
# would have done, so its rewards must not be credited to the earlier pairs. An action that ties for the maximum is
# one the greedy policy may take (it breaks ties at random), so following it is following the greedy policy; and
# with $Q_0 = 0$, where every action ties, cutting at ties would cut after every step and make the traces useless
# exactly when the reward is sparse.
#
# </details>
#
# Next: [exercises/03_reward_shaping](03_reward_shaping.ipynb).
