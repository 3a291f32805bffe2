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
# *Generated from `tools/notebooks/lectures/04_demonstrations_and_the_gaussian_potential.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 04_demonstrations_and_the_gaussian_potential`; edits made only in this notebook are lost.*

# %% [markdown]
# # 04 · Demonstrations and the Gaussian potential $\Phi^D$
#
# Notebook [03](03_reward_shaping.ipynb) showed that any potential $\Phi(s, a)$ can shape a learner without changing
# what it converges to. The paper's contribution (section 3) is a potential built from **demonstrations**: high
# where the teacher did the same thing, low where it never went. This notebook:
#
# 1. records demonstrations in Cart Pole, from the paper's kind of teacher and two others;
# 2. defines the similarity $g(s, s^d, \Sigma)$ with $\Sigma = \sigma I$, and why $\sigma$ is a **variance**;
# 3. builds $\Phi^D(s, a)$ and draws its "mountain ranges";
# 4. shows what reading $\sigma$ as a standard deviation would do;
# 5. shows how $\Phi^D$ enters learning (initialise $Q_0 = \Phi^D$, shape with $F^D$);
# 6. computes $\Phi^D$ exactly and fast with a k-d tree (section 6 of the paper);
# 7. lets you explore σ and the demonstration length with a widget.
#
# The exercise of this stage, [exercises/04_demo_potential](../exercises/04_demo_potential.ipynb), has you write
# $g$, $\Phi^D$ and $F$ yourself. Run time: under a minute (the first run also trains the teacher, once). The
# course's key terms are defined in its [glossary](../docs/glossary.md); the paper is Brys et al.,
# [IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# | | |
# |---|---|
# | **You will be able to** | record a demonstration; write the similarity $g$ with $\Sigma = \sigma I$ and say why σ is a **variance**; build $\Phi^D(s, a)$ and predict which action it prefers; say how $\Phi^D$ enters learning; explain why a k-d tree computes $\Phi^D$ exactly |
# | **Prerequisites** | [02](02_tile_coding_and_q_lambda.ipynb) (Cart Pole's state and its normalisation), [03](03_reward_shaping.ipynb) (state-action potentials); the multivariate Gaussian density |
#
# **Study time:** about 50 minutes of reading and running, and as long as you like with the explorer; then [exercises/04_demo_potential](../exercises/04_demo_potential.ipynb).

# %%
# %matplotlib inline
import tempfile
import time
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from sklearn.neighbors import KDTree

from rlfd_teach import (PAPER_SIGMA, Demonstration, DemoPotential, RandomPolicy, episode_lengths, hand_coded_cartpole,
                        record, rl, rlfd_shaping, time_kdtree_query, train_cartpole_demonstrator)
from rlfd_teach import PAPER_RANDOM_MOVE_PROB
from rlfd_teach.domains.cartpole import CARTPOLE, STATE_NAMES

plt.rcParams.update({"figure.dpi": 90})
np.set_printoptions(precision=4, suppress=True)

# %% [markdown]
# ## 1 · Recording demonstrations
#
# In learning from demonstration (section 2.3) "the agent is provided with a number of teacher demonstrations of
# the task [...]. These demonstrations typically consist of sequences of state-action pairs
# $\{(s_0, a_0), \dots, (s_n, a_n)\}$." The paper's Cart Pole teacher is "an RL agent that learned a near-optimal
# policy with the same setup as the RL baseline agent. The demonstrations include 5% random moves" (footnote 3).
# The library trains that agent with Q(λ) and the paper's parameters, deterministically, and caches it on disk
# (the first call takes seconds). Two other teachers for comparison: a hand-coded linear controller and a random
# policy. How long does each keep the pole up, with the 5% random moves?

# %%
teacher = train_cartpole_demonstrator()
print("the paper's teacher:", teacher.training)
teachers = {"near-optimal RL agent": teacher, "hand-coded controller": hand_coded_cartpole,
            "random moves": RandomPolicy(n_actions=2, seed=0)}
for name, policy in teachers.items():
    lengths = episode_lengths(CARTPOLE, policy, n_episodes=20, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=1)
    print(f"{name:22s} balances {lengths.mean():5.1f} steps on average over 20 episodes (cap 500)")

# %% [markdown]
# `record` runs a teacher for exactly $n$ steps (resetting after a fall) and keeps every state and the action
# actually taken, after the random moves. A `Demonstration` holds the raw states, the actions, where episodes start,
# and where it came from (demonstrator, seed, random-move probability), so an experiment can say what it learned
# from. It saves to a versioned `.npz` file, written atomically; here to a temporary folder, so running this
# notebook writes nothing into the course's files:

# %%
demo = record(CARTPOLE, teacher, n_steps=128, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=0)
print(demo)
print("\nfirst three steps (x, ẋ, θ, θ̇) → action (0: push left, 1: push right):")
for state, action in zip(demo.states[:3], demo.actions[:3]):
    print(" ", state, "→", action)

with tempfile.TemporaryDirectory() as folder:
    path = Path(folder) / "teacher_128.npz"
    demo.save(path)
    print(f"\nsaved {path.stat().st_size:,} bytes; loads back equal: {Demonstration.load(path) == demo}")

# %% [markdown]
# What the teacher does: the pole's angle over the 128 steps, and the same steps as a path in the
# $(\theta, \dot\theta)$ plane of the normalised state space that the potential uses (each variable clipped to the
# tiling bounds and rescaled to $[0, 1]$, see [02](02_tile_coding_and_q_lambda.ipynb)), coloured by the action taken.

# %%
normalised = CARTPOLE.normalise(demo.states)
theta, theta_dot = STATE_NAMES.index("theta"), STATE_NAMES.index("theta_dot")
action_colours = np.array(["tab:orange", "tab:blue"])

fig, (over_time, phase) = plt.subplots(1, 2, figsize=(10, 3.4))
max_angle = np.degrees(np.abs(demo.states[:, theta])).max()
assert max_angle < 3 and np.abs(normalised[:, theta] - 0.5).max() < 0.15  # the prose below: near upright, a small patch
over_time.plot(np.degrees(demo.states[:, theta]), color="0.6", lw=1, zorder=1)
over_time.scatter(np.arange(len(demo)), np.degrees(demo.states[:, theta]), c=action_colours[demo.actions], s=9,
                  zorder=2)
over_time.set(xlabel="step", ylabel="pole angle θ (degrees)",
              title="the pole's angle; dots: action (orange left, blue right)")
phase.plot(normalised[:, theta], normalised[:, theta_dot], color="0.75", lw=0.8, zorder=1)
phase.scatter(normalised[:, theta], normalised[:, theta_dot], c=action_colours[demo.actions], s=10, zorder=2)
phase.set(xlabel=r"$\theta$ (normalised)", ylabel=r"$\dot\theta$ (normalised)",
          title=r"the demonstration in the normalised ($\theta$, $\dot\theta$) plane")
fig.tight_layout()
plt.show()

# %% [markdown]
# The teacher keeps the pole within about two degrees of upright (at most {{ max_angle:.1f }}°), pushing right when
# the pole leans and falls to the right (larger θ and θ̇) and left otherwise, with the odd random move mixed in. In normalised units it visits a
# small patch around the centre: the tiling bounds allow θ up to ±0.21 rad (12°), and the teacher never comes close.
#
# ## 2 · How similar is a state to a demonstrated one?
#
# "Intuitively, we want the potential $\Phi^D(s, a)$ of a state-action pair $(s, a)$ to be high when action $a$ was
# demonstrated in a state $s^d$ similar to $s$" (section 3). The similarity is a non-normalised multivariate
# Gaussian; pairs that differ in the action have similarity 0, otherwise
#
# $$g(s, s^d, \Sigma) = \exp\!\left(-\tfrac{1}{2}\,(s - s^d)^\top \Sigma^{-1} (s - s^d)\right).$$
#
# States are normalised to $[0, 1]$ and "$\Sigma = \sigma I$, i.e. the identity matrix times a constant $\sigma$".
# Then $\Sigma^{-1} = I/\sigma$ and
#
# $$g(s, s^d) = \exp\!\left(-\frac{\lVert s - s^d \rVert^2}{2\sigma}\right).$$
#
# **σ is a variance.** It sits where $\sigma^2$ sits in the familiar $\exp(-x^2 / 2\sigma^2)$. It is tempting to
# read the paper's $\sigma = 0.2$ (Cart Pole) and $0.5$ (Mario) as standard deviations, i.e. to use $\Sigma = \sigma^2 I$;
# that is a different, much narrower potential. The similarity reaches $1/2$ at distance
# $\sqrt{2\sigma\ln 2}$:

# %%
distance = np.linspace(0.0, 1.0, 201)
readings = {"σ = 0.2 as the paper writes it: Σ = 0.2 I (variance 0.2)": 0.2,
            "σ = 0.2 read as a standard deviation: Σ = 0.04 I": 0.2**2}

