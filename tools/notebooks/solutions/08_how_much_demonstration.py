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
# *Generated from `tools/notebooks/solutions/08_how_much_demonstration.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 08_how_much_demonstration`; edits made only in this notebook are lost.*

# %% [markdown]
# # 08 · Exercise: testing Figure 2's claims
#
# Figure 2 of the paper (section 5.1) plots, against the demonstration length, each learner's average performance
# over its learning episodes and its final performance, with 95% confidence intervals over 100 trials. The
# reproduction (lecture notebook [08](../notebooks/08_how_much_demonstration.ipynb)) turns the paper's sentences
# about it into tests with criteria fixed in advance. You write the three statistics those tests are made of:
#
# 1. `average_performance`: the speed of learning of Figure 2(a), a mean over trials with its 95% interval;
# 2. `smallest_sufficient_length`: the shortest demonstration that reaches a threshold (claims 3 and 5);
# 3. `welch_p_value`: the one-sided Welch t-test behind "better than" (claims 1, 2 and 6).
#
# **Objectives.** After this exercise you can
#
# 1. compute the speed of learning as a mean over trials with its 95% interval, and say why the trial is the unit;
# 2. turn "needs fewer demonstrated samples" into a smallest sufficient length with a threshold fixed in advance;
# 3. compute a one-sided Welch t-test and read its p-value.
#
# | what you write | time | difficulty |
# |---|---|---|
# | `average_performance` | about 15 minutes | easy |
# | `smallest_sufficient_length` | about 10 minutes | easy |
# | `welch_p_value` | about 15 minutes | medium |
# | the claims on the shipped results and the concept question | about 5 minutes | easy |
#
# **Prerequisites:** lecture [08](../notebooks/08_how_much_demonstration.ipynb) sections 2 and 3 (Figure 2 live and at
# the paper's scale, its claims), exercise [07](07_hat.ipynb) task 2 (the t interval), lecture
# [05](../notebooks/05_rlfd_shaping_on_cartpole.ipynb) (how a claim is tested).
# Terms ([claim, criterion](../docs/glossary.md), [sample efficiency, demonstration length](../docs/glossary.md))
# are explained in the course's [glossary](../docs/glossary.md).
#
# **Study time:** about 45 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. Then use your functions on the paper-scale results shipped with the package.

# %%
import numpy as np
from scipy import stats

from rlfd_teach import checks as check
from rlfd_teach.reproduce import NEAR_OPTIMAL_FRACTION, shipped, smallest_length, welch_greater

rng = np.random.default_rng(2015)
figure2 = shipped.load("cartpole-fig2")
lengths = [int(length) for length in figure2["lengths"]]
print("lengths:", lengths, "| scale:", figure2["meta"]["scale"])


# %% [markdown]
# ## 1 · The speed of learning, with its interval
#
# Figure 2(a) shows "average performance over 1000 learning episodes, an indication of the speed of learning". A
# trial is one learner, learning from its first episode to its last; its episodes are not independent of each
# other (each depends on everything the learner did before), but different trials are, since each has its own
# seed. So the unit of the statistics is the trial: average each trial over its episodes, then take the mean and
# the 95% Student-t interval of those $n$ numbers,
#
# $$\bar x \pm t_{0.975,\, n-1}\, \frac{s}{\sqrt n}, \qquad x_i = \frac{1}{E} \sum_{e=1}^{E} \text{steps}_{i, e}.$$
#
# **Task 1** *(about 15 minutes, easy).* Write `average_performance(curves, confidence)`: `curves` has shape `(n_trials, n_episodes)`, the steps
# balanced in each episode of each trial; return `(mean, low, high)` of the trials' averages at the given
# confidence level.

# %% nbgrader={"grade": false, "grade_id": "average_performance", "locked": false, "schema_version": 3, "solution": true, "task": false}
def average_performance(curves, confidence):
    ### BEGIN SOLUTION
    averages = np.asarray(curves, dtype=float).mean(axis=1)  # one number per trial
    n = len(averages)
    mean = averages.mean()
    half_width = stats.t.ppf(0.5 + confidence / 2, n - 1) * averages.std(ddof=1) / np.sqrt(n)
    return mean, mean - half_width, mean + half_width
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_average_performance", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.average_performance(average_performance)

