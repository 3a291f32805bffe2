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
# *Generated from `tools/notebooks/lectures/05_rlfd_shaping_on_cartpole.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 05_rlfd_shaping_on_cartpole`; edits made only in this notebook are lost.*

# %% [markdown]
# # 05 · RLfD through shaping on Cart Pole
#
# Notebooks 02 to 04 built the pieces: Watkins's Q(λ) with tile coding (the RL baseline), potential-based shaping
# and its fine print, and the demonstration potential $\Phi^D$. Section 5.1 of the paper puts them together: "For
# the shaping component, σ = 0.2, and we both initialize and shape with the potential function." Figure 1 then
# shows that, "given this demonstration [of 128 steps], RLfD (shaping) manages to learn much faster compared to
# basic RL that only learns from the sparse reward signal."
#
# This notebook:
#
# 0. explains, once for the rest of the course, **how a claim of the paper is tested**;
# 1. sets up Figure 1: ten 128-step demonstrations by the paper's kind of teacher;
# 2. puts $\Phi^D$ into Q(λ): initialising by **Q-value reuse**, the shaped TD error, $\Phi^D(\text{terminal}) = 0$;
# 3. runs RL against RLfD (shaping) live at a small scale;
# 4. reads the paper-scale results: the paper's recipe **falls behind plain Q(λ)**;
# 5. takes the recipe apart (initialise, shape, both; $a'$ taken or greedy; acting on $Q$ or on $Q + \Phi^D$) and
#    finds why: with state-action potentials, shaping keeps the optimal policy only for an agent that acts on
#    $Q + \Phi^D$, Wiewiora's **look-ahead advice**;
# 6. lets you record a demonstration yourself and learn from it.
#
# The exercise of this stage, [exercises/05_rlfd_shaping](../exercises/05_rlfd_shaping.ipynb), has you write the
# Q-value reuse, the shaped TD target and the look-ahead action. Run time: under a minute (the first run also
# trains the teacher, once). The course's key terms are defined in its [glossary](../docs/glossary.md); the paper
# is Brys et al., [IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# | | |
# |---|---|
# | **You will be able to** | say how $\Phi^D$ enters Q(λ) (Q-value reuse and the shaped TD error); read a claim report (criterion, Welch test, p, margin); explain why the paper's recipe falls behind RL and why look-ahead advice removes the shortfall |
# | **Prerequisites** | [02](02_tile_coding_and_q_lambda.ipynb) (Q(λ) with tile coding), [03](03_reward_shaping.ipynb) sections 5 and 6 (state-action potentials, look-ahead advice), [04](04_demonstrations_and_the_gaussian_potential.ipynb) ($\Phi^D$); a two-sample t-test at the level of an introductory statistics course |
#
# **Study time:** about 60 minutes of reading and running; then [exercises/05_rlfd_shaping](../exercises/05_rlfd_shaping.ipynb).

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from rlfd_teach import (PAPER_SIGMA, DemoPotential, Results, active_tiles, colour, plot_learning_curves, record, rl,
                        rlfd_shaping, run_trials, smooth, t_interval, train_cartpole_demonstrator)
from rlfd_teach.domains.cartpole import CARTPOLE, SPEC
from rlfd_teach import make_agent, make_trial
from rlfd_teach import LOOK_AHEAD
from rlfd_teach.reproduce import (FIGURE1_LENGTH, Scale, cartpole_demonstrations, claims_markdown,
                                  figure1_claims, shipped, variants)

# %matplotlib inline
# (after the imports: rlfd_teach.reproduce selects matplotlib's file backend for the command line)
plt.rcParams.update({"figure.dpi": 90})
np.set_printoptions(precision=4, suppress=True)
LIVE = Scale(n_trials=10, n_episodes=300)  # the live runs; the paper's scale is Scale(): 100 trials × 1000 episodes


def summary_row(label, averages, finals, finals_explore):
    # One line of a results table: mean [95% CI] of the per-trial numbers, over trials.
    cells = []
    for values in (averages, finals, finals_explore):
        mean, low, high = t_interval(np.asarray(values, dtype=float))
        cells.append(f"{mean:6.1f} [{low:5.1f}, {high:5.1f}]")
    return f"{label:34s} " + "   ".join(cells)


TABLE_HEADER = (f"{'':34s} {'average over learning':>22s}   {'greedy final':>20s}   {'final with ε = 0.05':>20s}")

# %% [markdown]
# ## 0 · How a claim is tested
#
# From this notebook on, the course tests the paper's claims ("RLfD (shaping) learns *much faster* than RL") and
# reports each one the same way: the claim, its **criterion**, what was measured, and whether it held. Five
# things to know, once for all the claim reports of notebooks 05 to 09:
#
# * **The criteria are fixed in advance.** Each claim's test was written down (in `rlfd_teach/reproduce/claims.py`
#   and `cartpole_claims.py`) before the paper-scale numbers were looked at, and it is the same at every scale and
#   for every variant. A criterion chosen *after* seeing the numbers can be bent to make any claim hold.
# * **"Faster" is a one-sided t-test.** Each trial gives one number (here: steps balanced per episode,
#   averaged over all its learning episodes). "A learns faster than B" holds when A's mean is greater than B's by a
#   **one-sided** test (the claim says *greater*, not *different*) at α = 0.05: p < 0.05. Below, on made-up
#   numbers, it is **Welch's** t-test, which does not assume equal variances (one method can be far more variable
#   than the other).
# * **The unit is a demonstration, not a trial.** At the paper's scale each of the 10 demonstrations is used in 10
#   trials, and trials that share a demonstration are not independent. So the claim reports first average the
#   trials of each demonstration and test those means (paired by demonstration when both methods learned from the
#   same ones), and they correct the p-values for testing several claims on one figure (Holm's method). A
#   "faster" also has to clear the smallest difference that matters, 1% of the step cap (5 steps).
# * **What p = 1 means.** p is the probability of a difference at least as large in A's favour if A were in truth
#   no better than B. When A's mean lies far *below* B's, the one-sided p is all but 1 (printed as 1): there is no
#   evidence at all that A is greater. It is not evidence that the two are equal; the sign of the difference says
#   which way they differ.
# * **Why +10% is "much".** With 100 trials, a difference of 1% is easily significant. "Much faster" says more than
#   "significantly faster", so the criterion also asks for a margin: A's mean at least 10% above B's. Ten per cent
#   is our reading of "much", fixed before the run, and every claim with "much" uses it.
#
# Made-up numbers show the three cases: 100 "trials" of a baseline averaging about 450 steps per episode, against
# a method 1% better, 12% better, and 80 steps worse:

