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
# *Generated from `tools/notebooks/lectures/10_beyond_the_paper.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 10_beyond_the_paper`; edits made only in this notebook are lost.*

# %% [markdown]
# # 10 · Beyond the paper
#
# The paper ends with a discussion of its own method (section 6): RLfD (shaping) "appeared to be better at
# exploiting the limited and inconsistent information provided by the demonstrations, by using each demonstrated
# sample locally", but it is "not yet an off-the-shelf solution, but rather one requiring some tuning": Σ, "the
# scaling of the potential function (always 1 in our experiments)", and whether to "shape, initialize or both" are
# free choices, and computing $\Phi^D$ naively is slow. It proposes k-d trees, discarding similar samples, and
# "ensemble techniques [...] learning in parallel with multiple differently configured shapings and
# initializations [Brys et al., 2014; Harutyunyan et al., 2015]"; section 7 adds "combining multiple shapings
# [...] to combine demonstrations from multiple teachers".
#
# This last notebook tries each of those ideas at a small scale, live, with 95% confidence intervals over 10
# trials (wide intervals: these are experiments to start from, not verdicts); its section 7 reads the shipped
# paper-scale sensitivity study and its hold-out instead.
#
# **Learning objectives.** After this notebook you can
# - measure how *consistent* a demonstration is, and say why a global summary (C4.5) suffers from inconsistency
#   more than a local potential used as a bias;
# - compute $\Phi^D$ exactly with a k-d tree, and say what discarding similar samples costs;
# - judge the paper's free parameters (the scale of $\Phi^D$, σ, shape / initialise / both) against the size of a
#   task's values, and set up a first ensemble experiment of your own;
# - say which of the paper's unstated choices its Cart Pole conclusions turn on, and how a sensitivity study with
#   criteria fixed in advance finds out.
#
# **Prerequisites.** The whole course, in particular notebooks [05](05_rlfd_shaping_on_cartpole.ipynb)
# (initialise vs shape, look-ahead advice), [08](08_how_much_demonstration.ipynb) (local and global readings) and
# [09](09_mario.ipynb) (MiniMario). The [glossary](../docs/glossary.md) explains the course's terms; the paper is
# [Brys et al., IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# **Study time:** about 75 minutes (+15 optional) of reading with the three predict-then-run questions; the optional
# 15 are for recording demonstrations of your own. There is no exercise, but every section ends in an experiment to
# extend.
#
# 1. your own demonstrations, in Cart Pole and in MiniMario, and how consistent they are;
# 2. inconsistent and suboptimal demonstrators: local ($\Phi^D$) against global (C4.5) use of a demonstration;
# 3. computing $\Phi^D$ fast: the k-d tree, and discarding similar samples;
# 4. the free parameters: the scale of $\Phi^D$ and σ;
# 5. shaping, initialising, or both, and look-ahead advice;
# 6. a small ensemble of potentials;
# 7. which unstated choices decide the Cart Pole results (the sensitivity study);
# 8. dynamic potentials, and a reading list.
#
# Run time: about a minute (MiniMario's compiled learner does 300 episodes in a fraction of a second).

# %%
import time

import matplotlib.pyplot as plt
import numpy as np

from rlfd_teach import (PAPER_SIGMA, DemoPotential, colour, hand_coded_cartpole, lfd, record, rl, rlfd_shaping,
                        run_trials, smooth, t_interval)
from rlfd_teach.demonstrators.mario import demonstrations, paper_demonstrators, play_run
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.domains.mario import MARIO, SPEC
from rlfd_teach.experiments.mario import prior_table

# %matplotlib inline
plt.rcParams.update({"figure.dpi": 80})
LEVEL = SPEC.level()
N_TRIALS, N_EPISODES, SEED = 10, 300, 2015
PAPER_SHAPING = rlfd_shaping(PAPER_SIGMA["mario"], initialise=True, shape=False)  # Mario: initialise only (section 5.2)


def ci_text(values):
    # "mean [low, high]": the mean over trials with its 95% Student-t interval
    mean, low, high = t_interval(np.asarray(values, dtype=float))
    return f"{mean:7.1f} [{low:7.1f}, {high:7.1f}]"


def mario_trials(method, tables, n_trials=N_TRIALS, n_episodes=N_EPISODES, seed=SEED):
    # Trial i: tabular Q(λ) on MiniMario with the prior table tables[i % len(tables)] as b(s, a) (Q₀ = b when the
    # method initialises): run_trials takes the tables as the prior itself. Returns each trial's points per
    # episode, and its greedy final points (one episode: the game is deterministic).
    results = run_trials(MARIO, method, n_trials, n_episodes, seed=seed, prior=tables, eval_episodes=1, progress=False)
    return results.curves, results.final


def row(label, curves, finals):
    return f"{label:40s} {ci_text(curves.mean(axis=1))}   {ci_text(finals)}"


HEADER = f"{'':40s} {'average over learning':>25s}   {'greedy final':>25s}"

# %% [markdown]
# ## 1 · Your own demonstrations
#
# The paper's human demonstrator is its most interesting one: "Humans are very different from the student agent in
# internal representation and capabilities [...] resulting in very inconsistent demonstrations." The course has two
# recorders; both need a live kernel (run the cells), and both give a `Demonstration` that every learner of the
# course accepts:
#
# * **Cart Pole**, `rlfd_teach.widgets.demonstration_recorder()`: one push per step (buttons, or keys `a` / `d`),
#   as in notebook 05;
# * **MiniMario**, `rlfd_teach.widgets.mario_player()`: 12 action buttons, one tick (or a few) per press, as in
#   notebook 09.
#
# Above each live widget, a still picture of its first state, for readers of the stored notebook.

# %%
from IPython.display import display

from rlfd_teach.widgets import demonstration_recorder, mario_player, static_picture

recorder = demonstration_recorder(seed=0)
display(static_picture(recorder))
plt.show()

# %% tags=["nbval-ignore-output"]
recorder.widget

# %%
player = mario_player()
display(static_picture(player))
plt.show()

# %% tags=["nbval-ignore-output"]
player.widget


# %% [markdown]
# **How consistent is a demonstration?** One simple measure: for each demonstrated sample, find the *nearest other*
# sample (in the normalised state space $\Phi^D$ uses) and ask whether it shows the same action. A consistent
# teacher acts alike in alike states; a teacher who hesitates, corrects and overreacts does not. Your recordings
# next to Cart Pole's hand-coded controller with 0%, 5% (the paper's footnote 3) and 30% random moves, and to one
# run of two MiniMario demonstrators (a recording with fewer than 20 steps is skipped):

