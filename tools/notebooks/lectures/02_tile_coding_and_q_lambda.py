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
# *Generated from `tools/notebooks/lectures/02_tile_coding_and_q_lambda.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 02_tile_coding_and_q_lambda`; edits made only in this notebook are lost.*

# %% [markdown]
# # 02 · Tile coding and Watkins's Q(λ) on sparse-reward Cart Pole
#
# The paper's first experiment (section 5.1) is Cart Pole: "To learn the task with RL, we use Q(λ)-learning with
# tile-coding function approximation. Parameters are $\alpha = \frac{0.25}{16}$, $\gamma = 1$, $\varepsilon = 0.05$,
# $\lambda = 0.25$, with 16 10 × 10 × 10 × 10 tilings." This notebook explains every word of that sentence:
#
# 1. the Cart Pole task with the sparse reward the paper uses;
# 2. **tile coding**, which turns a continuous state into a handful of active binary features, and how it
#    generalises between nearby states;
# 3. **eligibility traces** and **Watkins's Q(λ)**, which pass a sparse reward back along the path that led to it;
# 4. the RL baseline of the paper's figures: Q(λ) learning Cart Pole from scratch, with 95% confidence bands.
#
# It builds on [01 · MDPs and Q-learning](01_mdps_and_q_learning.ipynb). Run time: well under a minute, most of it
# numba compiling the learner the first time. The course's key terms are defined in its
# [glossary](../docs/glossary.md).
#
# | | |
# |---|---|
# | **You will be able to** | say what the sparse Cart Pole reward and truncation at 500 steps mean for the learner; compute the active tiles of a state and explain how tile coding generalises; explain the step size α = 0.25/16; run Watkins's Q(λ) by hand (traces, the cut after an exploratory action); read the RL baseline's curve and its two measures |
# | **Prerequisites** | [01](01_mdps_and_q_learning.ipynb) (Q-learning, ε-greedy, confidence intervals); linear functions of features |
#
# **Study time:** about 45 minutes of reading and running; then [exercises/02_tile_coding_and_q_lambda](../exercises/02_tile_coding_and_q_lambda.ipynb).

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Rectangle

import rlfd_teach.domains.cartpole as cartpole
from rlfd_teach import PAPER_LEARNER
from rlfd_teach import active_tiles, make_tile_coder, rl, run_q_lambda, run_trials, smooth, t_interval
from rlfd_teach.domains.gridworld import make_gridworld

plt.rcParams.update({"figure.dpi": 90, "axes.grid": True, "grid.alpha": 0.3})
np.set_printoptions(precision=4, suppress=True)

# %% [markdown]
# ## 1 · Cart Pole with a sparse reward
#
# "Cart Pole [Michie and Chambers, 1968] is a task in which the agent controls a cart with a pole on top. The goal
# is to keep the pole balanced for as long as possible. The agent can move the cart either left or right [...]. The
# state space consists of the position of the cart, its velocity, the angle of the pole and its angular velocity
# $(x, \dot x, \theta, \dot\theta)$."
#
# We use Gymnasium's `CartPole-v1` dynamics with the *sparse* reward of Sutton & Barto (`sutton_barto_reward=True`):
# **0 on every step, −1 when the pole falls** (|θ| > 12°) or the cart leaves the track (|x| > 2.4). Episodes are
# capped at 500 steps; reaching the cap *truncates* the episode (the pole did not fall, so the learner still
# bootstraps from the last state), falling *terminates* it. Performance is the number of steps the pole stayed up.
# A random policy, seeded:

# %%
env = cartpole.make_env(max_steps=500)
start, _ = env.reset(seed=0)
rng = np.random.default_rng(0)
print("start state (x, ẋ, θ, θ̇):", start)
for t in range(1, 501):
    observation, reward, terminated, truncated, _ = env.step(int(rng.integers(2)))
    if reward != 0.0 or terminated or truncated:
        break
    last_zero_reward_step = t
print(f"steps 1..{last_zero_reward_step}: reward 0.0 each")
print(f"step {t}: reward {reward}, terminated={terminated}, state {observation}")
env.close()

