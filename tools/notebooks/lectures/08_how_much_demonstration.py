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
# *Generated from `tools/notebooks/lectures/08_how_much_demonstration.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 08_how_much_demonstration`; edits made only in this notebook are lost.*

# %% [markdown]
# # 08 · How much demonstration is enough?
#
# "To evaluate the effect of demonstration length on speed of learning and policy quality, we experimented with
# demonstrations ranging from just a single step, to demonstrations of 4096 steps" (section 5.1). Figure 2 of the
# paper plots, against the length on a log scale, (a) each learner's average performance over its 1000 learning
# episodes, "indicative of the speed of learning", and (b) the final performance of each method's policy. The
# paper reads it as follows: RLfD (shaping) "needs many fewer demonstrated samples to quickly learn good policies
# than RLfD (HAT), which requires more samples in order to derive a meaningful classifier"; "LfD on its own manages
# to build near-optimal policies only with the longest of demonstrations"; and "for the longest demonstrations,
# RLfD (shaping) is outperformed by RLfD (HAT) and LfD", which it explains by "the difference between using the
# demonstrations globally or locally".
#
# **Learning objectives.** After this notebook you can
# - read Figure 2: average performance over learning (speed) and final performance against the demonstration's
#   length, for RLfD (shaping), RLfD (HAT) and LfD;
# - tell the *local* reading of a demonstration ($\Phi^D$, the nearest sample) from the *global* one (the C4.5
#   tree), and say which wins at which length;
# - test the paper's claims 3 to 8 with criteria fixed in advance, for both readings of RLfD (shaping).
#
# **Prerequisites.** Notebooks [05](05_rlfd_shaping_on_cartpole.ipynb) (RLfD (shaping) and look-ahead advice),
# [06](06_c45_decision_trees.ipynb) (C4.5, LfD) and [07](07_hat.ipynb) (HAT, Figure 1); notebook 05's
# explanation of how a claim is tested. The [glossary](../docs/glossary.md) explains $\Phi^D$, look-ahead advice
# and HAT's $B$ and $C$; the paper is [Brys et al., IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# **Study time:** about 50 minutes: 40 of reading with the two predict-then-run questions, 10 with the dashboard.
# Run time: under a minute.
#
# This notebook:
#
# 1. looks at what demonstrations of 1 to 4096 steps contain, read locally (each sample in its neighbourhood, as
#    $\Phi^D$ does) and globally (one classifier for everything, as C4.5 does);
# 2. runs a small Figure 2 live;
# 3. reads the paper-scale Figure 2 shipped with the package and tests the paper's claims 3 to 8 about it, for the
#    paper's RLfD (shaping) and for the look-ahead variant of notebook 05;
# 4. discusses local against global use of demonstrations (section 6), and leaves you a dashboard to explore.
#
# The exercise, [exercises/08_how_much_demonstration](../exercises/08_how_much_demonstration.ipynb), has you write
# the statistics behind the claims.

# %%
import re

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from rlfd_teach import (PAPER_SIGMA, DemoPotential, Results, lfd, plot_against_length, record, rlfd_hat, rlfd_shaping,
                        run_trials, t_interval, train_cartpole_demonstrator)
from rlfd_teach.c45 import C45Classifier
from rlfd_teach.domains.cartpole import CARTPOLE, SPEC
from rlfd_teach import LOOK_AHEAD
from rlfd_teach.reproduce import (LONGEST_JUDGED, Scale, cartpole_demonstrations, claims_markdown, figure2_claims,
                                  shipped)

# %matplotlib inline
# (after the imports: rlfd_teach.reproduce selects matplotlib's file backend for the command line)
plt.rcParams.update({"figure.dpi": 90})
LIVE = Scale(n_trials=5, n_episodes=100)  # the paper's scale is Scale(): 100 trials × 1000 episodes per point
LIVE_LENGTHS = (1, 2, 4, 16, 128, 1024, 4096)