fig, ax = plt.subplots(figsize=(7, 3.3))
for label, variance in readings.items():
    (line,) = ax.plot(distance, np.exp(-distance**2 / (2 * variance)), label=label)
    half = np.sqrt(2 * variance * np.log(2))
    ax.plot([half, half], [0, 0.5], ls=":", color=line.get_color())
    print(f"{label:58s} g = 1/2 at distance {half:.3f};  g(0.5) = {np.exp(-0.25 / (2 * variance)):.3f}")
paper_reach = np.sqrt(2 * 0.2 * np.log(2))  # the paper's σ: where one sample's similarity halves (section 3)
ax.set(xlabel="distance ‖s − sᵈ‖ between normalised states", ylabel="similarity g", ylim=(0, 1.02),
       title="one demonstrated sample's sphere of influence")
ax.legend(frameon=False, fontsize=8)
plt.show()

# %% [markdown]
# ## 3 · The potential $\Phi^D$: mountain ranges along the demonstration
#
# "To calculate the potential of a given state-action pair, we look through the set of demonstrations, and find the
# sample with the same action that yields the highest similarity" (section 3):
#
# $$\Phi^D(s, a) = \max_{(s^d,\, a)} g(s, s^d, \Sigma).$$
#
# It is 1 on a demonstrated pair, and 0 for an action that was never demonstrated. "In other words, the potential
# function is piecewise Gaussian, a landscape with mountain ranges along the demonstrated trajectories, and flat
# plains where no demonstrations were provided." In the library it is `DemoPotential(states, actions, sigma,
# n_actions)`, on normalised states:

# %%
phi_d = DemoPotential(normalised, demo.actions, sigma=PAPER_SIGMA["cartpole"], n_actions=2)
print(phi_d)
first = normalised[0]
print(f"Φᴰ(s₀, a₀ = {demo.actions[0]}) = {phi_d(first, demo.actions[0]):.4f}   (a demonstrated pair)")
print(f"Φᴰ(s₀, other action) = {phi_d(first, 1 - demo.actions[0]):.4f}   (the closest sample with the other action)")
far = np.array([0.5, 0.5, 0.95, 0.95])  # pole far over to the right and falling fast
print(f"far from the demonstration, s = {far}: Φᴰ(s, left) = {phi_d(far, 0):.4f}, Φᴰ(s, right) = {phi_d(far, 1):.4f}")

# %% [markdown]
# To draw the landscape we cut the 4-D state space along the $(\theta, \dot\theta)$ plane, with the cart centred and
# at rest ($x = \dot x = 0.5$ normalised; the same slice as the explorer at the end of this notebook), and zoom in
# on the middle of the plane, where the pole goes. Each column is one reading of σ: the paper's 0.2, the
# standard-deviation reading 0.04, and a tiny 0.0005 at which the individual ranges become visible. Top row:
# pushing left; bottom row: pushing right. Dots: the demonstrated states with that action, projected onto the
# slice.
#
# **Predict, then run.** With the paper's σ = 0.2, will you see separate "mountain ranges" along the
# demonstrated path, or something else?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# Something else: one broad plateau. Each sample reaches about {{ paper_reach:.2f }} in normalised units before its
# similarity halves, far more than the patch the teacher visits, so the ranges merge. Only the tiny σ = 0.0005
# shows them.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
grid = np.linspace(0.3, 0.7, 101)  # a zoom on the region the pole visits
mesh_theta, mesh_theta_dot = np.meshgrid(grid, grid)
slice_states = np.full((grid.size**2, 4), 0.5)
slice_states[:, theta], slice_states[:, theta_dot] = mesh_theta.ravel(), mesh_theta_dot.ravel()

sigmas = {"σ = 0.2 (paper)": 0.2, "σ = 0.04 (std. dev. reading)": 0.04, "σ = 0.0005": 0.0005}
fig, axes = plt.subplots(2, 3, figsize=(10, 6.4), sharex=True, sharey=True)
for column, (title, sigma) in enumerate(sigmas.items()):
    landscape = DemoPotential(normalised, demo.actions, sigma, n_actions=2).table(slice_states)
    for action, ax in enumerate(axes[:, column]):
        image = ax.imshow(landscape[:, action].reshape(grid.size, grid.size), origin="lower",
                          extent=(grid[0], grid[-1], grid[0], grid[-1]), vmin=0, vmax=1, cmap="viridis")
        chosen = demo.actions == action
        ax.scatter(normalised[chosen, theta], normalised[chosen, theta_dot], s=4, c="white", lw=0)
        ax.set_title(f"{title}, a = {('left', 'right')[action]}", fontsize=9)
