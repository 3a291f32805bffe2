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
# *Generated from `tools/notebooks/lectures/07_hat.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 07_hat`; edits made only in this notebook are lost.*

# %% [markdown]
# # 07 · HAT, LfD, and Figure 1 complete
#
# The paper compares its method with the RLfD method that came before it: "The prior work most closely related to
# ours is HAT, an algorithm that leverages transfer learning principles to combine demonstrations and RL [Taylor et
# al., 2011b]. The algorithm derives a policy from the demonstrated samples using a simple classifier, much like
# some LfD techniques would do. This policy is then 'transferred' to the learning process [...] by either
# initializing Q-values, or probabilistically reusing the classifier's policy. We compare our technique with
# value-based HAT" (section 4). The classifier is a C4.5 decision tree, and executing the tree's policy without any
# learning is the paper's fourth method, **LfD**.
#
# **Learning objectives.** After this notebook you can
# - fit the C4.5 tree to a demonstration and run it as a policy (LfD), and say why agreeing with the teacher in
#   most states is not the same as balancing;
# - write value-based HAT's prior $b(s, a) = B\,[a = \pi_{\text{tree}}(s)] + C\,[a \neq \pi_{\text{tree}}(s)]$ and
#   explain how the course reads $B$ and $C$;
# - read the complete Figure 1 and test the paper's claim 2 (HAT worse than shaping, LfD poor).
#
# **Prerequisites.** Notebooks [05](05_rlfd_shaping_on_cartpole.ipynb) (RLfD by shaping on Cart Pole, how a claim
# is tested) and [06](06_c45_decision_trees.ipynb) (the C4.5 tree). The [glossary](../docs/glossary.md) explains
# Q-value reuse, look-ahead advice and HAT's $B$ and $C$; the paper is
# [Brys et al., IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# **Study time:** about 35 minutes of reading with the two predict-then-run questions. Run time: under a minute.
#
# This notebook:
#
# 1. fits the C4.5 tree to one of Figure 1's 128-step demonstrations and runs it as a policy (LfD);
# 2. builds value-based HAT's prior $b(s, a)$ from the tree, and states how we read its parameters $B$ and $C$;
# 3. runs HAT live and varies $B$ and $C$ to see what they do;
# 4. completes Figure 1 at the paper's scale: RL, RLfD (shaping), RLfD (HAT) and LfD, and tests the paper's
#    second claim.
#
# It builds on [05](05_rlfd_shaping_on_cartpole.ipynb) (RLfD by shaping on Cart Pole) and
# [06](06_c45_decision_trees.ipynb) (the C4.5 tree). The exercise, [exercises/07_hat](../exercises/07_hat.ipynb),
# has you write the HAT prior and the 95% confidence interval of the figures.

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from rlfd_teach import (PAPER_SIGMA, DemoPotential, Results, build_prior, colour, episode_lengths, lfd,
                        plot_learning_curves, record, rl, rlfd_hat, rlfd_shaping, run_trials, smooth, t_interval,
                        train_cartpole_demonstrator)
from rlfd_teach.c45 import C45Classifier
from rlfd_teach.domains.cartpole import CARTPOLE, STATE_NAMES
from rlfd_teach import LOOK_AHEAD
from rlfd_teach.reproduce import (FIGURE1_LENGTH, Scale, cartpole_demonstrations, claims_markdown,
                                  figure1_claims, shipped)

# %matplotlib inline
# (after the imports: rlfd_teach.reproduce selects matplotlib's file backend for the command line)
plt.rcParams.update({"figure.dpi": 90})
np.set_printoptions(precision=3, suppress=True)
LIVE = Scale(n_trials=10, n_episodes=300)  # the paper's scale is Scale(): 100 trials × 1000 episodes
ACTION_NAMES = ["left", "right"]


def live(method, n_episodes=LIVE.n_episodes):
    return run_trials(CARTPOLE, method, n_trials=LIVE.n_trials, n_episodes=n_episodes, seed=LIVE.seed,
                      demonstrations=demonstrations, progress=False)