# %%
from rlfd_teach.reproduce import welch_greater

rng = np.random.default_rng(0)
baseline = rng.normal(450, 10, size=100)
print(f"{'method':16s} {'difference':>10s} {'relative':>9s} {'p (one-sided)':>14s}  significant?  'much' (≥ 10%)?")
made_up = {}
for label, shift in (("1% better", 4.5), ("12% better", 54.0), ("80 steps worse", -80.0)):
    test = welch_greater(rng.normal(450 + shift, 10, size=100), baseline)
    relative = test["difference"] / test["mean_b"]
    made_up[label] = (test, relative)
    print(f"{label:16s} {test['difference']:+10.1f} {relative:+9.1%} {test['p']:14.3g}  "
          f"{'yes' if test['significant'] else 'no':>12s}  {'yes' if test['significant'] and relative >= 0.1 else 'no':>15s}")
# what the paragraph below says about these three cases
assert made_up["1% better"][0]["significant"] and made_up["1% better"][1] < 0.1
assert made_up["12% better"][0]["significant"] and made_up["12% better"][1] >= 0.1
assert made_up["80 steps worse"][0]["p"] > 0.999 and not made_up["80 steps worse"][0]["significant"]

# %% [markdown]
# A 1% gain is significant but not "much"; a 12% gain is both; a method 80 steps worse gets p = 1: nothing speaks
# for "greater". The claim reports below print exactly these numbers (the means, the difference, t, p and the
# relative improvement) for the real runs.

# %% [markdown]
# ### The same data, per trial and per demonstration
#
# Why insist on the demonstration? Take the shipped Figure 1 runs of RLfD (shaping) and RLfD (HAT): 100 trials
# each, and trial $i$ of either method learned from demonstration $i \bmod 10$, the *same* ten demonstrations for
# both. Each trial's number is its steps balanced per episode, averaged over learning. Treated as 100 independent
# observations per method, the trials give one p-value; averaged per demonstration first (ten numbers per method,
# paired by demonstration), they give another.
#
# **Predict, then run.** Is HAT worse than shaping? How small will the one-sided p be when the 100 trials are
# counted as 100 observations, and how small when the ten demonstrations are?
#
# <details><summary>Answer (open after running the next three cells)</summary>
#
# Per trial, p is tiny: HAT looks clearly worse. Per demonstration it is not even under α = 0.05, and after the
# correction for the other tests of Figure 1 it is further from it. The two tests see the same means; what differs
# is how much they believe those means. HAT's ten demonstration means spread from far below shaping's to far above,
# and the ten trials of one demonstration agree with each other: 100 trials carry barely more information than ten.
# A small simulation with no true difference shows that counting trials rejects far more often than the 5% a test
# at α = 0.05 promises.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
from rlfd_teach.reproduce.statistics import Sample, contrast, trial_level


def as_results(data, label):
    # A method's shipped per-trial numbers as Results, each trial's curve replaced by its average over episodes.
    return Results(curves=data[f"{label}/average"].astype(float)[:, np.newaxis],
                   final=data[f"{label}/final"].astype(float), final_explore=data[f"{label}/final_explore"])


figure1 = shipped.load("cartpole-fig1")
arms = {label: Sample.by_demonstration(figure1[f"{label}/average"], source="Figure 1's demonstrations")
        for label in ("RLfD (shaping)", "RLfD (HAT)")}
fig, ax = plt.subplots(figsize=(7.5, 3.4))
for offset, (label, sample) in zip((-0.15, 0.15), arms.items()):
    ax.scatter(sample.clusters + offset, sample.values, s=9, alpha=0.35, color=colour(label))
    ax.scatter(np.arange(10) + offset, sample.means(), s=60, marker="D", color=colour(label),
               edgecolor="black", label=f"{label}: mean of each demonstration's 10 trials")
ax.set(xlabel="demonstration", ylabel="steps per episode (average over learning)", xticks=range(10),
       title="Figure 1: one dot per trial, a diamond per demonstration")
ax.legend(frameon=False, fontsize=8, loc="lower left")
ax.grid(alpha=0.3)
plt.show()

# %% jupyter={"outputs_hidden": true}
print("Your prediction, checked:")
per_trial = trial_level(arms["RLfD (shaping)"], arms["RLfD (HAT)"])  # 100 + 100 trials, Welch
per_demo = contrast(arms["RLfD (shaping)"], arms["RLfD (HAT)"])  # 10 paired demonstration means
for name, test in (("per trial (pseudo-replicated)", per_trial), ("per demonstration", per_demo)):
    print(f"  {name:30s} shaping − HAT = {test['difference']:+5.1f} steps, 95% CI "
          f"[{test['ci95'][0]:+6.1f}, {test['ci95'][1]:+6.1f}], df = {test['df']:5.1f}, p = {test['p']:.2g}")