# %% [markdown]
# Why the trial is the unit, in numbers: ten simulated learners, each learning at its own pace, for 300 episodes.
# Treating every episode of every learner as an independent sample would claim a far narrower interval than the ten
# learners can support, and an interval that narrow would make two methods look different on evidence that ten
# learners do not hold.

# %%
pace = rng.uniform(0.005, 0.05, (10, 1))  # each learner's own learning rate
curves = np.clip(500 * (1 - np.exp(-pace * np.arange(1, 301))) + rng.normal(0, 40, (10, 300)), 1, 500)
mean, low, high = average_performance(curves, 0.95)
print(f"over the 10 trials:              {mean:.1f} [{low:.1f}, {high:.1f}]")
flat_low, flat_high = stats.t.interval(0.95, curves.size - 1, loc=curves.mean(),
                                       scale=curves.std(ddof=1) / np.sqrt(curves.size))
print(f"episodes taken as {curves.size} samples:  {curves.mean():.1f} [{flat_low:.1f}, {flat_high:.1f}]   (too narrow)")


# %% [markdown]
# ## 2 · The smallest demonstration that is enough
#
# Claim 3 says that RLfD (shaping) "needs many fewer demonstrated samples to quickly learn good policies than RLfD
# (HAT)". To test it, the reproduction fixes what "learning quickly" means, an average performance of at least 90%
# of the best average any learner reaches at any length, and asks for the **smallest length** whose average reaches
# that threshold, for each method. Claim 5 does the same with final performance and "near-optimal", at least 95% of
# the 500-step cap. "Reaches" means $\ge$, and the smallest length counts even if a longer demonstration happens to
# fall below the threshold again.
#
# **Task 2** *(about 10 minutes, easy).* Write `smallest_sufficient_length(lengths, values, threshold)`: `lengths` is an increasing list of
# demonstration lengths, `values[k]` the value measured at `lengths[k]`; return the smallest length whose value is at
# least `threshold`. (The checks always give you a threshold that some length reaches; the library's version returns
# `None` when none does.)

# %% nbgrader={"grade": false, "grade_id": "smallest_sufficient_length", "locked": false, "schema_version": 3, "solution": true, "task": false}
def smallest_sufficient_length(lengths, values, threshold):
    ### BEGIN SOLUTION
    for length, value in zip(lengths, values):
        if value >= threshold:
            return int(length)
    return None
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_smallest_sufficient_length", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.smallest_sufficient_length(smallest_sufficient_length)

# %% [markdown]
# Claims 3 and 5 on the paper-scale Figure 2, with your function. The shipped results hold each trial's average
# and final performance, per length: arrays of shape `(n_lengths, n_trials)`.

# %%
learners = ("RLfD (shaping)", "RLfD (shaping, look-ahead)", "RLfD (HAT)", "LfD")
average = {label: figure2[f"{label}/average"].mean(axis=1) for label in learners}
final = {label: figure2[f"{label}/final"].mean(axis=1) for label in learners}

quick = 0.9 * max(average[label].max() for label in learners if label != "LfD")
near = NEAR_OPTIMAL_FRACTION * 500
print(f"learning quickly: average ≥ {quick:.1f} steps per episode;  near-optimal: final ≥ {near:.0f} steps")
def from_length(length):
    return "at no length" if length is None else f"from {length} steps on"

for label in learners:
    if label != "LfD":  # LfD does not learn: claim 3 compares the learners only
        learns_quickly = smallest_sufficient_length(lengths, average[label], quick)
        assert learns_quickly == smallest_length(lengths, average[label], quick)
        print(f"{label:28s} learns quickly {from_length(learns_quickly)}")
for label in learners:
    print(f"{label:28s} is near-optimal {from_length(smallest_sufficient_length(lengths, final[label], near))}")


