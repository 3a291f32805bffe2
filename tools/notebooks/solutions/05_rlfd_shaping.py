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
# *Generated from `tools/notebooks/solutions/05_rlfd_shaping.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 05_rlfd_shaping`; edits made only in this notebook are lost.*

# %% [markdown]
# # 05 · Exercise: Φᴰ inside Q(λ)
#
# Brys et al. (2015) feed the demonstration potential $\Phi^D$ to a Q(λ) learner in two ways (section 3): as
# initial values, $Q_0(s, a) = \Phi^D(s, a)$, and as a shaping reward
# $F^D(s, a, s', a') = \gamma\Phi^D(s', a') - \Phi^D(s, a)$. Lecture notebook
# [05](../notebooks/05_rlfd_shaping_on_cartpole.ipynb) showed what comes of it on Cart Pole, and why an agent shaped
# with a state-action potential must act on $Q + \Phi$. Here you write the three pieces yourself:
#
# 1. `q_value_reuse`: the action values of a tile-coded learner initialised with $\Phi^D$;
# 2. `shaped_td_target`: the target of a shaped Q-learning update, with $\Phi(\text{terminal}) = 0$;
# 3. `look_ahead_action`: the action of an agent that follows Wiewiora's look-ahead advice.
#
# **Prerequisites:** lecture [05](../notebooks/05_rlfd_shaping_on_cartpole.ipynb) sections 2 and 5 (Q-value reuse, the shaped TD error, look-ahead advice). Terms are explained in the course's
# [glossary](../docs/glossary.md).
#
# **Study time:** about 60 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. A check calls your function on seeded inputs and edge cases and compares it with the library's own
# implementation: it says ✓, or shows the first input where your answer differs, both values, and a hint.

# %%
import numpy as np

from rlfd_teach import (PAPER_LEARNER, PAPER_RANDOM_MOVE_PROB, PAPER_SIGMA, DemoPotential, active_tiles,
                        hand_coded_cartpole, make_tile_coder, record)
from rlfd_teach import checks as check
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.domains.gridworld import ACTIONS, greedy_actions, make_gridworld, value_iteration

# %% [markdown]
# ## 1 · Initialising a tile-coded learner: Q-value reuse
#
# With tile coding (notebook 02) a state $s$ switches on one tile in each of the 16 tilings; its binary feature
# vector $\phi(s)$ has 16 active features, and the linear action value is the sum of the active tiles' weights,
# $\theta^\top\phi(s, a) = \sum_{i \in F(s)} \theta[a, i]$. There is no table in which to write
# $Q_0(s, a) = \Phi^D(s, a)$. The paper points to "the Q-value reuse technique [Taylor et al., 2007]", which the
# library realises as a fixed offset on top of the learned values:
#
# $$Q(s, a) = \theta^\top\phi(s, a) + \Phi^D(s, a), \qquad \theta_0 = 0 \;\Rightarrow\; Q_0(s, a) = \Phi^D(s, a).$$
#
# Learning changes $\theta$ only; $\Phi^D$ stays as it is. A method that does not initialise (plain RL, or shaping
# only) has $Q(s, a) = \theta^\top\phi(s, a)$.
#
# **Task 1.** Write `q_value_reuse(weights, tiles, prior, initialise)`: `weights` is $\theta$, an array of shape
# `(n_actions, n_features)`; `tiles` the indices of the active tiles of $s$ (an integer array, one per tiling);
# `prior` the array $\Phi^D(s, \cdot)$ of shape `(n_actions,)`; `initialise` a bool. Return the array
# $Q(s, \cdot)$ of shape `(n_actions,)`.

# %% nbgrader={"grade": false, "grade_id": "q_value_reuse", "locked": false, "schema_version": 3, "solution": true, "task": false}
def q_value_reuse(weights, tiles, prior, initialise):
    ### BEGIN SOLUTION
    q = np.asarray(weights)[:, tiles].sum(axis=1)
    return q + np.asarray(prior) if initialise else q
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_q_value_reuse", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.q_value_reuse(q_value_reuse)