# %%
def consistency(states, actions):
    # The share of samples whose nearest other sample shows the same action (leave-one-out 1-NN agreement).
    distances = ((states[:, np.newaxis, :] - states[np.newaxis, :, :]) ** 2).sum(axis=2)
    np.fill_diagonal(distances, np.inf)
    return float(np.mean(actions[distances.argmin(axis=1)] == actions))


mario_teachers = paper_demonstrators(SPEC)
teachers = {f"Cart Pole, hand-coded, {p:.0%} random moves": (CARTPOLE, record(
    CARTPOLE, hand_coded_cartpole, n_steps=256, random_move_prob=p, seed=0)) for p in (0.0, 0.05, 0.3)}
if recorder.state.n_steps >= 20:
    teachers["Cart Pole, your recording"] = (CARTPOLE, recorder.demonstration())
for label in ("near-optimal RL", "simulated human"):
    teachers[f"MiniMario, {label}, one run"] = (MARIO, play_run(mario_teachers[label], LEVEL, seed=0).demonstration)
if player.state.n_steps >= 20:
    teachers["MiniMario, your recording"] = (MARIO, player.demonstration())
shares = {}  # teacher -> consistency
for label, (domain, demo) in teachers.items():
    share = consistency(domain.normalise(demo.states), demo.actions)
    shares[label] = share
    print(f"{label:46s} {len(demo):4d} steps, consistency {share:.0%}")
# the prose: random moves lower the consistency; the simulated human is the less consistent MiniMario teacher
cartpole_shares = [shares[f"Cart Pole, hand-coded, {p:.0%} random moves"] for p in (0.0, 0.05, 0.3)]
assert cartpole_shares == sorted(cartpole_shares, reverse=True)
assert shares["MiniMario, simulated human, one run"] < shares["MiniMario, near-optimal RL, one run"]

# %% [markdown]
# Random moves lower the consistency roughly in proportion (a random push agrees with its neighbour half of the
# time). In MiniMario a run revisits its abstract states, so the nearest other sample is often the *same* state,
# and the measure asks whether the teacher chose the same action there again: the simulated human, which keeps
# each decision for a reaction time and draws its margins anew, is the less consistent. A first human recording
# usually lands well below the controllers: people push in bursts and correct late.
#
# ## 2 · Inconsistent and suboptimal demonstrators
#
# Section 5.1 explains Figure 2(b) by "C4.5 smoothing out the inconsistencies present in the demonstrations (5%
# random moves), while RLfD (shaping) uses each sample individually", "the difference between using the
# demonstrations globally or locally"; section 6 concludes that shaping exploits "limited and inconsistent
# information" better, while "when enough demonstrations are available [...] summarizing them in a global way can
# be more beneficial". In MiniMario we can make a good teacher inconsistent on purpose: the near-optimal RL agent
# of notebook 09, whose every action is replaced by a random one with probability $p$. Ten single-run
# demonstrations per $p$; LfD executes the C4.5 tree of each, RLfD (shaping) initialises with $\Phi^D$ (σ = 0.5).
#
# **Predict, then run.** As $p$ grows from 0 to 0.5, the teacher's runs lose about half their points. What happens
# to LfD's tree, and what to RLfD (shaping)? Will shaping still beat plain RL when half the teacher's actions are
# random?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# With a clean teacher the tree nearly matches it (the ten runs are one and the same, and the tree copies that
# run); with only 5% random moves it collapses to a small fraction of the teacher's points, and at $p = 0.5$ it
# falls below zero: it copies the random moves. RLfD (shaping) gains most from the clean teacher, about a third more points
# per episode than RL, and degrades gracefully: with half the actions random it is still above RL. A bias is
# corrected by the reward; an imitation is not.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
near_optimal, suboptimal = mario_teachers["near-optimal RL"], mario_teachers["suboptimal RL"]
lines = [f"{'random moves p':>14s} {'teacher points':>26s} {'LfD final':>26s} {'shaping, average':>26s}"]
noisy, lfd_final_by_p, teacher_points_by_p = {}, {}, {}
for p in (0.0, 0.05, 0.25, 0.5):
    runs = [play_run(near_optimal, LEVEL, seed=int(s), random_move_prob=p)
            for s in np.random.SeedSequence([SEED, 1]).generate_state(10)]
    demos = [r.demonstration for r in runs]
    lfd_results = run_trials(MARIO, lfd(), n_trials=N_TRIALS, n_episodes=1, seed=SEED, demonstrations=demos,
                             progress=False)
    noisy[p] = mario_trials(PAPER_SHAPING, [prior_table(PAPER_SHAPING, d) for d in demos])
    lfd_final_by_p[p], teacher_points_by_p[p] = lfd_results.final.mean(), np.mean([r.points for r in runs])
    lines.append(f"{p:14.2f} {ci_text([r.points for r in runs]):>26s} {ci_text(lfd_results.final):>26s} "
                 f"{ci_text(noisy[p][0].mean(axis=1)):>26s}")
rl_curves, rl_finals = mario_trials(rl(), [np.zeros((MARIO.n_states, MARIO.n_actions))])
lines.append(f"{'RL, no demonstration':>14s} {'':26s} {'':26s} {ci_text(rl_curves.mean(axis=1)):>26s}")
print("\n".join(lines))
rl_average = rl_curves.mean()
shaping_average = {p: curves.mean() for p, (curves, _) in noisy.items()}
# the prose: a third more than RL with the clean teacher, still above RL at p = 0.5, the tree far below its teacher
assert 0.25 <= shaping_average[0.0] / rl_average - 1 <= 0.45 and shaping_average[0.5] >= rl_average
# the prose: the tree nearly matches a clean teacher, collapses with 5% random moves, is below zero at p = 0.5
assert lfd_final_by_p[0.0] > 0.9 * teacher_points_by_p[0.0]
assert lfd_final_by_p[0.05] < 0.25 * teacher_points_by_p[0.05] and lfd_final_by_p[0.5] < 0

