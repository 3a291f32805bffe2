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
# *Generated from `tools/notebooks/solutions/10_capstone_rlfd.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 10_capstone_rlfd`; edits made only in this notebook are lost.*

# %% [markdown]
# # 10 · Capstone: build RLfD yourself
#
# Brys et al. (2015) give a Q(λ) learner a prior $b(s, a)$ built from a demonstration, $\Phi^D$, and use it in two
# ways (section 3): as initial values, $Q_0 = b$, and as a shaping reward $F = \gamma b(s', a') - b(s, a)$; lecture
# [05](../notebooks/05_rlfd_shaping_on_cartpole.ipynb) added the third switch, look-ahead advice (act on $Q + b$).
# Until now you wrote each piece on its own. Here you assemble the method in a learner of *your own* on the course's
# gridworld, plug in *your* $\Phi^D$, and run a small ablation that shows the course's main finding.
#
# **Objectives.** After this exercise you can
#
# 1. add a prior with the switches initialise / shape / look-ahead to your own Watkins's Q(λ);
# 2. build the table $\Phi^D(s, a)$ of a demonstration over every state, with $\Phi^D(\text{terminal}) = 0$;
# 3. explain from an ablation why an agent shaped with a state-action potential must act on $Q + \Phi$, and why
#    the gain of $\Phi^D$ over RL depends on whether RL's own start is optimistic.
#
# | what you write | time | difficulty |
# |---|---|---|
# | `prior_q_lambda_step` and `prior_q_lambda_episode`: Q(λ) with a prior | about 40 minutes | hard |
# | `demo_potential_table`: $\Phi^D$ over the grid | about 20 minutes | medium |
# | the ablation and the concept question (not graded) | about 20 minutes | medium |
#
# **Prerequisites:** exercise [02](02_tile_coding_and_q_lambda.ipynb) (your `q_lambda_episode`), exercise
# [04](04_demo_potential.ipynb) (your `demo_potential`), lecture [03](../notebooks/03_reward_shaping.ipynb)
# section 5 (Wiewiora's state-action potentials), lecture [05](../notebooks/05_rlfd_shaping_on_cartpole.ipynb)
# sections 2, 5 and 6 (Q-value reuse, look-ahead advice, the optimistic baseline).
# Terms are explained in the course's [glossary](../docs/glossary.md).
#
# **Study time:** about 80 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. A check calls your function on seeded inputs and edge cases and compares it with the library's own
# implementation: it says ✓, or shows the first input where your answer differs, both values, and a hint.

# %%
import numpy as np
from scipy import stats

from rlfd_teach import checks as check
from rlfd_teach.domains.gridworld import greedy_path, make_gridworld, render_layout, value_iteration

# %% [markdown]
# ## 1 · Your Q(λ), with a prior
#
# Start from your `q_lambda_episode` of exercise 02: Watkins's Q(λ) with replacing traces, one step at a time.
# The prior $b(s, a)$ enters through three switches (the library's `rlfd_teach.methods.prior_use`):
#
# * **initialise**: $Q_0 = b$. This happens once, before learning (section 4 below does it), so the step does not
#   see it.
# * **shape**: add $F = \gamma b(s', a') - b(s, a)$ to the reward, where $a'$ is the action taken next, and
#   $b(\text{terminal}, \cdot) = 0$: on the last step of an episode $F = -b(s, a)$.
# * **look_ahead**: act on $v = Q + b$ instead of $v = Q$. In Watkins's Q(λ) "acting" means two things: whether
#   $a'$ is greedy (which decides the cut), and the action $a^*$ the target bootstraps from.
#
# One step, with $v$ the acting values, decided on $Q$ *before* this step's update:
#
# $$\begin{aligned}
# &a^* \leftarrow a' \text{ if } v(s', a') = \max_c v(s', c), \text{ else } \arg\max_c v(s', c) \\
# &\delta \leftarrow r + F + \gamma\, Q(s', a^*) - Q(s, a) \quad (\delta \leftarrow r + F - Q(s, a) \text{ if } s' \text{ is terminal}) \\
# &e(s, a) \leftarrow 1; \quad Q \leftarrow Q + \alpha\,\delta\, e \\
# &e \leftarrow \gamma\lambda\, e \;\text{ if } a' \text{ is greedy on } v, \text{ else } e \leftarrow 0 \;\text{ (and } e \leftarrow 0 \text{ at the end)}
# \end{aligned}$$
#
# **Task 1** *(about 40 minutes, hard).* Write `prior_q_lambda_step(q, traces, prior, s, a, r, s_next, a_next,
# terminal, alpha, gamma, lam, shape, look_ahead)`, which updates the arrays `q` and `traces` (both of shape
# `(n_states, n_actions)`) in place and returns nothing (`a_next` is not used when `terminal`); then
# `prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead)`, which replays
# one recorded episode as in exercise 02 (`states` $= s_0, \dots, s_T$ with $s_T$ terminal, `actions`
# $= a_0, \dots, a_{T-1}$, `rewards` $= r_1, \dots, r_T$), starting with $e = 0$, and returns $Q$ after it. You may
# update `q` in place, but **do not change `prior`**: the caller's table may hold a non-zero row for the terminal
# state, which your step must treat as 0 without writing into it. The check grades the episode function; section 4
# runs your step online.

