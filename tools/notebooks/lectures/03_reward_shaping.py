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
# *Generated from `tools/notebooks/lectures/03_reward_shaping.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 03_reward_shaping`; edits made only in this notebook are lost.*

# %% [markdown]
# # 03 · Reward shaping
#
# The paper brings demonstrations into reinforcement learning through **reward shaping** (section 2.2). Shaping
# "provides a learning agent with extra intermediate rewards, much like a dog trainer would reward a dog for
# completing part of a task". The shaping reward $F$ is added to the environment's reward,
#
# $$R_F(s, a, s') = R(s, a, s') + F(s, a, s'),$$
#
# and the agent learns from $R_F$. The catch: "since the reward function defines the task, modifying the reward
# function may modify the total order over policies, and make the agent converge to suboptimal policies". This
# notebook shows that danger, the form of $F$ that removes it, and the fine print that the paper's method relies on:
#
# 1. a well-meant bonus that makes the optimal agent circle forever;
# 2. potential-based shaping $F = \gamma\Phi(s') - \Phi(s)$ (Ng et al. 1999), why it is safe, and a check of the
#    guarantee by value iteration;
# 3. what shaping buys: faster learning with a good potential, and no harm in the limit with a bad one;
# 4. *(optional deep dive)* the Mountain Car height example of the paper;
# 5. state-action potentials (Wiewiora et al. 2003) and the subtle point that the agent must act on $Q + \Phi$ for
#    the guarantee to hold (**look-ahead advice**);
# 6. the equivalence of shaping and **initialisation**, and what it means for the level of $\Phi$ (with an
#    *optional deep dive* on how floating point can break "the same experiences").
#
# **The core path is sections 1, 2, 3, 5 and 6.** The two parts marked *optional deep dive* deepen the picture, but
# nothing later in the course depends on them: skip them on a first reading and come back when you like.
#
# All checks use value iteration on the gridworlds of [01](01_mdps_and_q_learning.ipynb): exact answers, not a
# learner's estimates. Run time: about half a minute. The course's key terms are defined in its
# [glossary](../docs/glossary.md).
#
# | | |
# |---|---|
# | **You will be able to** | explain why a progress bonus breaks a task and a potential does not; derive the telescoping sum; say why an agent shaped with a state-action potential must act on $Q + \Phi$; say when shaping equals initialisation |
# | **Prerequisites** | [01](01_mdps_and_q_learning.ipynb) (value iteration, Q-learning, greedy actions); discounted returns; reading a learning curve with a 95% confidence interval |
#
# **Study time:** about 40 minutes (+20 optional) of reading and running, the optional deep dives being the 20; then [exercises/03_reward_shaping](../exercises/03_reward_shaping.ipynb).

# %%
# %matplotlib inline
from fractions import Fraction

import gymnasium
import matplotlib.pyplot as plt
import numpy as np

from rlfd_teach import run_q_lambda, run_q_learning, t_interval, trial_seeds
from rlfd_teach.domains.gridworld import (ACTIONS, build_mdp, evaluate_policy, greedy_actions, greedy_path,
                                          make_gridworld, render_layout, render_values, value_iteration)

plt.rcParams.update({"figure.dpi": 90, "axes.grid": True, "grid.alpha": 0.3})
TIES = 1e-8  # actions whose values differ by less than this are ties (value iteration is exact to 1e-10)


def distance_to_goal(world):
    # Fewest moves from each state to a terminal state, in a deterministic gridworld.
    successor = world.mdp.transition.argmax(axis=2)  # (state, action) -> next state
    distance = np.where(world.mdp.terminal, 0.0, np.inf)
    for _ in range(world.n_states):
        distance = np.where(world.mdp.terminal, 0.0, 1.0 + distance[successor].min(axis=1))
    return distance


def with_extra_reward(world, extra):
    # The same MDP with reward R(s, a, s') + extra[s, a, s'].
    mdp = world.mdp
    return build_mdp(mdp.transition, mdp.reward + extra, mdp.gamma, mdp.terminal, mdp.start)


room = make_gridworld("room")
d = distance_to_goal(room)
print(room)
print("\nfewest moves to G:")
print(render_values(room, d, decimals=0))