# %% [markdown]
# The tree imitates, and imitation from a single run is brittle. The clean near-optimal run (with $p = 0$ the ten
# runs are one and the same: the greedy teacher and the game are deterministic) is copied almost exactly: the tree
# replays the teacher's path. But 5% random moves are enough to ruin it: one run visits only about a hundred
# abstract states, the random moves put the teacher in states it then leaves at once, the tree must generalise
# from those, and one wrong action in a state the agent keeps returning to (in front of a pipe) ruins the episode.
# With more random moves the tree copies them and falls further. RLfD (shaping) learns from
# the game's points and uses the demonstration only as its starting bias: it gains most from the clean teacher
# (about a third more points per episode than RL over these 300 episodes) and degrades gracefully, still at or
# above RL when half of the teacher's actions are random. This is the paper's argument for using demonstrations
# as a heuristic rather than as the policy.
#
# ## 3 · Computing $\Phi^D$ fast
#
# "Instead of calculating the Gaussian for each demonstrated state-action pair, one can store the demonstrations in
# a k-d tree and quickly find the closest demonstration" (section 6). The Gaussian is monotone in the distance, so
#
# $$\Phi^D(s, a) = \max_{(s^d, a)} e^{-\lVert s - s^d\rVert^2 / 2\sigma} = e^{-\min_{(s^d, a)} \lVert s - s^d\rVert^2 / 2\sigma}:$$
#
# one nearest-neighbour query among the samples of action $a$ gives $\Phi^D$ *exactly*. The library's
# `DemoPotential` has both: `values(states)` computes every Gaussian with NumPy, `table(states)` searches one k-d
# tree per action (`rlfd_teach.priors.kdtree`), as the learners' kernels do at every step. On a 4096-step Cart Pole demonstration and 20,000 query states (the timings depend on your machine):

# %% tags=["nbval-ignore-output"]
long_demo = record(CARTPOLE, hand_coded_cartpole, n_steps=4096, random_move_prob=0.05, seed=1)
demo_states, demo_actions = CARTPOLE.normalise(long_demo.states), long_demo.actions
queries = np.random.default_rng(0).random((20_000, 4))
potential = DemoPotential(demo_states, demo_actions, sigma=0.2, n_actions=2)
potential.table(queries[:10])  # compile the k-d search once

started = time.perf_counter()
by_formula = potential.values(queries)  # every Gaussian, then the max (NumPy)
formula_seconds = time.perf_counter() - started
started = time.perf_counter()
by_tree = potential.table(queries)  # one nearest-neighbour search per action (the learners' kernel)
tree_seconds = time.perf_counter() - started
print(f"largest difference: {np.abs(by_formula - by_tree).max():.1e}")
print(f"the formula: {formula_seconds:.2f} s; the k-d trees: {tree_seconds:.3f} s "
      f"({formula_seconds / tree_seconds:.0f} times faster)")


# %% [markdown]
# **Discarding similar samples** ("samples that are too similar can be discarded from the demonstrations to reduce
# computation times"). Keep a sample only if no kept sample *of the same action* lies within a radius $r$. What
# does that cost? If a discarded $s^d$ lies within $r$ of a kept $s^k$, the triangle inequality gives
# $\lVert s - s^k\rVert \le \lVert s - s^d\rVert + r$ for every $s$, so $\Phi^D$ can only fall, and only by what
# moving a Gaussian's centre by $r$ costs. Two cases:
#
# * in MiniMario the abstract states are discrete and a run revisits them, so many samples are *exact* duplicates
#   ($r = 0$), and discarding them changes nothing at all: a max is not changed by repeating an element;
# * in Cart Pole the states are continuous; the table shows, for growing $r$, the samples kept and the largest and
#   mean change of $\Phi^D$ over the 20,000 query states.

# %%
def thin(states, actions, radius):
    # Greedy thinning: keep a sample unless a kept sample of the same action is within `radius` of it.
    kept = []
    for i in range(len(states)):
        same = [k for k in kept if actions[k] == actions[i]]
        if not same or np.min(((states[same] - states[i]) ** 2).sum(axis=1)) > radius**2:
            kept.append(i)
    return np.array(kept)


mario_demo = play_run(suboptimal, LEVEL, seed=0).demonstration
unique = thin(MARIO.normalise(mario_demo.states), mario_demo.actions, 0.0)
full_table = DemoPotential(MARIO.normalise(mario_demo.states), mario_demo.actions, 0.5, 12).table(
    MARIO.state_vectors())
thinned_table = DemoPotential(MARIO.normalise(mario_demo.states[unique]), mario_demo.actions[unique], 0.5,
                              12).table(MARIO.state_vectors())
lines = [f"MiniMario: {len(mario_demo)} samples, {len(unique)} distinct; the Q₀ tables are identical: "
         f"{np.array_equal(full_table, thinned_table)}\n",
         f"{'r':>6s} {'samples kept':>13s} {'max |ΔΦᴰ|':>10s} {'mean |ΔΦᴰ|':>11s}"]
thinning = {}  # radius -> (samples kept, largest change of Φᴰ)
for radius in (0.01, 0.02, 0.05, 0.1):
    kept = thin(demo_states, demo_actions, radius)
    change = np.abs(DemoPotential(demo_states[kept], demo_actions[kept], 0.2, 2).table(queries) - by_tree)
    lines.append(f"{radius:6.2f} {len(kept):6d} of {len(demo_states)} {change.max():10.4f} {change.mean():11.5f}")
    thinning[radius] = len(kept), change.max()
print("\n".join(lines))
# the prose: a few hundredths of the range discard most samples and move Φᴰ by a few hundredths at most
assert thinning[0.02][0] < 0.1 * len(demo_states) and thinning[0.05][1] < 0.05

# %% [markdown]
# A radius of a few hundredths of the normalised range discards most of a long demonstration and moves $\Phi^D$ by
# far less than the differences between the actions' potentials: with σ = 0.2 the Gaussians are wide compared to
# $r$. The k-d tree makes the potential cheap anyway; thinning matters where memory or the tree's construction
# does (very long or many demonstrations).
#
# ## 4 · The scale of $\Phi$ and σ
#
# "Σ and the scaling of the potential function (always 1 in our experiments) are free parameters that impact how
# much effect the technique has on learning." Scaling is the simplest: $Q_0 = k\,\Phi^D$. In MiniMario the
# Q-values the learner must find are in the tens (γ = 0.9, up to 8 points per tick), so with $k = 1$ the prior only
# breaks ties. The same 10 single-run demonstrations of the suboptimal RL agent as Figure 3, the paper's learner
# initialised with $k\,\Phi^D$ for several $k$, then with several σ.
#
# **Predict, then run.** $Q_0 = k\,\Phi^D$ with $k$ = 1 (the paper), 10, 30 and 100. Does a larger $k$, which makes
# the demonstration count more, always help?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# No. $k = 10$ and 30 gain more than $k = 1$, but $k = 100$ collapses far below RL: initial values larger than
# any the learner can find come down only as fast as α = 0.01 lets them, and meanwhile the agent is drawn to
# whatever it has tried least. The best $k$ depends on the size of the task's values.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
figure3_demos = [r.demonstration for r in demonstrations(suboptimal, LEVEL, 10, seed=SEED)]
base_tables = [prior_table(PAPER_SHAPING, d) for d in figure3_demos]
lines = [HEADER, row("RL", rl_curves, rl_finals)]
by_scale = {}
for k in (1, 10, 30, 100):
    by_scale[k] = mario_trials(PAPER_SHAPING, [k * table for table in base_tables])
    lines.append(row(f"Q₀ = {k} Φᴰ (σ = 0.5)" + (", the paper" if k == 1 else ""), *by_scale[k]))