# %% nbgrader={"grade": false, "grade_id": "prior_q_lambda_episode", "locked": false, "schema_version": 3, "solution": true, "task": false}
def prior_q_lambda_step(q, traces, prior, s, a, r, s_next, a_next, terminal, alpha, gamma, lam, shape, look_ahead):
    ### BEGIN SOLUTION
    if terminal:  # Q(s', ·) = 0 and b(s', ·) = 0: nothing follows
        delta = r - (prior[s, a] if shape else 0.0) - q[s, a]
        keep_traces = False
    else:
        acting = q[s_next] + prior[s_next] if look_ahead else q[s_next]
        keep_traces = acting[a_next] == acting.max()  # a' greedy, on the values before the update
        best = a_next if keep_traces else int(np.argmax(acting))
        shaping = gamma * prior[s_next, a_next] - prior[s, a] if shape else 0.0
        delta = r + shaping + gamma * q[s_next, best] - q[s, a]
    traces[s, a] = 1.0
    q += alpha * delta * traces
    if keep_traces:
        traces *= gamma * lam
    else:
        traces[:] = 0.0
    ### END SOLUTION


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    ### BEGIN SOLUTION
    q = np.array(q, dtype=float)
    traces = np.zeros_like(q)
    n_steps = len(actions)
    for t in range(n_steps):
        terminal = t == n_steps - 1
        a_next = -1 if terminal else actions[t + 1]
        prior_q_lambda_step(q, traces, prior, states[t], actions[t], rewards[t], states[t + 1], a_next, terminal,
                            alpha, gamma, lam, shape, look_ahead)
    return q
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_prior_q_lambda_episode", "locked": true, "points": 12, "schema_version": 3, "solution": false, "task": false}
check.prior_q_lambda_episode(prior_q_lambda_episode)
### BEGIN HIDDEN TESTS
check.prior_q_lambda_episode(prior_q_lambda_episode, seed=1001)
### END HIDDEN TESTS

# %% [markdown]
# ## 2 · The room, its costs, and the demonstration
#
# The course's two-room gridworld, with a cost per step instead of a reward at the goal: every move costs
# $r = -1$ and reaching `G` ends the episode with $r = 0$. As in Cart Pole, no return is positive, so
# **$Q_0 = 0$ is optimistic**: an untried action looks better than any tried one. The opposite start,
# $Q_0 = -1/(1 - \gamma)$, the return of never arriving, is **pessimistic**. Value iteration gives the ground
# truth, and its greedy path from `S` is the demonstration.