figure1_results = {label: as_results(figure1, label) for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD")}
claim_2 = next(claim for claim in figure1_claims(figure1_results, "RLfD (shaping)") if claim.number == 2)
hat_test = next(test for name, test in claim_2.tests.items() if "HAT" in name)
print(f"  claim 2's test (shaping > HAT by the 5-step SESOI): per trial p = {hat_test['trial_level']['p']:.2g}, "
      f"per demonstration p = {hat_test['p']:.2g}, Holm-adjusted over Figure 1's tests p = {hat_test['p_holm']:.2g}")


def intraclass(sample):
    # The share of a trial's variance that lies between demonstrations (one-way ANOVA estimate, equal cluster sizes).
    per = sample.values.size // sample.means().size
    within = np.mean([sample.values[sample.clusters == k].var(ddof=1) for k in np.unique(sample.clusters)])
    between = max(sample.means().var(ddof=1) - within / per, 0.0)
    return between / (between + within), per


icc, per_demo_trials = intraclass(arms["RLfD (HAT)"])
effective_n = 100 / (1 + (per_demo_trials - 1) * icc)
print(f"  HAT's intraclass correlation {icc:.2f}: its 100 trials are worth about {effective_n:.0f} independent ones")
# the paragraph below: per trial p < 0.001, per demonstration not significant, before and after Holm
assert per_trial["p"] < 0.001 and hat_test["trial_level"]["p"] < 0.001
assert per_demo["p"] > 0.05 and hat_test["p_holm"] > 0.05 and per_demo["paired"]
assert icc > 0.5 and effective_n < 20

# %% jupyter={"outputs_hidden": true}
def null_rejections(n_sims=2000, n_demos=10, trials_each=10, spread=1.0, noise=1.0, seed=5):
    # Both methods equally good; each (method, demonstration) pair has its own effect. How often does each test reject?
    rng = np.random.default_rng(seed)
    rejected = np.zeros(2)
    for _ in range(n_sims):
        effects = np.tile(rng.normal(0, spread, size=(2, n_demos)), trials_each)  # trial i: demonstration i mod 10
        values = effects + rng.normal(0, noise, size=effects.shape)
        a, b = (Sample.by_demonstration(v, n_demos, source="simulated") for v in values)
        rejected += [trial_level(a, b)["p"] < 0.05, contrast(a, b)["p"] < 0.05]
    return rejected / n_sims


SPREAD, NOISE = 1.0, 1.0  # the demonstrations' effects and the trials' own noise (standard deviations)
null_per_trial, null_per_demo = null_rejections(spread=SPREAD, noise=NOISE)
print(f"no true difference, 10 demonstrations × 10 trials, intraclass correlation "
      f"{SPREAD**2 / (SPREAD**2 + NOISE**2):.2f}, 2000 simulated studies:\n"
      f"  the per-trial test rejects in {null_per_trial:.0%}, the per-demonstration test in {null_per_demo:.1%}"
      f" (a test at α = 0.05 should reject in 5%)")
# the paragraph below: counting trials rejects far too often; counting demonstrations keeps its 5%
assert null_per_trial > 0.15 and 0.02 <= null_per_demo <= 0.10

# %% [markdown]
# The means are the same in both analyses; the uncertainty is not. The trial-level test computes its standard
# error as if each of the 100 trials were a fresh draw, but ten trials of one demonstration share that
# demonstration's luck: under HAT, the **intraclass correlation** (the share of a trial's variance that lies
# between demonstrations) is {{ icc:.2f }}. With $m$ trials per demonstration and correlation $\rho$, $N$ trials
# are worth $N / (1 + (m - 1)\rho)$ independent ones (the *design effect*), here about {{ effective_n:.0f }}:
# close to the ten demonstrations, nowhere near 100. Counted as 100 observations, the trials give
# p = {{ per_trial['p']:.1g }}; counted as ten demonstrations, p = {{ per_demo['p']:.2f }}, and claim 2's
# Holm-adjusted p is {{ hat_test['p_holm']:.2f }}. What the paper's "HAT does worse" would need is more
# *demonstrations*, not more trials of the same ones.
#
# The course ran that too: `rlfd-teach reproduce cartpole-fig1 --demonstrations 30` is Figure 1 with 30 distinct
# demonstrations, each in ten trials (a *powered* replication: docs/reproduction.md says how many demonstrations
# each claim needs for 80% power).

# %%
powered = shipped.load("cartpole-fig1.30demos")
powered_results = {label: as_results(powered, label) for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD")}
n_powered = powered["meta"]["scale"]["n_demos"]
powered_2 = next(claim for claim in figure1_claims(powered_results, "RLfD (shaping)", n_demos=n_powered)
                 if claim.number == 2)
powered_test = next(test for name, test in powered_2.tests.items() if "HAT" in name)
print(f"{n_powered} demonstrations: shaping − HAT = {powered_test['difference']:+.1f} steps "
      f"[{powered_test['ci95'][0]:+.1f}, {powered_test['ci95'][1]:+.1f}], Holm p = {powered_test['p_holm']:.2g}; "
      f"claim 2 {'holds' if powered_2.held else 'does not hold'}")
# the sentence below: with more demonstrations the interval narrows and the claim holds
assert powered_2.held and powered_test["p_holm"] < 0.05 < hat_test["p_holm"]
assert np.ptp(powered_test["ci95"]) < np.ptp(hat_test["ci95"])

# %% [markdown]
# With {{ n_powered }} demonstrations the same contrast is {{ powered_test['difference']:+.1f }} steps
# [{{ powered_test['ci95'][0]:+.1f }}, {{ powered_test['ci95'][1]:+.1f }}], its interval narrower, and claim 2 holds
# (Holm p = {{ powered_test['p_holm']:.2g }}): the paper's "HAT does worse" is there, and ten demonstrations were too
# few to show it.
#
# The simulation makes the same point without any reinforcement learning: two equally good methods, each
# demonstration with its own effect. Per trial, "significant at 5%" comes up in {{ null_per_trial:.0% }} of the
# simulated studies; per demonstration, in {{ null_per_demo:.1% }}, as a 5% test should.

# %% [markdown]
# ## 1 · The set-up of Figure 1
#
# "We will use a range of different demonstrations, varying in length and demonstrator [...]. For each type, we
# generated 10 distinct demonstrations, each of which is used in 10 distinct trials" (section 5). For Figure 1 the
# type is "an expert demonstration of 128 steps" by "an RL agent that learned a near-optimal policy with the same
# setup as the RL baseline agent. The demonstrations include 5% random moves" (footnote 3).
#
# `cartpole_demonstrations` records exactly the demonstrations `rlfd-teach reproduce cartpole-fig1` uses: its
# teacher is a Q(λ) agent trained (once, then cached) until its greedy policy balances the whole 500 steps, and each
# demonstration is 128 steps of that teacher with 5% random moves, from its own seed. With 10 trials, trial $i$
# learns from demonstration $i$; at the paper's 100 trials, each demonstration serves 10 trials.

# %%
demonstrations = cartpole_demonstrations(FIGURE1_LENGTH, LIVE)
teacher = train_cartpole_demonstrator(seed=LIVE.seed)
print("teacher:", teacher.training)
for k, demo in enumerate(demonstrations[:3]):
    print(f"demonstration {k}: {len(demo)} steps in {demo.n_episodes} episode(s), "
          f"{demo.actions.mean():.0%} pushes to the right, seed {demo.seed}")
print("...")

# %% [markdown]
# ## 2 · $\Phi^D$ inside Q(λ)
#
# The potential enters the learner in the two ways of section 3.
#
# **Initialising**, "$Q_0(s, a) = \Phi^D(s, a)$", which "allows the agent to immediately use the bias in action
# selection". With tile coding there is no table to fill in; the paper points to "the Q-value reuse technique
# [Taylor et al., 2007]", and the library realises it as a fixed offset on top of the linear values:
#
# $$Q(s, a) = \theta^\top \phi(s, a) + \Phi^D(s, a), \qquad \theta_0 = 0 \;\Rightarrow\; Q_0 = \Phi^D .$$
#
# **Shaping**, $F^D(s, a, s', a') = \gamma\,\Phi^D(s', a') - \Phi^D(s, a)$ added to the reward, "This rewards the
# agent for taking actions that were demonstrated in a similar state." With Watkins's Q(λ) the TD error becomes
#
# $$\delta = r + \underbrace{\gamma\,\Phi^D(s', a') - \Phi^D(s, a)}_{F^D} + \gamma \max_b Q(s', b) - Q(s, a),$$
#
# with $Q(s', \cdot) = 0$ and $\Phi^D(s', \cdot) = 0$ when the pole has fallen ($s'$ terminal; notebook 03 showed
# why the potential of a terminal state must be 0). Q(λ) is off-policy, so the paper leaves open which $a'$ enters
# $F^D$: the library uses the action the agent actually takes next (`next_action="taken"`, the default) and offers
# the greedy one (`"greedy"`). The learner's kernel, `rlfd_teach.learners.linear.cartpole_q_lambda`, has exactly
# these lines:
#
# ```
# δ ← R + γ max_a Q(S', a) − Q(S, A)          (Q(S', ·) = 0 when S' is terminal)
# δ ← δ + γ b(S', A') − b(S, A)               (only when shaping; b(terminal, ·) = 0)
# ```
#
# How large is this bias, compared with what the agent has to learn? With $\gamma = 1$ and a reward of 0 per step
# and −1 on failure, $Q^*(s, a)$ is the negative probability of eventually failing, so $Q^* \in [-1, 0]$, and it
# is close to 0 in every state from which the pole can still be saved. The teacher's own learned values on its
# demonstrated states, next to $\Phi^D$ built from the same demonstration:

# %%
demo = demonstrations[0]
demo_states = CARTPOLE.normalise(demo.states)
potential = DemoPotential(demo_states, demo.actions, sigma=PAPER_SIGMA["cartpole"], n_actions=2)
phi_d = potential.values(demo_states)
teacher_q = np.array([teacher.weights[:, active_tiles(teacher.coder, s)].sum(axis=1) for s in demo_states])

def median_gap(values):
    return np.median(np.abs(values[:, 1] - values[:, 0]))

for name, values in (("teacher's Q(s, ·)", teacher_q), ("Φᴰ(s, ·)", phi_d)):
    print(f"{name:18s} values in [{values.min():+.2e}, {values.max():+.2e}], "
          f"|gap between the actions|: median {median_gap(values):.1e}")
print(f"\nthe advice's gap is {median_gap(phi_d) / median_gap(teacher_q):.0f} times the teacher's own gap "
      "between the two actions")
# the next paragraph's statements
assert median_gap(teacher_q) < 1e-5 and median_gap(phi_d) / median_gap(teacher_q) > 100


# %% [markdown]
# A teacher that never drops the pole has learned values that are all but 0, with differences between the two
# pushes in the sixth decimal: in Cart Pole, once the pole is up, *no single push matters much*. $\Phi^D$ is of
# order 1 and its gap between the actions is hundreds of times larger. Whatever $\Phi^D$ does to the action values
# will dominate them. Keep that in mind for section 4.
#
# ## 3 · RL against RLfD (shaping), live
#
# Ten trials of 300 episodes each, with the paper's parameters: plain Q(λ), and Q(λ) initialised and shaped with
# $\Phi^D$ (σ = 0.2, $a'$ the action taken next, acting greedily on $Q$). This is
# `rlfd-teach reproduce cartpole-fig1 --trials 10 --episodes 300` in miniature. After learning, each trial's final
# policy is measured twice, over 10 episodes without learning: greedily (ε = 0) and with the learner's own ε = 0.05
# random moves.
#
# **Predict, then run.** After 300 episodes, which learner balances longer per episode: plain RL, or RL helped by a
# 128-step demonstration of a near-optimal teacher?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# The demonstration helps early, but by the last 50 episodes plain RL has caught up and gone past. More surprising
# still: the shaped agents' final greedy policies balance (almost) the whole 500 steps, yet fall far sooner with
# the 5% random moves of exploration. Sections 4 and 5 find out why.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
def live(method):
    return run_trials(CARTPOLE, method, n_trials=LIVE.n_trials, n_episodes=LIVE.n_episodes, seed=LIVE.seed,
                      demonstrations=demonstrations, progress=False)


live_results = {"RL": live(rl()), "RLfD (shaping)": live(rlfd_shaping(PAPER_SIGMA["cartpole"]))}
fig, ax = plt.subplots(figsize=(7, 3.8))
plot_learning_curves(live_results, ax,
                     title=f"live: {LIVE.n_trials} trials, 95% CI (curves smoothed over 10 episodes)")
plt.show()

# %% jupyter={"outputs_hidden": true}
print(TABLE_HEADER)
for label, results in live_results.items():
    print(summary_row(label, results.curves.mean(axis=1), results.final, results.final_explore))
first, last = (slice(0, 50), slice(-50, None))
for label, results in live_results.items():
    print(f"{label:16s} first 50 episodes: {results.curves[:, first].mean():5.1f} steps;  "
          f"last 50: {results.curves[:, last].mean():5.1f}")
plain, shaped = live_results["RL"], live_results["RLfD (shaping)"]
head_start = shaped.curves[:, first].mean() - plain.curves[:, first].mean()
# the next paragraph's statements
assert head_start > 50, "a head start"
assert plain.curves[:, last].mean() > shaped.curves[:, last].mean(), "RL has gone past by the last 50"
assert shaped.final.mean() > 0.96 * SPEC.max_steps, "the greedy policies balance (almost) the whole 500 steps"
assert shaped.final_explore.mean() < shaped.final.mean() - 50, "... and fall far sooner with the random moves"
assert plain.final_explore.mean() > plain.final.mean() - 30, "RL barely notices the random moves"

# %% [markdown]
# Shaping gives a head start: in the first 50 episodes the demonstration is worth about {{ head_start:.0f }} steps
# per episode. But by the last 50 episodes plain RL has caught up and gone past it, and the columns on the right say
# something odd: the shaped agents' final *greedy* policies balance (almost) the whole 500 steps
# ({{ shaped.final.mean():.0f }} on average), yet the same policies with 5% random moves, the way the agent behaves
# while it learns, last only about {{ shaped.final_explore.mean():.0f }}. RL's final policy
# barely notices the random moves. Ten trials of 300 episodes are a small sample; the paper's scale settles it.
#
# ## 4 · The paper's scale: the claim does not hold
#
# The package ships the results of `rlfd-teach reproduce cartpole-fig1` at the paper's scale (100 trials, 10
# demonstrations × 10 trials, 1000 episodes, 95% Student-t intervals) as mean curves with their bands and every
# trial's average and final performance; `shipped.load` reads them. To regenerate them (takes a while; trials are
# cached, so a rerun is instant):
#
# ```bash
# rlfd-teach reproduce cartpole-fig1            # writes results/cartpole-fig1/: figure, curves, CSVs, summary.md
# rlfd-teach reproduce cartpole-fig1 --ship     # ... and replaces the copy these notebooks read
# ```

# %%
figure1 = shipped.load("cartpole-fig1")
print("scale:", figure1["meta"]["scale"])


def plot_shipped(ax, data, label, window=10, **style):
    # A shipped mean curve and its 95% band, both smoothed over `window` episodes for readability.
    mean = smooth(data[f"{label}/mean_curve"], window)
    episodes = np.arange(1, mean.size + 1)
    (line,) = ax.plot(episodes, mean, label=label, color=style.pop("color", colour(label)), lw=1.5, **style)
    ax.fill_between(episodes, smooth(data[f"{label}/ci_low"], window), smooth(data[f"{label}/ci_high"], window),
                    color=line.get_color(), alpha=0.2, lw=0)


fig, ax = plt.subplots(figsize=(7.5, 4))
for label in ("RL", "RLfD (shaping)"):
    plot_shipped(ax, figure1, label)
ax.set(xlabel="episode", ylabel="steps balanced", ylim=(0, 510),
       title=f"Figure 1: {figure1['meta']['scale']['n_trials']} trials, 95% CI (smoothed over 10 episodes)")
ax.legend(frameon=False, loc="lower right")
ax.grid(alpha=0.3)
plt.show()

# %%
print(TABLE_HEADER)
for label in ("RL", "RLfD (shaping)"):
    print(summary_row(label, figure1[f"{label}/average"], figure1[f"{label}/final"],
                      figure1[f"{label}/final_explore"]))
shortfall = figure1["RL/average"].mean() - figure1["RLfD (shaping)/average"].mean()
print(f"\nthe paper's recipe balances {shortfall:.0f} steps per episode fewer than RL, averaged over learning")
recipe, baseline = figure1["RLfD (shaping)/mean_curve"], figure1["RL/mean_curve"]
overtaken = int(np.flatnonzero(recipe >= baseline)[-1]) + 2  # the first episode from which RL stays ahead
print(f"RL's mean curve is above the recipe's from episode {overtaken} on; the recipe's mean: "
      f"{recipe[50:100].mean():.0f} steps in episodes 51-100, {recipe[-200:].mean():.0f} in the last 200")
# the paragraph below: fewer steps than RL over learning; overtaken early, then a slow decline
assert shortfall > 0 and overtaken < 200 and recipe[-200:].mean() < recipe[50:100].mean() - 20
assert figure1["RLfD (shaping)/final_explore"].mean() < figure1["RLfD (shaping)/final"].mean() - 50


claim_1 = [claim for claim in figure1_claims(figure1_results, "RLfD (shaping)") if claim.number == 1]
report = claims_markdown("Figure 1, claim 1, as the paper describes RLfD (shaping)", claim_1, heading_level=3)
display(Markdown(report))  # an H3 heading: a report inside this notebook's section 4
assert not claim_1[0].held  # "the claim fails", below

# %% [markdown]
# At the paper's scale the head start is still there, but from episode {{ overtaken }} on plain Q(λ) stays ahead,
# and the paper's recipe **slowly declines below it** (from {{ recipe[50:100].mean():.0f }} steps per episode in
# episodes 51–100 to {{ recipe[-200:].mean():.0f }} in the last 200): averaged over the 1000 episodes it balances
# about {{ shortfall:.0f }} steps per episode *fewer* than RL, and the claim fails by the criterion fixed before
# the run (`rlfd_teach/reproduce/claims.py`; the
# `summary.md` of the reproduction states it). The two right-hand columns repeat the live observation with 100
# trials: a greedy policy that balances {{ figure1['RLfD (shaping)/final'].mean():.0f }} steps out of 500 but falls
# far sooner with the 5% exploratory moves ({{ figure1['RLfD (shaping)/final_explore'].mean():.0f }}).
# `docs/reproduction.md` discusses everything the paper leaves open; the next section shows the cause.
#
# ## 5 · Taking the recipe apart
#
# **The theory** (notebook 03, section 5). Learning from $R + F$ with a state-action potential converges, whatever
# $Q_0$, to
#
# $$Q_F^* = Q^* - \Phi, \qquad\text{so}\qquad \arg\max_a Q^*(s, a) = \arg\max_a \big[Q^*_F(s, a) + \Phi(s, a)\big]
#   \neq \arg\max_a Q^*_F(s, a) \text{ in general.}$$
#
# Wiewiora et al. (2003) keep the optimal policy by having the agent **act on $Q + \Phi$**, "look-ahead advice". An
# agent that acts on its shaped $Q$ alone, as the paper's description implies, follows $\arg\max_a (Q^* - \Phi)$:
# it is pushed *away* from the demonstrated actions by exactly the advice that was meant to pull it towards them.
# Wiewiora (2003) also showed that initialising with $\Phi$ is the same algorithm as shaping with look-ahead
# advice, given the same experiences. And section 2 showed that in Cart Pole the bias is hundreds of times larger
# than the differences between the true values, so the learned values cannot win against it until the pole is
# near the edge of failure, where $Q^*$ finally differs between the actions. The result: a policy that balances,
# but lives near the edge, where an exploratory push is fatal.
#
# **The experiment.** The library's `Method` has one flag per choice: `initialise`, `shape`, `next_action`
# (`"taken"` or `"greedy"`) and `look_ahead`. The ablation `rlfd-teach reproduce cartpole-ablation` runs eight
# combinations; here are five of them live, same seeds and demonstrations as above.
#
# **Predict, then run.** Two agents are shaped with the same $\Phi^D$; one acts on its $Q$ (the paper's recipe),
# the other on $Q + \Phi^D$ (look-ahead advice). What will the agent that acts on $Q$ do with its final greedy
# policy, compared with the look-ahead agent: balance as long, but only while nothing disturbs it? And which other
# row of the table will the look-ahead row "shape + look-ahead" equal, episode for episode?
#
# <details><summary>Answer (open after running the next two cells)</summary>
#
# The agent that acts on $Q$ learns values near $Q^* - \Phi^D$, so it is pushed away from the demonstrated
# actions; its greedy policy still balances, but the 5% exploratory moves topple it far sooner than the look-ahead
# agent's. "Shape + look-ahead" equals "init" exactly: initialising with $\Phi$ is the same algorithm as shaping
# with look-ahead advice (notebook 03, section 6).
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
ablation = variants()
for label in ("init", "shape, a' taken", "init + shape, a' taken (paper)", "init + shape + look-ahead",
              "shape + look-ahead"):
    method = ablation[label]
    print(f"{label:32s} initialise={method.initialise!s:5s}  shape={method.shape!s:5s}  "
          f"next_action={method.next_action!r:8s}  look_ahead={method.look_ahead}")

# %% jupyter={"outputs_hidden": true}
live_ablation = {"RL": live_results["RL"], "init + shape, a' taken (paper)": live_results["RLfD (shaping)"]}
for label in ("init", "shape, a' taken", "init + shape + look-ahead", "shape + look-ahead"):
    live_ablation[label] = live(ablation[label])

print(TABLE_HEADER)
for label, results in live_ablation.items():
    print(summary_row(label, results.curves.mean(axis=1), results.final, results.final_explore))
same = np.array_equal(live_ablation["init"].curves, live_ablation["shape + look-ahead"].curves)
print(f"\ninitialising only and shaping with look-ahead advice give identical episodes in every trial: {same}")
average = {label: results.curves.mean() for label, results in live_ablation.items()}
# the findings listed next
assert same
assert average["shape, a' taken"] == min(average.values()), "shaping alone, acting on Q, is the worst"
assert abs(average["init + shape + look-ahead"] - average["init"]) < 10, "as fast as initialising alone"
assert average["init + shape + look-ahead"] > average["init + shape, a' taken (paper)"] + 20
assert (live_ablation["init + shape + look-ahead"].final_explore.mean()
        > live_ablation["init + shape, a' taken (paper)"].final_explore.mean() + 30), "keeps balancing under ε"

# %% [markdown]
# Three findings, each visible already at this small scale:
#
# * **Initialising is shaping with look-ahead advice.** The two rows are identical, episode for episode, as
#   Wiewiora's equivalence predicts: in the Q-value reuse form both compute the same TD error at every step, and
#   the agent acts on the same values.
# * **Shaping without look-ahead is the problem.** Shaping alone, acting on $Q$, is the worst of all: it starts
#   with no bias in action selection ($Q_0 = 0$) and learns values biased against the demonstrated actions. Adding
#   initialisation (the paper's recipe) hides part of the damage early on, which is the head start of section 3.
# * **With look-ahead advice, initialising and shaping works**: it learns as fast as initialising alone, far faster
#   than the paper's recipe, and its final policy keeps balancing under the exploratory moves. (With look-ahead,
#   initialising *and* shaping amounts to initialising with $2\Phi^D$.)
#
# Why the greedy policy of the paper's recipe is fragile, seen directly: train one agent of each kind on the same
# demonstration and ask, in 1000 states of the teacher's own (fresh) episodes, whether the action the agent would
# choose greedily is the one the teacher chooses. The paper's agent chooses on $Q$, the look-ahead agent on
# $Q + \Phi^D$:

# %%
fresh = record(CARTPOLE, teacher, n_steps=1000, random_move_prob=0.0, seed=99)  # the teacher's own choices
fresh_states = CARTPOLE.normalise(fresh.states)
advice = potential.values(fresh_states)
agrees = {}
print(f"argmax Φᴰ alone (the nearest demonstrated sample) agrees with the teacher in "
      f"{np.mean(advice.argmax(axis=1) == fresh.actions):.0%} of the states")
for label in ("init + shape, a' taken (paper)", "init + shape + look-ahead"):
    method = ablation[label]
    agent = make_agent(make_trial(CARTPOLE, method, demo))
    agent.episodes(LIVE.n_episodes, seed=3)  # learn, as one trial does
    q = np.array([agent.weights[:, active_tiles(agent.coder, s)].sum(axis=1) for s in fresh_states]) + advice
    acting = q + advice if method.look_ahead else q
    agreement = np.mean(acting.argmax(axis=1) == fresh.actions)
    print(f"{label:32s} chooses as the teacher in {agreement:.0%} of the states")
    agrees[label] = agreement
assert 0.4 < agrees["init + shape, a' taken (paper)"] < 0.6, "about half: no better than a coin"
assert agrees["init + shape + look-ahead"] > agrees["init + shape, a' taken (paper)"] + 0.1, "much more often"

# %% [markdown]
# After learning, the paper's agent (acting on $Q \approx Q^* - \Phi^D$) chooses the teacher's action in about half
# of the teacher's states ({{ agrees["init + shape, a' taken (paper)"]:.0% }}), no better than a coin: the advice it
# was given has been subtracted from its values. The
# look-ahead agent (acting on $Q + \Phi^D \approx Q^*$) agrees with the teacher much more often. Both balance when
# nothing disturbs them, because in Cart Pole many policies do; only the look-ahead agent keeps balancing when the
# random pushes of exploration come (the right-hand column of the live table above).
#
# **At the paper's scale**, all eight variants (100 trials each, from `rlfd-teach reproduce cartpole-ablation`):

# %%
ablation_results = shipped.load("cartpole-ablation")
print(TABLE_HEADER)
for label in ablation:
    print(summary_row(label, ablation_results[f"{label}/average"], ablation_results[f"{label}/final"],
                      ablation_results[f"{label}/final_explore"]))
over_learning = {label: ablation_results[f"{label}/average"].mean() for label in ablation}
look_ahead_rows = ("init", "shape + look-ahead", "init + shape + look-ahead")
# the next paragraph: the three look-ahead rows reach about the same level, above RL's
assert max(over_learning[label] for label in look_ahead_rows) - min(over_learning[label] for label in look_ahead_rows) < 2
assert min(over_learning[label] for label in look_ahead_rows) > over_learning["RL"]
# ... and which a' enters F matters little (a few steps), acting on Q + Φᴰ a lot (about a hundred)
assert max(abs(over_learning[f"{rows}, a' taken{paper}"] - over_learning[f"{rows}, a' greedy"])
           for rows, paper in (("shape", ""), ("init + shape", " (paper)"))) < 15
assert over_learning["init + shape + look-ahead"] - over_learning["init + shape, a' taken (paper)"] > 50

fig, ax = plt.subplots(figsize=(8, 4.2))
styles = {"RL": dict(color=colour("RL")), "init + shape, a' taken (paper)": dict(color=colour("RLfD (shaping)")),
          "shape, a' taken": dict(color="C1"), "init": dict(color="C2", ls=":"),
          "init + shape + look-ahead": dict(color=colour("RLfD (shaping, look-ahead)"), ls="--")}
for label, style in styles.items():
    plot_shipped(ax, ablation_results, label, **style)
ax.set(xlabel="episode", ylabel="steps balanced", ylim=(0, 510),
       title=f"how Φᴰ enters Q(λ): {ablation_results['meta']['scale']['n_trials']} trials, 95% CI "
             "(smoothed over 10 episodes)")
ax.legend(frameon=False, fontsize=8, loc="lower right")
ax.grid(alpha=0.3)
plt.show()

# %% [markdown]
# The full ablation says the same with 100 trials and 1000 episodes, and a little more:
#
# * initialising alone, shaping with look-ahead, and both with look-ahead all reach about
#   {{ over_learning['init + shape + look-ahead']:.0f }} steps per episode over learning, against RL's
#   {{ over_learning['RL']:.0f }}: **with look-ahead advice, RLfD (shaping) does learn faster than RL**, and its
#   shortfall from the 500-step cap shrinks from {{ SPEC.max_steps - over_learning['RL']:.0f }} to
#   {{ SPEC.max_steps - over_learning['init + shape + look-ahead']:.0f }} steps per episode;
# * which $a'$ enters $F^D$ (taken or greedy) matters little; whether the agent acts on $Q + \Phi^D$ matters a lot.
#
# Figure 1's first claim once more, with the same fixed criterion, now with the look-ahead variant (the
# reproduction of Figure 1 runs it alongside the paper's methods) standing for RLfD (shaping):

# %%
figure1_results[LOOK_AHEAD] = as_results(figure1, LOOK_AHEAD)
claim_1 = [claim for claim in figure1_claims(figure1_results, LOOK_AHEAD) if claim.number == 1]
display(Markdown(claims_markdown("Figure 1, claim 1, with look-ahead advice", claim_1,
                                  heading_level=3)))
# the claim's test (its name starts "shaping > 1.1 × RL"): its difference and interval are look-ahead minus RL
[faster] = [test for name, test in claim_1[0].tests.items() if name.startswith("shaping > 1.1")]
rl_share = figure1["RL/average"].mean() / SPEC.max_steps
# the paragraph below: faster (the interval over the demonstrations is above 0), not "much", and "much" (10% more)
# would take RL's mean above the cap
assert faster["ci95"][0] > 0 and not claim_1[0].held and 1.10 * rl_share > 1

# %% [markdown]
# Faster, by {{ faster['difference']:.0f }} steps per episode (95% interval over the demonstrations
# [{{ faster['ci95'][0]:.0f }}, {{ faster['ci95'][1]:.0f }}]), but not *much* faster by the 10% margin fixed for
# "much" (section 0): RL already averages {{ rl_share:.0% }} of the cap, so a 10% gain is out of reach, because
# $Q_0 = 0$ is the largest value any state can have under a reward of 0 per step and −1 on failure.
# The baseline is optimistically initialised, and optimism is systematic exploration.
#
# The paper's default stays the library's default (`rlfd_shaping(0.2)`): the paper does not say that it acted on
# $Q + \Phi$, and we cannot show that it did. Look-ahead advice is one flag away:
# `rlfd_shaping(0.2, next_action="greedy", look_ahead=True)`, which is the "RLfD (shaping, look-ahead)" curve of
# the reproduced Figure 1.
#
# ## 6 · Your own demonstration
#
# Do you demonstrate better than the paper's teacher? Record yourself: press the buttons (or click the text box and
# type `a` for left, `d` for right), one push per step, and start a new episode when the pole falls. A few dozen
# steps are enough; "show Φᴰ" draws the potential your demonstration induces. The recorder needs a live kernel: run
# the cell (the still picture above it shows its first state for a reader of the stored notebook).

# %%
from rlfd_teach.widgets import demonstration_recorder, static_picture

recorder = demonstration_recorder(seed=0)
display(static_picture(recorder))  # its first state, as a still picture for a reader of the stored notebook
plt.show()

# %% tags=["nbval-ignore-output"]
recorder.widget  # the live widget

# %% [markdown]
# The next cell learns from your recording: 10 trials of 300 episodes of the paper's recipe and of the look-ahead
# variant, against the RL curve of section 3. Every trial uses your one demonstration. If you have not recorded at
# least 10 steps, it uses the teacher's first demonstration instead, so the cell always runs.

# %%
if recorder.state.n_steps < 10:
    print(f"{recorder.state.n_steps} steps recorded: learning from the teacher's first demonstration instead")
    mine = demonstrations[0]
else:
    mine = recorder.demonstration()
    print(f"learning from your {len(mine)}-step demonstration ({mine.n_episodes} episode(s))")

yours = {"RL": live_results["RL"]}
for label, method in (("RLfD (shaping)", rlfd_shaping(PAPER_SIGMA["cartpole"])),
                      ("RLfD (shaping, look-ahead)", ablation["init + shape + look-ahead"])):
    yours[label] = run_trials(CARTPOLE, method, n_trials=LIVE.n_trials, n_episodes=LIVE.n_episodes,
                              seed=LIVE.seed, demonstrations=mine, progress=False)
fig, ax = plt.subplots(figsize=(7, 3.8))
plot_learning_curves(yours, ax, title=f"learning from one {len(mine)}-step demonstration, {LIVE.n_trials} trials")
plt.show()

# %% [markdown]
# A demonstration you made in a minute is usually a poor one: a few short episodes, and pushes chosen by eye
# rather than by the pole's speed, so it covers few of the states the learner meets and prefers some wrong actions
# there. Look at how far that hurts each learner. A poor demonstration slows the start down, but with look-ahead
# advice it cannot change what the agent converges to: the advice decides where the agent looks first, the reward
# decides what it learns.
#
# ## What you should now understand
#
# * The paper's RLfD (shaping) is Q(λ) with $\Phi^D$ as initial values, realised by Q-value reuse
#   $Q = \theta^\top\phi + \Phi^D$ with $\theta_0 = 0$, and as shaping reward
#   $F^D = \gamma\Phi^D(s', a') - \Phi^D(s, a)$ in the TD error, with $\Phi^D(\text{terminal}) = 0$.
# * With a 128-step demonstration it starts faster than RL, but at the paper's scale the recipe falls behind
#   plain Q(λ) and slowly declines: Figure 1's claim does not hold as the paper describes the method.
# * The cause is policy invariance with state-action potentials: shaped values converge to $Q^* - \Phi^D$, so an
#   agent acting on $Q$ is pushed away from the demonstrated actions; in Cart Pole, where $Q^* \approx 0$, the bias
#   dominates and the greedy policy balances but is fragile to exploratory moves.
# * Acting on $Q + \Phi^D$ (look-ahead advice) removes the shortfall; initialising alone is the same algorithm as
#   shaping with look-ahead. With it, RLfD (shaping) learns faster than RL, though not by much, since RL with
#   $Q_0 = 0$ is already optimistic.
#
# **Now:** write the Q-value reuse, the shaped TD target and the look-ahead action yourself in
# [exercises/05_rlfd_shaping](../exercises/05_rlfd_shaping.ipynb).
# **Next:** [06 · C4.5 decision trees](06_c45_decision_trees.ipynb) builds the classifier that the paper's LfD and
# HAT baselines use; [07 · HAT](07_hat.ipynb) completes Figure 1 with them.