# %% [markdown]
# ## 1 · A helpful bonus that breaks the task
#
# The goal is {{ d[np.argmax(room.mdp.start)]:.0f }} moves away. A natural piece of advice: "getting closer is
# good". So pay a bonus $c = 0.5$ for every move that brings the agent one step closer to `G`, and nothing otherwise:
#
# $$F(s, a, s') = c \cdot [\,d(s') < d(s)\,].$$
#
# What is the optimal behaviour under $R + F$?
#
# **Predict, then run.** Will the optimal agent of $R + F$ walk to `G` along a shortest path, walk to `G` by a
# detour, or never arrive?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# It never arrives. Next to the goal, stepping away and back pays the bonus again and again, which is worth more
# than finishing once; the arithmetic follows the output.
# </details>
#
# Value iteration knows:

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
c = 0.5
progress_bonus = c * (d[None, None, :] < d[:, None, None])  # F[s, a, s']
bonus_world = with_extra_reward(room, progress_bonus)
circling = greedy_path(bonus_world, value_iteration(bonus_world).q, max_steps=500)
print(render_layout(room, circling))
last = [tuple(room.cells[s].tolist()) for s in circling[-4:]]
print(f"\nafter 500 moves the agent has not arrived; its last cells: {last}")
print(f"fewest moves to G from those cells: {sorted({int(d[s]) for s in circling[-4:]})}")


# %% [markdown]
# The optimal agent of the bonus task walks up to the goal and then steps away and back, forever. The arithmetic:
# from a cell next to `G`, finishing is worth $1 + c = 1.5$ once; stepping away and back earns $c$ every second step,
# $\gamma c + \gamma^3 c + \dots = \gamma c / (1 - \gamma^2) \approx 2.37$. The bonus pays for progress but never
# charges for regress, so a cycle is a money machine. (Ng et al. 1999 cite the same failure from Randløv & Alstrøm,
# whose bicycle-riding agent, rewarded for progress towards its goal, learned to ride in circles.)
#
# ## 2 · Potential-based shaping is safe
#
# Ng et al. (1999) proved that shaping rewards of one form leave the task intact. Pick any **potential function**
# $\Phi : S \to \mathbb{R}$ and take the shaping reward as the change in potential:
#
# $$F(s, a, s') = \gamma\,\Phi(s') - \Phi(s).$$
#
# Then "the total order over policies remains unchanged, and convergence guarantees are preserved" (section 2.2).
# Why: along any episode $s_0, s_1, \dots, s_T$ the discounted shaping rewards *telescope*,
#
# $$\sum_{t=0}^{T-1} \gamma^t \big(\gamma\Phi(s_{t+1}) - \Phi(s_t)\big) = \gamma^T\Phi(s_T) - \Phi(s_0) = -\Phi(s_0)
#   \quad\text{if } \Phi(\text{terminal}) = 0 .$$
#
# Every policy's return from $s_0$ changes by the same amount, $-\Phi(s_0)$, so the best policy stays the best, and
# $Q^*_F(s, a) = Q^*(s, a) - \Phi(s)$. A cycle gains nothing: going up in potential and back down again sums to
# (about) zero.
#
# The potential version of the progress advice is $\Phi(s) = -c\, d(s)$: a move closer earns
# $F = c\,(d(s) - \gamma d(s')) > 0$, but a move away now *costs*. Check it, and check the theorem on 100 random
# potentials, all by value iteration on the shaped MDP:

# %%
def potential_shaping(world, phi):
    # F[s, a, s'] = γ Φ(s') − Φ(s) (Ng et al. 1999); the potential of a terminal state must be 0.
    return world.mdp.gamma * phi[None, None, :] - phi[:, None, None]


progress_potential = -c * d
shaped_world = with_extra_reward(room, potential_shaping(room, progress_potential))
shaped_path = greedy_path(shaped_world, value_iteration(shaped_world).q)
print(render_layout(room, shaped_path))
print(f"\nshaped with Φ = −c·d: reaches G in {len(shaped_path) - 1} moves (a shortest path)\n")

