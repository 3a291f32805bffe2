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
# *Generated from `tools/notebooks/solutions/04_demo_potential.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 04_demo_potential`; edits made only in this notebook are lost.*

# %% [markdown]
# # 04 · The demonstration potential $\Phi^D$
#
# Brys et al. (2015) give a reinforcement learner demonstrations *without* trusting them blindly: the demonstrations
# become a **potential function** $\Phi^D(s, a)$ that biases exploration, while the agent still learns from the true
# reward. This notebook builds $\Phi^D$ from its two equations in section 3 of the paper, and then the shaping reward
# it feeds the learner.
#
# You will write three small functions:
#
# 1. `gaussian_similarity` — how similar a state is to a demonstrated state;
# 2. `demo_potential` — the potential $\Phi^D(s, a)$ of a state-action pair, given a demonstration;
# 3. `shaping_reward` — the shaping reward $F = \gamma\Phi(s', a') - \Phi(s, a)$.
#
# **Prerequisites:** lecture [04](../notebooks/04_demonstrations_and_the_gaussian_potential.ipynb) sections 2 and 3 ($g$ with $\Sigma = \sigma I$, $\Phi^D$). Terms are explained in the course's
# [glossary](../docs/glossary.md).
#
# **Study time:** about 60 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. A check calls your function on seeded random inputs and edge cases and compares it with the
# library's own implementation: it either says ✓, or shows the first input where your answer differs, the expected
# and the received value, and a hint.

# %%
import matplotlib.pyplot as plt
import numpy as np

from rlfd_teach import checks as check

rng = np.random.default_rng(2015)


# %% [markdown]
# ## 1 · How similar are two states?
#
# The paper compares a state $s$ with a demonstrated state $s^d$ through "a non-normalized multi-variate Gaussian":
#
# $$g(s, s^d, \Sigma) = \exp\!\left(-\tfrac{1}{2}\,(s - s^d)^\top \Sigma^{-1} (s - s^d)\right)$$
#
# It is 1 when $s = s^d$ and trails to zero as the states move apart. States are first normalised to $[0, 1]$, and
# the covariance is $\Sigma = \sigma I$, the identity times a constant $\sigma$. Then
# $(s - s^d)^\top \Sigma^{-1} (s - s^d) = \lVert s - s^d \rVert^2 / \sigma$, so
#
# $$g(s, s^d) = \exp\!\left(-\frac{\lVert s - s^d \rVert^2}{2\sigma}\right).$$
#
# Note what this makes of $\sigma$: it sits where a **variance** sits (the paper's values are $\sigma = 0.2$ in Cart
# Pole and $\sigma = 0.5$ in Mario). At distance 1 with $\sigma = 0.5$, the similarity is $e^{-1} \approx 0.37$.
#
# **Task 1.** Write `gaussian_similarity(s, s_d, sigma)`: `s` and `s_d` are 1-D NumPy arrays of the same length
# (normalised states), `sigma` is a positive number; return $g(s, s^d)$ as a number.

# %% nbgrader={"grade": false, "grade_id": "gaussian_similarity", "locked": false, "schema_version": 3, "solution": true, "task": false}
def gaussian_similarity(s, s_d, sigma):
    ### BEGIN SOLUTION
    squared_distance = np.sum((np.asarray(s) - np.asarray(s_d)) ** 2)
    return float(np.exp(-squared_distance / (2.0 * sigma)))
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_gaussian_similarity", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.gaussian_similarity(gaussian_similarity)

# %% [markdown]
# How far does a demonstrated state reach? The "sphere of influence" grows with $\sigma$; at distance
# $\sqrt{\sigma}$ the similarity has fallen to $e^{-1/2} \approx 0.61$.

# %%
distances = np.linspace(0.0, 1.0, 101)
fig, ax = plt.subplots(figsize=(6, 3.2))
for sigma in (0.05, 0.2, 0.5):
    similarity = [gaussian_similarity(np.array([d]), np.array([0.0]), sigma) for d in distances]
    ax.plot(distances, similarity, label=f"σ = {sigma}")
ax.set(xlabel="distance ‖s − sᵈ‖", ylabel="similarity g", title="Gaussian similarity, Σ = σI")
ax.legend()
plt.show()


# %% [markdown]
# ## 2 · The potential of a state-action pair
#
# A demonstration is a list of state-action pairs $(s^d, a^d)$. Two pairs that differ in the action have similarity
# zero; otherwise their similarity is $g$. The potential of $(s, a)$ is the similarity of the closest demonstrated
# pair *with the same action*:
#
# $$\Phi^D(s, a) = \max_{(s^d,\, a)} g(s, s^d, \Sigma).$$
#
# "In other words, the potential function is piecewise Gaussian, a landscape with mountain ranges along the
# demonstrated trajectories, and flat plains where no demonstrations were provided." When the action $a$ was never
# demonstrated, there is nothing to take the maximum over, and $\Phi^D(s, a) = 0$ (a flat plain).
#
# **Task 2.** Write `demo_potential(s, a, demo_states, demo_actions, sigma)` by brute force: `demo_states` is an
# array of shape `(n, d)` (one demonstrated state per row), `demo_actions` an integer array of shape `(n,)`, `s` a
# state of shape `(d,)`, `a` an integer action. Use your `gaussian_similarity`. (Section 6 of the paper notes that a
# k-d tree finds the closest sample faster; the library does that, but the brute force is the definition.)