by_sigma = {}
for sigma in (0.02, 0.1, 0.5, 2.0):
    method = rlfd_shaping(sigma, initialise=True, shape=False)
    by_sigma[sigma] = mario_trials(method, [prior_table(method, d) for d in figure3_demos])
    lines.append(row(f"Q₀ = Φᴰ, σ = {sigma}", *by_sigma[sigma]))
print("\n".join(lines))
scale_average = {k: curves.mean() for k, (curves, _) in by_scale.items()}
sigma_average = {sigma: curves.mean() for sigma, (curves, _) in by_sigma.items()}
# the prose: k = 10 and 30 above k = 1, k = 100 far below RL; σ = 0.02 loses most of the gain σ = 0.5 has over RL
assert min(scale_average[10], scale_average[30]) > scale_average[1] and scale_average[100] < 0.8 * rl_average
assert sigma_average[0.02] - rl_average < 0.5 * (sigma_average[0.5] - rl_average)

# %%
fig, (ax_k, ax_s) = plt.subplots(1, 2, figsize=(11, 3.8), sharey=True)
for ax, runs, name in ((ax_k, by_scale, "k"), (ax_s, by_sigma, "σ")):
    for i, (value, (curves, _)) in enumerate(runs.items()):
        mean, low, high = t_interval(smooth(curves, 20))
        (line,) = ax.plot(np.arange(1, N_EPISODES + 1), mean, color=plt.cm.viridis(i / len(runs)),
                          label=f"{name} = {value}")
        ax.fill_between(np.arange(1, N_EPISODES + 1), low, high, color=line.get_color(), alpha=0.15, lw=0)
    ax.plot(np.arange(1, N_EPISODES + 1), smooth(rl_curves, 20).mean(axis=0), color=colour("RL"), ls="--",
            label="RL")
    ax.set(xlabel="episode", title=f"Q₀ = Φᴰ with other {name}: 10 trials, 95% CI")
    ax.legend(frameon=False, fontsize=8)
    ax.grid(alpha=0.3)
ax_k.set_ylabel("points (smoothed over 20 episodes)")
plt.show()

# %% [markdown]
# Scaling $\Phi^D$ up makes the demonstration *count*. With $k = 10$ or 30 the learner gains more than with the
# paper's $k = 1$ (the intervals overlap at 10 trials); with $k = 100$ it collapses far *below* RL. Its initial values are now larger than any value the learner can find, and they come
# down only as fast as α = 0.01 lets them: meanwhile the agent is drawn to whatever it has tried least, much like
# an optimistically initialised learner, and the suboptimal teacher's mistakes take many episodes to unlearn. The best $k$ depends on the size of the task's values, which is why the paper calls the scale a
# free parameter. σ matters less here: from 0.1 to 2 the averages lie within each other's intervals, and only the
# narrowest σ = 0.02, which gives advice almost only in the states the teacher visited, loses most of the gain.
#
# ## 5 · Shaping, initialising, or both
#
# "In Cart Pole, both initializing and shaping proved to be the best alternative, while in Mario, this proved less
# effective than only initializing (results not included)." Notebook 05 found the reason for Cart Pole's trouble:
# with state-action potentials, shaping leaves the optimal policy unchanged only for an agent that acts on
# $Q + \Phi$ (Wiewiora et al.'s **look-ahead advice**), and initialising alone is the same algorithm as shaping with
# look-ahead advice, given the same experiences. Here are the combinations on MiniMario, with the paper's σ and
# scale and the same demonstrations; the library's `rlfd_shaping` has one flag per choice:

# %%
variants = {
    "initialise (the paper's Mario recipe)": PAPER_SHAPING,
    "shape": rlfd_shaping(0.5, initialise=False, shape=True),
    "initialise + shape": rlfd_shaping(0.5, initialise=True, shape=True),
    "shape + look-ahead (a' greedy)": rlfd_shaping(0.5, initialise=False, shape=True, next_action="greedy",
                                                  look_ahead=True),
    "initialise + shape + look-ahead": rlfd_shaping(0.5, initialise=True, shape=True, next_action="greedy",
                                                   look_ahead=True),
}
by_variant = {label: mario_trials(method, base_tables) for label, method in variants.items()}
print(HEADER)
print(row("RL", rl_curves, rl_finals))
for label, (curves, finals) in by_variant.items():
    print(row(label, curves, finals))
init, look = by_variant["initialise (the paper's Mario recipe)"][0], by_variant["shape + look-ahead (a' greedy)"][0]
print(f"\ninitialising and shaping with look-ahead advice: identical episodes in "
      f"{np.mean(np.all(init == look, axis=1)):.0%} of the trials, "
      f"largest difference in an episode's points {np.abs(init - look).max():.0f}")
variant_average = {label: curves.mean() for label, (curves, _) in by_variant.items()}
# the prose: shaping alone about RL; both ways of initialising about 200 points above it; identical episodes
assert abs(variant_average["shape"] - rl_average) < 100 and np.array_equal(init, look)
assert all(150 <= variant_average[label] - rl_average <= 300
           for label in ("initialise (the paper's Mario recipe)", "initialise + shape"))