for ax in axes[1]:
    ax.set_xlabel(r"$\theta$ (normalised)")
for ax in axes[:, 0]:
    ax.set_ylabel(r"$\dot\theta$ (normalised)")
fig.colorbar(image, ax=axes, shrink=0.8, label="Φᴰ(s, a)")
plt.show()

# %% [markdown]
# With the paper's σ each demonstrated sample reaches far (g = 1/2 at distance {{ paper_reach:.2f }}, half the
# normalised range of
# any one variable): the ranges merge into one plateau over the whole region the pole visits, and
# the plains only begin far outside this zoom. The standard-deviation reading shrinks every sample's reach by a
# factor $\sqrt{5} \approx 2.2$, and the plateau becomes a hill. Only at a tiny σ do the ranges follow the
# demonstrated path, the two actions' ranges interleaving: left where the teacher pushed left, right where it
# pushed right.
#
# ## 4 · What a standard-deviation reading would do
#
# Only the states the learner actually meets matter. Take two sets: the states of a *random* agent, which is what a
# learner starting from scratch experiences in its first episodes, and the states of the teacher in 1000 *new*
# steps (other episodes than the demonstrated ones). For each set and each reading of σ: how much potential the
# states get, and how strongly $\Phi^D$ prefers one action over the other (the gap
# $|\Phi^D(s, \text{right}) - \Phi^D(s, \text{left})|$, which is what biases the choice between them).
#
# **Predict, then run.** Going from σ = 0.2 to σ = 0.04 (or even 0.0005), will $\Phi^D$ prefer *other* actions in
# some of the teacher's states?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# No, never. $g$ falls monotonically with distance, so the preferred action is always that of the nearest
# demonstrated state, whatever σ; σ only changes how strong and how far-reaching the preference is. The first
# lesson below the output says it in full.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
random_steps = record(CARTPOLE, RandomPolicy(2, seed=1), n_steps=1000, random_move_prob=0.0, seed=1)
new_steps = record(CARTPOLE, teacher, n_steps=1000, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=7)
visited = {"random agent": CARTPOLE.normalise(random_steps.states),
           "teacher, new episodes": CARTPOLE.normalise(new_steps.states)}

print(f"{'states':22s} {'reading':24s} {'median max_a Φᴰ':>16s} {'share with Φᴰ > 1/2':>21s} {'median gap':>11s}")
for name, states in visited.items():
    for reading, variance in (("σ = 0.2 (variance)", 0.2), ("σ² = 0.04 (std. dev.)", 0.04)):
        values = DemoPotential(normalised, demo.actions, variance, n_actions=2).values(states)
        best = values.max(axis=1)
        gap = np.abs(values[:, 1] - values[:, 0])
        print(f"{name:22s} {reading:24s} {np.median(best):16.3f} {np.mean(best > 0.5):21.1%} {np.median(gap):11.4f}")

teacher_states = visited["teacher, new episodes"]
preferred = {variance: np.argmax(DemoPotential(normalised, demo.actions, variance, 2).values(teacher_states), axis=1)
             for variance in (0.2, 0.04, 0.0005)}
same = all(np.array_equal(preferred[0.2], p) for p in preferred.values())
agreement = np.mean(preferred[0.2] == new_steps.actions)
print(f"\nthe action Φᴰ prefers is the same for σ = 0.2, 0.04 and 0.0005: {same}; "
      f"it agrees with the teacher's own choice in {agreement:.1%} of its new steps")
# the lessons below: the same preference for every σ; broad and gentle for the variance reading, narrower and
# sharper for the standard-deviation reading
assert same
for states in visited.values():
    broad, narrow = (DemoPotential(normalised, demo.actions, variance, n_actions=2).values(states)
                     for variance in (0.2, 0.04))
    assert np.mean(broad.max(axis=1) > 0.5) > 0.95 and np.mean(narrow.max(axis=1) > 0.5) < 0.95
    assert np.median(np.abs(np.diff(narrow, axis=1))) > np.median(np.abs(np.diff(broad, axis=1)))

