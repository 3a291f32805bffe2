# ---
# jupyter:
#   jupytext:
#     formats: notebooks///ipynb,tools/notebooks/lectures///py:percent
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
# *Generated from `tools/notebooks/lectures/01_mdps_and_q_learning.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 01_mdps_and_q_learning`; edits made only in this notebook are lost.*

# %% [markdown]
# # 01 · MDPs and Q-learning
#
# The paper's method is *reinforcement learning* with a bias from demonstrations. Before adding the bias we need
# the learner itself, and a way to tell whether it learned the right thing. This notebook covers section 2.1 of
# Brys et al. (2015):
#
# 1. what a Markov decision process (MDP) is, on gridworlds small enough to print;
# 2. the optimal action values $Q^*$, computed **exactly** by value iteration: the ground truth that later
#    notebooks use to check claims such as "shaping does not change the optimal policy";
# 3. Q-learning with ε-greedy exploration, and why a *sparse* reward makes it slow (the problem the paper sets out
#    to fix);
# 4. learning curves over many seeded trials with **95% confidence intervals**, the way every figure of the paper
#    (and of this course) reports results;
# 5. what Q-learning's convergence guarantee asks for.
#
# Everything runs in well under a minute; every number is seeded and comes out the same on every run. The course's key terms are
# defined in its [glossary](../docs/glossary.md); the paper is Brys et al.,
# [IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# | | |
# |---|---|
# | **You will be able to** | write an MDP as arrays; compute $Q^*$ by value iteration and use it as ground truth; write the Q-learning update and ε-greedy action selection with random tie-breaking; read a learning curve with a 95% confidence interval; state what Q-learning's convergence guarantee assumes |
# | **Prerequisites** | Python and NumPy; expected values and the Student $t$ interval at the level of an introductory statistics course; [00 · Welcome](00_welcome.ipynb) |
#
# **Study time:** about 45 minutes of reading and running; then [exercises/01_mdps_and_q_learning](../exercises/01_mdps_and_q_learning.ipynb).

# %%
# %matplotlib inline
import inspect

import matplotlib.pyplot as plt
import numpy as np

from rlfd_teach import epsilon_greedy, run_q_learning, t_interval, trial_seeds
from rlfd_teach.domains.gridworld import (ACTIONS, greedy_actions, greedy_path, make_gridworld, render_layout,
                                          render_policy, render_values, value_iteration)

plt.rcParams.update({"figure.dpi": 90, "axes.grid": True, "grid.alpha": 0.3})

# %% [markdown]
# ## 1 · An MDP you can print
#
# The paper (section 2.1) defines an RL problem as an MDP $\langle S, A, T, \gamma, R \rangle$:
#
# * $S$, the states the agent can observe, and $A$, the actions it can take;
# * $T(s' \mid s, a)$, the probability of moving to $s'$ after taking $a$ in $s$ (the *dynamics*);
# * $R(s, a, s')$, the reward of each transition, which *defines the task*;
# * $\gamma \in (0, 1]$, the discount factor: how far-sighted the agent is.
#
# A gridworld is an MDP drawn as a map. In the `room` below the agent starts at `S`, walls `#` block it, and the
# only reward is $R = 1$ for entering the goal `G`, which ends the episode. Every other transition gives 0. This is
# exactly the kind of signal the paper has in mind in section 3: "a very sparse signal that only gives non-zero
# feedback when the goal is reached".

# %%
world = make_gridworld("room")
print(world)
print(f"\n{world.n_states} states, actions {ACTIONS}, γ = {world.mdp.gamma}")

# %% [markdown]
# The MDP is just arrays: `world.mdp.transition[s, a, s']` is $T(s' \mid s, a)$ and `world.mdp.reward[s, a, s']` is
# $R(s, a, s')$. In the room every move is deterministic. On Gymnasium's *FrozenLake* the ice is slippery: a move
# goes in the intended direction with probability 1/3 and to either side with probability 1/3 each. Here are the
# outcomes of moving right from the start, in both worlds:

# %%
lake = make_gridworld("frozen_lake")
right = ACTIONS.index("right")
for name, mdp_world in (("room", world), ("frozen_lake", lake)):
    start = mdp_world.state_at(0, 0)
    outcomes = np.flatnonzero(mdp_world.mdp.transition[start, right])
    described = ", ".join(f"cell {tuple(mdp_world.cells[s].tolist())} with p = {mdp_world.mdp.transition[start, right, s]:.3f}"
                          for s in outcomes)
    print(f"{name:12s} T(· | start, right): {described}")

# %% [markdown]
# ## 2 · The goal, and the ground truth: $Q^*$
#
# The agent looks for a policy $\pi : S \to A$ that maximises the expected discounted return
# $G_t = \sum_{k \ge 0} \gamma^k r_{t+k+1}$. The quality of taking $a$ in $s$ and acting optimally afterwards is
# the optimal action value $Q^*(s, a)$. It is the unique solution of the Bellman optimality equation
# (Sutton & Barto 2018, eq. 3.20)
#
# $$Q^*(s, a) = \sum_{s'} T(s' \mid s, a)\left[R(s, a, s') + \gamma \max_{a'} Q^*(s', a')\right],
#   \qquad Q^*(\text{terminal}, \cdot) = 0 .$$
#
# When we *know* $T$ and $R$ we can solve it: **value iteration** applies the right-hand side over and over,
# starting from $Q_0 = 0$. For $\gamma < 1$ that map is a $\gamma$-contraction, so the error shrinks by at least a
# factor $\gamma$ per sweep, and `value_iteration` stops once $\lVert Q - Q^* \rVert_\infty < 10^{-10}$ is
# guaranteed. A greedy policy on $Q^*$, $\pi^*(s) = \arg\max_a Q^*(s, a)$, is optimal.

# %%
solution = value_iteration(world)
print(f"value iteration: {solution.n_iterations} sweeps\n")
print("V*(s) = max_a Q*(s, a):")
print(render_values(world, solution.v))
print("\noptimal actions (ties show several arrows):")
print(render_policy(world, solution.greedy))
path = greedy_path(world, solution.q)  # the first greedy path from S, a shortest one
shortest = len(path) - 1

# %% [markdown]
# Read the numbers: the goal is {{ shortest }} moves from `S`, and the reward 1 arrives on the {{ shortest }}th, so
# $V^*(S) = \gamma^{ {{ shortest - 1 }} } = 0.9^{ {{ shortest - 1 }} } \approx {{ solution.v[path[0]]:.2f }}$.
# Discounting makes nearer rewards worth more, so the optimal
# agent takes a shortest path; there are several, hence the ties. The first greedy path:

# %%
print(render_layout(world, path))
print(f"\n{shortest} moves;  V*(S) = {solution.v[path[0]]:.6f} = 0.9^{shortest - 1} = {0.9 ** (shortest - 1):.6f}")

# %% [markdown]
# ## 3 · Learning without knowing $T$: Q-learning
#
# A learning agent does not know $T$ or $R$; it only experiences transitions $(s, a, r, s')$. Temporal-difference
# algorithms such as Q-learning (Watkins 1989) "approximate the true Q-function by iteratively updating their
# estimates" (paper, section 2.1):
#
# $$Q(s, a) \leftarrow Q(s, a) + \alpha\,\delta, \qquad
#   \delta = R(s, a, s') + \gamma \max_{a'} Q(s', a') - Q(s, a),$$
#
# where $\alpha$ is the learning rate and $\delta$ the TD error, "the difference between the previous estimate and
# the target being tracked". In the library this is `td_error` and `q_learning_update` in
# `rlfd_teach.learners.tabular`, and `run_q_learning` runs whole episodes of it.
#
# **Exploration.** To learn about actions it does not yet rate highly, the agent acts *ε-greedily*: with
# probability $\varepsilon$ a uniformly random action, otherwise a greedy one, $\arg\max_a Q(s, a)$, with ties
# broken uniformly at random (Sutton & Barto 2018, section 2.2). This is the code every learner of the course runs,
# compiled by numba (the same Python runs interpreted with `NUMBA_DISABLE_JIT=1`); `inline="always"` pastes it into
# each learner's compiled loop instead of calling it, which saves the cost of a call at every step:

# %%
print(inspect.getsource(epsilon_greedy.py_func))

# %% [markdown]
# Now learn the room: $\alpha = 0.5$, $\varepsilon = 0.1$, $Q_0 = 0$, one seeded run of 100 episodes. Watch the
# first episodes. With $Q_0 = 0$ every action ties, so until the agent first stumbles into `G` it performs a
# random walk, and only the very last update of that first episode changes $Q$: the single reward then has to
# propagate back one state per visit. That is the slowness of sparse rewards the paper wants to remove (section 3:
# "it takes many experiences for the sparse information to propagate throughout the agent's representation of the
# state space").
#
# **Predict, then run.** The shortest path is {{ shortest }} moves. Roughly how many steps will the *first* episode
# take: about {{ shortest }}, a few dozen, or more than a hundred?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# Over a hundred, and an early episode can hit the 1000-step cap. With $Q_0 = 0$ every action ties, so the first
# episode is a random walk until it happens to enter `G`; only then does the agent learn anything, and the later
# episodes become short.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
run = run_q_learning(world, alpha=0.5, epsilon=0.1, n_episodes=100, seed=0)
print("steps of the first 8 episodes:", run.steps[:8])
print("steps of the last 8 episodes: ", run.steps[-8:])
assert run.steps[0] > 100 and run.steps[:8].max() == 1000  # the answer above: over a hundred; one hits the cap

learned = greedy_actions(run.q)
live = ~world.mdp.terminal
optimal_states = np.all(~learned | solution.greedy, axis=1)[live]  # every greedy action is an optimal one
learned_path = greedy_path(world, run.q)
assert len(learned_path) - 1 == shortest and optimal_states.sum() < live.sum()  # a shortest path; wrong elsewhere
print(f"\ngreedy actions of the learned Q (optimal in {optimal_states.sum()} of {live.sum()} states):")
print(render_policy(world, learned))
print(f"\nits greedy path takes {len(learned_path) - 1} moves:")
print(render_layout(world, learned_path))

# %% [markdown]
# (An episode that reaches the cap of 1000 steps, `max_steps`, is cut off there.) After 100 episodes the episodes are
# short, near the shortest path of {{ shortest }} plus the odd exploratory step, and the greedy path of the learned
# $Q$ is a
# shortest one. Away from that path, in the corners the agent rarely visits, many greedy actions are still wrong
# (four arrows: never updated, all tied at 0). The agent only learns about what it experiences, and it does not need
# more to act optimally from `S`.
#
# ## 4 · Learning curves with 95% confidence intervals
#
# One run is an anecdote: another seed gives other numbers. The paper averages 100 trials and shows "the 95%
# confidence interval" in every figure (section 5). We do the same at a smaller scale. Trial $i$ draws all its
# randomness from `SeedSequence(seed).spawn(n)[i]` (`trial_seeds`), so each trial is reproducible on its own. The
# interval is Student's $t$ interval of the mean over $n$ trials,
#
# $$\bar x \pm t_{0.975,\, n-1}\,\frac{s}{\sqrt{n}},$$
#
# with $s$ the sample standard deviation over trials (`rlfd_teach.experiments.t_interval`). Here are 20 trials for
# three exploration rates.
#
# **Predict, then run.** Which ε gives the shortest *first* episode: 0.01, 0.1 or 0.3? And which the shortest
# episodes at the end?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# The first episode is the same for all three: before the first reward every action ties, and the random
# tie-break makes the walk random whatever ε is. At the end the *least* exploration wins, because a learning curve
# counts the exploratory steps too; the bullet points after the output explain both.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
N_TRIALS, N_EPISODES = 20, 150
seeds = trial_seeds(2015, N_TRIALS)
epsilons = (0.01, 0.1, 0.3)
steps = {eps: np.array([run_q_learning(world, alpha=0.5, epsilon=eps, n_episodes=N_EPISODES, seed=s).steps
                        for s in seeds])
         for eps in epsilons}  # shape (n_trials, n_episodes) each