# %% [markdown]
# Three observations, at this small scale:
#
# * **Shaping alone gains nothing over RL**, and both ways of initialising gain about
#   {{ variant_average["initialise (the paper's Mario recipe)"] - rl_average:.0f }} and
#   {{ variant_average['initialise + shape'] - rl_average:.0f }} points per episode: as
#   in Cart Pole (notebook 05), what helps is the bias in *action selection* at the start.
# * **Initialising and shaping is not worse than initialising only** here (it is slightly above, within the
#   intervals). The paper's remark that in Mario both "proved less effective than only initializing" does not show
#   on MiniMario: with $\Phi^D \in [0, 1]$ and rewards of several points per tick, the shaping reward
#   $F = \gamma\Phi^D(s', a') - \Phi^D(s, a)$ is small next to the game's, so it can neither help nor hurt much.
#   In Cart Pole, whose reward is 0 on every step, $F$ was the loudest signal.
# * **Initialising is shaping with look-ahead advice**: with $a'$ the greedy action, the two agents compute the
#   same TD errors and make the same choices, so their episodes are identical in every trial, Wiewiora's
#   equivalence "given the same experiences". The paper's choice for Mario, initialising only, is the safe one: it
#   needs no look-ahead to keep the optimal policy.
#
# ## 6 · An ensemble of potentials
#
# The paper's proposal for "avoiding parameter tuning" is an ensemble: "learning in parallel with multiple
# differently configured shapings and initializations" (Brys et al. 2014: several Q-functions learned off-policy
# from the same experience, each with its own shaping, their greedy actions combined by voting). A cheaper cousin
# combines the *advice* rather than the learners: three potentials with σ = 0.02, 0.5 and 2.0, and a prior that gives
# each action the share of members that prefer it,
#
# $$b(s, a) = \frac{1}{3} \sum_{m = 1}^{3} [a = \arg\max_{a'} \Phi^D_{\sigma_m}(s, a')]\quad\text{(a majority vote)},$$
#
# used to initialise Q; and, for comparison, the plain mean of the three potentials. Neither is Brys et al.'s
# ensemble, only the smallest experiments in its spirit:

# %%
def vote_table(demo, sigmas=(0.02, 0.5, 2.0)):
    votes = np.zeros((MARIO.n_states, MARIO.n_actions))
    for sigma in sigmas:
        member = prior_table(rlfd_shaping(sigma, initialise=True, shape=False), demo)
        votes[np.arange(MARIO.n_states), member.argmax(axis=1)] += 1.0 / len(sigmas)
    return votes


def mean_table(demo, sigmas=(0.02, 0.5, 2.0)):
    return np.mean([prior_table(rlfd_shaping(sigma, initialise=True, shape=False), demo) for sigma in sigmas],
                   axis=0)


ensemble = mario_trials(PAPER_SHAPING, [vote_table(d) for d in figure3_demos])
averaged = mario_trials(PAPER_SHAPING, [mean_table(d) for d in figure3_demos])
print(HEADER)
print(row("RL", rl_curves, rl_finals))
for sigma in (0.02, 0.5, 2.0):
    print(row(f"one member: Q₀ = Φᴰ, σ = {sigma}", *by_sigma[sigma]))
print(row("the vote of the three", *ensemble))
print(row("the mean of the three potentials", *averaged))
# the prose: the vote below every member and below RL; the mean between its members, below σ = 0.5
assert ensemble[0].mean() < min(min(sigma_average[s] for s in (0.02, 0.5, 2.0)), rl_average)
assert min(sigma_average[s] for s in (0.02, 0.5, 2.0)) <= averaged[0].mean() < sigma_average[0.5]

# %% [markdown]
# **Neither cheap ensemble beats its best member.** The vote does worse than every member, and worse than RL: like
# HAT's prior ($B = 1$ for one action, 0 for the others, which also starts below RL in Figure 3), it keeps only
# each member's favourite action and discards the ranking of the other actions that $\Phi^D$ gives. The mean of
# the three potentials keeps that ranking and lands between its members, below the paper's σ = 0.5. Averaging
# advice is not what Brys et al. propose: their members *learn* side by side, each with its own shaping, and only
# their decisions are combined, so that a badly configured member is outvoted once its own values show it. That
# is a different learner (several Q-tables updated from every step), and a good project to start from here.
# Combining demonstrations of *several teachers* (section 7 of the paper) fits the same mould: one member per
# teacher.
#
# ## 7 · Which unstated choices decide the Cart Pole results?
#
# Notebook 05 found that, as we set Cart Pole up, the paper's first claim does not hold: RLfD (shaping) does not
# learn much faster than RL. Our RL baseline may simply be stronger than the paper's: $Q_0 = 0$ is *optimistic*
# under a reward of 0 per step and −1 on failure (every untried action looks at least as good as a tried one), and
# the paper states neither its episode cap, nor its reward in full, nor its RL numbers. So the course asks: is
# there a reasonable reading of what the paper leaves open under which Figures 1 and 2 look like the paper's?
#
# `rlfd-teach reproduce cartpole-sensitivity` varies, each alone from our default, σ, what the shaped agent acts on
# ($Q$ or $Q + \Phi$), $a'$ in $F$, the demonstrator, the episode cap (with a fixed budget of steps per trial),
# the reward's form, $\theta_0$ (zero, or *pessimistic*: the return of the worst episode) and how "initialise" is
# realised under tile coding; then it combines the *promising* changes by a rule fixed before any run. Every
# reading is judged by exactly the criteria of Figures 1 and 2 (claims 3–6 at lengths 2, 8, 128 and 2048), never
# tuned per reading. The course ships one run of the sweep.
#
# ### Before the verdicts: one claim, many readings, many chances
#
# A sweep is many tests. Each claim is tested under every reading of the sweep, and a test at α = 0.05 rejects a
# true null hypothesis once in twenty: a claim that holds under *no* reading would still look "significant" under
# about one reading of a grid this size by chance alone. So the study treats each claim across all its readings as
# one **family** and keeps the chance of even one false "holds" in it at 5%, by Holm's step-down procedure (Holm,
# 1979): sort the family's $m$ p-values, compare the smallest with $\alpha/m$, the next with $\alpha/(m-1)$, and
# so on, stopping at the first that fails. Equivalently, the $i$-th smallest p is adjusted to
# $\max_{j \le i} (m - j + 1)\,p_{(j)}$ and compared with α. A very small p survives the multiplication; a p of a
# few per cent among twenty tests does not.
#
# **Predict, then run.** Claim 2 (HAT does worse than shaping, and LfD alone is far from the cap) has a test under
# every reading. Under how many readings is its raw p < 0.05, and under how many is its Holm-adjusted p < 0.05?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# Several readings give claim 2 a raw p < 0.05, but most of those p-values are only moderately small, and
# multiplied by the number of tests still standing they exceed α: only one reading survives. Claims whose evidence
# is overwhelming (claim 1 under a pessimistic θ₀) keep their verdict. The correction removes the marginal
# "holds", the ones a sweep of this size would produce by chance.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
from rlfd_teach.reproduce import claims_heat_map, shipped
from rlfd_teach.reproduce.statistics import ALPHA, holm