# %% [markdown]
# Before it has learned anything, an agent initialised this way acts on $\Phi^D$ alone: in every state it pushes
# the way the nearest demonstrated sample pushed. Here is a 128-step demonstration by a simple hand-coded
# controller (with 5% random moves), the paper's 16 tilings of $10^4$ tiles and $\theta_0 = 0$; in how many of the
# demonstrated states does the untrained agent choose the demonstrated action?

# %%
demo = record(CARTPOLE, hand_coded_cartpole, n_steps=128, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=0)
states = CARTPOLE.normalise(demo.states)
potential = DemoPotential(states, demo.actions, sigma=PAPER_SIGMA["cartpole"], n_actions=2)
coder = make_tile_coder(4, PAPER_LEARNER["cartpole"].n_tilings, PAPER_LEARNER["cartpole"].tiles_per_dim)
theta = np.zeros((2, coder.n_features))

chosen = [int(np.argmax(q_value_reuse(theta, active_tiles(coder, s), potential.values(s[np.newaxis])[0], True)))
          for s in states]
print(f"the untrained agent repeats the demonstrated action in {np.mean(np.array(chosen) == demo.actions):.0%} "
      "of the demonstrated states")


# %% [markdown]
# Every demonstrated pair has $\Phi^D = 1$, the largest possible value, so the agent repeats each demonstrated
# action, including the random moves the demonstration contains.
#
# ## 2 · The shaped TD target
#
# Q-learning moves $Q(s, a)$ towards a target; with the shaping reward $F$ added to the reward $r$ (section 2.2
# and 3),
#
# $$\text{target} = r + \underbrace{\gamma\,\Phi(s', a') - \Phi(s, a)}_{F} + \gamma \max_b Q(s', b),$$
#
# where $a'$ is the action the agent takes next (the library's default, `next_action="taken"`). When $s'$ is
# terminal (the pole fell, the goal was reached) the episode has no future: $Q(s', \cdot) = 0$, and **the potential
# of a terminal state is 0**, so the target is $r - \Phi(s, a)$. Without that convention the shaping rewards of an
# episode would not telescope to $-\Phi(s_0, a_0)$, and how an episode ends would earn or cost potential
# (notebook 03, section 2).
#
# **Task 2.** Write `shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma)` for a tabular learner:
# `q` and `phi` are arrays of shape `(n_states, n_actions)` holding $Q$ and $\Phi$; `s`, `a`, `s_next`, `a_next`
# are integers; `r` and `gamma` numbers; `terminal` a bool saying whether $s'$ ends the episode. (When it does,
# `a_next` is some action that will never be taken.) Return the target as a number.

# %% nbgrader={"grade": false, "grade_id": "shaped_td_target", "locked": false, "schema_version": 3, "solution": true, "task": false}
def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    ### BEGIN SOLUTION
    if terminal:
        return r - phi[s, a]  # Q(s', ·) = 0 and Φ(s', ·) = 0
    shaping = gamma * phi[s_next, a_next] - phi[s, a]
    return r + shaping + gamma * np.max(q[s_next])
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_shaped_td_target", "locked": true, "points": 6, "schema_version": 3, "solution": false, "task": false}
check.shaped_td_target(shaped_td_target)
### BEGIN HIDDEN TESTS
check.shaped_td_target(shaped_td_target, seed=505)
### END HIDDEN TESTS

# %% [markdown]
# The last step of a Cart Pole episode that fails, in numbers: the reward −1 of a failure, and $s'$ terminal. A pair with a
# large potential pays it back on that step, whatever potential the fallen state would have had:

# %%
q = np.zeros((2, 2))  # state 0: the last state before the fall; state 1: the fallen (terminal) state
phi = np.array([[0.9, 0.1], [0.7, 0.7]])  # Φ of the fallen state would be 0.7 if we forgot the convention
for a in (0, 1):
    print(f"a = {a}, Φ(s, a) = {phi[0, a]}: target = {shaped_td_target(q, phi, 0, a, -1.0, 1, 0, True, 1.0):+.2f}")