# %% [markdown]
# Three lessons:
#
# * **σ does not decide *which* action $\Phi^D$ prefers.** $g$ falls monotonically with distance, so
#   $\arg\max_a \Phi^D(s, a)$ is the action of the nearest demonstrated state, for *every* σ: the
#   1-nearest-neighbour classifier of the demonstration. σ decides how strongly and how far that preference is
#   felt.
# * **The variance reading gives a broad, gentle bias.** Almost every state the learner meets gets a potential
#   above 1/2, but the gap between the two actions is small: neighbouring samples of both actions are all
#   "similar".
# * **The standard-deviation reading gives a narrow, sharper one.** Fewer states are reached, and there the two
#   actions are further apart. The paper's σ values mean what its formula says, $\Sigma = \sigma I$; read as
#   standard deviations they give another potential, with a variance five times smaller. The library's error
#   messages and docstrings say "σ is the variance of Σ = σI" for that reason.
#
# σ "needs to be tailored for each domain" and is one of the technique's free parameters (sections 3 and 6).
#
# ## 5 · How $\Phi^D$ enters learning
#
# The potential is used in two ways (section 3), which are the two flags of a `Method`:
#
# * **shaping**: $F^D(s, a, s', a') = \gamma\,\Phi^D(s', a') - \Phi^D(s, a)$ is added to every reward, "This rewards
#   the agent for taking actions that were demonstrated in a similar state";
# * **initialisation**: $Q_0(s, a) = \Phi^D(s, a)$, which "allows the agent to immediately use the bias in action
#   selection". With tile coding the library realises it as $Q(s, a) = \theta^\top\phi(s, a) + \Phi^D(s, a)$ with
#   $\theta_0 = 0$, the "Q-value reuse" the paper points to for function approximators.
#
# In Cart Pole the paper does both, with σ = 0.2. Since $\Phi^D \in [0, 1]$ and Cart Pole's values are $\le 0$
# (reward 0 per step, −1 on failure, γ = 1), $Q_0 = \Phi^D$ is optimistic about demonstrated actions, the good kind
# of initial bias (notebook 03, section 6). The methods, as data:

# %%
for method in (rl(), rlfd_shaping(sigma=PAPER_SIGMA["cartpole"])):
    print(method)

# %% [markdown]
# ## 6 · Fast and exact: a k-d tree
#
# Evaluated as written, $\Phi^D$ compares $s$ with every demonstrated sample, and the learner needs it at every
# step. "Instead of calculating the Gaussian for each demonstrated state-action pair, one can store the
# demonstrations in a k-d tree and quickly find the closest demonstration" (section 6). No approximation is
# involved: since $g$ falls monotonically with distance,
#
# $$\Phi^D(s, a) = \max_{(s^d, a)} e^{-\lVert s - s^d \rVert^2 / 2\sigma}
#   = \exp\!\Big(-\min_{(s^d, a)} \lVert s - s^d \rVert^2 \,/\, 2\sigma\Big),$$
#
# one exact nearest-neighbour search per action gives the same number. The library keeps one k-d tree per action
# (`DemoPotential.table` and the learners' kernels use it; `DemoPotential.values` evaluates the formula as written).
# Both, and scikit-learn's `KDTree` as an outside reference, on a 4096-step demonstration and 10 000 random states:

# %%
long_demo = record(CARTPOLE, teacher, n_steps=4096, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=1)
long_states = CARTPOLE.normalise(long_demo.states)
potential = DemoPotential(long_states, long_demo.actions, sigma=PAPER_SIGMA["cartpole"], n_actions=2)
queries = np.random.default_rng(0).random((10_000, 4))

by_formula = potential.values(queries)  # every sample, as in section 3
by_tree = potential.table(queries)  # one k-d tree search per action, as in section 6
by_sklearn = np.column_stack([
    np.exp(-KDTree(long_states[long_demo.actions == a]).query(queries)[0][:, 0] ** 2 / (2 * PAPER_SIGMA["cartpole"]))
    for a in (0, 1)])
# equal up to rounding: a few 1e-16 (the last bits depend on the CPU's vector instructions, so print a bound)
assert np.abs(by_formula - by_tree).max() < 1e-12 and np.abs(by_tree - by_sklearn).max() < 1e-12
print("max |formula − k-d tree| < 1e-12")
print("max |k-d tree − scikit-learn KDTree| < 1e-12")

# %% [markdown]
# Equal up to the last bits of rounding, a few $10^{-16}$ (the sums of squares are added in a different order). And the speed, per
# evaluation of $\Phi^D(s, a)$ for one action, for demonstrations of growing length (times from this machine, so
# this cell's output differs from run to run):