# %% [markdown]
# ## 1 · What a demonstration of $n$ steps contains
#
# The demonstrations are the paper's kind, recorded as `rlfd-teach reproduce cartpole-fig2` records them: $n$
# steps of the near-optimal RL teacher with 5% random moves. For five demonstrations of each length: does it show
# both actions at all? How much does $\Phi^D$ prefer one action over the other, in the median state of 2000 states
# of the teacher's new episodes? How large a tree does C4.5 grow from it? And how often, in those states, does each
# reading of the demonstration choose what the teacher chooses: the **local** reading, the action of the nearest
# demonstrated sample (which is $\arg\max_a \Phi^D(s, a)$, for any σ; notebook 04), and the **global** reading,
# the C4.5 tree's prediction (the LfD policy and HAT's suggestion; notebook 06 measures the tree as a policy)?
#
# **Predict, then run.** With a demonstration of **4** steps, which reading agrees with the teacher more often, the
# nearest sample or the tree? And with 4096 steps?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# With 4 steps the local reading, clearly: four samples already place one push on each side of the balance point,
# and the nearest sample weighs all four state variables, while C4.5's tree makes at most one test, on one
# variable. With 4096 steps the two are level, the tree a little ahead:
# it has the evidence to grow, and as a summary it is not thrown by the single random moves that the
# nearest-sample rule repeats in their neighbourhoods. (The numbers are under the next cell.)
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
teacher = train_cartpole_demonstrator(seed=LIVE.seed)
fresh = record(CARTPOLE, teacher, n_steps=2000, random_move_prob=0.0, seed=99)
fresh_states = CARTPOLE.normalise(fresh.states)
demonstrations = {length: cartpole_demonstrations(length, LIVE) for length in LIVE_LENGTHS}

print(f"{'length':>6s} {'both actions':>13s} {'|Φᴰ gap|':>9s} {'tree leaves':>12s} {'local agrees':>13s} "
      f"{'global agrees':>14s}")
agreement = {}  # length -> (local, global) agreement with the teacher
for length, demos in demonstrations.items():
    both, gap, leaves, local, global_ = [], [], [], [], []
    for demo in demos:
        states = CARTPOLE.normalise(demo.states)
        advice = DemoPotential(states, demo.actions, PAPER_SIGMA["cartpole"], n_actions=2).values(fresh_states)
        tree = C45Classifier().fit(states, demo.actions)
        both.append(len(np.unique(demo.actions)) == 2)
        gap.append(np.median(np.abs(advice[:, 1] - advice[:, 0])))
        leaves.append(tree.n_leaves_)
        local.append(np.mean(advice.argmax(axis=1) == fresh.actions))
        global_.append(np.mean(tree.predict(fresh_states) == fresh.actions))
    print(f"{length:6d} {sum(both):9d} of {len(demos)} {np.mean(gap):9.4f} {np.mean(leaves):12.1f} "
          f"{np.mean(local):13.0%} {np.mean(global_):14.0%}")
    agreement[length] = np.mean(local), np.mean(global_)
tree_leaves_at_4 = np.mean([C45Classifier().fit(CARTPOLE.normalise(demo.states), demo.actions).n_leaves_
                            for demo in demonstrations[4]])
# the prose: one step, a coin; local clearly ahead with four samples, where the tree makes at most one test; the
# global reading level with the local one, a little ahead, with the most
assert abs(agreement[1][0] - 0.5) < 0.1 and abs(agreement[1][1] - 0.5) < 0.1
assert agreement[4][0] > agreement[4][1] + 0.05 and tree_leaves_at_4 <= 2
assert 0 <= agreement[4096][1] - agreement[4096][0] < 0.03