def summary_row(label, averages, finals, finals_explore):
    # One line of a results table: mean [95% CI] over trials of each per-trial number.
    cells = []
    for values in (averages, finals, finals_explore):
        mean, low, high = t_interval(np.asarray(values, dtype=float))
        cells.append(f"{mean:6.1f} [{low:5.1f}, {high:5.1f}]")
    return f"{label:28s} " + "   ".join(cells)


TABLE_HEADER = f"{'':28s} {'average over learning':>22s}   {'greedy final':>20s}   {'final with ε = 0.05':>20s}"

# %% [markdown]
# ## 1 · LfD: a decision tree from 128 steps
#
# The demonstrations are Figure 1's: 128 steps each of the near-optimal RL teacher with 5% random moves, exactly as
# `rlfd-teach reproduce cartpole-fig1` records them. The library fits `C45Classifier` (Quinlan's C4.5 as Weka's J48
# builds it, with its default pruning) to the demonstrated states, normalised to $[0, 1]$ as for $\Phi^D$, and the
# actions taken. The tree of the first demonstration:

# %%
demonstrations = cartpole_demonstrations(FIGURE1_LENGTH, LIVE)
demo = demonstrations[0]
demo_states = CARTPOLE.normalise(demo.states)
tree = C45Classifier().fit(demo_states, demo.actions)
print(tree.export_text(feature_names=list(STATE_NAMES), class_names=ACTION_NAMES))
print(f"it reproduces {np.mean(tree.predict(demo_states) == demo.actions):.0%} of the 128 demonstrated actions")
assert tree.n_leaves_ == 2 and "theta_dot" in tree.export_text(feature_names=list(STATE_NAMES))  # "a single test"

# %% [markdown]
# From 128 steps C4.5 keeps a single test: push in the direction in which the pole is turning, $\dot\theta$ (0.5 is
# $\dot\theta = 0$ after normalising). It is a reasonable rule of thumb, and about all that 128 steps of a teacher
# who keeps the pole near upright can say, since the teacher rarely visits the states where more is needed. Is it
# a good policy? Two measures: how often it agrees with the teacher's own choice in 2000 states of new teacher
# episodes, next to the nearest-demonstrated-sample rule that $\arg\max_a \Phi^D(s, a)$ amounts to (notebook 04);
# and how long each rule balances when it is in charge.
#
# **Predict, then run.** Suppose the tree and the nearest-sample rule agree with the teacher about equally often.
# Will they then keep the pole up about equally long?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# No. Both agree with the teacher in most states, but in charge of the cart the tree balances less than half as
# long as the nearest-sample rule (the numbers follow the next cell). What counts is *where* a rule
# disagrees: the tree's one threshold is wrong in whole regions that the pole, once it drifts there, keeps
# visiting; the nearest sample errs in scattered states.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
teacher = train_cartpole_demonstrator(seed=LIVE.seed)
fresh = record(CARTPOLE, teacher, n_steps=2000, random_move_prob=0.0, seed=99)  # the teacher's own choices
fresh_states = CARTPOLE.normalise(fresh.states)
nearest = DemoPotential(demo_states, demo.actions, sigma=PAPER_SIGMA["cartpole"], n_actions=2)
rules = {"C4.5 tree (global)": tree.predict(fresh_states),
         "nearest sample, argmax Φᴰ (local)": nearest.values(fresh_states).argmax(axis=1)}
for name, choices in rules.items():
    print(f"{name:36s} agrees with the teacher in {np.mean(choices == fresh.actions):.0%} of its states")



def nearest_sample_rule(demonstration):
    # The policy "do what the nearest demonstrated sample did": argmax_a Φᴰ(s, a).
    potential = DemoPotential(CARTPOLE.normalise(demonstration.states), demonstration.actions, PAPER_SIGMA["cartpole"], 2)
    return lambda observation: int(np.argmax(potential.values(CARTPOLE.normalise(observation)[np.newaxis])))


lfd_results = live(lfd(), n_episodes=50)  # LfD, the tree in charge, does not learn: 50 episodes measure it
nearest_steps = [episode_lengths(CARTPOLE, nearest_sample_rule(d), n_episodes=5, seed=k).mean()
                 for k, d in enumerate(demonstrations)]