# %% tags=["nbval-ignore-output"]
rng = np.random.default_rng(1)
print(f"{'samples':>8s} {'formula (NumPy)':>16s} {'k-d tree':>10s} {'speed-up':>9s}")
for n_samples in (128, 1024, 4096, 16384):
    samples = rng.random((n_samples, 4))
    brute = DemoPotential(samples, np.zeros(n_samples, dtype=np.int64), sigma=0.2, n_actions=1)
    few = rng.random((500, 4))
    started = time.perf_counter()
    brute.values(few)
    per_formula = (time.perf_counter() - started) / len(few)
    per_tree = time_kdtree_query(n_samples, n_queries=20_000)
    print(f"{n_samples:8d} {per_formula * 1e6:13.1f} µs {per_tree * 1e6:7.2f} µs {per_formula / per_tree:8.0f}×")

# %% [markdown]
# The formula's cost grows with the demonstration; the tree's barely does. At the paper's scale (100 trials of 1000
# episodes of up to 500 steps, two actions per step, demonstrations up to 4096 steps) that is the difference
# between hours and minutes of potential evaluations.

# %% [markdown]
# ## 7 · Explore σ and the demonstration length
#
# The explorer below redraws $\Phi^D$ on the $(\theta, \dot\theta)$ slice as you move the σ and length sliders, and
# runs a quick learning curve of RLfD (shaping) against RL for each setting (a few seconds the first time, then
# cached). Try the paper's σ = 0.2 against the slider's values around its standard-deviation reading 0.04 (the
# slider offers 0.02 and 0.05, printed below), and demonstrations from 1 to 4096 steps (the x axis of the paper's
# Figure 2). Tick **look-ahead advice (act on Q + Φᴰ)** to add the same shaping with the agent acting on
# $Q + \Phi^D$: notebook 05 shows that this choice decides whether the paper's recipe falls behind RL. The widget needs a live
# kernel: run the cell; the still picture above it shows its first state for a reader of the stored notebook.

# %%
from IPython.display import display

from rlfd_teach.widgets import SIGMA_OPTIONS, sigma_explorer, static_picture

print("σ on the slider:", ", ".join(f"{sigma:g}" for sigma in SIGMA_OPTIONS))
assert 0.2 in SIGMA_OPTIONS and {0.02, 0.05} <= set(SIGMA_OPTIONS) and 0.04 not in SIGMA_OPTIONS
explorer = sigma_explorer()
display(static_picture(explorer))  # its first state, as a still picture for a reader of the stored notebook
plt.show()

# %% tags=["nbval-ignore-output"]
explorer  # the live widget

# %% [markdown]
# ## What you should now understand
#
# * A demonstration is a sequence of state-action pairs $(s_i, a_i)$ with its provenance; the paper's Cart Pole
#   teacher is a trained RL agent with 5% random moves, and `record` produces such demonstrations reproducibly.
# * $g(s, s^d) = \exp(-\lVert s - s^d \rVert^2 / 2\sigma)$ on normalised states: with $\Sigma = \sigma I$, **σ is a
#   variance**; reading it as a standard deviation narrows every sample's reach by a factor $1/\sqrt{\sigma}$
#   ($\sqrt 5 \approx 2.2$ for σ = 0.2).
# * $\Phi^D(s, a) = \max_{(s^d, a)} g(s, s^d)$: mountain ranges along the demonstration, flat plains elsewhere,
#   and 0 for actions never demonstrated. Which action it prefers is the nearest demonstrated sample's, for any σ;
#   σ sets how broad and how strong the preference is.
# * $\Phi^D$ initialises ($Q_0 = \Phi^D$) and shapes ($F^D = \gamma\Phi^D(s', a') - \Phi^D(s, a)$) a Q(λ) learner;
#   both are flags of a `Method`.
# * A k-d tree per action computes $\Phi^D$ exactly, because the Gaussian is monotone in distance, and orders of
#   magnitude faster than the formula for long demonstrations.
#
# **Now:** write $g$, $\Phi^D$ and $F$ yourself in [exercises/04_demo_potential](../exercises/04_demo_potential.ipynb).
# **Next:** [05 · RLfD by shaping on Cart Pole](05_rlfd_shaping_on_cartpole.ipynb) puts $\Phi^D$ to work in Q(λ)
# and reproduces the paper's Figure 1.