# %% [markdown]
# With $\gamma = 1$ the return of an episode is simply −1 if the pole falls and 0 if it survives the cap: nothing
# tells the agent *which* of its many moves was the mistake. That is the sparse signal of section 3, "that only
# gives non-zero feedback when [...] the task can no longer be completed".
#
# The library reproduces Gymnasium's physics bit for bit in a numba kernel (`cartpole.physics_step`, tested side by
# side with the Gymnasium env), so learning runs at compiled speed. Its parameters are the paper's:

# %%
print(cartpole.SPEC)
print(PAPER_LEARNER["cartpole"])
print("\ntiling bounds (a state is clipped to them, then rescaled to [0, 1]):")
for name, low, high in zip(cartpole.STATE_NAMES, cartpole.STATE_LOW, cartpole.STATE_HIGH):
    print(f"  {name:10s} [{low:+.2f}, {high:+.2f}]")
print("\nthe start state above, normalised:", cartpole.normalise(start))

# %% [markdown]
# ## 2 · Tile coding
#
# The state is continuous, so a table $Q(s, a)$ is out of the question. Tile coding (Sutton & Barto 2018, section
# 9.5.4) lays several grids, the **tilings**, over the normalised state space, each shifted by a fraction of a tile.
# A state activates exactly one tile in each tiling; its features are those $n$ active tiles, $F(s)$, and the action
# value is linear in them:
#
# $$Q(s, a) = \sum_{i \in F(s)} \theta[a, i].$$
#
# The library shifts tiling $t$ in dimension $i$ by $\big(t\,(2i + 1) \bmod n\big)/n$ of a tile, Sutton's
# *asymmetric* offsets (displacements 1, 3, 5, 7, ...). Here are 4 tilings of 4 × 4 tiles over a 2-D state space,
# with the tile each of them activates for the black point:

# %%
small = make_tile_coder(n_dims=2, n_tilings=4, tiles_per_dim=4)
point = np.array([0.42, 0.61])
colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

def tile_lines(offset, n):
    return [(k - offset) / n for k in range(n + 2) if 0.0 < (k - offset) / n < 1.0]

fig, axes = plt.subplots(1, 5, figsize=(11, 2.6))
for t, ax in enumerate(axes[:4]):
    off = small.offsets[t]
    for x in tile_lines(off[0], small.tiles_per_dim):
        ax.axvline(x, color=colours[t], lw=0.8)
    for y in tile_lines(off[1], small.tiles_per_dim):
        ax.axhline(y, color=colours[t], lw=0.8)
    corner = (np.floor(point * small.tiles_per_dim + off) - off) / small.tiles_per_dim
    for target in (ax, axes[4]):
        target.add_patch(Rectangle(corner, 0.25, 0.25, color=colours[t], alpha=0.25 if target is ax else 0.15))
    ax.set_title(f"tiling {t}: offset {off[0]:.2f}, {off[1]:.2f}", fontsize=9)
axes[4].set_title("all 4 active tiles", fontsize=9)
for ax in axes:
    ax.plot(*point, "k.", ms=8)
    ax.set(xlim=(0, 1), ylim=(0, 1), xticks=[], yticks=[], aspect="equal")
    ax.grid(False)
fig.tight_layout()
plt.show()

# %% [markdown]
# The tiles overlap, so a state shares features with every state that falls in some of the same tiles. An update
# of $Q(s, a)$ moves $Q$ at nearby states too, in proportion to the number of tiles they share. That is
# *generalisation*, and its shape is set by the offsets. With the paper's resolution, 16 tilings of 10 tiles per
# dimension, here in two dimensions so that we can draw it: the number of tiles each state shares with the centre,
# for Sutton's asymmetric offsets and for uniform offsets (every tiling shifted along the diagonal):

# %%
paper_coder = make_tile_coder(n_dims=2, n_tilings=16, tiles_per_dim=10)
uniform_coder = paper_coder._replace(offsets=np.repeat(np.arange(16)[:, None] / 16, 2, axis=1))
centre = np.array([0.5, 0.5])
grid = np.linspace(0.35, 0.65, 91)