in_charge = {}
print("\nin charge of the cart, over the 10 demonstrations (steps balanced, of 500, 95% CI):")
for name, steps in (("C4.5 tree (LfD)", lfd_results.curves.mean(axis=1)), ("nearest sample", nearest_steps)):
    mean, low, high = t_interval(np.asarray(steps, dtype=float))
    print(f"  {name:16s} {mean:5.0f} [{low:3.0f}, {high:3.0f}]")
    in_charge[name] = mean
agreement = {name: np.mean(choices == fresh.actions) for name, choices in rules.items()}
# the prose: both agree in most states, about equally often (within 5 points); the nearest sample balances over
# twice as long as the tree
assert min(agreement.values()) > 0.5
assert abs(agreement["C4.5 tree (global)"] - agreement["nearest sample, argmax Φᴰ (local)"]) < 0.05
assert in_charge["nearest sample"] > 2 * in_charge["C4.5 tree (LfD)"]

# %% [markdown]
# The tree agrees with the teacher about as often as the nearest-sample rule
# ({{ agreement['C4.5 tree (global)']:.0% }} against {{ agreement['nearest sample, argmax Φᴰ (local)']:.0% }} of the
# states), but agreeing in most states is not the same as balancing: in charge of the cart, the tree keeps the pole
# up for about {{ in_charge['C4.5 tree (LfD)']:.0f }} of the 500 steps, the nearest-sample rule for
# {{ in_charge['nearest sample']:.0f }}, more than twice as long. The tree's poor balance is the paper's
# observation: "the
# demonstration is not sufficient to derive a meaningful classifier that summarizes the demonstrator's policy, as
# shown by the LfD performance in the graph" (section 5.1).
#
# ## 2 · Value-based HAT: the prior $b(s, a)$, and what $B$ and $C$ mean
#
# HAT transfers the tree's policy $\pi_{\text{tree}}$ into Q-learning through the initial values. The paper's
# settings (section 5.1): "With HAT, parameters are B = 1, meaning that the Q-values of the actions suggested by
# the LfD policy are initialized to 1 (and the others to 0), and C = 0, i.e. the LfD policy is not exclusively
# executed during the initial phases of learning."
#
# **How we read them.** $B$ is unambiguous: the initial value of the suggested action. $C$, in HAT and in the
# paper's sentence, is not a value at all: it sets how long the tree's policy is executed *exclusively* at the start
# of learning, and $C = 0$ switches that phase off. With it off, value-based HAT is the bonus alone, and the paper
# fixes the other actions' value by "(and the others to 0)". The library implements the value bonus and gives the
# other actions' value the name $C$, so that every method's prior is one formula:
#
# $$b(s, a) = B\,[a = \pi_{\text{tree}}(s)] + C\,[a \neq \pi_{\text{tree}}(s)] .$$
#
# At the paper's setting, $B = 1$ and $C = 0$, both readings give the same $Q_0$ and the same run; an exclusive
# execution phase is not implemented. HAT *initialises only* (no shaping), by the same Q-value reuse as RLfD
# (shaping): $Q(s, a) = \theta^\top\phi(s, a) + b(s, a)$ with $\theta_0 = 0$. `build_prior` makes the prior from a
# method and a demonstration, fitting the tree itself:

# %%
hat = rlfd_hat()
print(hat)
prior = build_prior(hat, demo, CARTPOLE.normalise)
print(prior)
some_states = fresh_states[:400:80]
theta_dot = STATE_NAMES.index("theta_dot")
print("\nθ̇ (normalised)   π_tree(s)   b(s, left)   b(s, right)   Φᴰ(s, left)   Φᴰ(s, right)")
for state, b, phi in zip(some_states, prior.values(some_states), nearest.values(some_states)):
    suggestion = ACTION_NAMES[int(tree.predict(state[np.newaxis])[0])]
    print(f"{state[theta_dot]:15.3f}   {suggestion:>9s}   {b[0]:10.0f}   {b[1]:11.0f}   "
          f"{phi[0]:11.4f}   {phi[1]:12.4f}")