q_star = value_iteration(room).q
rng = np.random.default_rng(2015)
worst_offset, same_policy = 0.0, 0
for _ in range(100):
    phi = rng.uniform(-5.0, 5.0, room.n_states)
    phi[room.mdp.terminal] = 0.0
    q_shaped = value_iteration(with_extra_reward(room, potential_shaping(room, phi))).q
    worst_offset = max(worst_offset, np.abs(q_shaped - (q_star - phi[:, None])).max())
    same_policy += np.array_equal(greedy_actions(q_shaped, TIES), greedy_actions(q_star, TIES))
assert same_policy == 100 and worst_offset < 1e-10
print(f"100 random potentials Φ ∈ [−5, 5]: the optimal actions are unchanged for {same_policy} of them;")
print("max |Q*_F − (Q* − Φ)| < 1e-10, value iteration's tolerance")

# %% [markdown]
# **The potential of a terminal state must be 0.** The telescoping sum ends in $\gamma^T\Phi(s_T)$: if the episode
# can end in states of different potential, *how* it ends earns or costs potential, and the optimal policy can
# change. (The library takes $\Phi(\text{terminal}) = 0$ everywhere, a convention the paper leaves implicit.) In the
# corridor, a potential of −20 on the goal makes the goal something to avoid:

# %%
corridor = make_gridworld("corridor")
phi = np.linspace(0.0, 0.9, corridor.n_states)  # rising towards the goal; the goal itself is the last cell
for goal_potential in (0.0, -20.0):
    phi[corridor.mdp.terminal] = goal_potential
    world = with_extra_reward(corridor, potential_shaping(corridor, phi))
    path = greedy_path(world, value_iteration(world).q, max_steps=30)
    outcome = f"reaches G in {len(path) - 1} moves" if corridor.mdp.terminal[path[-1]] else "never enters G"
    print(f"Φ(G) = {goal_potential:6.1f}: {render_layout(corridor, path)}   {outcome}")

# %% [markdown]
# ## 3 · What shaping buys: biased exploration
#
# The guarantee is about the *limit*. The point of shaping is the way there: "the agent's exploration will no longer
# be uniformly random initially, but instead, it will be biased towards states with high potential" (section 2.2).
# Compare Q-learning in the room (α = 0.5, ε = 0.1, $Q_0 = 0$, 20 trials) without shaping and with two potentials:
#
# * a **helpful** heuristic: closeness to `G` as the crow flies, $\Phi(s) = \gamma^{m(s) - 1}$ with $m(s)$ the
#   Manhattan distance to `G`, ignoring the wall (it is the value of $s$ if the wall were not there);
# * a **misleading** one: the helpful potential turned upside down, $\Phi(s) = 1 - \gamma^{m(s) - 1}$, highest far
#   from `G`, so that every step towards the goal *loses* potential.
#
# **Predict, then run.** After 150 episodes, will the agent shaped with the *misleading* potential take the
# shortest route, or a longer one than the unshaped agent?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# The shortest route, like the others (plus its ε-exploration). The misleading potential costs time early on, but
# potential-based shaping cannot change what the agent converges to: the guarantee of section 2 at work.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
gamma = room.mdp.gamma
goal_cell = room.cells[room.mdp.terminal][0]
manhattan = np.abs(room.cells - goal_cell).sum(axis=1)
# γ^(m − 1) computed exactly with fractions, then rounded once to the nearest float: the same bits on every CPU
# (numpy's `gamma ** x` takes CPU-specific SIMD paths, and one ulp of Φ can change a learning run's ties)
towards_goal = np.array([float(Fraction(gamma) ** int(m - 1)) for m in manhattan])
potentials = {
    "no shaping": None,
    "helpful Φ (towards G, ignoring the wall)": towards_goal,
    "misleading Φ (away from G)": 1.0 - towards_goal,
}
N_TRIALS, N_EPISODES = 20, 150
seeds = trial_seeds(3, N_TRIALS)


def learning_curves(phi, **options):
    # Steps per episode of Q-learning shaped with the state potential phi (None: no shaping), one row per trial.
    shaping = {} if phi is None else dict(prior=np.repeat(phi[:, None], room.n_actions, axis=1), **options)
    return np.array([run_q_learning(room, alpha=0.5, epsilon=0.1, n_episodes=N_EPISODES, seed=s, **shaping).steps
                     for s in seeds])