# %%
world = make_gridworld("room", rewards={".": -1.0, "S": -1.0, "G": 0.0})
mdp = world.mdp
assert np.all(mdp.transition.max(axis=2) == 1.0)  # no slip: every move is deterministic
solution = value_iteration(world)
path = greedy_path(world, solution.q)
demo_states, demo_actions = path[:-1], np.argmax(solution.q[path[:-1]], axis=1)
shortest = len(demo_actions)
pessimistic = -1.0 / (1.0 - mdp.gamma)
assert solution.q.max() <= 0.0 and solution.q.min() > pessimistic  # Q₀ = 0 is optimistic, −1/(1−γ) pessimistic
print(render_layout(world, path))
print(f"γ = {mdp.gamma}, the shortest path is {shortest} moves, V*(S) = {solution.v[path[0]]:.2f}, "
      f"the pessimistic start is Q₀ = {pessimistic:.0f}")

# %% [markdown]
# The shortest path takes {{ shortest }} moves and $V^*(S) \approx {{ solution.v[path[0]]:.2f }}$, between the
# pessimistic $Q_0 = {{ pessimistic:.0f }}$ and the optimistic $Q_0 = 0$.
#
# ## 3 · Your $\Phi^D$ over the grid
#
# A state of the room is its cell (row, column), normalised to $[0, 1]$ by dividing by the largest row and column.
# Your $\Phi^D$ of exercise 04, for every state and action at once:
#
# $$\Phi^D(s, a) = \max_{(s^d, a^d):\, a^d = a} \exp\!\left(-\frac{\lVert s - s^d\rVert^2}{2\sigma}\right),$$
#
# 0 for an action never demonstrated, and $\Phi^D(\text{terminal}, \cdot) = 0$.
#
# **Task 2** *(about 20 minutes, medium).* Write `demo_potential_table(cells, demo_cells, demo_actions, sigma,
# n_actions, terminal)`: `cells` is an array of shape `(n_states, n_dims)` (the normalised states), `demo_cells`
# of shape `(n_samples, n_dims)` and `demo_actions` of shape `(n_samples,)` the demonstration, `terminal` a boolean
# array of shape `(n_states,)`. Return the table of shape `(n_states, n_actions)`; do not change the inputs.

# %% nbgrader={"grade": false, "grade_id": "demo_potential_table", "locked": false, "schema_version": 3, "solution": true, "task": false}
def demo_potential_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    ### BEGIN SOLUTION
    cells, demo_cells, demo_actions = np.asarray(cells), np.asarray(demo_cells), np.asarray(demo_actions)
    squared = ((cells[:, np.newaxis, :] - demo_cells[np.newaxis, :, :]) ** 2).sum(axis=2)
    similarity = np.exp(-squared / (2.0 * sigma))
    table = np.zeros((len(cells), n_actions))
    for action in range(n_actions):
        mine = demo_actions == action
        if mine.any():
            table[:, action] = similarity[:, mine].max(axis=1)
    table[np.asarray(terminal, dtype=bool)] = 0.0
    return table
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_demo_potential_table", "locked": true, "points": 8, "schema_version": 3, "solution": false, "task": false}
check.demo_potential_table(demo_potential_table)
### BEGIN HIDDEN TESTS
check.demo_potential_table(demo_potential_table, seed=1002)
### END HIDDEN TESTS

# %% [markdown]
# Your table for the demonstration of section 2. On the demonstrated pairs it is 1, the largest value; the
# prior points along the shortest path:

# %%
sigma = 0.05
scale = world.cells.max(axis=0).astype(float)
phi = demo_potential_table(world.cells / scale, world.cells[demo_states] / scale, demo_actions, sigma,
                           world.n_actions, mdp.terminal)
advised = np.argmax(phi, axis=1)
on_path = np.mean(advised[demo_states] == demo_actions)
assert np.allclose(phi[demo_states, demo_actions], 1.0) and on_path == 1.0, (
    f"expected Φᴰ = 1 on every demonstrated pair and the demonstrated action largest in every demonstrated state; "
    f"your table gives {phi[demo_states, demo_actions].min():.3f} at least and the demonstrated action largest in "
    f"{on_path:.0%} of them. Check that demo_potential_table passes its check and takes the states scaled as here")
print(f"σ = {sigma}: Φᴰ is 1 on the {shortest} demonstrated pairs, and its largest action is the demonstrated one "
      f"in {on_path:.0%} of the demonstrated states")