print("Your prediction, checked:")
sweep = shipped.load("cartpole-sensitivity")
meta = sweep["meta"]
raw_held, holm_held = {}, {}
print(f"  {'claim':5s} {'tests':>5s} {'raw p < 0.05':>13s} {'Holm p < 0.05':>14s}")
for number in ("1", "2", "3", "4", "5", "6"):
    tested = [reading["claims"][number] for reading in meta["readings"] if reading["claims"][number]["p"] is not None]
    if not tested:
        continue  # claims 3 and 4 are thresholds on point estimates, with no test to correct
    raw_held[number] = sum(claim["p"] < ALPHA for claim in tested)
    holm_held[number] = sum(claim["p_holm"] < ALPHA for claim in tested)
    print(f"  {number:5s} {len(tested):5d} {raw_held[number]:13d} {holm_held[number]:14d}")
claim_1_p = [reading["claims"]["1"]["p"] for reading in meta["readings"]]
print(f"  claim 1's family: Holm's step-down of its {len(claim_1_p)} raw p-values gives the digest's adjusted ones")
# the paragraph below: the correction is Holm's over the readings; it removes claim 2's marginal rejections only
assert np.allclose(holm(claim_1_p), [reading["claims"]["1"]["p_holm"] for reading in meta["readings"]])
assert raw_held["2"] >= 4 and holm_held["2"] == 1 and sum(raw_held.values()) > sum(holm_held.values())
STRONG, MARGINAL = 0.001, 0.01  # claim 1's raw p-values: very small, and merely under α
claim_1_holm = {reading["claims"]["1"]["p"]: reading["claims"]["1"]["p_holm"] for reading in meta["readings"]}
assert all(adjusted < ALPHA for p, adjusted in claim_1_holm.items() if p < STRONG)
assert all(adjusted > ALPHA for p, adjusted in claim_1_holm.items() if MARGINAL < p < ALPHA)
assert any(MARGINAL < p < ALPHA for p in claim_1_holm)
assert holm_held["1"] < raw_held["1"]

# %% [markdown]
# Of the {{ len(meta['readings']) }} readings, claim 2's raw p is under α for {{ raw_held['2'] }} and its
# Holm-adjusted p for {{ holm_held['2'] }}; over all the tested claims, {{ sum(raw_held.values()) }} raw
# rejections become {{ sum(holm_held.values()) }}. Claim 1 keeps {{ holm_held['1'] }} of its {{ raw_held['1'] }}:
# every raw p under {{ STRONG }} survives the correction, and the ones between {{ MARGINAL }} and α do not. The
# verdicts below are the corrected ones.
#
# The shipped sweep's verdicts, as a table and a heat map:

# %%
readings = {reading["label"]: reading for reading in meta["readings"]}
print(f"the shipped sweep: {meta['scale']['n_trials']} trials × {meta['scale']['n_episodes']} episodes per point, "
      f"{len(readings)} readings\n")
print(f"{'reading':52s} {'held':>4s}   {'claim 1: shaping vs RL':>22s}   which claims hold")
for label, reading in readings.items():
    gain = reading["claims"]["1"]
    held = [number for number, claim in reading["claims"].items() if claim["held"]]
    print(f"{label:52s} {reading['claims held']:>2d}/6   {gain['effect']:+12.0%} (p = {gain['p']:.2g})"
          f"   {', '.join(held) or 'none'}")
claims_heat_map(meta["readings"])
plt.show()

# %% [markdown]
# What the sweep answers, read from the verdicts above (each sentence below is computed from them):

# %%
from IPython.display import Markdown

singles = {label: r for label, r in readings.items() if ";" not in label}
best_single = max((label for label in singles if label != "default"),
                  key=lambda label: singles[label]["claims"]["1"]["effect"])
most_held = max(r["claims held"] for r in readings.values())
held_most = [label for label, r in readings.items() if r["claims held"] == most_held]
never = [n for n in ("1", "2", "3", "4", "5", "6") if not any(r["claims"][n]["held"] for r in readings.values())]
rl_default = sweep["default/RL/average"].astype(float).mean()
rl_best = sweep[f"{best_single}/RL/average"].astype(float).mean()
rl_alive = sweep["reward = alive/RL/average"].astype(float).mean()
claim_6 = {label: r["claims"]["6"] for label, r in readings.items() if r["claims"]["6"]["held"]}
smallest = meta["smallest readings where all claims hold"]
display(Markdown("\n".join([
    f"* **All six claims hold under:** {', '.join(f'`{label}`' for label in smallest)}." if smallest else
    "* **No reading in the grid makes all six claims hold.**",
    f"* The most claims held by one reading: **{most_held} of 6**, under "
    f"{', '.join(f'`{label}`' for label in held_most)}.",
    f"* Claims that hold under no reading: {', '.join(never) or 'none'}.",
    f"* The single change that raises claim 1's effect most: **`{best_single}`** "
    f"({singles[best_single]['claims']['1']['effect']:+.0%}, against "
    f"{readings['default']['claims']['1']['effect']:+.0%} by default). RL then averages {rl_best:.0f} steps per episode, against {rl_default:.0f} by default.",
    f"* Under `reward = alive` (+1 per step) RL averages {rl_alive:.0f} steps per episode.",
    "* Claim 6 (HAT and LfD beat shaping at 2048 steps; effect: the smaller final gain of HAT and of LfD over "
    "shaping) holds under: "
    + ("; ".join(f"`{label}` ({claim['effect']:+.1%}, p = {claim['p']:.2g})" for label, claim in claim_6.items())
       or "no reading") + ".",
])))
alive = singles["reward = alive"]["claims"]
held_by = {n: [label for label, r in readings.items() if r["claims"][n]["held"]] for n in ("1", "2", "6")}
# the prose below: pessimistic θ₀ is the change that matters most for claim 1, because it weakens RL; σ alone never
# makes claim 1 hold; no reading makes all six hold, claim 6 holds under none and claim 2 under the 10,000-step cap
# only; +1 per step weakens RL too, and shaping gains over it, but not clearly by the 10% of "much", while HAT
# beats shaping (claim 2's first half fails)
assert best_single == "initial_q = pessimistic" and singles[best_single]["claims"]["1"]["held"]
assert rl_best < rl_default / 2
assert not any(singles[f"sigma = {sigma}"]["claims"]["1"]["held"] for sigma in (0.05, 0.1, 0.5))
assert not smallest and not held_by["6"] and held_by["2"] == ["cap = 10000"]
assert not alive["1"]["held"] and alive["1"]["ci95"][0] > 0 and alive["1"]["ci95"][0] < 0.10 < alive["1"]["ci95"][1]
assert rl_alive < rl_default and alive["2"]["effect"] < 0

