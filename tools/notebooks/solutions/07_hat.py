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
# *Generated from `tools/notebooks/solutions/07_hat.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 07_hat`; edits made only in this notebook are lost.*

# %% [markdown]
# # 07 · Exercise: the HAT prior, and Figure 1's confidence intervals
#
# Value-based HAT (Taylor et al. 2011; the paper's section 4 and 5.1) summarises a demonstration with a C4.5
# decision tree and initialises Q-learning with a bonus for the tree's action. Lecture notebook
# [07](../notebooks/07_hat.ipynb) ran it on Cart Pole and completed the paper's Figure 1, whose "error bars indicate
# the 95% confidence interval" over 100 trials (section 5). You write:
#
# 1. `hat_prior`: HAT's prior $b(s, a)$ from a C4.5 tree fitted to a demonstration;
# 2. `t_confidence_interval`: the 95% confidence interval of a mean over trials, as in every figure of the course.
#
# **Objectives.** After this exercise you can
#
# 1. build HAT's prior $b(s, a)$ from a C4.5 tree, with one column per action;
# 2. tell the tree's global reading of a demonstration from $\Phi^D$'s local one;
# 3. compute a 95% Student-t confidence interval over trials, and say why not the normal's.
#
# | what you write | time | difficulty |
# |---|---|---|
# | `hat_prior` | about 20 minutes | medium |
# | `t_confidence_interval` | about 15 minutes | easy |
# | the two comparisons (not graded) and the concept question | about 5 minutes | easy |
#
# **Prerequisites:** lecture [07](../notebooks/07_hat.ipynb) sections 2 and 4 (the prior $b(s, a)$ and what $B$ and
# $C$ mean; Figure 1 complete), exercise [06](06_c45_decision_trees.ipynb) (the C4.5 tree), lecture
# [01](../notebooks/01_mdps_and_q_learning.ipynb) section 4 (learning curves with 95% confidence intervals).
# Terms ([HAT](../docs/glossary.md), [B and C](../docs/glossary.md),
# [local and global use of demonstrations](../docs/glossary.md)) are explained in the course's
# [glossary](../docs/glossary.md).
#
# **Study time:** about 40 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it.

# %%
import numpy as np

from rlfd_teach import PAPER_SIGMA, DemoPotential, hand_coded_cartpole, record, t_interval
from rlfd_teach import checks as check
from rlfd_teach.c45 import C45Classifier
from rlfd_teach import PAPER_RANDOM_MOVE_PROB
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.reproduce import shipped

# %% [markdown]
# ## 1 · The HAT prior
#
# HAT "derives a policy from the demonstrated samples using a simple classifier [...]. This policy is then
# 'transferred' to the learning process [...] by initializing Q-values" (section 4). The classifier is C4.5
# (`rlfd_teach.c45.C45Classifier`, a scikit-learn estimator: `fit(X, y)`, `predict(X)`), fitted to the demonstrated
# states and actions; call its policy $\pi_{\text{tree}}$. The paper sets "B = 1, meaning that the Q-values of the
# actions suggested by the LfD policy are initialized to 1 (and the others to 0)". The library names the others'
# value $C$ (notebook 07 explains how this reading relates to HAT's own $C$), so the prior is
#
# $$b(s, a) = B\,[a = \pi_{\text{tree}}(s)] + C\,[a \neq \pi_{\text{tree}}(s)],$$
#
# with $[\cdot]$ 1 when the condition holds and 0 otherwise. A demonstration need not show every action; the table
# still has one column per action.
#
# **Task 1** *(about 20 minutes, medium).* Write `hat_prior(demo_states, demo_actions, states, B, C, n_actions)`: fit a `C45Classifier()` (default
# parameters) to `demo_states` (shape `(n, d)`, already normalised) and `demo_actions` (integers), and return the
# array $b(s, a)$ of shape `(len(states), n_actions)` for the rows of `states`.

# %% nbgrader={"grade": false, "grade_id": "hat_prior", "locked": false, "schema_version": 3, "solution": true, "task": false}
def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    ### BEGIN SOLUTION
    tree = C45Classifier().fit(demo_states, demo_actions)
    suggested = tree.predict(states)  # π_tree(s), one action per state
    return np.where(np.arange(n_actions) == suggested[:, np.newaxis], float(B), float(C))
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_hat_prior", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.hat_prior(hat_prior)
### BEGIN HIDDEN TESTS
check.hat_prior(hat_prior, seed=707)
### END HIDDEN TESTS

# %% [markdown]
# The tree summarises a demonstration *globally*; the demonstration potential $\Phi^D$ of section 3 uses each
# sample *locally* (its preferred action is the nearest sample's). A demonstration by a hand-coded controller with
# 5% random moves, and the states of the same controller's new episodes (the cell records both and says how many):
# how often does each reading choose the controller's action, and how often do the two readings disagree?

# %%
demo = record(CARTPOLE, hand_coded_cartpole, n_steps=256, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=0)
new = record(CARTPOLE, hand_coded_cartpole, n_steps=2000, random_move_prob=0.0, seed=1)
demo_states, new_states = CARTPOLE.normalise(demo.states), CARTPOLE.normalise(new.states)
print(f"a {len(demo.states)}-step demonstration and {len(new.states)} new states")

