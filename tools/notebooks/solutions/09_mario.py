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
# *Generated from `tools/notebooks/solutions/09_mario.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 09_mario`; edits made only in this notebook are lost.*

# %% [markdown]
# # 09 · Exercise: Mario's state abstraction, and its initial Q-table
#
# Lecture notebook [09](../notebooks/09_mario.ipynb) showed the paper's Mario learner (section 5.2): tabular Q(λ)
# over six features of the screen, initialised with the demonstration potential, $Q_0 = \Phi^D$. You write the
# three pieces that connect a screen to that table:
#
# 1. `mario_state_index`: the six features to the row of the Q-table;
# 2. `mario_state_vector`: the six features to the $[0, 1]^6$ vector $\Phi^D$ works on;
# 3. `mario_initial_q`: $Q_0(s, \cdot) = \Phi^D(\bar s, \cdot)$ for MiniMario's 12 actions.
#
# Then you build the whole 7072 × 12 table with your functions and let the paper's learner start from it.
#
# **Objectives.** After this exercise you can
#
# 1. map the paper's six Mario features to a row of a Q-table and back;
# 2. normalise them to the $[0, 1]^6$ vector that $\Phi^D$ compares;
# 3. initialise a tabular learner with $Q_0 = \Phi^D$ and check that it speeds up learning.
#
# | what you write | time | difficulty |
# |---|---|---|
# | `mario_state_index` | about 15 minutes | medium |
# | `mario_state_vector` | about 10 minutes | easy |
# | `mario_initial_q` | about 20 minutes | medium |
#
# **Prerequisites:** lecture [09](../notebooks/09_mario.ipynb) sections 2 and 3 (the state abstraction, from a
# demonstration to $Q_0 = \Phi^D$), exercise [04](04_demo_potential.ipynb) (your $g$ and $\Phi^D$). Terms ([state abstraction](../docs/glossary.md), [Φᴰ](../docs/glossary.md),
# [initialise and shape](../docs/glossary.md)) are explained in the course's [glossary](../docs/glossary.md).
#
# **Study time:** about 45 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it.

# %%
import numpy as np

from rlfd_teach import PAPER_SIGMA, rl, rlfd_shaping, t_interval
from rlfd_teach import checks as check
from rlfd_teach.demonstrators.mario import demonstrations, train_rl_demonstrator
from rlfd_teach.domains.mario import MARIO, SPEC, abstract_features_of_index
from rlfd_teach import run_trials
from rlfd_teach.experiments.mario import prior_table

# %% [markdown]
# ## 1 · The tabular index
#
# "The state-space used by the agent consists of four boolean variables (telling whether Mario is able to jump, on
# the ground, which direction he is facing, and whether he is able to shoot fireballs), and two variables
# indicating the relative position (x and y) of the closest enemy within a 21×21 grid surrounding Mario." The
# features are
#
# $$s = (\text{can\_jump},\ \text{on\_ground},\ \text{facing\_right},\ \text{can\_shoot},\ d_x,\ d_y),$$
#
# booleans as 0 or 1, $(d_x, d_y) \in \{-10, \dots, 10\}^2$ the enemy's offset in cells (right and *down*), and
# $(11, 11)$ when no enemy is in the window. A table needs one integer per state. Four booleans make 16
# combinations, and each owns a block of $21 \cdot 21 + 1 = 442$ positions, the window's cells and "no enemy":
#
# $$\text{index}(s) = 442\,(8\,\text{can\_jump} + 4\,\text{on\_ground} + 2\,\text{facing\_right} + \text{can\_shoot})
#   + \begin{cases} 21\,(d_y + 10) + (d_x + 10) & \text{an enemy in the window,}\\
#                   441 & \text{no enemy } (d_x = d_y = 11).\end{cases}$$
#
# **Task 1** *(about 15 minutes, medium).* Write `mario_state_index(features)`: `features` is a sequence of six integers in the order above;
# return the index, an integer in $0, \dots, 7071$.