# %% [markdown]
# * **One step shows one action**, and both readings then say "always push that way": they agree with the teacher
#   in {{ agreement[1][0]:.0% }} and {{ agreement[1][1]:.0% }} of its states, a coin. $\Phi^D$ of the
#   demonstrated action is then close to 1 everywhere the pole goes and that of the other action is 0, a gap of
#   almost 1. Two steps show both actions only sometimes; from four steps on every demonstration does, and the
#   gap becomes tiny: both actions have a demonstrated sample nearby, and the preference is a slight tilt.
# * **With a few samples the local reading is the better one.** Four samples already give the nearest-sample rule
#   a real idea of the teacher's policy ({{ agreement[4][0]:.0% }} agreement against the tree's
#   {{ agreement[4][1]:.0% }}), while C4.5 can make at most one test on so little evidence (its leaves need at
#   least two cases, and pruning removes splits it cannot trust): its trees have {{ tree_leaves_at_4:.0f }}
#   leaves on average, one threshold on one variable.
# * **With many samples the global reading catches up and passes**, narrowly: at 4096 steps the tree agrees in
#   {{ agreement[4096][1]:.0% }} of the states, the nearest sample in {{ agreement[4096][0]:.0% }}. The tree
#   grows with the evidence and, being a
#   summary, is not thrown by the single inconsistent samples the 5% random moves leave behind; the nearest-sample
#   rule repeats every one of them in its neighbourhood.
#
# Which of these matters for learning is what Figure 2 measures.
#
# ## 2 · Figure 2, small and live
#
# Five trials of 100 episodes for each learner and length (the paper: 100 trials of 1000 episodes, thirteen
# lengths): RLfD (shaping) as the paper describes it, the look-ahead variant of notebook 05, RLfD (HAT), and the
# LfD tree's policy (which does not learn; 20 episodes measure it). About 15 seconds:

# %%
live_methods = {"RLfD (shaping)": rlfd_shaping(PAPER_SIGMA["cartpole"]), LOOK_AHEAD: rlfd_shaping(PAPER_SIGMA["cartpole"], look_ahead=True),
                "RLfD (HAT)": rlfd_hat(), "LfD": lfd()}
live_results = {label: [run_trials(CARTPOLE, method, n_trials=LIVE.n_trials,
                                   n_episodes=LIVE.n_episodes if method.learn else 20, seed=LIVE.seed,
                                   demonstrations=demonstrations[length], progress=False)
                        for length in LIVE_LENGTHS]
                for label, method in live_methods.items()}

fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11.5, 4))
plot_against_length(LIVE_LENGTHS, {k: v for k, v in live_results.items() if k != "LfD"}, ax_a, metric="average",
                    title=f"(a) average over {LIVE.n_episodes} learning episodes")
plot_against_length(LIVE_LENGTHS, live_results, ax_b, metric="final", title="(b) final performance")
for ax in (ax_a, ax_b):
    ax.set_ylim(0, 520)
    ax.legend(frameon=False, fontsize=8)
fig.suptitle(f"live: {LIVE.n_trials} trials per point, 95% CI")
plt.show()

# %%
print(f"{'length':>36s}" + "".join(f"{length:>7d}" for length in LIVE_LENGTHS))
for metric in ("average", "final"):
    for label, per_length in live_results.items():
        values = [r.curves.mean() if metric == "average" else r.final.mean() for r in per_length]
        print(f"{label + ', ' + metric:36s}" + "".join(f"{value:7.0f}" for value in values))

# the paragraph below, at this scale: one sample, four samples, 4096 samples
live_final = {label: dict(zip(LIVE_LENGTHS, (r.final.mean() for r in per_length)))
              for label, per_length in live_results.items()}
assert live_final["RLfD (shaping)"][1] < min(live_final[LOOK_AHEAD][1], live_final["RLfD (HAT)"][1])
assert live_final["RLfD (shaping)"][4] > 2 * max(live_final["RLfD (HAT)"][4], live_final["LfD"][4])
assert min(live_final["RLfD (HAT)"][4096], live_final["LfD"][4096]) > live_final["RLfD (shaping)"][4096]
assert live_final[LOOK_AHEAD][4096] >= max(live_final["RLfD (HAT)"][4096], live_final["LfD"][4096]) - 5

# %% [markdown]
# Even at this scale the shape of Figure 2 appears. RLfD (shaping) learns well from four samples, where HAT and
# LfD, with trees of one or two leaves, get nowhere; HAT and LfD need hundreds to thousands of samples. At 4096
# steps LfD and HAT are near-optimal, and the paper's RLfD (shaping) falls behind them. Two things the paper does
# not show: with **one** sample the paper's RLfD (shaping) ends with the worst policy of the three learners, and
# the look-ahead variant does not fall behind at the longest demonstrations. Section 4 comes back to both. First,
# the paper's scale.
#
# ## 3 · The paper's scale
#
# The package ships `rlfd-teach reproduce cartpole-fig2` at the paper's scale: 13 lengths × 4 learners × 100
# trials of 1000 episodes, plus RL, about 5,300 trials. For each learner and length it keeps every trial's average
# and final performance. To regenerate (about 75 minutes of CPU with the look-ahead variant, some 40 minutes on
# two cores, as the README measured; more on a busy machine; trials are cached, so an interrupted run resumes where
# it stopped):
#
# ```bash
# rlfd-teach reproduce cartpole-fig2          # results/cartpole-fig2/: figure, curves, CSVs, summary.md
# rlfd-teach reproduce cartpole-fig2 --ship   # ... and replaces the copy these notebooks read
# ```
#
# Each trial's average over its learning episodes is all Figure 2(a) needs, so the shipped per-trial numbers can
# stand in for the learning curves: a `Results` whose "curve" is that one average gives the same means, intervals
# and claims as the full curves would.