fig, ax = plt.subplots(figsize=(7, 3.8))
episodes = np.arange(1, N_EPISODES + 1)
for eps, curves in steps.items():
    mean, low, high = t_interval(curves)
    ax.plot(episodes, mean, label=f"ε = {eps}")
    ax.fill_between(episodes, low, high, alpha=0.25, lw=0)
ax.axhline(shortest, color="k", ls="--", lw=1, label=f"shortest path ({shortest})")
ax.set(yscale="log", xlabel="episode", ylabel="steps to reach G",
       title=f"Q-learning in the room: mean of {N_TRIALS} trials, 95% CI")
ax.legend(frameon=False)
plt.show()

# %% jupyter={"outputs_hidden": true}
for eps, curves in steps.items():
    first, first_low, first_high = t_interval(curves[:, 0])
    last, last_low, last_high = t_interval(curves[:, -20:].mean(axis=1))
    print(f"ε = {eps:<4}  first episode {first:6.1f} steps [{first_low:5.1f}, {first_high:5.1f}]   "
          f"last 20 episodes {last:5.1f} [{last_low:5.1f}, {last_high:5.1f}]")
at_end = {eps: curves[:, -20:].mean() for eps, curves in steps.items()}
# the list below: the same first episode for every ε, hundreds of steps long; at the end the least exploration
# wins, and with ε = 0.3 the episodes stay longer than the shortest path on average
assert all(np.array_equal(curves[:, 0], steps[epsilons[0]][:, 0]) for curves in steps.values())
assert steps[epsilons[0]][:, 0].mean() > 200  # "hundreds of steps" for the first reward
# "too little exploration learns about as fast here": ε = 0.01 against ε = 0.1 over episodes 2 to 30
assert 0.75 < steps[0.01][:, 1:30].mean() / steps[0.1][:, 1:30].mean() < 1.25
assert at_end[0.01] < at_end[0.1] < at_end[0.3] and at_end[0.3] > shortest + 3

# %% [markdown]
# What the curves say:
#
# * **The first episode is the same for every ε.** With $Q_0 = 0$ the greedy choice is a uniformly random tie-break,
#   so until the first reward the agent walks at random whatever ε is (here even with the very same random draws).
#   Hundreds of steps are spent finding a single reward.
# * **Later, exploration costs.** A learning curve measures behaviour *while learning*, exploration included: with
#   ε = 0.3 the agent keeps taking random steps, and its episodes stay longer: {{ at_end[0.3]:.1f }} steps on
#   average over the last 20 episodes, against the shortest path's {{ shortest }}. The paper's Figure 1 plots
#   exactly this on-line performance; Figure 2(b) measures the final policy greedily, without exploration.
# * **Too little exploration** (ε = 0.01) learns about as fast here, because the tie-breaking already explores; in
#   worlds with traps or distractions it can lock in a poor route.
#
# The bands are narrow where the 20 trials agree, wide where single unlucky trials take long walks. With more
# trials they shrink like $1/\sqrt{n}$: for the paper's scale, pass `trial_seeds(2015, 100)` (a few seconds more).
#
# ## 5 · Does Q-learning find $Q^*$?
#
# "Q-learning is guaranteed to converge to the true Q-values, and thus an optimal policy, given certain assumptions
# such as a decreasing learning rate [Tsitsiklis, 1994]" (section 2.1). The assumptions: every state-action pair
# keeps being tried, and the step sizes of each pair satisfy $\sum_n \alpha_n = \infty$, $\sum_n \alpha_n^2 < \infty$,
# for instance $\alpha_n(s, a) = 1 / n(s, a)^{\omega}$ with $\omega \in (0.5, 1]$ and $n(s, a)$ the number of updates
# of the pair so far (`alpha_decay=ω`).
#
# We test this where it matters, on the slippery FrozenLake: with a random next state, a constant $\alpha$ keeps
# chasing the latest sample. To visit every pair we start episodes in random states (*exploring starts*) and act
# uniformly at random ($\varepsilon = 1$): Q-learning is *off-policy*, it learns $Q^*$ whatever the behaviour. A run
# of $k$ episodes with a given seed is the first $k$ episodes of any longer run with that seed, so we can measure
# the error $\lVert Q_k - Q^* \rVert_\infty$ after $k$ episodes by running $k$ episodes. Five trials per rule:

# %%
explored_lake = make_gridworld("frozen_lake", exploring_starts=True)
q_star = value_iteration(explored_lake).q
checkpoints = np.unique(np.logspace(1, 5, 13).astype(int))
rules = {"constant α = 0.1": dict(alpha=0.1), "decaying α = 1 / n(s, a)^0.7": dict(alpha=1.0, alpha_decay=0.7)}

fig, ax = plt.subplots(figsize=(7, 3.6))
mean_error = {}
for label, step_size in rules.items():
    errors = np.array([[np.abs(run_q_learning(explored_lake, epsilon=1.0, n_episodes=int(k), seed=s, max_steps=100,
                                              **step_size).q - q_star).max()
                        for k in checkpoints]
                       for s in trial_seeds(1, 5)])
    mean, low, high = t_interval(errors)
    ax.plot(checkpoints, mean, marker="o", ms=3, label=label)
    ax.fill_between(checkpoints, low, high, alpha=0.25, lw=0)
    print(f"{label:30s} ‖Q − Q*‖∞ after {checkpoints[-1]} episodes: {mean[-1]:.3f}")
    mean_error[label] = mean
constant, decaying = mean_error.values()
# the next paragraph: over the last five checkpoints (from about 5000 episodes on) the constant step's error stays
# within a band, while the decaying step's keeps falling, to a fraction of the constant's
assert constant[-5:].max() < 1.6 * constant[-5:].min() and np.all(np.diff(decaying[-7:]) < 0)
assert decaying[-1] < constant[-1] / 4
ax.set(xscale="log", yscale="log", xlabel="episodes", ylabel="‖Q − Q*‖∞",
       title="Q-learning on FrozenLake: mean of 5 trials, 95% CI")
ax.legend(frameon=False)
plt.show()

# %% [markdown]
# With a constant step size the error stalls at the level of the noise it keeps absorbing; with the decaying one it
# keeps falling towards 0, as the theorem promises. The guarantee is asymptotic, though: it says nothing about how
# *many* experiences are needed. That number, the sample complexity, is what the paper attacks by adding prior
# knowledge, and it must do so without breaking this guarantee.
#
# ## What you should now understand
#
# * An MDP $\langle S, A, T, \gamma, R \rangle$ is a set of arrays; the reward defines the task.
# * $Q^*$ solves the Bellman optimality equation; value iteration computes it exactly when $T$ and $R$ are known.
#   The course uses it as **ground truth**.
# * Q-learning updates $Q(s, a) \leftarrow Q(s, a) + \alpha\delta$ from experience alone; ε-greedy exploration
#   with random tie-breaking makes the first episodes of a sparse-reward task random walks.
# * Results are means over seeded trials with 95% $t$ confidence intervals; a learning curve measures behaviour
#   during learning, exploration included.
# * Q-learning converges to $Q^*$ under decreasing step sizes and continued exploration, but slowly when the reward
#   is sparse: the problem the paper's demonstrations are meant to solve.
#
# **Next:** [02 · Tile coding and Watkins's Q(λ)](02_tile_coding_and_q_lambda.ipynb) takes Q-learning to the
# continuous Cart Pole of section 5.1, with function approximation and eligibility traces.