fig, axes = plt.subplots(1, 2, figsize=(8, 3.5), sharey=True)
for ax, (label, coder) in zip(axes, (("asymmetric offsets (library)", paper_coder),
                                     ("uniform offsets", uniform_coder))):
    reference = active_tiles(coder, centre)
    shared = np.array([[np.sum(active_tiles(coder, np.array([x, y])) == reference) for x in grid] for y in grid])
    # the next paragraph: only states less than one tile width from the centre in every coordinate share tiles with
    # it, and those within half a tile width all do (checked away from the boundaries, where rounding decides)
    apart = np.maximum(*np.meshgrid(np.abs(grid - 0.5), np.abs(grid - 0.5))) * coder.tiles_per_dim  # in tile widths
    assert np.all(shared[apart > 1.01] == 0) and np.all(shared[apart < 0.5] > 0)
    image = ax.imshow(shared, origin="lower", extent=(grid[0], grid[-1], grid[0], grid[-1]), vmin=0, vmax=16,
                      cmap="magma")
    ax.set(title=label, xlabel="state variable 1")
    ax.grid(False)
axes[0].set_ylabel("state variable 2")
fig.colorbar(image, ax=axes, shrink=0.85, label="tiles shared with the centre")
plt.show()

# %% [markdown]
# Uniform offsets stretch generalisation along the diagonal; asymmetric offsets make it roughly even in every
# direction. In both, only a state less than one tile width (0.1) from the centre in every coordinate can share a
# tile with it; a tile width or more away in any one coordinate, it shares none.
#
# **The step size.** With 16 active features, one update $\theta[a, i] \mathrel{+}= \alpha\delta$ for each
# $i \in F(s)$ moves $Q(s, a)$ by $16\,\alpha\,\delta$. The paper's $\alpha = 0.25/16$ therefore moves $Q(s, a)$ a
# quarter of the way to its target, and a neighbour that shares $k$ of the 16 tiles by $k/16$ of that. In the 4-D
# Cart Pole coder:

# %%
coder = make_tile_coder(n_dims=4, n_tilings=16, tiles_per_dim=10)
theta = np.zeros((2, coder.n_features))
alpha, delta, action = PAPER_LEARNER["cartpole"].alpha, 1.0, 1
state = cartpole.normalise(np.array([0.0, 0.0, 0.02, 0.0]))
theta[action, active_tiles(coder, state)] += alpha * delta  # one update with δ = 1

print(f"{coder.n_tilings} tilings of {coder.tiles_per_dim}^4 tiles (+1 per dimension for the shift): "
      f"{coder.n_features:,} features per action\n")
for d_theta in (0.0, 0.005, 0.01, 0.02, 0.04):
    neighbour = cartpole.normalise(np.array([0.0, 0.0, 0.02 + d_theta, 0.0]))
    tiles = active_tiles(coder, neighbour)
    shared = np.isin(tiles, active_tiles(coder, state)).sum()
    print(f"θ + {d_theta:.3f} rad: shares {shared:2d} of 16 tiles, Q moved by {theta[action, tiles].sum():.4f}")

# %% [markdown]
# ## 3 · Eligibility traces and Watkins's Q(λ)
#
# One-step Q-learning moves the value of the *last* state-action pair only. After a long episode that ends with the
# single informative reward, only the final step learns anything; the earlier steps must wait for the value to creep
# back, one visit at a time.
#
# **Eligibility traces** keep a short memory of the recent pairs. Every pair has a trace $e(s, a)$: it is set to 1
# when the pair is visited (*replacing* traces, Singh & Sutton 1996) and decays by $\gamma\lambda$ every step. Each
# TD error then updates all pairs in proportion to their trace, so one reward reaches back along the path that led
# to it. **Watkins's Q(λ)** does this for Q-learning, with one catch: Q-learning learns about the *greedy* policy,
# so after an exploratory (non-greedy) action the earlier path is no longer the greedy policy's, and the traces are
# cut. The algorithm as the library runs it (Sutton & Barto 1998, Figure 7.14; `rlfd_teach.learners`):
#
# > Initialise $\theta = 0$. Repeat for each episode: $e \leftarrow 0$; initialise $s$; $a \leftarrow$ ε-greedy$(Q(s, \cdot))$.
# > Repeat for each step:
# > 1. take $a$, observe $r$, $s'$ (`physics_step`);
# > 2. $a' \leftarrow$ ε-greedy$(Q(s', \cdot))$, $\;a^* \leftarrow \arg\max_b Q(s', b)$ ($a^* = a'$ if $a'$ ties for the max);
# > 3. $\delta \leftarrow r + \gamma Q(s', a^*) - Q(s, a)$, with $Q(s', \cdot) = 0$ if $s'$ is terminal;
# > 4. $e(i) \leftarrow 1$ for $i \in F(s)$ of action $a$ (`visit`);
# > 5. $\theta \leftarrow \theta + \alpha\,\delta\,e$ (`apply_traces`);
# > 6. if $a' = a^*$: $e \leftarrow \gamma\lambda e$, else $e \leftarrow 0$ (the cut);
# > 7. $s \leftarrow s'$, $a \leftarrow a'$; until $s$ is terminal or the cap is reached.
#
# With $\lambda = 0$ it is one-step Q-learning. To *see* what the traces do, take the 10-cell corridor of notebook
# 01, with the reward 1 at its right end, and look at $\max_a Q(s, a)$ after the very first episode, a random walk
# (with $Q = 0$ every action is greedy, so nothing is cut).
#
# **Predict, then run.** After that one episode, how many cells have a non-zero value with $\lambda = 0$, and with
# $\lambda = 0.9$?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# With $\lambda = 0$ only the pair that entered the goal learned anything: one cell. With $\lambda = 0.9$ the
# reward flows back along the end of the walk, weighted by $(\gamma\lambda)^k$, so several cells before the goal
# get a visible value, the more the nearer the goal.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
corridor = make_gridworld("corridor")
print(corridor)
fig, ax = plt.subplots(figsize=(7, 3))
lambdas = (0.0, 0.5, 0.9, 1.0)
width = 0.2
first_episodes = {lam: run_q_lambda(corridor, alpha=0.5, epsilon=0.1, lam=lam, n_episodes=1, seed=3)
                  for lam in lambdas}