# %%
figure2 = shipped.load("cartpole-fig2")
lengths = [int(length) for length in figure2["lengths"]]
print("scale:", figure2["meta"]["scale"], "| lengths:", lengths)


def per_length_results(data, label):
    # Shipped per-trial summaries as one Results per length (each trial's curve replaced by its average).
    return [Results(curves=average.astype(float)[:, np.newaxis], final=final.astype(float))
            for average, final in zip(data[f"{label}/average"], data[f"{label}/final"])]


def rl_results_of(data):
    # RL's shipped per-trial summaries as one Results (RL uses no demonstration: one for every length).
    return Results(curves=data["RL/average"].astype(float)[:, np.newaxis], final=data["RL/final"].astype(float))


learners = ("RLfD (shaping)", LOOK_AHEAD, "RLfD (HAT)", "LfD")
paper_scale = {label: per_length_results(figure2, label) for label in learners}

fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11.5, 4.2))
plot_against_length(lengths, {k: v for k, v in paper_scale.items() if k != "LfD"}, ax_a, metric="average",
                    title="(a) average performance over learning")
plot_against_length(lengths, paper_scale, ax_b, metric="final", title="(b) final performance")
for ax, rl_values in ((ax_a, figure2["RL/average"]), (ax_b, figure2["RL/final"])):
    mean, low, high = t_interval(rl_values.astype(float))
    ax.axhline(mean, color="#4c4c4c", ls=":", lw=1.4, label="RL")
    ax.axhspan(low, high, color="#4c4c4c", alpha=0.1, lw=0)
    ax.set_ylim(0, 520)
    ax.legend(frameon=False, fontsize=8)
fig.suptitle(f"Figure 2: {figure2['meta']['scale']['n_trials']} trials per point, 95% CI")
plt.show()

# %% [markdown]
# The paper's claims about Figure 2, each tested with the criterion fixed before any paper-scale run
# (`rlfd_teach/reproduce/cartpole_claims.py`, the same at every scale): once with the paper's RLfD (shaping) and
# once with the look-ahead variant standing for "RLfD (shaping)".
#
# **Predict, then run.** Claim 6 says that with the longest demonstrations HAT and LfD beat RLfD (shaping). The
# course judges every claim of Figure 2 at lengths up to {{ LONGEST_JUDGED }} steps, the longest the sensitivity study
# of notebook 10 runs, so that one claim has one criterion wherever it is tested; the figure still draws 4096. In
# section 2's live run, the paper's RLfD (shaping) ended at 4096 steps below HAT and LfD, the look-ahead variant level
# with them. At the paper's scale, 100 trials per point and judged at {{ LONGEST_JUDGED }} steps, will claim 6 hold for
# either?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# For neither, by its criterion, which asks that *both* HAT and LfD beat shaping by at least 1% of the cap
# (5 steps), significantly over the demonstrations. At the judged length HAT is level with both readings of shaping,
# and LfD is behind them. The live run's gap belongs to the longest demonstrations only: twenty times as many trials
# leave the paper's RLfD (shaping) a few steps behind HAT and LfD at 4096 steps, beyond the judged lengths.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
rl_results = rl_results_of(figure2)
readings = {"RLfD (shaping)": "RLfD (shaping) as the paper describes it",
            LOOK_AHEAD: "RLfD (shaping) with look-ahead advice"}
verdicts = {}
for shaping, reading in readings.items():
    claims = figure2_claims(lengths, paper_scale, shaping, rl=rl_results)
    display(Markdown(claims_markdown(f"Figure 2's claims: {reading}", claims, heading_level=3)))
    verdicts[shaping] = {claim.number: claim for claim in claims}