# %% [markdown]
# ## 4 · The ablation
#
# The learner below is yours: ε-greedy on the acting values (random tie-breaking), your `prior_q_lambda_step` after
# every move, and the switch **initialise** as $Q_0 = b$. It returns the number of steps of each episode (fewer is
# better).

# %%
def epsilon_greedy(values, epsilon, rng):
    """A random action with probability ε, else a greedy one, ties broken at random."""
    if rng.random() < epsilon:
        return int(rng.integers(len(values)))
    return int(rng.choice(np.flatnonzero(values == values.max())))


def learn(prior, *, q_start=0.0, initialise=False, shape=False, look_ahead=False, seed=0, n_episodes=50,
          alpha=0.25, epsilon=0.1, lam=0.9, max_steps=200):
    """Your Q(λ) with the prior b on the room; returns the number of steps of each episode."""
    rng = np.random.default_rng(seed)
    q = prior.copy() if initialise else np.full(prior.shape, q_start)
    q[mdp.terminal] = 0.0
    traces = np.zeros_like(q)
    steps = np.zeros(n_episodes, dtype=int)
    start = int(np.flatnonzero(mdp.start)[0])
    for episode in range(n_episodes):
        traces[:] = 0.0
        s = start
        a = epsilon_greedy(q[s] + prior[s] if look_ahead else q[s], epsilon, rng)
        for t in range(max_steps):
            s_next = int(np.argmax(mdp.transition[s, a]))
            r, terminal = mdp.reward[s, a, s_next], bool(mdp.terminal[s_next])
            a_next = -1 if terminal else epsilon_greedy(q[s_next] + prior[s_next] if look_ahead else q[s_next],
                                                        epsilon, rng)
            prior_q_lambda_step(q, traces, prior, s, a, r, s_next, a_next, terminal, alpha, mdp.gamma, lam, shape,
                                look_ahead)
            steps[episode] = t + 1
            if terminal:
                break
            s, a = s_next, a_next
    return steps


n_trials, n_episodes, max_steps = 10, 50, 200
none = np.zeros_like(phi)
configurations = {
    "RL, Q₀ = 0 (optimistic)": dict(prior=none),
    "shape, act on Q, Q₀ = 0": dict(prior=phi, shape=True),
    "shape, act on Q + Φ, Q₀ = 0": dict(prior=phi, shape=True, look_ahead=True),
    "RL, Q₀ pessimistic": dict(prior=none, q_start=pessimistic),
    "shape, act on Q, Q₀ pessimistic": dict(prior=phi, shape=True, q_start=pessimistic),
    "shape, act on Q + Φ, Q₀ pessimistic": dict(prior=phi, shape=True, look_ahead=True, q_start=pessimistic),
    "initialise Q₀ = Φᴰ": dict(prior=phi, initialise=True),
}

# %% [markdown]
# Each configuration learns for {{ n_episodes }} episodes in {{ n_trials }} trials (seeds), each episode cut at
# {{ max_steps }} steps; the optimum is {{ shortest }} steps. Six configurations cross the start ($Q_0 = 0$ or
# pessimistic) with the use of $\Phi^D$ (none, shaping while acting on $Q$, shaping while acting on $Q + \Phi^D$),
# and a seventh is the paper's initialisation $Q_0 = \Phi^D$.
#
# **Predict, then run.** From the pessimistic start, an agent shaped with $\Phi^D$ that acts on $Q$ alone: does it
# learn faster than RL, as fast, or much slower?

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
runs = {name: np.array([learn(**options, seed=seed, n_episodes=n_episodes, max_steps=max_steps)
                        for seed in range(n_trials)]) for name, options in configurations.items()}
mean_steps = {name: steps.mean(axis=1) for name, steps in runs.items()}  # one number per trial
print(f"mean steps per episode over {n_episodes} episodes, {n_trials} trials (mean and 95% t interval):")
for name, per_trial in mean_steps.items():
    half = stats.t.ppf(0.975, n_trials - 1) * stats.sem(per_trial)  # 0 when every trial hit the cap
    print(f"  {name:37s} {per_trial.mean():6.1f}   [{per_trial.mean() - half:6.1f}, {per_trial.mean() + half:6.1f}]")