# %% nbgrader={"grade": false, "grade_id": "demo_potential", "locked": false, "schema_version": 3, "solution": true, "task": false}
def demo_potential(s, a, demo_states, demo_actions, sigma):
    ### BEGIN SOLUTION
    potential = 0.0
    for s_d, a_d in zip(demo_states, demo_actions):
        if a_d == a:
            potential = max(potential, gaussian_similarity(s, s_d, sigma))
    return potential
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_demo_potential", "locked": true, "points": 6, "schema_version": 3, "solution": false, "task": false}
check.demo_potential(demo_potential)
### BEGIN HIDDEN TESTS
check.demo_potential(demo_potential, seed=19)
### END HIDDEN TESTS

# %% [markdown]
# Here is the landscape for a made-up demonstration in a 2-D state space: a teacher moves right (action 1) along the
# bottom and up (action 0) along the right-hand side. Each action has its own mountain range; where an action was not
# demonstrated, its potential is a flat plain.

# %%
bottom = np.column_stack([np.linspace(0.1, 0.8, 8), np.full(8, 0.15)])
right = np.column_stack([np.full(8, 0.85), np.linspace(0.2, 0.9, 8)])
demo_states = np.vstack([bottom, right])
demo_actions = np.array([1] * 8 + [0] * 8)

grid = np.linspace(0.0, 1.0, 31)
fig, axes = plt.subplots(1, 2, figsize=(8, 3.6), sharey=True)
for action, ax in zip((0, 1), axes):
    landscape = [[demo_potential(np.array([x, y]), action, demo_states, demo_actions, 0.01) for x in grid]
                 for y in grid]
    image = ax.imshow(landscape, origin="lower", extent=(0, 1, 0, 1), vmin=0, vmax=1, cmap="viridis")
    chosen = demo_actions == action
    ax.plot(*demo_states[chosen].T, "w.", markersize=4)
    ax.set(title=f"Φᴰ(s, a = {action}), σ = 0.01", xlabel="s₁")
axes[0].set_ylabel("s₂")
fig.colorbar(image, ax=axes, shrink=0.8)
plt.show()


# %% [markdown]
# ## 3 · From potential to shaping reward
#
# Potential-based shaping adds $F$ to the environment's reward. Wiewiora et al. (2003) extend Ng et al.'s
# $F = \gamma\Phi(s') - \Phi(s)$ to state-action potentials, and the paper uses it with $\Phi^D$:
#
# $$F^D(s, a, s', a') = \gamma\,\Phi^D(s', a') - \Phi^D(s, a).$$
#
# One convention the paper leaves implicit: **the potential of a terminal state is 0.** Over an episode
# $s_0, a_0, \dots, s_T$ the discounted shaping rewards telescope,
#
# $$\sum_{t=0}^{T-1} \gamma^t F_t = \gamma^T \Phi(s_T, a_T) - \Phi(s_0, a_0),$$
#
# so with $\Phi(s_T, \cdot) = 0$ every episode from $s_0$ gets the same total shaping, $-\Phi(s_0, a_0)$, whatever
# the agent did, and the best policy stays the best. Without it, how an episode *ends* would earn or cost potential,
# and the optimal policy could change.
#
# **Task 3.** Write `shaping_reward(potential, next_potential, gamma, next_is_terminal)`: the potentials
# $\Phi(s, a)$ and $\Phi(s', a')$ are numbers, `gamma` is the discount factor, and `next_is_terminal` says whether
# $s'$ ends the episode.

# %% nbgrader={"grade": false, "grade_id": "shaping_reward", "locked": false, "schema_version": 3, "solution": true, "task": false}
def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    ### BEGIN SOLUTION
    if next_is_terminal:
        next_potential = 0.0
    return gamma * next_potential - potential
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_shaping_reward", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.shaping_reward(shaping_reward)

# %% [markdown]
# Check the telescoping sum on a random episode with Mario's $\gamma = 0.9$: the total discounted shaping reward is
# $-\Phi(s_0, a_0)$, however the episode went.

# %%
gamma = 0.9
potentials = rng.random(12)  # Φ(s_t, a_t) along an episode; the last state is terminal
rewards = [shaping_reward(potentials[t], potentials[t + 1], gamma, next_is_terminal=(t + 1 == len(potentials) - 1))
           for t in range(len(potentials) - 1)]
total = sum(gamma**t * f for t, f in enumerate(rewards))
print(f"Σ γᵗ F_t = {total:.6f}   −Φ(s₀, a₀) = {-potentials[0]:.6f}")

# %% [markdown]
# ## Summary
#
# * $g(s, s^d) = \exp(-\lVert s - s^d\rVert^2 / 2\sigma)$ on normalised states, with $\Sigma = \sigma I$: $\sigma$ is
#   a variance.
# * $\Phi^D(s, a)$ is the largest similarity to a demonstrated state *with the same action*, and 0 for an action that
#   was never demonstrated.
# * $F = \gamma\Phi(s', a') - \Phi(s, a)$, with the potential of a terminal state taken as 0.
#
# The library has all three, fast: `rlfd_teach.priors.DemoPotential` (with a k-d tree per action) and
# `rlfd_teach.priors.shaping_reward`. The next stages plug them into Q(λ)-learning, to initialise $Q_0 = \Phi^D$ and to
# shape.
#
# **Concept question.** Which demonstrated samples decide $\Phi^D(s, a)$, and what does a larger σ change about
# them?
#
# <details><summary>Answer</summary>
#
# Only the samples demonstrated *with action a*, and of those only the closest one to $s$ (the max). A larger σ
# widens every Gaussian (σ is a variance: the similarity falls to $e^{-1/2}$ at distance $\sqrt\sigma$), so each
# sample's mountain range is broader: the advice reaches states further from the demonstration, and nearby samples
# with different actions overlap more, so it is less sharp.
#
# </details>
#
# Next: [exercises/05_rlfd_shaping](05_rlfd_shaping.ipynb), where $\Phi^D$ enters Q(λ).