# %% jupyter={"outputs_hidden": true}
# Every number the next paragraphs quote, from the shipped results
cap = SPEC.max_steps
final_at = {label: dict(zip(lengths, (float(r.final.mean()) for r in results)))
            for label, results in paper_scale.items()}
average_at = {label: dict(zip(lengths, (float(r.curves.mean()) for r in results)))
              for label, results in paper_scale.items()}
paper_reading, look_ahead = verdicts["RLfD (shaping)"], verdicts[LOOK_AHEAD]
from_four = [average_at["RLfD (shaping)"][n] for n in lengths if n >= 4]
near_optimal = {label: min(n for n in lengths if final_at[label][n] >= 0.95 * cap) for label in learners}


def test_of(claim, start):
    # The one test of a claim whose name starts with `start` (the names end in the length they test).
    [test] = [test for name, test in claim.tests.items() if name.startswith(start)]
    return test


at_longest = {label: {rival: test_of(verdicts[label][6], f"{rival} > shaping") for rival in ("RLfD (HAT)", "LfD")}
              for label in readings}
much_faster = {label: test_of(verdicts[label][5], "shaping > 1.1 × RL") for label in readings}
hat_over_lfd = {int(re.search(r"(\d+)[- ]step", name).group(1)): test for name, test in paper_reading[7].tests.items()}
hat_not_better = [length for length, test in hat_over_lfd.items() if not test["significant"]]
print(f"paper's RLfD (shaping), average over learning from 4 steps on: {min(from_four):.0f} to {max(from_four):.0f}")
print(f"shortest length with a near-optimal final policy (≥ 95% of the cap): {near_optimal}")
for label in readings:
    print(f"at {LONGEST_JUDGED} steps, against {label}: " + "; ".join(
        f"{rival} ahead by {test['difference']:.1f} steps [{test['ci95'][0]:.1f}, {test['ci95'][1]:.1f}]"
        for rival, test in at_longest[label].items()))
print(f"HAT's final policy beats LfD's significantly at every length below LfD's near-optimal one but {hat_not_better}")
# claim 7 again, with three times as many demonstrations per length: the powered replication
powered = shipped.load("cartpole-fig2.30demos")
n_powered = powered["meta"]["scale"]["n_demos"]
powered_7 = {claim.number: claim for claim in figure2_claims(
    lengths, {label: per_length_results(powered, label) for label in learners}, "RLfD (shaping)",
    rl=rl_results_of(powered), n_demos=n_powered)}[7]
powered_gap = test_of(powered_7, f"HAT > LfD + SESOI (final, {max(hat_over_lfd)}-step")
print(f"with {n_powered} demonstrations, HAT − LfD at {max(hat_over_lfd)} steps: {powered_gap['difference']:+.1f} "
      f"[{powered_gap['ci95'][0]:+.1f}, {powered_gap['ci95'][1]:+.1f}], Holm p = {powered_gap['p_holm']:.2g}")
# the verdicts the paragraphs below are written for (a new verdict needs new words)
assert {n: claim.held for n, claim in paper_reading.items()} == {3: False, 4: True, 5: False, 6: False, 7: False,
                                                                  8: False}
assert {n: claim.held for n, claim in look_ahead.items()} == {3: True, 4: True, 5: False, 6: False, 7: False, 8: False}
assert paper_reading[3].evidence["smallest length, shaping"] is None
assert near_optimal["RLfD (shaping)"] == near_optimal[LOOK_AHEAD] == look_ahead[3].evidence["smallest length, shaping"]
lfd_near_optimal = paper_reading[4].evidence["lengths where LfD is near-optimal"]
assert lfd_near_optimal == [n for n in lengths if near_optimal["LfD"] <= n <= LONGEST_JUDGED]
assert much_faster["RLfD (shaping)"]["difference"] < 0 < much_faster[LOOK_AHEAD]["difference"]
assert much_faster[LOOK_AHEAD]["mean_a"] < 1.1 * much_faster[LOOK_AHEAD]["mean_b"]
# claim 6 at the judged length: HAT level with both readings, LfD behind; the paper's reading falls behind HAT and LfD
# only at 4096 steps
for label in readings:
    assert abs(at_longest[label]["RLfD (HAT)"]["difference"]) < 5 and at_longest[label]["LfD"]["difference"] < 0
    assert not any(test["significant"] for test in at_longest[label].values())