# %% [markdown]
# ## 5 · What the ablation shows
#
# Two effects, each as a difference of mean steps per episode with its 95% Welch interval over the trials:

# %%
def effect(worse, better):
    """Mean steps of ``worse`` minus those of ``better``, and its 95% Welch interval over the trials."""
    x, y = mean_steps[worse], mean_steps[better]
    shares = x.var(ddof=1) / x.size, y.var(ddof=1) / y.size  # one may be 0 (every trial hit the cap)
    df = sum(shares) ** 2 / sum(share**2 / (n - 1) for share, n in zip(shares, (x.size, y.size)))
    half = stats.t.ppf(0.975, df) * np.sqrt(sum(shares))
    difference = x.mean() - y.mean()
    return difference, difference - half, difference + half


look_ahead_gain = {start: effect(f"shape, act on Q, Q₀ {start}", f"shape, act on Q + Φ, Q₀ {start}")
                   for start in ("= 0", "pessimistic")}
prior_gain = {start: effect(f"RL, Q₀ {label}", f"shape, act on Q + Φ, Q₀ {start}")
              for start, label in (("= 0", "= 0 (optimistic)"), ("pessimistic", "pessimistic"))}
for start in ("= 0", "pessimistic"):
    print(f"Q₀ {start:12s} acting on Q + Φ saves {look_ahead_gain[start][0]:5.1f} steps [{look_ahead_gain[start][1]:5.1f}, "
          f"{look_ahead_gain[start][2]:5.1f}] over acting on Q;  Φᴰ saves {prior_gain[start][0]:5.1f} steps "
          f"[{prior_gain[start][1]:5.1f}, {prior_gain[start][2]:5.1f}] over RL")
stuck = np.mean(runs["shape, act on Q, Q₀ pessimistic"][:, -1] == max_steps)


def expect(holds, expected, got):
    """Stop, saying what the text below claims, what your run gave and what to check, when a claim fails."""
    if not holds:
        raise AssertionError(
            f"Expected {expected}, but your run gave {got}. Check that your prior_q_lambda_step passes "
            "check.prior_q_lambda_episode (run its check cell again), that with look_ahead=True it cuts the traces "
            "and takes a* on Q + b, that with shape=True its b(terminal) is 0, and that section 3's table Φᴰ is yours "
            "for this room (σ and the scaled cells as given).")


def interval(gain):
    """A saving and its interval, as the text below writes them."""
    return f"{gain[0]:.1f} steps [{gain[1]:.1f}, {gain[2]:.1f}]"


# the claims of the text below
expect(all(gain[1] > 0 for gain in look_ahead_gain.values()),
       "acting on Q + Φ to save steps over acting on Q from either start (each interval above 0)",
       " and ".join(f"{interval(gain)} from Q₀ {start}" for start, gain in look_ahead_gain.items()))
expect(prior_gain["pessimistic"][1] > 0, "Φᴰ to save steps over RL from the pessimistic start (interval above 0)",
       interval(prior_gain["pessimistic"]))
expect(prior_gain["= 0"][1] < 0, "Φᴰ to save no steps that the trials can tell over RL from Q₀ = 0 (the "
       "interval's lower end below 0)", interval(prior_gain["= 0"]))
expect(prior_gain["pessimistic"][1] > prior_gain["= 0"][2], "Φᴰ to save more from the pessimistic start than from "
       "Q₀ = 0 (the two intervals apart)", f"{interval(prior_gain['pessimistic'])} and {interval(prior_gain['= 0'])}")
expect(stuck == 1.0, "every trial shaped while acting on Q alone, from the pessimistic start, to hit the cap of "
       f"{max_steps} steps in its last episode", f"{stuck:.0%} of them")
expect(mean_steps["RL, Q₀ pessimistic"].mean() < mean_steps["RL, Q₀ = 0 (optimistic)"].mean(),
       "RL from the pessimistic start to take fewer steps per episode than RL from Q₀ = 0",
       f"{mean_steps['RL, Q₀ pessimistic'].mean():.1f} against {mean_steps['RL, Q₀ = 0 (optimistic)'].mean():.1f}")