# %% nbgrader={"grade": false, "grade_id": "mario_state_index", "locked": false, "schema_version": 3, "solution": true, "task": false}
def mario_state_index(features):
    ### BEGIN SOLUTION
    can_jump, on_ground, facing_right, can_shoot, dx, dy = (int(v) for v in features)
    booleans = 8 * can_jump + 4 * on_ground + 2 * facing_right + can_shoot
    position = 441 if (dx, dy) == (11, 11) else 21 * (dy + 10) + (dx + 10)
    return 442 * booleans + position
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_mario_state_index", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.mario_state_index(mario_state_index)
### BEGIN HIDDEN TESTS
check.mario_state_index(mario_state_index, seed=909)
### END HIDDEN TESTS

# %% [markdown]
# Every index must come back to its features: `abstract_features_of_index` is the library's inverse. Your function,
# over all 7072 states:

# %%
all_features = abstract_features_of_index(np.arange(MARIO.n_states))
round_trip = np.array([mario_state_index(f) for f in all_features])
print(f"index(features(i)) == i for all {MARIO.n_states} states: {np.array_equal(round_trip, np.arange(MARIO.n_states))}")


# %% [markdown]
# ## 2 · The vector for $\Phi^D$
#
# The Gaussian of section 3 compares states in a normalised space: "we always normalize the state space (map state
# variables to [0,1])". The booleans already are; the offsets are shifted and scaled by the window's width,
#
# $$\bar s = \Big(\text{can\_jump},\ \text{on\_ground},\ \text{facing\_right},\ \text{can\_shoot},\
#   \tfrac{d_x + 10}{21},\ \tfrac{d_y + 10}{21}\Big),$$
#
# so the window spreads over $[0, 20/21]$, and "no enemy" ($d_x = d_y = 11$) lands at exactly 1, one more, distant,
# position just beyond the far corner.
#
# **Task 2** *(about 10 minutes, easy).* Write `mario_state_vector(features)`: return $\bar s$ as a NumPy array of six floats.

# %% nbgrader={"grade": false, "grade_id": "mario_state_vector", "locked": false, "schema_version": 3, "solution": true, "task": false}
def mario_state_vector(features):
    ### BEGIN SOLUTION
    vector = np.asarray(features, dtype=float).copy()
    vector[4:] = (vector[4:] + 10) / 21
    return vector
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_mario_state_vector", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.mario_state_vector(mario_state_vector)


# %% [markdown]
# ## 3 · $Q_0 = \Phi^D$ for 12 actions
#
# "For RLfD (shaping), σ = 0.5, and we initialize the Q-function with the potential function":
#
# $$Q_0(s, a) = \Phi^D(\bar s, a) = \max_{(s^d, a)} \exp\Big(-\frac{\lVert \bar s - \bar s^d\rVert^2}{2\sigma}\Big),$$
#
# the max over the demonstrated samples *with the same action* $a$ (0 when $a$ was never demonstrated), with
# Σ = σI, so σ is a variance.
#
# **Task 3** *(about 20 minutes, medium).* Write `mario_initial_q(demo_features, demo_actions, query_features, sigma)`: `demo_features` is an
# array `(n, 6)` of demonstrated abstract states (raw features, not normalised), `demo_actions` their actions
# (each an action's index), `query_features` an array `(m, 6)` of states to evaluate. Return the array of shape `(m, 12)`
# whose row $i$ is $Q_0$ of query $i$. Use your `mario_state_vector`.

# %% nbgrader={"grade": false, "grade_id": "mario_initial_q", "locked": false, "schema_version": 3, "solution": true, "task": false}
def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    ### BEGIN SOLUTION
    demo_vectors = np.array([mario_state_vector(f) for f in demo_features])
    queries = np.array([mario_state_vector(f) for f in query_features])
    demo_actions = np.asarray(demo_actions)
    q0 = np.zeros((len(queries), 12))
    for a in range(12):
        samples = demo_vectors[demo_actions == a]
        if len(samples):
            squared = ((queries[:, np.newaxis, :] - samples[np.newaxis, :, :]) ** 2).sum(axis=2)
            q0[:, a] = np.exp(-squared / (2 * sigma)).max(axis=1)
    return q0
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_mario_initial_q", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.mario_initial_q(mario_initial_q)
### BEGIN HIDDEN TESTS
check.mario_initial_q(mario_initial_q, seed=919)
### END HIDDEN TESTS

# %% [markdown]
# ## 4 · Your table in the paper's learner
#
# The run's settings: the trials and learning episodes of the learning run below.