assert 0 < min(final_at["RLfD (HAT)"][4096], final_at["LfD"][4096]) - final_at["RLfD (shaping)"][4096] < 10
assert hat_not_better == [max(hat_over_lfd)]  # only the longest length tested
assert powered_7.held and powered_gap["significant"] and n_powered > figure2["meta"]["scale"]["n_demos"]
assert final_at["RLfD (shaping)"][2] < final_at[LOOK_AHEAD][2] < 0.95 * cap
# section 4: with one sample every reading stays far below RL over learning, the paper's never recovers; the local
# bias (look-ahead) ahead of the global one (HAT) up to some length, level beyond
rl_average = figure2["RL/average"].mean()
assert max(average_at[label][1] for label in (*readings, "RLfD (HAT)")) < 0.7 * rl_average
assert final_at["RLfD (shaping)"][1] < 20 < final_at["RLfD (HAT)"][1] < final_at[LOOK_AHEAD][1]
local_ahead = [n for n in lengths if average_at[LOOK_AHEAD][n] > average_at["RLfD (HAT)"][n] + 5]
assert local_ahead == [n for n in lengths if n <= max(local_ahead)]
assert all(abs(average_at[LOOK_AHEAD][n] - average_at["RLfD (HAT)"][n]) <= 5 for n in lengths if n > max(local_ahead))