global_choice = hat_prior(demo_states, demo.actions, new_states, 1.0, 0.0, 2).argmax(axis=1)
local_choice = DemoPotential(demo_states, demo.actions, PAPER_SIGMA["cartpole"], 2).values(new_states).argmax(axis=1)
print(f"the HAT prior's suggestion agrees with the controller in {np.mean(global_choice == new.actions):.0%} "
      "of the new states")
print(f"Φᴰ's preferred action agrees with it in {np.mean(local_choice == new.actions):.0%}")
print(f"the two readings disagree in {np.mean(global_choice != local_choice):.0%} of the states")


# %% [markdown]
# ## 2 · A 95% confidence interval over trials
#
# Every curve and every number of the paper's figures is a mean over 100 independent trials with a 95% confidence
# interval (section 5). With $n$ trials whose results $x_1, \dots, x_n$ have mean $\bar x$ and *sample* standard
# deviation $s = \sqrt{\sum_i (x_i - \bar x)^2 / (n - 1)}$, the interval is Student's
#
# $$\bar x \pm t_{(1 + c)/2,\; n - 1}\, \frac{s}{\sqrt n},$$
#
# where $t_{q, n-1}$ is the $q$-quantile of the $t$ distribution with $n - 1$ degrees of freedom
# (`scipy.stats.t.ppf(q, n - 1)`) and $c$ the confidence level, $c = 0.95$ here. The $t$ quantile, not the normal's
# $z_{0.975} = 1.96$, because $s$ is itself estimated from the same few trials: with $n = 5$ trials
# $t_{0.975, 4} = 2.78$.
#
# **Task 2** *(about 15 minutes, easy).* Write `t_confidence_interval(samples, confidence)`: `samples` is a 1-D array of per-trial results (at
# least two), `confidence` a level such as `confidence=0.95`. Return the tuple `(mean, low, high)`.

# %% nbgrader={"grade": false, "grade_id": "t_confidence_interval", "locked": false, "schema_version": 3, "solution": true, "task": false}
def t_confidence_interval(samples, confidence):
    ### BEGIN SOLUTION
    from scipy import stats

    samples = np.asarray(samples, dtype=float)
    n = len(samples)
    mean = samples.mean()
    half_width = stats.t.ppf(0.5 + confidence / 2, n - 1) * samples.std(ddof=1) / np.sqrt(n)
    return mean, mean - half_width, mean + half_width
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_t_confidence_interval", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.t_confidence_interval(t_confidence_interval)

# %% [markdown]
# Figure 1's numbers at the paper's scale, from the results shipped with the package (`rlfd-teach reproduce
# cartpole-fig1`): each trial's average over its 1000 learning episodes, one number per trial, and your interval
# over the 100 trials. How much wider would the interval be with only the first 10 trials, and how much too
# narrow would the normal's $z_{0.975}$ make it there?

# %%
figure1 = shipped.load("cartpole-fig1")
n_trials = figure1["meta"]["scale"]["n_trials"]
print(f"{'method':28s} {f'all {n_trials} trials':>22s} {'first 10 trials':>22s} {'10 trials with z = 1.96':>26s}")
for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"):
    averages = figure1[f"{label}/average"].astype(float)
    mean, low, high = t_confidence_interval(averages, 0.95)
    mean10, low10, high10 = t_confidence_interval(averages[:10], 0.95)
    half_z = 1.96 * averages[:10].std(ddof=1) / np.sqrt(10)
    print(f"{label:28s} {mean:6.1f} [{low:5.1f}, {high:5.1f}]   {mean10:6.1f} [{low10:5.1f}, {high10:5.1f}]   "
          f"{mean10:6.1f} [{mean10 - half_z:5.1f}, {mean10 + half_z:5.1f}]")
assert np.allclose(t_confidence_interval(figure1["RL/average"], 0.95), t_interval(figure1["RL/average"]))

# %% [markdown]
# ## Summary
#
# * HAT's prior is $B$ for the action a C4.5 tree, fitted to the whole demonstration, suggests, and $C$ for the
#   others; one column per action, whether or not the demonstration shows it.
# * The tree reads a demonstration globally, $\Phi^D$ locally, and the two readings need not agree: on the new
#   states above they disagree in {{ np.mean(global_choice != local_choice):.0% }} of them.
# * A 95% interval over $n$ trials is $\bar x \pm t_{0.975, n-1}\, s / \sqrt n$ with the sample standard deviation;
#   with few trials the normal's $z_{0.975}$ makes it too narrow.
#
# The library's versions: `rlfd_teach.priors.build_prior(rlfd_hat(B, C), demonstration, normalise)` and
# `rlfd_teach.experiments.t_interval`.
#
# **Concept question.** In a state far from every demonstrated state, what does each prior say: HAT's $b(s, a)$ and
# $\Phi^D(s, a)$?
#
# <details><summary>Answer</summary>
#
# $\Phi^D$ is close to 0 for every action there (a flat plain): it expresses no preference, and the learner's own
# start decides. The tree still names an action, by extending its thresholds to the whole state space, so HAT's
# prior gives $B$ to that action everywhere: a global bias, right or wrong, far from anything the teacher did.
# </details>
#
# **Next:** [exercises/08_how_much_demonstration](08_how_much_demonstration.ipynb), the statistics behind Figure 2's
# claims.