# %% [markdown]
# ## 3 · "Better than": a one-sided Welch test
#
# Is method $a$ better than method $b$? The reproduction answers with a one-sided **Welch t-test** on the per-trial
# numbers at α = 0.05. Welch's test does not assume that the two methods' results have the same variance (they
# rarely do: a method whose every trial balances 500 steps has none), so its statistic and its degrees of freedom
# are
#
# $$t = \frac{\bar a - \bar b}{\sqrt{s_a^2/n_a + s_b^2/n_b}}, \qquad
#   \nu = \frac{\left(s_a^2/n_a + s_b^2/n_b\right)^2}
#              {\dfrac{(s_a^2/n_a)^2}{n_a - 1} + \dfrac{(s_b^2/n_b)^2}{n_b - 1}},$$
#
# with the sample variances $s^2$, and the one-sided p-value for $H_1$: mean($a$) > mean($b$) is
# $P(T_\nu \ge t)$, `scipy.stats.t.sf(t, ν)`.
#
# **Task 3** *(about 15 minutes, medium).* Write `welch_p_value(a, b)`: `a` and `b` are 1-D arrays of per-trial results (at least two each, not
# both constant); return the one-sided p-value.

# %% nbgrader={"grade": false, "grade_id": "welch_p_value", "locked": false, "schema_version": 3, "solution": true, "task": false}
def welch_p_value(a, b):
    ### BEGIN SOLUTION
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    error_a, error_b = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    t = (a.mean() - b.mean()) / np.sqrt(error_a + error_b)
    nu = (error_a + error_b) ** 2 / (error_a**2 / (len(a) - 1) + error_b**2 / (len(b) - 1))
    return float(stats.t.sf(t, nu))
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_welch_p_value", "locked": true, "points": 3, "schema_version": 3, "solution": false, "task": false}
check.welch_p_value(welch_p_value)
### BEGIN HIDDEN TESTS
check.welch_p_value(welch_p_value, seed=808)
### END HIDDEN TESTS

# %% [markdown]
# Claim 6: "for the longest demonstrations, RLfD (shaping) is outperformed by RLfD (HAT) and LfD". At 4096 steps,
# with your test on the trials' final performances, for the paper's RLfD (shaping) and for the look-ahead variant:

# %%
longest = len(lengths) - 1
for shaping in ("RLfD (shaping)", "RLfD (shaping, look-ahead)"):
    for other in ("RLfD (HAT)", "LfD"):
        a, b = figure2[f"{other}/final"][longest], figure2[f"{shaping}/final"][longest]
        if a.std() == 0 and b.std() == 0:  # every trial of both balanced the same: nothing to test
            print(f"{other:11s} vs {shaping:28s}: every trial of both scored {a[0]:.0f}; no difference")
            continue
        p = welch_p_value(a, b)
        print(f"{other:11s} > {shaping:28s} at {lengths[longest]} steps: means {a.mean():5.1f} vs {b.mean():5.1f}, "
              f"p = {p:.3g}: {'significant' if p < 0.05 else 'not significant'} at α = 0.05")
        assert np.isclose(p, welch_greater(a, b)["p"])

# %% [markdown]
# ## Summary
#
# * The speed of learning is a mean over *trials* of each trial's average over its episodes, with a t interval over
#   the trials; episodes of one learner are not independent samples.
# * "Needs fewer samples" becomes the smallest length whose value reaches a fixed threshold (≥), compared between
#   methods.
# * "Better than" becomes a one-sided Welch t-test at α = 0.05, which allows the two methods different variances.
# * The reproduction's claims go one step further: trials that share a demonstration are not independent either,
#   so they test the demonstrations' means, with a margin and Holm's correction (notebook 05, section 0).
#
# The library's versions: `rlfd_teach.experiments.Results.average_performance`,
# `rlfd_teach.reproduce.claims.smallest_length` and `rlfd_teach.reproduce.claims.welch_greater`.
#
# **Concept question.** Twenty trials of a method reuse the same five demonstrations, four trials each. How many
# independent samples does a claim about the method rest on, and why?
#
# <details><summary>Answer</summary>
#
# Five, one per demonstration: the four trials that learn from one demonstration share its luck (a good or a poor
# teacher run), so they are not independent of each other. Averaging them first and testing the five
# demonstrations' means is what the reproduction's claims do.
# </details>
#
# **Next:** [exercises/09_mario](09_mario.ipynb), the Mario learner's state and its initial Q-table.