# %% [markdown]
# Compare the two priors. HAT's is a hard step: 1 for the tree's action, 0 for the other, with the tree's one
# threshold deciding between them. $\Phi^D$ with the paper's σ = 0.2 is close to 1 for both actions everywhere the
# teacher went, and differs between them only slightly, by which action the nearest demonstrated samples took.
# Since HAT only initialises, it is policy-invariant (initialising is shaping with look-ahead advice, notebook 05):
# it converges to the optimal policy, whatever the tree says. The question is how fast.
#
# ## 3 · HAT live, and what $B$ and $C$ do
#
# Ten trials of 300 episodes, as in notebook 05, for HAT at the paper's setting and with other values of $B$ and
# $C$. Two comparisons help to read them: plain RL, and $\Phi^D$ used the way HAT uses its prior, to initialise
# only.
#
# **Predict, then run.** HAT gives the tree's action a head start of $B = 1$ and only initialises, so it keeps
# the optimal policy. Will it learn faster or slower than plain RL? And does it matter whether $B$ is 0.01 or 2?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# Slower, far slower, and $B$ hardly matters. In Cart Pole the true values of the two pushes are both close to 0
# and nearly equal wherever the pole can still be saved, so *any* bonus makes the tree's action the greedy one,
# and the agent follows a tree that balances about {{ in_charge['C4.5 tree (LfD)']:.0f }} steps until failures have
# driven the bonus down state by
# state. The next list says more.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
hat_variants = {"RL": rl(), "HAT, B = 1, C = 0 (paper)": hat, "HAT, B = 0.01": rlfd_hat(0.01, 0.0),
                "HAT, B = 2": rlfd_hat(2.0, 0.0), "HAT, B = C = 1 (no advice)": rlfd_hat(1.0, 1.0),
                "Φᴰ, initialise only": rlfd_shaping(PAPER_SIGMA["cartpole"], shape=False)}
hat_results = {label: live(method) for label, method in hat_variants.items()}
print(TABLE_HEADER)
for label, results in hat_results.items():
    print(summary_row(label, results.curves.mean(axis=1), results.final, results.final_explore))

# the list below, in numbers: the mean over learning of each variant, and what the prose says of them
speed = {label: results.curves.mean() for label, results in hat_results.items()}
assert speed["HAT, B = 1, C = 0 (paper)"] < 0.75 * speed["RL"]
assert max(abs(speed[label] - speed["HAT, B = 1, C = 0 (paper)"]) for label in ("HAT, B = 0.01", "HAT, B = 2")) < 40
assert abs(speed["HAT, B = C = 1 (no advice)"] - speed["RL"]) < 40
assert speed["Φᴰ, initialise only"] > 1.1 * speed["RL"], "much faster: by more than the course's 10% for 'much'"

# %% [markdown]
# * **HAT at the paper's setting learns far more slowly than plain RL.** The agent starts by following the tree,
#   which balances for about {{ in_charge['C4.5 tree (LfD)']:.0f }} steps, and has to unlearn its advice state by
#   state.
# * **$B$ hardly matters**, from 0.01 to 2. In Cart Pole the true values of the two actions are both close to 0
#   and nearly equal wherever the pole can still be saved (notebook 05, section 2), so *any* bonus makes the
#   tree's action the greedy one until failures drive its value down.
# * **$C = B$ removes the advice**: every action starts at 1, which is just a different optimistic initial value,
#   and learning looks like plain RL.
# * $\Phi^D$ used in the same way, initialising only, learns much *faster* than RL. Its advice between the two
#   actions is tiny, but it is the advice of the nearest demonstrated sample, which in section 1 balanced more than
#   twice as long as the tree (notebook 08 follows the two readings of a demonstration as it grows).
#
# ## 4 · Figure 1 complete
#
# The paper's Figure 1 has four methods: "RLfD (HAT) performs worse, as the demonstration is not sufficient to
# derive a meaningful classifier that summarizes the demonstrator's policy, as shown by the LfD performance in the
# graph." Live first (the same ten trials; RL and HAT are reused from above):

# %%
figure1_live = {"RL": hat_results["RL"], "RLfD (shaping)": live(rlfd_shaping(PAPER_SIGMA["cartpole"])),
                "RLfD (HAT)": hat_results["HAT, B = 1, C = 0 (paper)"]}