# %%
n_trials, n_episodes = 10, 200

# %% [markdown]
# With your three functions, the whole initial table for ten single-run demonstrations of the suboptimal RL agent
# (Figure 3's setting), next to the library's, and then the paper's learner started from your table:
# {{ n_trials }} trials of {{ n_episodes }} episodes against plain RL. Row $i$ of the table is the state with index
# $i$, so `all_features` from section 1 are the queries in table order.

# %% [markdown]
# The learning run starts from *your* tables. A last-digit difference in a table can change which of two nearly
# equal actions is greedy and so the whole trajectory on another machine, so this cell's numbers are not stored
# for comparison; it asserts its claims instead: your tables equal the library's to 1e-12, and starting from your
# $\Phi^D$ beats starting from zeros.

# %% tags=["nbval-ignore-output"]
suboptimal = train_rl_demonstrator("suboptimal", SPEC)
demos = [run.demonstration for run in demonstrations(suboptimal, SPEC.level(), 10, seed=2015)]
shaping = rlfd_shaping(PAPER_SIGMA["mario"], initialise=True, shape=False)
tables = [mario_initial_q(d.states, d.actions, all_features, PAPER_SIGMA["mario"]) for d in demos]
difference = max(np.abs(t - prior_table(shaping, d)).max() for t, d in zip(tables, demos))
# the last digits of exp differ between CPUs, so compare at a tolerance rather than print the difference
print(f"your table has shape {tables[0].shape}; it equals the library's to within 1e-12 in all ten: "
      f"{difference < 1e-12}")
assert difference < 1e-12, "your table differs from the library's; check the three functions"


def learn(method, tables, seed=9):
    # trial i learns with tables[i % len(tables)] as its prior b(s, a): run_trials takes the tables themselves
    results = run_trials(MARIO, method, n_trials, n_episodes, seed=seed, prior=tables, eval_episodes=0, progress=False)
    return t_interval(results.curves.mean(axis=1))


lines, averages = [], {}
for label, method, prior in (("RL", rl(), [np.zeros_like(tables[0])]), ("Q₀ = your Φᴰ", shaping, tables)):
    mean, low, high = learn(method, prior)
    averages[label] = mean
    lines.append(f"{label:14s} points per episode over {n_episodes} episodes: {mean:6.0f} [{low:6.0f}, {high:6.0f}] "
                 "(95% CI)")
print("\n".join(lines))
assert averages["Q₀ = your Φᴰ"] > averages["RL"], "your Φᴰ should speed up learning; check the three functions"

# %% [markdown]
# ## Summary
#
# * The paper's Mario state is six features; its tabular index is
#   $442\,(8 b_1 + 4 b_2 + 2 b_3 + b_4) + 21 (d_y + 10) + (d_x + 10)$, with position 441 for "no enemy": 7072 rows.
# * For $\Phi^D$ the same features become $[0, 1]^6$: the offsets as $(d + 10)/21$, "no enemy" at 1.
# * With a table, initialising is literal: $Q_0(s, a) = \Phi^D(\bar s, a)$ for every state and action, the
#   table `prior_table(rlfd_shaping(0.5, initialise=True, shape=False), demonstration)` of the library.
#
# The library's versions: `rlfd_teach.domains.mario.observation_index`, `observation_vector` and
# `rlfd_teach.experiments.mario.prior_table`.
#
# **Concept question.** Why does $\Phi^D$ compare the normalised vectors $\bar s$ and not the states' table
# indices?
#
# <details><summary>Answer</summary>
#
# The Gaussian treats a small distance as "similar", but the index order is a bookkeeping choice. Neighbouring
# indices need not be similar states (the last cell of one row of the window and the first cell of the next are
# neighbours in the index, a whole window's width apart on the screen), and similar states can be far apart in it
# (flip one boolean, and the index jumps by a whole block). In $\bar s$ each feature is a coordinate on the same $[0, 1]$ scale, so distance means
# difference in the features, and σ has the same meaning in every direction.
# </details>
#
# **Next:** the capstone exercise [exercises/10_capstone_rlfd](10_capstone_rlfd.ipynb), where you build RLfD
# yourself, and lecture [10 · Beyond the paper](../notebooks/10_beyond_the_paper.ipynb).