def plot_curves(curves_by_label, title):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    episodes = np.arange(1, N_EPISODES + 1)
    for label, curves in curves_by_label.items():
        mean, low, high = t_interval(curves)
        (line,) = ax.plot(episodes, mean, label=label)
        # a t interval can reach below 0 when a few trials dominate; the log axis shows it from 1 step up
        ax.fill_between(episodes, np.maximum(low, 1.0), high, color=line.get_color(), alpha=0.2, lw=0)
    ax.axhline(d[np.argmax(room.mdp.start)], color="k", ls="--", lw=1, label="shortest path")
    ax.set(yscale="log", ylim=(8, 2000), xlabel="episode", ylabel="steps to reach G", title=title)
    ax.legend(frameon=False)
    return ax


def summarise(curves_by_label):
    for label, curves in curves_by_label.items():
        first, first_low, first_high = t_interval(curves[:, :10].sum(axis=1))
        last, last_low, last_high = t_interval(curves[:, -20:].mean(axis=1))
        print(f"{label:42s} first 10 episodes: {first:6.0f} steps [{first_low:5.0f}, {first_high:5.0f}]   "
              f"last 20: {last:5.1f} [{last_low:4.1f}, {last_high:4.1f}]")


exploration = {label: learning_curves(phi, shape=True) for label, phi in potentials.items()}
plot_curves(exploration, f"Q-learning in the room, shaped: mean of {N_TRIALS} trials, 95% CI")
plt.show()

# %% jupyter={"outputs_hidden": true}
summarise(exploration)
first_ten = {label: curves[:, :10].sum(axis=1).mean() for label, curves in exploration.items()}
last_twenty = {label: curves[:, -20:].mean() for label, curves in exploration.items()}
helpful, misleading = list(exploration)[1:]
# the next paragraph's statements, with margins that a different learning trajectory respects
assert 6 < first_ten["no shaping"] / first_ten[helpful] < 10, "about eightfold"
assert 1.5 < first_ten[misleading] / first_ten["no shaping"] < 2.5, "about double"
assert all(steps < d[np.argmax(room.mdp.start)] + 5 for steps in last_twenty.values()), "all end near the shortest route"

# %% [markdown]
# The helpful potential cuts the steps of the first ten episodes about eightfold. The misleading one doubles them,
# yet all three end on the shortest route (plus exploration): a bad potential costs time, never the final answer.
# This is the property the paper builds on: demonstrations may be
# suboptimal, and through potential-based shaping "the potential sub-optimality of demonstrations will furthermore
# not compromise optimality" (section 3).
#
# ## 4 · *Optional deep dive:* Mountain Car, height as a potential
#
# > *Optional.* This section shows the telescoping sum on a continuous task; nothing later depends on it. On a
# > first reading, skip to section 5, *Potentials over states and actions*.
#
# The paper's example: "using height as a potential function in Mountain Car [Singh and Sutton, 1996] biases the
# agent to selecting actions that will increase height. Since the goal location in Mountain Car lies on top of a
# hill, shaping using this heuristic helps an agent solve that task faster." An under-powered car sits in a valley
# and must reach the flag on the right hilltop ($x \ge 0.5$); the reward is −1 per step until it does. Its engine
# is too weak to drive straight up: it has to rock back and forth, climbing the *left* slope to gather momentum.
#
# An illustration with Gymnasium's `MountainCar-v0` and the hill's height $h(x) = \sin(3x)$ (up to scale and
# offset) as $\Phi$: one seeded episode of a simple rocking policy (push in the direction the car is moving), with
# the shaping reward $F_t = \Phi(s_{t+1}) - \Phi(s_t)$ of every step ($\gamma = 1$) and $\Phi = 0$ at the goal:

# %%
env = gymnasium.make("MountainCar-v0")
observation, _ = env.reset(seed=0)
positions = [observation[0]]
terminated = truncated = False
while not (terminated or truncated):
    push = 2 if observation[1] >= 0 else 0  # 0: push left, 2: push right
    observation, reward, terminated, truncated, _ = env.step(push)
    positions.append(observation[0])