for k, (lam, first) in enumerate(first_episodes.items()):
    ax.bar(np.arange(corridor.n_states) + (k - 1.5) * width, first.q.max(axis=1), width, label=f"λ = {lam}")
print(f"the first episode took {first.steps[0]} steps (the same walk for every λ: nothing is learned before the goal)")
learned_cells = {lam: np.count_nonzero(first.q.max(axis=1)) for lam, first in first_episodes.items()}
# the answer and the paragraph below: the same walk; one cell with λ = 0, several with λ = 0.9
assert len({first.steps[0] for first in first_episodes.values()}) == 1
assert learned_cells[0.0] == 1 and learned_cells[0.9] > 2
ax.set(xlabel="corridor cell (goal = 9)", ylabel="max_a Q(s, a)", xticks=range(corridor.n_states),
       title="values after one episode of Q(λ), α = 0.5, γ = 0.9")
ax.legend(frameon=False, loc="upper left")
plt.show()

# %% [markdown]
# With $\lambda = 0$ one pair learned something; with larger $\lambda$ the reward reaches further back, weighted by
# $(\gamma\lambda)^k$ for a pair last visited $k$ steps before the goal. (Cells visited long before the end of the
# walk get little: their traces had decayed.) In Cart Pole the informative event is a failure, and traces send its
# −1 back to the moves that led to it.
#
# ## 4 · The RL baseline: Q(λ) on Cart Pole
#
# `run_trials` runs seeded trials of a *method* on a domain (here `rl()`: plain Q(λ), no prior) with the paper's
# parameters, and returns a `Results` with every trial's learning curve and 95% confidence intervals. We compare the
# paper's $\lambda = 0.25$ with one-step Q-learning ($\lambda = 0$) and long traces ($\lambda = 0.9$), on 10 trials
# of 300 episodes each.
#
# **Predict, then run.** Will one-step Q-learning ($\lambda = 0$) end up close to the two learners with traces after
# 300 episodes, or far behind?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# Far behind, on both measures: without traces the −1 of a failure reaches only the last move before it, one
# step back per episode.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
N_TRIALS, N_EPISODES = 10, 300
by_lambda = {f"λ = {lam}": run_trials("cartpole", rl(), n_trials=N_TRIALS, n_episodes=N_EPISODES, seed=2015,
                                      lam=lam, progress=False)
             for lam in (0.0, 0.25, 0.9)}

fig, ax = plt.subplots(figsize=(7, 3.8))
episodes = np.arange(1, N_EPISODES + 1)
for label, results in by_lambda.items():
    mean, low, high = t_interval(smooth(results.curves, window=10))  # per-trial moving average, then the CI
    (line,) = ax.plot(episodes, mean, label=label)
    ax.fill_between(episodes, low, high, color=line.get_color(), alpha=0.2, lw=0)