# %% [markdown]
# ## 3 · Acting with look-ahead advice
#
# Learning on $R + F$ with a state-action potential converges to $Q^*_F = Q^* - \Phi$ (Wiewiora et al. 2003;
# notebook 03, section 5). Its greedy action $\arg\max_a Q^*_F(s, a)$ can be wrong, exactly where the advice
# $\Phi$ differs between actions. Wiewiora et al. keep the optimal policy by having the agent choose
#
# $$a = \arg\max_a \big[\,Q(s, a) + \Phi(s, a)\,\big],$$
#
# which for $Q = Q^*_F$ is $\arg\max_a Q^*(s, a)$. This is **look-ahead advice**; in the library it is the flag
# `look_ahead=True` of a method.
#
# **Task 3.** Write `look_ahead_action(q_s, phi_s)`: `q_s` is $Q(s, \cdot)$ and `phi_s` is $\Phi(s, \cdot)$, arrays
# of shape `(n_actions,)`. Return the greedy look-ahead action as an integer (the checks have no ties).

# %% nbgrader={"grade": false, "grade_id": "look_ahead_action", "locked": false, "schema_version": 3, "solution": true, "task": false}
def look_ahead_action(q_s, phi_s):
    ### BEGIN SOLUTION
    return int(np.argmax(np.asarray(q_s) + np.asarray(phi_s)))
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_look_ahead_action", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.look_ahead_action(look_ahead_action)

# %% [markdown]
# Now use it where it matters. In notebook 03's room, a teacher who always says "go right":
# $\Phi(s, \text{right}) = 1$ and 0 for the other moves. Value iteration on the shaped task gives $Q^*_F$ exactly;
# in how many states is the action chosen on $Q^*_F$ alone optimal, and in how many the action your
# `look_ahead_action` chooses?

# %%
room = make_gridworld("room")
advice = np.zeros((room.n_states, room.n_actions))
advice[:, ACTIONS.index("right")] = 1.0
advice[room.mdp.terminal] = 0.0  # the potential of a terminal state is 0

optimal = greedy_actions(value_iteration(room).q, 1e-8)  # [s, a]: is a optimal in s?
q_shaped = value_iteration(room, potential=advice).q  # Q*_F = Q* − Φ
live = np.flatnonzero(~room.mdp.terminal)
on_q = sum(optimal[s, int(np.argmax(q_shaped[s]))] for s in live)
on_advice = sum(optimal[s, look_ahead_action(q_shaped[s], advice[s])] for s in live)
print(f"acting on Q*_F:          an optimal action in {on_q} of {live.size} states")
print(f"acting on Q*_F + Φ:      an optimal action in {on_advice} of {live.size} states")

# %% [markdown]
# ## Summary
#
# * Q-value reuse initialises a function approximator with $\Phi^D$ by adding it to the learned values:
#   $Q = \theta^\top\phi + \Phi^D$, $\theta_0 = 0$; only methods that initialise add it.
# * The shaped target is $r + \gamma\Phi(s', a') - \Phi(s, a) + \gamma\max_b Q(s', b)$, and $r - \Phi(s, a)$ into a
#   terminal state: $Q$ and $\Phi$ of a terminal state are 0.
# * Shaped values tend to $Q^* - \Phi$; acting on $Q + \Phi$ (look-ahead advice) recovers the optimal choice,
#   acting on $Q$ alone can avoid exactly the advised actions.
#
# The library's versions are `rlfd_teach.priors.prior_step.acting_values_into` (the values every learner acts on),
# `rlfd_teach.priors.prior_step.shaped_target` and `rlfd_teach.methods.rlfd_shaping(..., look_ahead=True)`.
# **Concept question.** Why does acting on $Q + \Phi$ recover the optimal action once $Q$ has converged to $Q^*_F$,
# and what does an agent that acts on $Q$ alone do with the advice?
#
# <details><summary>Answer</summary>
#
# $Q^*_F = Q^* - \Phi$, so $Q^*_F + \Phi = Q^*$, whose greedy action is optimal. Acting on $Q^*_F$ alone subtracts the
# advice from the values it acts on: the more strongly an action is advised, the lower it ranks, so where $\Phi$
# differs between actions the agent turns away from the advised one (in exercise 03's room, the agent told "go
# right" never goes right).
#
# </details>
#
# Next: [exercises/06_c45_decision_trees](06_c45_decision_trees.ipynb), the C4.5 tree behind the paper's LfD and HAT
# baselines.