fig, ax = plt.subplots(figsize=(7.5, 4))
plot_learning_curves(figure1_live, ax, levels={"LfD": lfd_results},
                     title=f"live: {LIVE.n_trials} trials, 95% CI (curves smoothed over 10 episodes)")
ax.legend(frameon=False, loc="lower right")
plt.show()

# %% [markdown]
# And at the paper's scale, shipped with the package from `rlfd-teach reproduce cartpole-fig1` (100 trials, 1000
# episodes; regenerate with that command, and `--ship` to replace the copy read here). The figure also shows
# RLfD (shaping) with look-ahead advice, which is not in the paper (notebook 05):

# %%
figure1 = shipped.load("cartpole-fig1")


def plot_shipped(ax, data, label, window=10, **style):
    # A shipped mean curve and its 95% band, both smoothed over `window` episodes for readability.
    mean = smooth(data[f"{label}/mean_curve"], window)
    episodes = np.arange(1, mean.size + 1)
    (line,) = ax.plot(episodes, mean, label=label, color=colour(label), lw=1.5, **style)
    ax.fill_between(episodes, smooth(data[f"{label}/ci_low"], window), smooth(data[f"{label}/ci_high"], window),
                    color=line.get_color(), alpha=0.2, lw=0)


fig, ax = plt.subplots(figsize=(7.5, 4.2))
for label in ("RL", "RLfD (shaping)", "RLfD (HAT)"):
    plot_shipped(ax, figure1, label)
plot_shipped(ax, figure1, LOOK_AHEAD, ls="--")
lfd_mean, lfd_low, lfd_high = t_interval(figure1["LfD/average"])
ax.axhline(lfd_mean, color=colour("LfD"), ls="--", lw=1.4, label="LfD")
ax.axhspan(lfd_low, lfd_high, color=colour("LfD"), alpha=0.12, lw=0)
ax.set(xlabel="episode", ylabel="steps balanced", ylim=(0, 510),
       title=f"Figure 1: {figure1['meta']['scale']['n_trials']} trials, 95% CI (smoothed over 10 episodes)")
ax.legend(frameon=False, fontsize=8, loc="lower right")
ax.grid(alpha=0.3)
plt.show()

# %%
print(TABLE_HEADER)
for label in ("RL", "RLfD (shaping)", LOOK_AHEAD, "RLfD (HAT)", "LfD"):
    print(summary_row(label, figure1[f"{label}/average"], figure1[f"{label}/final"],
                      figure1[f"{label}/final_explore"]))


def as_results(data, label):
    # A method's shipped per-trial numbers as Results, each trial's curve replaced by its average over episodes.
    return Results(curves=data[f"{label}/average"].astype(float)[:, np.newaxis],
                   final=data[f"{label}/final"].astype(float), final_explore=data[f"{label}/final_explore"])