ax.set(xlabel="episode", ylabel="steps balanced",
       title=f"Q(λ) on Cart Pole: mean of {N_TRIALS} trials (10-episode moving average), 95% CI")
ax.legend(frameon=False, loc="lower right")
plt.show()

# %% jupyter={"outputs_hidden": true}
print(f"{'':10s} {'average over 300 episodes':>32s} {'final greedy policy':>30s}")
for label, results in by_lambda.items():
    mean, low, high = results.average_performance()
    final, final_low, final_high = results.final_performance()
    print(f"{label:10s} {mean:12.1f} steps [{low:5.1f}, {high:5.1f}]   {final:12.1f} steps [{final_low:5.1f}, {final_high:5.1f}]")
average = {label: results.average_performance()[0] for label, results in by_lambda.items()}
final = {label: results.final_performance()[0] for label, results in by_lambda.items()}
# the next paragraph's statements
assert min(average["λ = 0.25"], average["λ = 0.9"]) > average["λ = 0.0"] + 50, "traces win by a wide margin"
assert min(final["λ = 0.25"], final["λ = 0.9"]) > final["λ = 0.0"] + 50
assert average["λ = 0.25"] == max(average.values()) and final["λ = 0.9"] == max(final.values())
widths = {label: np.subtract(*results.final_performance()[:0:-1]) for label, results in by_lambda.items()}
assert widths["λ = 0.9"] == min(widths.values()), "λ = 0.9: the steadiest greedy policy (the narrowest interval)"
paper_lambda = by_lambda["λ = 0.25"].curves
assert paper_lambda[:, :3].mean(axis=0).max() < 30, "a few dozen steps at most in each of the first three episodes"
assert paper_lambda[:, 6:12].mean() > 100, "after several failures, a hundred steps and more"

# %% [markdown]
# The *average performance over the learning episodes* (the paper's measure of the speed of learning, Figure 2a)
# and the *final performance* (10 greedy episodes after learning, ε = 0, Figure 2b) both favour traces by a wide
# margin over one-step Q-learning. Between the two trace lengths the differences are smaller and depend on the
# measure: the paper's $\lambda = 0.25$ learns fastest on average here, $\lambda = 0.9$ ends with the steadiest
# greedy policy in these 10 trials. (The upper end of an interval can exceed the 500-step cap: a $t$ interval knows
# nothing about the cap.)
#
# Plain RL does learn Cart Pole, but it spends its first few episodes dropping the pole within a few dozen steps
# (about {{ paper_lambda[:, :3].mean():.0f }} in each of the first three, for λ = 0.25), because nothing in the
# reward says what balancing looks like; only after several failures does it keep the pole up for a hundred steps
# and more. Demonstrations can say it, and the next two notebooks show how to let them speak without taking over.
#
# **Full scale.** The paper uses 100 trials of 1000 episodes:
# `run_trials("cartpole", rl(), n_trials=100, n_episodes=1000, n_jobs=2)` takes under a minute on two free
# cores (`rlfd-teach bench --suite fig1` measures it on yours; results are cached on disk, so a second call is
# instant). `rlfd-teach bench` measures the learner's speed on your
# machine against a plain-Python Q(λ) over the Gymnasium env (`rlfd_teach.learners.reference`).
#
# ## What you should now understand
#
# * Cart Pole's sparse reward (0 per step, −1 on failure, γ = 1) says only *that* the pole fell, not why.
# * Tile coding: $n$ shifted tilings, one active tile each; $Q(s, a) = \sum_{i \in F(s)} \theta[a, i]$ generalises
#   to states that share tiles; $\alpha = 0.25/16$ moves $Q(s, a)$ a quarter of the way to its target.
# * Replacing eligibility traces decay by $\gamma\lambda$ and spread each TD error back along the recent path;
#   Watkins's Q(λ) cuts them after a non-greedy action, because it learns about the greedy policy.
# * `run_trials(domain, method, ...)` gives seeded trials with means and 95% CIs; the paper's measures are the
#   average performance during learning and the final greedy performance.
#
# **Next:** [03 · Reward shaping](03_reward_shaping.ipynb): how to add extra rewards that speed learning up *without*
# changing what the agent learns.