print(f"shaped, acting on Q, from the pessimistic start: {stuck:.0%} of the trials still hit the cap in the last episode")

# %% [markdown]
# * **Act on $Q + \Phi$.** Shaping with a state-action potential drives $Q$ towards $Q^* - \Phi$; an agent that acts
#   on $Q$ alone is pushed away from the advised actions. From either start, acting on $Q + \Phi^D$ saves steps (from
#   $Q_0 = 0$: {{ look_ahead_gain["= 0"][0]:.1f }}, interval {{ look_ahead_gain["= 0"][1]:.1f }} to
#   {{ look_ahead_gain["= 0"][2]:.1f }}). From the pessimistic start the agent that acts on $Q$ alone does not learn
#   the task at all: {{ stuck:.0% }} of its trials still hit the cap of {{ max_steps }} steps in the last episode.
# * **What $\Phi^D$ is worth depends on the start.** From $Q_0 = 0$ every untried action looks best, so the agent
#   explores the room systematically whatever the prior says, and $\Phi^D$ saves no steps that {{ n_trials }} trials
#   can tell from none{{ "; in this run it even costs a few" if prior_gain["= 0"][2] < 0 else "" }}: the difference is {{ prior_gain["= 0"][0]:.1f }} steps per episode (interval
#   {{ prior_gain["= 0"][1]:.1f }} to {{ prior_gain["= 0"][2]:.1f }}). From the pessimistic start the
#   agent repeats what it has tried, and $\Phi^D$ tells it where to go: it saves
#   {{ prior_gain["pessimistic"][0]:.1f }} steps (interval {{ prior_gain["pessimistic"][1]:.1f }} to
#   {{ prior_gain["pessimistic"][2]:.1f }}), clearly more than from $Q_0 = 0$ (the two intervals are apart).
#   Optimism is thorough, not fast: in this small deterministic room RL from the pessimistic start takes fewer steps
#   per episode than RL from $Q_0 = 0$
#   ({{ mean_steps["RL, Q₀ pessimistic"].mean():.1f }} against {{ mean_steps["RL, Q₀ = 0 (optimistic)"].mean():.1f }}).
#   A benefit of $\Phi^D$ is always a benefit over a particular baseline, which is why lecture
#   [10](../notebooks/10_beyond_the_paper.ipynb) asks whether our optimistic Cart Pole baseline is stronger than the
#   paper's.
#
# **Concept question.** Wiewiora (2003) proved that shaping with a *state* potential $\Phi(s)$ and initialising
# $Q_0 = \Phi$ are equivalent. Why can you not simply replace the look-ahead switch by initialising with $\Phi^D$?
#
# <details><summary>Answer</summary>
#
# The equivalence holds for a state potential, where $F$ shifts every action of a state by the same amount and the
# greedy action does not change. $\Phi^D(s, a)$ differs between actions: shaping with it makes the learned values
# tend to $Q^* - \Phi^D$, whose greedy action can differ from that of $Q^*$, and only acting on $Q + \Phi^D$ undoes
# the shift. Initialising with $\Phi^D$ shifts $Q_0$ by $+\Phi^D$ and learning then washes it out; it biases early
# exploration, not the limit.
#
# </details>
#
# ## Summary
#
# * A prior enters Q(λ) in three places: $Q_0 = b$; $F = \gamma b(s', a') - b(s, a)$ with $b(\text{terminal}) = 0$;
#   and, with look-ahead, the acting values $Q + b$ that decide both the cut and $a^*$.
# * $\Phi^D$ over a grid is a table built from the demonstration, with its terminal rows 0.
# * Acting on $Q + \Phi$ is what makes shaping with a state-action potential safe; the benefit of $\Phi^D$ over RL is
#   measured against a baseline whose start may already be optimistic.
#
# The library's versions are `rlfd_teach.learners.tabular.run_q_lambda(..., prior=..., initialise=..., shape=...,
# look_ahead=...)` and `rlfd_teach.priors.DemoPotential`. **Next:** lecture
# [10](../notebooks/10_beyond_the_paper.ipynb) goes beyond the paper: record your own demonstration and see where
# the method could go; the course's [glossary](../docs/glossary.md) collects its terms.