# %% [markdown]
# What the paper's scale says (`docs/reproduction.md` tabulates every point), each claim tested over the
# {{ figure2['meta']['scale']['n_demos'] }} demonstrations of a length (each used in
# {{ figure2['meta']['scale']['n_trials'] // figure2['meta']['scale']['n_demos'] }} trials), Holm-adjusted within
# Figure 2:
#
# * **Claim 3 does not hold for the paper's RLfD (shaping).** Its average performance over learning stays between
#   about {{ min(from_four):.0f }} and {{ max(from_four):.0f }} steps from 4 demonstrated steps on (notebook 05's
#   fragile policy), so it never reaches the "learning quickly" level, 90% of the best average
#   ({{ paper_reading[3].evidence['threshold (steps per episode)']:.0f }} steps), which HAT reaches at
#   {{ paper_reading[3].evidence['smallest length, HAT'] }} steps. **With look-ahead advice it holds**: RLfD
#   (shaping) learns quickly from {{ look_ahead[3].evidence['smallest length, shaping'] }} demonstrated steps,
#   {{ paper_reading[3].evidence['smallest length, HAT'] // look_ahead[3].evidence['smallest length, shaping'] }}
#   times fewer than HAT needs.
# * **Claim 4 holds**: LfD's final policy is near-optimal only from {{ near_optimal['LfD'] }} steps on.
# * **Claim 5 does not hold** as a whole sentence, for either reading. Its first half does: from
#   {{ near_optimal['RLfD (shaping)'] }} demonstrated steps on, RLfD (shaping)'s final policy is near-optimal, with
#   {{ near_optimal['LfD'] // near_optimal['RLfD (shaping)'] }} times fewer samples than LfD needs. Its second half,
#   "much faster than RL" at that length, does not: the paper's reading averages
#   {{ much_faster['RLfD (shaping)']['mean_a']:.0f }} steps per episode over learning there against RL's
#   {{ much_faster['RLfD (shaping)']['mean_b']:.0f }}, the look-ahead variant
#   {{ much_faster[LOOK_AHEAD]['mean_a']:.0f }}, faster than RL but by less than the 10% of "much".
# * **Claim 6 does not hold** by its criterion, which asks that HAT *and* LfD beat shaping at
#   {{ LONGEST_JUDGED }} steps by at least 5 steps. Against the paper's RLfD (shaping) HAT's final policy is ahead by
#   {{ at_longest['RLfD (shaping)']['RLfD (HAT)']['difference']:.1f }} steps (95% interval over the demonstrations
#   [{{ at_longest['RLfD (shaping)']['RLfD (HAT)']['ci95'][0]:.1f }},
#   {{ at_longest['RLfD (shaping)']['RLfD (HAT)']['ci95'][1]:.1f }}]) and LfD's by
#   {{ at_longest['RLfD (shaping)']['LfD']['difference']:.1f }}: level, and behind. Against the look-ahead variant
#   the differences are {{ at_longest[LOOK_AHEAD]['RLfD (HAT)']['difference']:.1f }} and
#   {{ at_longest[LOOK_AHEAD]['LfD']['difference']:.1f }} steps. Only at 4096 steps, beyond the judged lengths, does
#   the paper's RLfD (shaping) end below both ({{ final_at['RLfD (shaping)'][4096]:.1f }} steps against HAT's
#   {{ final_at['RLfD (HAT)'][4096]:.1f }} and LfD's {{ final_at['LfD'][4096]:.1f }}).
# * **Claim 7 does not hold**, narrowly: HAT's final policy is better than LfD's alone at every length where LfD is
#   not yet near-optimal, significantly so except at {{ hat_not_better[0] }} steps, where
#   {{ figure2['meta']['scale']['n_demos'] }} demonstrations cannot show the difference. With
#   {{ n_powered }} demonstrations per length (the powered replication, `cartpole-fig2.30demos`) they can: at
#   {{ hat_not_better[0] }} steps HAT's final policy is ahead by {{ powered_gap['difference']:+.1f }} steps
#   [{{ powered_gap['ci95'][0]:+.1f }}, {{ powered_gap['ci95'][1]:+.1f }}] (Holm p =
#   {{ powered_gap['p_holm']:.2g }}), and claim 7 holds.
# * **Claim 8, "two demonstrated samples suffice", does not hold**: a two-step demonstration sometimes shows only one
#   action (section 1), and the final policies of the 2-step trials average
#   {{ final_at['RLfD (shaping)'][2]:.0f }} steps (the paper's reading) and {{ final_at[LOOK_AHEAD][2]:.0f }}
#   (look-ahead), below the near-optimal level of 95% of the cap.
#
# ## 4 · Local and global use of demonstrations
#
# Section 6 of the paper: "RLfD (shaping) appeared to be better at exploiting the limited and inconsistent
# information provided by the demonstrations, by using each demonstrated sample locally. When enough
# demonstrations are available on the other hand, summarizing them in a global way can be more beneficial." The
# paper explains HAT's and LfD's lead at 4096 steps by "C4.5 smoothing out the inconsistencies present in the
# demonstrations (5% random moves), while RLfD (shaping) uses each sample individually, and comparatively suffers
# from the accumulation of inconsistent data in longer demonstrations", as Sammut et al. (2002) saw C4.5 "clean up"
# the corrections of human pilots.
#
# Section 1 supports part of that story: the global reading does overtake the local one as demonstrations grow.
# The learners' results add two observations.
#
# **One sample.** A one-step demonstration shows one action $a^d$, so $\Phi^D(s, a^d) > 0$ everywhere and
# $\Phi^D(s, a) = 0$ for the other action: the advice is "always push the same way", and with σ = 0.2 its size is
# close to 1 in the whole region the pole visits. An agent that acts on its shaped $Q \approx Q^* - \Phi^D$ is
# pushed towards the *other* action everywhere, the one that was never demonstrated, and in Cart Pole pushing the
# same way all the time drops the pole in about ten steps, whichever way it is. At the paper's scale its final
# policy, after 1000 episodes, balances {{ final_at['RLfD (shaping)'][1]:.0f }} steps. Acting on $Q + \Phi^D$
# instead, the look-ahead agent starts out pushing the demonstrated way, which is just as bad, but its values are
# not biased against the truth, and it learns: its final policies average {{ final_at[LOOK_AHEAD][1]:.0f }} steps.
# HAT with a one-step demonstration gives the same advice (its tree has a single leaf: "always push the
# demonstrated way") and only initialises, the policy-invariant form; it recovers too, to
# {{ final_at['RLfD (HAT)'][1]:.0f }}. All three stay far below plain RL's {{ rl_average:.0f }} steps per episode
# over learning: one-sided advice
# is bad advice however it is used, but only the paper's reading never gets over it.
#
# **The longest demonstrations.** The look-ahead variant uses every sample just as locally as the paper's RLfD
# (shaping), the same $\Phi^D$ with the same random moves in it, yet it does not fall behind HAT or LfD at 4096
# steps. So the accumulation of inconsistent samples cannot be the whole reason the paper's learner is a few steps
# behind there (not significantly, section 3). What the look-ahead variant does not share is notebook 05's
# mechanism: an agent acting on its shaped
# values $Q \approx Q^* - \Phi^D$ leans, wherever the true values of the two pushes are nearly equal, towards the
# action *opposite* to the nearest demonstrated sample's. A plausible reason for the small shortfall at 4096 steps
# is that this lean is more often wrong the better the demonstration: the nearest-sample rule agrees with the
# teacher more often as the demonstration grows (section 1), so its opposite disagrees more often.
#
# What remains of section 6's argument is the part section 1 showed directly: with enough samples the global
# summary catches up with the local reading and passes it, and by itself the tree becomes a near-optimal policy
# (LfD, from {{ near_optimal['LfD'] }} steps on). But the RLfD methods do not execute the demonstration's policy;
# they learn from the
# reward and use the demonstration as a bias. For them the local bias is better than the global one at every
# length up to {{ max(local_ahead) }} steps and level with it beyond, provided the agent acts on $Q + \Phi^D$.
#
# ## 5 · Explore
#
# The dashboard runs the paper's four methods on Cart Pole for a demonstration length, a demonstrator and a σ you
# choose (a few trials, a few hundred episodes; runs are cached, so repeating one is instant), and draws the
# learning curves with 95% bands: Figure 1 at any point of Figure 2's x axis. Tick **RLfD (shaping, look-ahead)**
# too, the course's main finding (notebook 05): shaping with the agent acting on $Q + \Phi^D$. Try a 2-step and a
# 4096-step demonstration, or the hand-coded controller as the teacher. It needs a live kernel: run the cell. The
# still picture above the live widget is what it shows after one run with look-ahead ticked and 100 episodes, so
# that a reader of the stored notebook sees it too.