env.close()
positions = np.array(positions, dtype=float)
height = np.sin(3 * positions)
potential = np.append(height[:-1], 0.0)  # the goal is terminal: Φ = 0 there
shaping = potential[1:] - potential[:-1]
print(f"the rocking policy reaches the flag after {len(shaping)} steps (terminated={terminated})")
print(f"Σ F_t = {shaping.sum():+.4f} = −Φ(s_0) = {-potential[0]:+.4f}: the telescoping sum")
climbing = np.mean(shaping[:-1] > 0)  # the steps before the goal that gain height, paid by F > 0
assert 0 < climbing < 1  # the prose below: height pays only for the steps that climb

fig, (hill, rocking, trace) = plt.subplots(1, 3, figsize=(11, 3.0), gridspec_kw={"width_ratios": [1, 1, 1.3]})
x = np.linspace(-1.2, 0.6, 200)
hill.plot(x, np.sin(3 * x), color="0.4")
hill.plot(positions[0], height[0], "o", color="tab:orange", label="start")
hill.plot(0.5, np.sin(1.5), ">", color="k", ms=9, label="flag (goal)")
hill.set(xlabel="position x", ylabel="Φ = height sin(3x)", title="the valley")
hill.legend(frameon=False, loc="lower right")
rocking.plot(positions, color="tab:orange")
rocking.axhline(0.5, color="k", ls="--", lw=1)
rocking.set(xlabel="step t", ylabel="position x", title="rocking to gather momentum")
steps_shown = np.arange(len(shaping) - 1)  # all but the last step, which enters the goal
trace.bar(steps_shown, shaping[:-1], width=1.0,
          color=np.where(shaping[:-1] > 0, "tab:blue", "tab:red"))
trace.set(xlabel="step t", ylabel="F_t = Φ(s_t+1) − Φ(s_t)", title="shaping reward (blue > 0, red < 0)")
trace.annotate(f"last step, into the goal:\nF = −Φ = {shaping[-1]:.2f} (not drawn)", xy=(0.03, 0.05),
               xycoords="axes fraction", fontsize=8)
fig.tight_layout()
plt.show()

# %% [markdown]
# Height rewards climbing *either* slope, including the climb away from the flag, which is exactly what the car
# needs to gather momentum, and it charges the same amount back on the way down. Over the episode the shaping
# rewards sum to $-\Phi(s_0)$, whatever the car did: shaping changes *when* the agent hears good news, not how much
# good news there is in total. The last step looks odd at first: entering the goal "refunds" the potential the car
# holds at the top, because $\Phi(\text{terminal}) = 0$; without that refund, as section 2 showed, the way an
# episode ends would change the task. (A potential that knows the physics, the car's mechanical energy
# $\propto h(x) + \tfrac{1}{2}\dot x^2$ up to units, would pay for every push of a rocking policy; height alone pays
# only for the steps that climb, {{ climbing:.0% }} of this episode's.)
#
# ## 5 · Potentials over states *and actions*
#
# Demonstrations are about actions: "in this state the teacher did *this*". Wiewiora et al. (2003) extended shaping
# to state-action potentials, "allowing for the incorporation of behavioural knowledge" (section 2.2):
#
# $$F(s, a, s', a') = \gamma\,\Phi(s', a') - \Phi(s, a).$$
#
# $F$ now depends on the *next* action $a'$, and the telescoping works as before for every policy $\pi$:
# $Q^\pi_F(s, a) = Q^\pi(s, a) - \Phi(s, a)$, hence $Q^*_F = Q^* - \Phi$. Here is the subtle point. With a state
# potential, subtracting $\Phi(s)$ shifts all actions of a state equally, so $\arg\max_a Q^*_F(s, a)$ is optimal.
# With a state-action potential it shifts each action differently:
#
# $$\arg\max_a Q^*(s, a) = \arg\max_a \big[\,Q^*_F(s, a) + \Phi(s, a)\,\big] \;\neq\; \arg\max_a Q^*_F(s, a)
#   \text{ in general.}$$
#
# The guarantee holds for an agent that **acts on $Q + \Phi$**; Wiewiora et al. call this *look-ahead advice*. An
# agent that acts greedily on its shaped $Q$ alone converges to the wrong policy. A demonstration-like example: a
# teacher who always says "go right", $\Phi(s, \text{right}) = 1$ and 0 for the other actions.
#
# **Predict, then run.** An agent that acts greedily on $Q^*_F$ of this advice: will it go right *more* often than
# the optimal agent, as the advice intends, or less?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# Less. $Q^*_F = Q^* - \Phi$ takes exactly one unit off "right" in every state, so the agent avoids the advised
# action, even where it is the only optimal move. Acting on $Q^*_F + \Phi$ undoes this.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
right = ACTIONS.index("right")
advice = np.zeros((room.n_states, room.n_actions))
advice[:, right] = 1.0
advice[room.mdp.terminal] = 0.0