# %% [markdown]
# **Read with care.** The shipped run is at the paper's scale, {{ meta['scale']['n_trials'] }} trials per point
# ({{ meta['scale']['n_demos'] }} demonstrations, each used in
# {{ meta['scale']['n_trials'] // meta['scale']['n_demos'] }} trials) and {{ meta['scale']['n_episodes'] }}
# episodes (the line above the table), and every verdict is judged per demonstration, with Holm's correction across
# the readings. Three things the cell above asserts. First, the choice that turns claim 1 around is $\theta_0$: a
# pessimistic start removes the optimism that made our RL baseline strong (RL then averages {{ rl_best:.0f }} steps
# per episode instead of {{ rl_default:.0f }}), and then a demonstration helps enormously, which is what the paper's
# Figure 1 shows. Second, σ, the parameter the paper discusses most, never makes claim 1 hold on its own. Third, no
# reading in the grid makes all six claims hold: claim 6 holds under none, and claim 2 only under
# `{{ held_by['2'][0] }}`, a reading that changes the task's budget of episodes.
#
# The +1-per-step reward, Gymnasium's default, is worth a second look. Every return is then positive, so $Q_0 = 0$
# is pessimistic too, and RL is weaker for the same reason ({{ rl_alive:.0f }} steps per episode). Shaping gains
# {{ alive['1']['effect']:+.0% }} over RL under it, but its interval over the demonstrations
# ([{{ alive['1']['ci95'][0]:+.0% }}, {{ alive['1']['ci95'][1]:+.0% }}]) does not clear the 10% of "much", and HAT
# now beats shaping, which costs claim 2. The paper calls its reward "a very sparse signal", which fits the
# default's 0 per step and −1 on failure better than +1 per step. A reproduction that omits how Q was initialised,
# what an episode's cap was and what the reward was omits the choices its conclusions turn on.
#
# ### A hold-out: does the selection survive fresh data?
#
# The sweep chose its promising readings by looking at the very trials it then judged them on. A reading can look
# good there partly by luck, and a rule that picks the best-looking readings picks the luckiest first: the
# *winner's curse*. A confirmatory trial answers it by fixing, before it runs, what it will confirm, and testing that
# on data the choice never saw. `rlfd-teach reproduce cartpole-holdout` does this for the sweep: it reruns the
# default and every reading the fixed rule selected, with a fresh root seed (new trials, a newly trained
# demonstrator, new demonstrations), and judges each by the same criteria, Holm within each claim across its own
# readings. The course reports the hold-out's answer. A selected reading is *confirmed* when, on the fresh data, it
# still makes more claims hold than the hold-out's own default. Readings that change the task rather than a choice
# the paper leaves open (a shorter or a longer episode cap redefines success and the number of episodes) are flagged
# ⚑.
#
# **Predict, then run.** In the sweep, a pessimistic θ₀ made claim 1's effect enormous. On fresh seeds and
# demonstrations, will that survive? And will the readings that looked better than the default still look better?
#
# <details><summary>Answer (open after running the next cell)</summary>
#
# Yes. On fresh seeds and fresh demonstrations, a pessimistic θ₀ still makes shaping's gain over RL enormous, about
# as large as in the sweep, and the sweep's best reading (a pessimistic θ₀ with look-ahead advice) is still the best.
# Most of the readings that looked better than the default still are; the caps alone are not, and nothing makes all
# six claims hold. The numbers are below the table.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
held_out = shipped.load("cartpole-holdout")["meta"]
confirmation = {row["label"]: row for row in held_out["confirmation"]}
confirmed = [label for label, row in confirmation.items() if row["confirmed"]]
readings_out = {reading["label"]: reading for reading in held_out["readings"]}
best_out = max(readings_out, key=lambda label: readings_out[label]["claims held"])
pessimistic = confirmation["initial_q = pessimistic"]
gain_sweep, gain_out = pessimistic["claim 1 (study)"], pessimistic["claim 1 (hold-out)"]
# the answer above and the paragraph below: the pessimistic start's gain survives (its interval on fresh data overlaps
# the sweep's and is as far from zero), the best reading is the sweep's, most selections hold up, the caps alone do not
assert gain_out["ci95"][0] > 10 and gain_out["ci95"][0] <= gain_sweep["effect"] <= gain_out["ci95"][1] + 0.5
assert best_out == max(readings, key=lambda label: readings[label]["claims held"])
assert len(confirmed) > (len(confirmation) - 1) / 2
assert not confirmation["cap = 200"]["confirmed"] and not confirmation["cap = 10000"]["confirmed"]
assert not held_out["smallest readings where all claims hold"]

print(f"the hold-out: seed {held_out['scale']['seed']} (the sweep's: {held_out['exploratory seed']}), "
      f"{held_out['scale']['n_trials']} trials × {held_out['scale']['n_episodes']} episodes per point\n")
print(f"{'reading':54s} {'claims held: sweep → hold-out':>31s}   claim 1's gain: sweep → hold-out   confirmed")
for label, row in confirmation.items():
    before = "not run" if row["held (study)"] is None else ",".join(row["held (study)"]) or "none"
    after = ",".join(row["held (hold-out)"]) or "none"
    gain_before = "–" if row["claim 1 (study)"] is None else f"{row['claim 1 (study)']['effect']:+.0%}"
    verdict = {None: "(reference)", True: "yes", False: "no"}[row["confirmed"]]
    print(f"{('⚑ ' if row['task change'] else '  ') + label:54s} {before:>15s} → {after:<13s}"
          f"   {gain_before:>9s} → {row['claim 1 (hold-out)']['effect']:+.0%}   {verdict}")
claims_heat_map(held_out["readings"])
plt.show()

# %% [markdown]
# The hold-out's default holds {{ readings_out['default']['claims held'] }} of the six claims; of the
# {{ len(confirmation) - 1 }} selected readings, {{ len(confirmed) }} hold more on fresh data. Under a pessimistic
# θ₀, shaping's gain over RL is {{ gain_out['effect']:+.0% }} [{{ gain_out['ci95'][0]:+.0% }},
# {{ gain_out['ci95'][1]:+.0% }}] per demonstration, against {{ gain_sweep['effect']:+.0% }} in the sweep, and the
# best reading, `{{ best_out }}`, holds {{ readings_out[best_out]['claims held'] }} of the six again. What the sweep found
# is not an artefact of choosing on the same data: the start value θ₀ and acting on $Q + \Phi$ decide the paper's
# Cart Pole claims. What it could not find, a reading under which all six hold, the hold-out does not find either.