figure1_results = {label: as_results(figure1, label) for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD")}
claim_2 = [claim for claim in figure1_claims(figure1_results, "RLfD (shaping)") if claim.number == 2]
display(Markdown(claims_markdown("Figure 1, claim 2", claim_2, heading_level=3)))
tests = claim_2[0].tests
[hat_gap] = [test for name, test in tests.items() if name.startswith("shaping > HAT")]  # shaping − HAT
[lfd_poor] = [test for name, test in tests.items() if name.startswith("LfD <")]  # LfD below half the cap
# the paragraph below: claim 2 fails on its first half only (shaping ahead of HAT, but not significantly over the
# demonstrations), LfD poor; HAT's greedy final the weakest learner's, HAT below RL; and HAT's behaviour while
# learning (ε = 0.05) ahead of the paper's RLfD (shaping) at the end
shipped_mean = {label: {key: figure1[f"{label}/{key}"].mean() for key in ("average", "final", "final_explore")}
                for label in ("RL", "RLfD (shaping)", LOOK_AHEAD, "RLfD (HAT)", "LfD")}
assert not claim_2[0].held and lfd_poor["significant"]
assert hat_gap["difference"] > 0 and not hat_gap["significant"] and hat_gap["ci95"][0] < 0 < hat_gap["ci95"][1]
learners_final = [shipped_mean[label]["final"] for label in shipped_mean if label != "LfD"]
assert shipped_mean["RLfD (HAT)"]["final"] == min(learners_final)
assert shipped_mean["RLfD (HAT)"]["average"] < shipped_mean["RL"]["average"]
assert shipped_mean["RLfD (HAT)"]["final_explore"] > shipped_mean["RLfD (shaping)"]["final_explore"]
# HAT keeps improving (its mean curve rises from one hundred episodes to the next) and its curve is above the
# paper's RLfD (shaping) over the last few hundred episodes
hat_windows = figure1["RLfD (HAT)/mean_curve"].reshape(-1, 100).mean(axis=1)
assert np.all(np.diff(hat_windows) > 0)
assert figure1["RLfD (HAT)/mean_curve"][-300:].mean() > figure1["RLfD (shaping)/mean_curve"][-300:].mean()

# %% [markdown]
# The paper's second claim does **not** hold at its scale by the criterion fixed before the run, though its
# direction is right: HAT learns more slowly than RLfD (shaping), by {{ hat_gap['difference']:.0f }} steps per
# episode on average, but the test counts the {{ figure1['meta']['scale']['n_demos'] }} demonstrations, not
# the trials that reuse them, and over so few the difference's 95% interval, [{{ hat_gap['ci95'][0]:.0f }},
# {{ hat_gap['ci95'][1]:.0f }}], still includes 0 (Holm-adjusted p = {{ hat_gap['p_holm']:.2f }}). Its other half
# holds: LfD alone balances only about {{ shipped_mean['LfD']['average']:.0f }} of the 500 steps. HAT also falls
# well below plain RL, here and
# live, a comparison the paper's Figure 1 does not comment on, and its final greedy policies are the weakest of the
# learners after 1000 episodes ({{ shipped_mean['RLfD (HAT)']['final']:.0f }} of 500): the advice of a poor tree
# costs more than it gives when the learner trusts it wherever its own
# values are undecided. HAT does keep improving, though; it is policy-invariant, and by the last few hundred
# episodes its behaviour while learning has overtaken the paper's RLfD (shaping), whose fragile policy notebook 05
# explained.
#
# Both RLfD methods use the demonstration as a bias and learn from the true reward; they differ in how they read
# the demonstration. HAT summarises it *globally*, with one classifier for the whole state space; $\Phi^D$ uses
# every sample *locally*, in its neighbourhood. With 128 samples the local reading is the better one. Section 6 of
# the paper expects the balance to turn with longer demonstrations, which is Figure 2 and the next notebook.
#
# ## What you should now understand
#
# * LfD in the paper is a C4.5 tree fitted to the demonstrated (normalised) states and actions and executed as a
#   policy; from 128 steps the tree is one test on $\dot\theta$, and it balances about
#   {{ shipped_mean['LfD']['average']:.0f }} of 500 steps.
# * Value-based HAT initialises Q with $b(s, a) = B\,[a = \pi_{\text{tree}}(s)] + C\,[a \neq \pi_{\text{tree}}(s)]$
#   by Q-value reuse. $B = 1$ is the suggested action's value; the paper's $C = 0$ switches off HAT's phase of
#   exclusive tree execution, and the library reads $C$ as the other actions' value, which coincides at the
#   paper's setting.
# * HAT only initialises, so it keeps the optimal policy; but in Cart Pole, where the true values barely differ,
#   any bonus makes the learner follow the tree, and a poor tree slows learning below plain RL. $B$ hardly
#   matters; $C = B$ removes the advice.
# * Figure 1 complete: RL, RLfD (shaping) with and without look-ahead, RLfD (HAT) and LfD with 95% intervals over
#   100 trials; the paper's claim 2 (HAT worse than shaping, LfD poor) points the right way, but its first half is
#   not significant over the {{ figure1['meta']['scale']['n_demos'] }} demonstrations.
#
# **Now:** write the HAT prior and the t interval yourself in [exercises/07_hat](../exercises/07_hat.ipynb).
# **Next:** [08 · How much demonstration is enough?](08_how_much_demonstration.ipynb), Figure 2: demonstrations from
# 1 to 4096 steps, and the local and global uses of demonstrations.