q_advised = value_iteration(room, potential=advice).q  # Q*_F of look-ahead advice: Q* − Φ
assert np.abs(q_advised - (q_star - advice)).max() < 1e-10
print("max |Q*_F − (Q* − Φ)| < 1e-10, value iteration's tolerance")
optimal = greedy_actions(q_star, TIES)
live = ~room.mdp.terminal
for label, acting_values in (("acting on Q*_F", q_advised), ("acting on Q*_F + Φ", q_advised + advice)):
    wrong = np.any(greedy_actions(acting_values, TIES) & ~optimal, axis=1)[live].sum()
    path = greedy_path(room, acting_values, max_steps=40)
    ending = f"reaches G in {len(path) - 1} moves" if room.mdp.terminal[path[-1]] else "never reaches G"
    print(f"\n{label}: a non-optimal greedy action in {wrong} of {live.sum()} states; {ending}")
    print(render_layout(room, path))

# %% [markdown]
# Acting on $Q^*_F$ alone, "right" looks exactly one unit worse than it is (the bonus it will be paid on the next
# step has been taken out of its value), so the agent avoids the very action it was advised to take, and it gets
# stuck in the first cell where "right" is the only optimal move. Adding $\Phi$ back restores the optimal policy. The same holds
# for any state-action potential; here are 100 random ones, and the policy-evaluation form of the theorem,
# $Q^\pi_F = Q^\pi - \Phi$, for random stochastic policies, solved exactly as linear systems:

# %%
rng = np.random.default_rng(7)
restored, broken, worst_gap = 0, 0, 0.0
for _ in range(100):
    phi = rng.uniform(-1.0, 1.0, (room.n_states, room.n_actions))
    phi[room.mdp.terminal] = 0.0
    q_shaped = value_iteration(room, potential=phi).q
    restored += np.array_equal(greedy_actions(q_shaped + phi, TIES), optimal)
    broken += not np.array_equal(greedy_actions(q_shaped, TIES), optimal)
    policy = rng.dirichlet(np.ones(room.n_actions), size=room.n_states)
    worst_gap = max(worst_gap, np.abs(evaluate_policy(room, policy, potential=phi)
                                      - (evaluate_policy(room, policy) - phi)).max())
print(f"100 random Φ(s, a): acting on Q*_F + Φ is optimal for {restored}; acting on Q*_F is not, for {broken}")
# exact linear solves agree up to rounding (about 1e-15; the last digits depend on the CPU and its BLAS/LAPACK)
assert worst_gap < 1e-12
print("max |Q^π_F − (Q^π − Φ)| over 100 random policies < 1e-12: equal up to rounding")