# %%
from IPython.display import display

from rlfd_teach.widgets import learning_curve_dashboard, static_picture

dashboard = learning_curve_dashboard()
dashboard.method_boxes[LOOK_AHEAD].value = True
dashboard.episodes.value = 100
dashboard.run()
display(static_picture(dashboard))
plt.show()

# %% tags=["nbval-ignore-output"]
dashboard.widget

# %% [markdown]
# ## What you should now understand
#
# * Figure 2 plots each method's average performance over learning (speed) and final performance against the
#   demonstration length, 1 to 4096 steps, log scale, with 95% intervals over 100 trials per point.
# * A demonstration can be read locally (each sample in its neighbourhood: $\Phi^D$, the nearest-sample rule) or
#   globally (one classifier: the C4.5 tree of LfD and HAT). Local reading works from a handful of samples; the
#   global one needs hundreds or thousands, and then summarises better, smoothing out the random moves.
# * At the paper's scale, RLfD (shaping) reaches near-optimal final policies from
#   {{ near_optimal['RLfD (shaping)'] }} demonstrated steps, where HAT needs {{ near_optimal['RLfD (HAT)'] }} and LfD
#   {{ near_optimal['LfD'] }}. As the paper describes it, RLfD (shaping) does not learn quickly at any length,
#   collapses with a one-step demonstration and is a few steps behind HAT at 4096 steps, within the noise; with
#   look-ahead advice it learns quickly from {{ look_ahead[3].evidence['smallest length, shaping'] }} steps,
#   recovers from one-step demonstrations, and is level with HAT and LfD at 4096 steps, so
#   the accumulation of inconsistent samples is not what costs the paper's learner there.
# * Every claim is a test with a criterion fixed in advance: a smallest length that reaches a threshold, a
#   one-sided test over the demonstrations at α = 0.05 (Holm-adjusted within the figure, with a 5-step margin), a
#   near-optimal level of 95% of the cap.
#
# **Now:** compute the average performance with its interval, the smallest sufficient length and the Welch test
# yourself in [exercises/08_how_much_demonstration](../exercises/08_how_much_demonstration.ipynb).
# **Next:** [09 · Mario](09_mario.ipynb) moves to the paper's second domain (section 5.2), where demonstrators
# differ in kind: a suboptimal RL agent, a hand-coded agent, a human, a near-optimal RL agent.