# %% [markdown]
# ## 8 · Dynamic potentials, and where to read on
#
# A potential need not stay fixed. Devlin and Kudenko (2012) showed that a potential that changes during learning,
# $F = \gamma\,\Phi(s', t') - \Phi(s, t)$ with $t$ the time of each visit, still leaves the Nash equilibria (and,
# for one agent, the optimal policy) unchanged, though the equivalence with initialisation is lost. That opens
# potentials that *learn*: Harutyunyan et al. (2015) learn, alongside the agent, the potential whose shaping
# reward expresses an arbitrary advice signal, for instance a demonstration's "do what the teacher did here". A
# demonstration's influence could also simply fade as the agent's own estimates grow reliable.
#
# **Reading list**
#
# * T. Brys, A. Harutyunyan, H. B. Suay, S. Chernova, M. E. Taylor, A. Nowé. *Reinforcement Learning from
#   Demonstration through Shaping.* IJCAI 2015, pp. 3352–3358.
#   [ijcai.org/Proceedings/15/Papers/472.pdf](https://www.ijcai.org/Proceedings/15/Papers/472.pdf). The paper of
#   this course.
# * A. Y. Ng, D. Harada, S. Russell. *Policy invariance under reward transformations: theory and application to
#   reward shaping.* ICML 1999 (no DOI;
#   [author's page](http://www.andrewng.org/portfolio/policy-invariance-under-reward-transformations-theory-and-application-to-reward-shaping/)).
#   Potential-based shaping (notebook 03).
# * E. Wiewiora, G. Cottrell, C. Elkan. *Principled methods for advising reinforcement learning agents.* ICML 2003
#   (no DOI; [Sciweavers entry](http://www.sciweavers.org/publications/principled-methods-advising-reinforcement-learning-agents)).
#   State-action potentials, look-ahead advice. E. Wiewiora, *Potential-based shaping and Q-value initialization are
#   equivalent*, JAIR 19, 2003, [doi:10.1613/jair.1190](https://doi.org/10.1613/jair.1190).
# * M. E. Taylor, H. B. Suay, S. Chernova. *Integrating reinforcement learning with human demonstrations of varying
#   ability.* AAMAS 2011 (IFAAMAS proceedings; no DOI). HAT (notebook 07).
# * S. Devlin, D. Kudenko. *Dynamic potential-based reward shaping.* AAMAS 2012
#   ([OpenReview entry](https://openreview.net/forum?id=xKG_z_eSeKP)).
# * T. Brys, A. Nowé, D. Kudenko, M. E. Taylor. *Combining multiple correlated reward and shaping signals by
#   measuring confidence.* AAAI 2014 (AAAI-14 proceedings). T. Brys, A. Harutyunyan, P. Vrancx, M. E. Taylor,
#   D. Kudenko, A. Nowé, *Multi-objectivization of reinforcement learning problems by reward shaping*, IJCNN 2014,
#   [doi:10.1109/IJCNN.2014.6889732](https://doi.org/10.1109/IJCNN.2014.6889732). Ensembles of shapings.
# * A. Harutyunyan, T. Brys, P. Vrancx, A. Nowé. *Off-policy reward shaping with ensembles.* 2015,
#   [arXiv:1502.03248](https://arxiv.org/abs/1502.03248). Several shapings learned off-policy in parallel, combined
#   by voting.
# * A. Harutyunyan, S. Devlin, P. Vrancx, A. Nowé. *Expressing arbitrary reward functions as potential-based
#   advice.* AAAI 2015, [doi:10.1609/aaai.v29i1.9628](https://doi.org/10.1609/aaai.v29i1.9628). A dynamic potential
#   learned alongside the agent.
# * B. D. Argall, S. Chernova, M. Veloso, B. Browning. *A survey of robot learning from demonstration.* Robotics and
#   Autonomous Systems 57(5), 2009, [doi:10.1016/j.robot.2008.10.024](https://doi.org/10.1016/j.robot.2008.10.024).
# * T. Hester et al. *Deep Q-learning from demonstrations.* AAAI 2018,
#   [arXiv:1704.03732](https://arxiv.org/abs/1704.03732); A. Nair et al., *Overcoming exploration in reinforcement
#   learning with demonstrations*, ICRA 2018, [arXiv:1709.10089](https://arxiv.org/abs/1709.10089). Demonstrations in
#   deep RL, a few years later.
# * R. S. Sutton, A. G. Barto. *Reinforcement Learning: An Introduction*, 2nd ed., MIT Press, 2018, free online at
#   [incompleteideas.net/book/the-book-2nd.html](http://incompleteideas.net/book/the-book-2nd.html). Q(λ), tile
#   coding.
# * J. R. Quinlan. *C4.5: Programs for Machine Learning.* Morgan Kaufmann, 1993 (notebook 06).
#
# ## What you should now understand
#
# * Demonstrations differ in *consistency* as much as in quality; a global summary (C4.5) copies a teacher's
#   mistakes, while a local potential used as a bias is corrected by the reward.
# * $\Phi^D$ is a nearest-neighbour query in disguise: a k-d tree computes it exactly and fast, and discarding
#   exact duplicates changes nothing, near duplicates very little.
# * The scale of $\Phi^D$ must be read against the size of the task's values, σ against the spacing of its states;
#   in MiniMario the paper's scale 1 is a gentle tie-breaker.
# * Shaping with state-action potentials needs look-ahead advice to keep the optimal policy; initialising alone
#   does not, which makes it the safe choice when the Q-function is a table.
# * A reproduction's verdicts can turn on choices its paper does not state: in Cart Pole, how Q is initialised
#   decides whether a demonstration helps much, and a sweep judged by fixed criteria is how to find that out.
# * Ensembles and dynamic potentials are the paper's and its successors' answers to "this requires tuning"; a
#   cheap ensemble of *advice* (a vote, a mean) is not one of *learners*, and did not beat its best member here.
#
# This is the last notebook of the course. The paper's figures can be regenerated at full scale with
# `rlfd-teach reproduce` (see [00 · Welcome](00_welcome.ipynb) and `docs/reproduction.md`); every experiment above
# is a few lines to change and rerun at 100 trials.