# %% [markdown]
# ## 6 · Shaping or initialising?
#
# The paper uses its potential in a second way too: "by initializing the Q-function with $\Phi^D$
# [Wiewiora et al., 2003]: $Q_0(s, a) = \Phi^D(s, a)$". Wiewiora (2003) showed why this is the same thing. Take
# two Q-learners fed **the same experiences**: one starts from $Q_0 = 0$ and is shaped with
# $F = \gamma\Phi(s') - \Phi(s)$, the other starts from $Q_0(s, a) = \Phi(s)$ and is not shaped. If
# $Q_{\text{init}} = Q_{\text{shaped}} + \Phi$ before an update, their TD errors are equal,
#
# $$r + \gamma\Phi(s') - \Phi(s) + \gamma\max_{a'} Q_{\text{shaped}}(s', a') - Q_{\text{shaped}}(s, a)
#   \;=\; r + \gamma\max_{a'} Q_{\text{init}}(s', a') - Q_{\text{init}}(s, a),$$
#
# so the difference stays $\Phi$ forever. A state-wise offset does not change the greedy actions, so the two agents
# also *choose* the same actions and, with the same random numbers, live through the same experiences. The
# library's learners, same seed, shaped versus initialised, with the progress potential of section 2 rescaled to
# $[0, 1)$, $\Phi(s) = 1 - d(s)/13$:

# %%
def shaped_versus_initialised(phi, seed=11):
    # Q(λ) shaped with the state potential phi from Q₀ = 0, and Q(λ) started from Q₀ = phi: same seed, same α, ε, λ.
    phi = phi.copy()
    phi[room.mdp.terminal] = 0.0
    prior = np.repeat(phi[:, None], room.n_actions, axis=1)
    common = dict(alpha=0.5, epsilon=0.1, lam=0.8, n_episodes=200, seed=seed, prior=prior)
    shaped = run_q_lambda(room, shape=True, **common)
    initialised = run_q_lambda(room, initialise=True, **common)
    same = np.array_equal(shaped.steps, initialised.steps)
    gap = np.abs(initialised.q - shaped.q - prior).max()
    print(f"  identical episodes: {same}; max |Q_init − Q_shaped − Φ| "
          + ("< 1e-12: equal up to rounding" if gap < 1e-12 else f"= {gap:.2f}"))
    return same, gap


print("Φ = 1 − d/13:")
same, gap = shaped_versus_initialised(1.0 - d / 13.0)
assert same and gap < 1e-12

# %% [markdown]
# Identical, to rounding.
#
# > **Optional deep dive: floating point and "the same experiences".** On a first reading, skip the next cell and
# > its explanation, down to *End of the optional deep dive*.
#
# "Given the same experiences" is a real condition, though, and floating point can break it. The helpful potential of section 3 pays $F = \gamma\Phi(s') - \Phi(s) = 0$ *exactly*, in real arithmetic, for
# every move towards `G`; in floating point that zero comes out as $\pm 10^{-17}$ or so. That separates two
# actions for the shaped agent, while for the initialised agent, whose values are of the order of $\Phi$, the tiny
# difference rounds away: it sees a tie and breaks it at random. From then on the two draw
# different actions, live through different experiences, and drift apart (each one still a correct learner):

# %%
print("helpful Φ of section 3:")
same, gap = shaped_versus_initialised(potentials["helpful Φ (towards G, ignoring the wall)"])
assert not same and gap > 1e-3

# %% [markdown]
# *End of the optional deep dive.*
#
# With a **state-action** potential the same algebra gives $Q_{\text{init}} = Q_{\text{shaped}} + \Phi(s, a)$ for an
# agent that bootstraps from, and acts on, $Q_{\text{shaped}} + \Phi$: initialising with $\Phi(s, a)$ *is*
# look-ahead advice, with the advice already inside $Q$. That is one reason the paper initialises with $\Phi^D$;
# it also shapes, because "the initial bias can be quickly lost" and shaping keeps reminding the agent (section 3).
# The paper's own caveat applies: the two "have only been shown to be equivalent *given the same experiences*".
# For the Cart Pole learner the library offers both choices, acting on $Q$ (the paper says nothing, so this is the
# default) or on $Q + \Phi^D$ (`rlfd_shaping(..., look_ahead=True)`); later notebooks compare them.
#
# **A consequence: the level of Φ matters.** Shaping with $\Phi$ behaves like starting from $Q_0 = \Phi$, so adding
# a constant to $\Phi$ changes how the agent explores. Take the progress potential of section 2 in two versions
# with the same differences between states, $\Phi = -d/13$ (from −1 at `S` to almost 0 at the goal) and
# $\Phi = 1 - d/13$ (from 0 to almost 1).
#
# **Predict, then run.** The two potentials differ by a constant, so their shaping rewards differ only by
# $(\gamma - 1)$ times that constant per step. Will the two shaped learners learn about equally fast?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# No. With $\Phi = 1 - d/13$ every trial learns within a few episodes; with $\Phi = -d/13$ the first episodes take
# longer than without shaping and some trials stay stuck. The constant acts like a pessimistic or an optimistic
# initial value; the explanation follows the output.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
levels = {"no shaping": None, "Φ = −d/13": -d / 13.0, "Φ = 1 − d/13": 1.0 - d / 13.0}
for phi in levels.values():
    if phi is not None:
        phi[room.mdp.terminal] = 0.0
by_level = {label: learning_curves(phi, shape=True) for label, phi in levels.items()}
plot_curves(by_level, f"same shape, different level: mean of {N_TRIALS} trials, 95% CI")
plt.show()

# %% jupyter={"outputs_hidden": true}
summarise(by_level)
stuck = {}
for label, curves in by_level.items():
    stuck[label] = np.all(curves[:, -20:] == 1000, axis=1).sum()  # 1000 = max_steps, the cap on an episode
    print(f"{label:42s} trials whose last 20 episodes all hit the 1000-step cap: {stuck[label]} of {N_TRIALS}")
first_ten = {label: curves[:, :10].sum(axis=1).mean() for label, curves in by_level.items()}
# the next paragraph's statements
assert first_ten["Φ = −d/13"] > 2 * first_ten["no shaping"], "more than twice as long as without shaping"
assert stuck["Φ = −d/13"] >= 1 and stuck["Φ = 1 − d/13"] == 0, "a few stuck with −d/13, none with 1 − d/13"
assert by_level["Φ = 1 − d/13"][:, 3:10].max() < 4 * d[np.argmax(room.mdp.start)], "every trial learns in a few episodes"

# %% [markdown]
# Both potentials rank the states identically and both are safe, yet with $\Phi = 1 - d/13$ every trial learns
# within a few episodes, while with $\Phi = -d/13$ the first ten episodes take more than twice as long as without
# shaping, and a few trials are still stuck after 150 episodes (hence the wide interval). With $\gamma < 1$, staying put (bumping into a wall) earns $F = (\gamma - 1)\Phi(s)$: a
# *negative* potential pays the agent for standing still. In the initialisation view, $Q_0 = -d/13$ lies below
# every value the agent can reach, so any action it tries, even walking into a wall, rises above the untried ones
# and gets repeated. The paper's $\Phi^D$ lies in $[0, 1]$ and Cart Pole's rewards are $\le 0$ with $\gamma = 1$, so
# there $Q_0 = \Phi^D$ is *optimistic* about demonstrated actions: the agent is drawn to try them.
#
# ## What you should now understand
#
# * Adding rewards can change the task: a bonus for progress without a charge for regress makes the optimal agent
#   circle forever.
# * Potential-based shaping $F = \gamma\Phi(s') - \Phi(s)$ with $\Phi(\text{terminal}) = 0$ telescopes to
#   $-\Phi(s_0)$ along every episode, so $Q^*_F = Q^* - \Phi$ and the optimal policy is unchanged (checked by value
#   iteration); a terminal potential $\ne 0$ breaks this.
# * Shaping biases exploration towards high potential: a good $\Phi$ speeds learning, a bad one slows it, neither
#   changes the limit.
# * State-action potentials $F = \gamma\Phi(s', a') - \Phi(s, a)$ give $Q^*_F = Q^* - \Phi$ too, so the agent must
#   act on $Q + \Phi$ (look-ahead advice); acting on $Q$ alone can avoid exactly the advised actions.
# * Shaping with $\Phi$ and initialising $Q_0 = \Phi$ are equivalent given the same experiences (Wiewiora); hence
#   the level of $\Phi$ acts like optimism or pessimism of the initial values.
#
# **Next:** [04 · Demonstrations and the Gaussian potential](04_demonstrations_and_the_gaussian_potential.ipynb)
# turns a teacher's demonstrations into the potential $\Phi^D(s, a)$ of section 3.
