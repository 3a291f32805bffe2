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
# *Generated from `tools/notebooks/lectures/09_mario.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 09_mario`; edits made only in this notebook are lost.*

# %% [markdown]
# # 09 · Mario: the paper's second domain
#
# Section 5.2 of the paper moves from Cart Pole to "the Mario benchmark problem [Karakovskiy and Togelius, 2012], a
# public reimplementation of the original Super Mario Bros® game". Mario collects points "for finishing the level,
# finding coins, getting hurt (negative points), etc.", an episode ends "when time runs out, Mario dies, or when he
# finishes the level", and "Mario can take 12 distinct composite actions". The learner is *tabular* Q(λ) over a
# small hand-made abstraction of the screen, and the section asks two questions: does RLfD (shaping) still learn
# faster than RL and HAT when the demonstration is a single run by a *suboptimal* agent (Figure 3)? And how does
# the kind of demonstrator matter (Figure 4)?
#
# The Mario AI benchmark is a Java program; the course ships **MiniMario** instead, a small Mario-like platformer
# written for it in numba (`rlfd_teach.domains.mario`): the same kinds of rules, points and actions, fast enough
# to run the paper's 100 trials × 1000 episodes in minutes on a laptop. It is a different game, so its points are
# not the paper's points; the *comparisons* between methods are what we reproduce.
#
# **Learning objectives.** After this notebook you can
# - describe the paper's six-feature Mario state, its tabular index (7072 states) and its $[0, 1]^6$ vector for
#   $\Phi^D$;
# - build the initial Q-table $Q_0 = \Phi^D$ of a demonstration and say why, in a table, initialising is literal;
# - read Figures 3 and 4 at the paper's scale and say, claim by claim, what reproduces on MiniMario and what does not.
#
# **Prerequisites.** Notebooks [04](04_demonstrations_and_the_gaussian_potential.ipynb) ($\Phi^D$),
# [05](05_rlfd_shaping_on_cartpole.ipynb) (initialise vs shape), [07](07_hat.ipynb) (HAT and LfD) and
# [08](08_how_much_demonstration.ipynb) (local vs global readings of a demonstration). The
# [glossary](../docs/glossary.md) explains $\Phi^D$, Q-value reuse, HAT's $B$ and $C$; the paper is
# [Brys et al., IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# **Study time:** about 45 minutes (+45 optional): the core path (sections 1–6) with the two predict-then-run
# questions, then the exercise [exercises/09_mario](../exercises/09_mario.ipynb) (the abstraction and the initial
# Q-table). The four **optional deep dives** at the end (A: why the abstraction is not Markov, B: the landscape of
# $Q_0$, C: Figure 3 live and a learned episode, D: be the human demonstrator) take 30 to 45 minutes; skip them on
# a first pass. Run time: under a minute (the first run also trains the two RL demonstrators, once).
#
# **Core path**
#
# 1. MiniMario: its rules, points and actions, and a rendered frame;
# 2. the paper's state abstraction for that frame: six features, a tabular index, a [0, 1] vector for $\Phi^D$;
# 3. a demonstration turned into the learner's initial Q-table $Q_0 = \Phi^D$ over all abstract states;
# 4. the four demonstrators of Figure 4, one of them a **simulated** human;
# 5. Figure 3 at the paper's scale: a single run of a suboptimal RL agent;
# 6. Figure 4 at the paper's scale: the effect of the demonstrator.
#
# **Optional deep dives** (after the summary): A · the abstraction is not Markov (footnote 4); B · the landscape of
# $Q_0$ over the enemy window; C · Figure 3 in miniature, live, and a learned episode played back; D · be the human
# demonstrator (a live player widget).

# %%
import io

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Image, display
from PIL import Image as PILImage

from rlfd_teach import colour, paper_methods, plot_learning_curves, run_trials, smooth, t_interval
from rlfd_teach.demonstrators.mario import DEMONSTRATOR_TYPES, paper_demonstrators, play_run
from rlfd_teach.domains.mario import (ACTION_MEANINGS, MARIO, SPEC, abstract_features_of_index, abstraction, engine,
                                      level_to_text, normalise, render)
from rlfd_teach import make_agent, make_trial
from rlfd_teach.reproduce import PAPER_POINTS, claims, shipped
from rlfd_teach.reproduce.statistics import Sample, contrast, equivalent, holm, trial_level

# %matplotlib inline
# (after the imports: rlfd_teach.reproduce selects matplotlib's file backend for the command line)
plt.rcParams.update({"figure.dpi": 80})
np.set_printoptions(precision=3, suppress=True)
LEVEL = SPEC.level()


def ci_text(values):
    # "mean [low, high]": the mean over trials (or runs) with its 95% Student-t interval
    mean, low, high = t_interval(np.asarray(values, dtype=float))
    return f"{mean:7.1f} [{low:7.1f}, {high:7.1f}]"


def arm(data, key, source):
    # A shipped arm's per-trial numbers as a Sample: RL used no demonstration (independent trials); every other
    # method's trial i used demonstration i mod 10 of `source`, the unit of analysis (notebook 05, section 0)
    values = data[key].astype(float)
    n_demos = data["meta"]["scale"]["n_demos"]
    return Sample.independent(values) if key.startswith("RL/") else Sample.by_demonstration(values, n_demos, source)


def tested(comparisons):
    # One family of one-sided tests on demonstration means, Holm-adjusted together, printed with the per-trial p
    # beside it (what counting trials would claim); comparisons: name -> (a, b, contrast options)
    tests = {name: {**contrast(a, b, **options), "trial p": trial_level(a, b, **options)["p"]}
             for name, (a, b, options) in comparisons.items()}
    for test, p_holm in zip(tests.values(), holm([test["p"] for test in tests.values()])):
        test["p_holm"] = float(p_holm)
    for name, test in tests.items():
        print(f"{name:44s} {test['difference']:+7.1f} [{test['ci95'][0]:+7.1f}, {test['ci95'][1]:+7.1f}]  "
              f"p = {test['p']:<7.2g} Holm {test['p_holm']:<7.2g} (per trial: {test['trial p']:.2g})")
    return tests


def show_frames(frames, titles, width=2.6):
    # Frames side by side, each with its title.
    fig, axes = plt.subplots(1, len(frames), figsize=(width * len(frames), width * 0.95))
    for ax, frame, title in zip(np.atleast_1d(axes), frames, titles):
        ax.imshow(frame, interpolation="nearest")
        ax.set_title(title, fontsize=8)
        ax.set_axis_off()
    plt.tight_layout()


# %% [markdown]
# ## 1 · MiniMario
#
# One level, 80 tiles long and 15 high, the same every episode (the paper's agent also learns one level: Mario AI's
# level seed and difficulty). As text: `M` Mario's start, `#` ground, `X` hard blocks (staircases), `P` pipes,
# `B` bricks, `?` and `!` question blocks (coin, power-up), `o` coins, `w` walkers, `s` a spiky, `|` the flag.

# %%
print(level_to_text(LEVEL))
print(f"\n{LEVEL.tiles.shape[1]} tiles long, {LEVEL.enemies.shape[0]} enemies, Mario starts "
      f"{engine.MODE_NAMES[LEVEL.start_mode]}, {LEVEL.time_limit} ticks on the clock")

# %% [markdown]
# **The 12 actions** are the paper's "combination of one action from these three sets: {left, right, no direction},
# {jump, do not jump} and {run, do not run}", numbered
# $a = 4\,(\text{direction} + 1) + 2\,\text{jump} + \text{run}$ with direction $\in \{-1, 0, +1\}$.
#
# **The points** follow the Mario AI benchmark's system of values (the engine's docstring,
# `rlfd_teach.domains.mario.engine`, gives the reasons for each): one point per pixel moved right, coins, kills and
# power-ups, a price for getting hurt, a large bonus for the flag, and −1 per tick on the clock, so that dawdling
# costs. The reward of a step is the change of the score, and the return of an episode (undiscounted) is its score.

# %%
for a, meaning in enumerate(ACTION_MEANINGS):
    print(f"{a:2d} {meaning:18s}", end="\n" if a % 4 == 3 else "")
print()
for event, points in (("distance, per pixel to the right", engine.DISTANCE_POINTS), ("coin", engine.COIN_POINTS),
                      ("stomp kill", engine.STOMP_KILL_POINTS), ("fireball kill", engine.FIRE_KILL_POINTS),
                      ("mushroom", engine.MUSHROOM_POINTS), ("fire flower", engine.FIRE_FLOWER_POINTS),
                      ("mode gained / lost (hurt)", engine.MODE_POINTS), ("death", engine.DEATH_POINTS),
                      ("win (touch the flag)", engine.WIN_POINTS), ("time, per tick", engine.TIME_POINTS)):
    print(f"{event:34s} {points:+6d}")

# %% [markdown]
# The game is deterministic: a level and a sequence of actions fix the episode. Here is the start, and the screen
# a few dozen ticks into a run of the hand-coded demonstrator (right, right + jump, right + jump + run at random),
# when the first walker is near. `engine.new_game` and `engine.step` are the whole game;
# `render.draw_frame(level, game)` draws the screen (the score top left, the ticks left top right).

# %%
from rlfd_teach.demonstrators.mario import HandCodedMario

hand_coded = HandCodedMario()
hand_coded.reset(np.random.default_rng(0))
game = engine.new_game(LEVEL)
start_frame = render.draw_frame(LEVEL, game)
features = np.empty(abstraction.N_FEATURES, np.int64)
tick = 0
while True:  # play until an enemy is within 4 cells
    engine.step(LEVEL, game, hand_coded.act(LEVEL, game))
    tick += 1
    abstraction.abstract_features(game, features)
    if features[4] != abstraction.NO_ENEMY and abs(features[4]) <= 4:
        break
near_enemy = render.draw_frame(LEVEL, game)
show_frames([start_frame, near_enemy], ["tick 0", f"tick {tick}: an enemy is near"], width=3.6)
plt.show()

# %% [markdown]
# ## 2 · The paper's state abstraction
#
# Mario AI offers a rich observation: the enemies on screen, Mario's mode, and "a gridlike receptive field in which
# each cell indicates what type of object is in it". The paper's learner sees very little of it: "four boolean
# variables (telling whether Mario is able to jump, on the ground, which direction he is facing, and whether he is
# able to shoot fireballs), and two variables indicating the relative position (x and y) of the closest enemy within
# a 21×21 grid surrounding Mario". In MiniMario (`rlfd_teach.domains.mario.abstraction`):
#
# $$s = (\text{can\_jump},\ \text{on\_ground},\ \text{facing\_right},\ \text{can\_shoot},\ d_x,\ d_y),$$
#
# with $(d_x, d_y) \in \{-10, \dots, 10\}^2$ the cell offset of the closest enemy (columns to the right, rows *down*),
# or $(11, 11)$ when no enemy is in the window. For **tabular** Q(λ) each $s$ is one row of the Q-table:
#
# $$\text{index}(s) = 442\,(8\,\text{can\_jump} + 4\,\text{on\_ground} + 2\,\text{facing\_right} + \text{can\_shoot})
#   + \begin{cases} 21\,(d_y + 10) + (d_x + 10) & \text{an enemy in the window}\\ 441 & \text{no enemy,}\end{cases}$$
#
# so there are $2^4 \times (21 \cdot 21 + 1) = 7072$ states. For the **potential** $\Phi^D$, whose Gaussian needs
# states in $[0, 1]$ (section 3: "we always normalize the state space"), the offsets are scaled:
#
# $$\bar s = \Big(\text{can\_jump},\ \text{on\_ground},\ \text{facing\_right},\ \text{can\_shoot},\
#   \tfrac{d_x + 10}{21},\ \tfrac{d_y + 10}{21}\Big) \in [0, 1]^6,$$
#
# which puts "no enemy" at 1, just beyond the window's far corner (at $20/21$). The frame above, abstracted:

# %%
for name, value in zip(abstraction.FEATURE_NAMES, features):
    print(f"{name:13s} {value:3d}")
index = int(abstraction.abstract_index(game))
print(f"\ntabular index {index} of {abstraction.N_ABSTRACT_STATES};  [0, 1]⁶ vector {normalise(features)}")
print(f"the start of the level: features {abstraction.abstract_features(engine.new_game(LEVEL), features)}, "
      f"index {abstraction.abstract_index(engine.new_game(LEVEL))}")

# %% [markdown]
# Six numbers for a whole screen. Footnote 4 of the paper warns that this setup "is non-Markovian (partial
# representation of the state-space), which can cause abnormal behaviour": screens that need different actions
# share one abstract state. *Optional deep dive A* at the end shows two such screens from one run.
#
# ## 3 · From a demonstration to $Q_0 = \Phi^D$
#
# "For RLfD (shaping), σ = 0.5, and we initialize the Q-function with the potential function" (section 5.2):
# in Mario the paper *only initialises*, it does not shape (section 6: in Mario shaping as well "proved less
# effective than only initializing"). With a tabular learner, initialising is literal. Every abstract state has a
# vector $\bar s$, so the potential of the demonstration becomes a table,
#
# $$Q_0(s, a) = \Phi^D(\bar s, a) = \max_{(s^d, a)} \exp\Big(-\frac{\lVert \bar s - \bar s^d\rVert^2}{2\sigma}\Big)
#   \qquad\text{for all 7072 states } s \text{ and 12 actions } a,$$
#
# which the library builds with `prior.table(MARIO.state_vectors())`. HAT's prior becomes a table the same way:
# $B = 1$ for the action the C4.5 tree suggests in $\bar s$, $C = 0$ for the others. A demonstration is
# "a single run in Mario, either ending in death, time-out or completion of the level"; here is one by the
# suboptimal RL agent (training the two RL demonstrators takes a few seconds the first time; they are cached).

# %%
from rlfd_teach.experiments.mario import prior_table

demonstrators = paper_demonstrators(SPEC)
run = play_run(demonstrators["suboptimal RL"], LEVEL, seed=0)
demo = run.demonstration
pairs = {(tuple(state), action) for state, action in zip(demo.states.astype(int).tolist(), demo.actions.tolist())}
methods = paper_methods("mario")
q0 = prior_table(methods["RLfD (shaping)"], demo)
hat = prior_table(methods["RLfD (HAT)"], demo)
agree = np.mean(q0.argmax(axis=1) == hat.argmax(axis=1))
print(f"one run of the suboptimal RL agent: {len(demo)} ticks, {run.points:.0f} points, ended by {run.outcome}; "
      f"{len(pairs)} distinct (s, a) pairs\n"
      f"Q₀ = Φᴰ: a table of shape {q0.shape}, values in [{q0.min():.2f}, {q0.max():.2f}]\n"
      f"Φᴰ's preferred action and the HAT tree's action agree in {agree:.0%} of the 7072 states")

# %% [markdown]
# How far does one demonstrated sample reach with σ = 0.5? Two states that differ in one boolean are 1 apart, so
# their similarity is $e^{-1/(2 \cdot 0.5)} = e^{-1} \approx 0.37$; an enemy one cell further away moves $\bar s$ by
# $1/21$, a similarity of $e^{-(1/21)^2} \approx 0.998$, and one from the window's left edge to its right edge
# ($20/21$) a similarity of $e^{-(20/21)^2} \approx 0.40$. So a single boolean flip costs about as much as the enemy
# crossing the whole window: the booleans matter at least as much as where the enemy is, and the bias is strong but
# *coarse*. The Q-values it competes with are of another order: with γ = 0.9 and up to 8 points per tick for running
# right, $Q^*$ is in the tens. So $\Phi^D \in [0, 1]$ only breaks the ties of a fresh table, and the learner's first
# rewards soon outweigh it (notebook 10 scales $\Phi^D$ up to see what that costs and gains; *optional deep dive B*
# draws the landscape).
#
# ## 4 · The four demonstrators
#
# "we look at four types of demonstrators, ordered by the quality of their demonstrations" (section 5.2);
# `rlfd_teach.demonstrators.mario` builds each of them for MiniMario:
#
# | paper | here | paper's points |
# |---|---|---|
# | a suboptimal RL agent, "same internal representation as the student agent" | the paper's Q(λ) learner stopped after 100 episodes, 5% random moves | 962 |
# | a hand-coded agent: "randomly takes one of three actions in any state: (1) go right, (2) go right and jump, and (3) go right, jump and run" | `HandCodedMario`, exactly that | 1250.4 |
# | a human: "less responsive, and often take[s] time to asses the situation [...] very inconsistent" | `SimulatedHuman`, a **simulated** human: reacts every 4 to 8 ticks, stops to watch new enemies, jumps at hazards with a random margin, runs half of the time | 1923.6 |
# | a (near-) optimal RL agent | the same learner after up to 20,000 episodes (the best checkpoint), 5% random moves | 2619.4 |
#
# No human plays in the core of this notebook: the third demonstrator is a model of the paper's description, not of
# anyone's play, and it is called "simulated human" wherever it appears. *Optional deep dive D* lets you be the real
# one. One run of each:

# %%
for label, demonstrator in demonstrators.items():
    one = play_run(demonstrator, LEVEL, seed=0)
    print(f"{label:16s} {one.points:6.0f} points, {one.outcome:7s} after {len(one.demonstration):3d} ticks, "
          f"actions used: {sorted(set(one.demonstration.actions.tolist()))}")

# %% [markdown]
# One run says little; Figure 4's reproduction scores each demonstrator over 100 runs. From the shipped
# paper-scale results (`rlfd-teach reproduce mario-fig4`), next to the paper's numbers for the Mario AI benchmark:

# %%
figure4 = shipped.load("mario-fig4")
figure3 = shipped.load("mario-fig3")
print(f"{'demonstrator':18s} {'MiniMario points, 100 runs':>30s} {'paper (Mario AI)':>18s}")
for label in DEMONSTRATOR_TYPES:
    points = figure4[f"demonstrator/{label}/points"]
    print(f"{label:18s} {ci_text(points):>30s} {PAPER_POINTS[label.replace('simulated ', '')]:18.1f}")
demonstrator_points = {label: figure4[f"demonstrator/{label}/points"].mean() for label in DEMONSTRATOR_TYPES}
hat_curve, rl_curve = figure3["RLfD (HAT)/mean_curve"], figure3["RL/mean_curve"]  # for the answers below
ranked = sorted(demonstrator_points, key=demonstrator_points.get, reverse=True)
print(f"\nbest to worst on MiniMario: {', '.join(ranked)}")
assert ranked[0] == "near-optimal RL" and ranked[-1] == "simulated human"  # the prose below says so
(_, sub_low, sub_high), (_, hand_low, hand_high) = (t_interval(figure4[f"demonstrator/{label}/points"].astype(float))
                                                    for label in ("suboptimal RL", "hand-coded"))
assert sub_low <= hand_high and hand_low <= sub_high  # "about equally good here (their intervals overlap)"


# %% [markdown]
# **The order does not match the paper's.** The near-optimal RL agent is the best, as in the paper, but the
# suboptimal RL agent and the hand-coded one are about equally good here (their intervals overlap), and the
# simulated human is the *worst* (the paper's human was second best). Our simulated human pauses whenever a new
# enemy appears and waits several ticks before it reacts, and on this short level with little time that costs more
# than its good intentions gain; a real human on MiniMario might well rank elsewhere. We keep the paper's order of
# the *types* in every table and say what the numbers are.
#
# ## 5 · Figure 3: a single run of a suboptimal RL agent
#
# "RLfD (shaping) again yields much faster learning than RL alone, while RLfD (HAT) yields a small initial
# improvement, but otherwise shows statistically the same behaviour as RL. Notice the LfD line, showing that the
# quality of a classifier derived from this suboptimal demonstration is low." At the paper's scale (100 trials:
# 10 single-run demonstrations, each used in 10 trials; 1000 episodes).
#
# **Predict, then run.** HAT starts with $Q_0 = 1$ for the tree's action in every state and 0 for the other eleven;
# RL starts from a table of zeros. (1) In the *first* episode, which of the two scores more? (2) After a hundred
# episodes?
#
# <details><summary>Answer (open after you have run the next two cells)</summary>
#
# (1) HAT, by far: in episode 1 a blank table plays its ties and dawdles (RL's mean is {{ rl_curve[0]:.0f }} points),
# while the tree's advice, poor as it is, at least moves Mario right ({{ hat_curve[0]:.0f }} points). HAT stays above
# RL for the first {{ np.argmin(hat_curve > rl_curve) }} episodes. (2) RL: from episode
# {{ np.argmin(hat_curve > rl_curve) + 1 }} on, HAT's curve lies below RL's in all but
# {{ np.sum(hat_curve > rl_curve) - np.argmin(hat_curve > rl_curve) }} isolated episodes of the thousand. Once
# tried, the suggested action's value grows with the game's mostly positive rewards, so the agent keeps following a
# poor tree, and the other eleven actions are tried only by the 5% exploration.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
def plot_shipped(ax, data, label, window=20, **style):
    # A shipped mean curve and its 95% band, smoothed over `window` episodes for readability.
    mean = smooth(data[f"{label}/mean_curve"], window)
    episodes = np.arange(1, mean.size + 1)
    (line,) = ax.plot(episodes, mean, label=label, color=style.pop("color", colour(label)), lw=1.5, **style)
    ax.fill_between(episodes, smooth(data[f"{label}/ci_low"], window), smooth(data[f"{label}/ci_high"], window),
                    color=line.get_color(), alpha=0.2, lw=0)


scale3 = figure3["meta"]["scale"]
fig, ax = plt.subplots(figsize=(7.5, 4))
for label in ("RL", "RLfD (shaping)", "RLfD (HAT)"):
    plot_shipped(ax, figure3, label)
lfd_mean, lfd_low, lfd_high = t_interval(figure3["LfD/average"].astype(float))
ax.axhline(lfd_mean, color=colour("LfD"), ls="--", lw=1.4, label="LfD")
ax.axhspan(lfd_low, lfd_high, color=colour("LfD"), alpha=0.12, lw=0)
ax.set(xlabel="episode", ylabel="points",
       title=f"Figure 3: {scale3['n_trials']} trials, 95% CI (smoothed over 20 episodes)")
ax.legend(frameon=False, loc="center right")
ax.grid(alpha=0.3)
plt.show()

# %% jupyter={"outputs_hidden": true}
early = scale3["n_episodes"] // 10
print(f"{'':16s} {'average over learning':>26s} {f'first {early} episodes':>26s} {'greedy final':>26s}")
for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"):
    first = figure3[f"{label}/mean_curve"][:early].mean()
    print(f"{label:16s} {ci_text(figure3[f'{label}/average']):>26s} {first:26.1f} "
          f"{ci_text(figure3[f'{label}/final']):>26s}")


average = {label: figure3[f"{label}/average"] for label in ("RL", "RLfD (shaping)", "RLfD (HAT)", "LfD")}
fig3 = {key: arm(figure3, key, "suboptimal RL") for key in figure3 if key.endswith(("/average", "/final"))}
comparisons3 = {
    "shaping > RL (average over learning)": (fig3["RLfD (shaping)/average"], fig3["RL/average"], {}),
    "shaping > 1.1 × RL (average, 'much')": (fig3["RLfD (shaping)/average"], fig3["RL/average"],
                                             {"ratio": 1 + claims.MUCH}),
    "shaping > HAT (average over learning)": (fig3["RLfD (shaping)/average"], fig3["RLfD (HAT)/average"], {}),
    "RL > HAT (average over learning)": (fig3["RL/average"], fig3["RLfD (HAT)/average"], {}),
    "RL > shaping (greedy final)": (fig3["RL/final"], fig3["RLfD (shaping)/final"], {}),
    "shaping > RL (greedy final)": (fig3["RLfD (shaping)/final"], fig3["RL/final"], {}),
    "RL > LfD (RL's final policy vs the tree)": (fig3["RL/final"], fig3["LfD/average"], {}),
}
print(f"\n{'one-sided test, per demonstration':44s} {'difference [95% CI]':>25s}  p, Holm-adjusted over these "
      f"{len(comparisons3)}")
tests3 = tested(comparisons3)
gain = average["RLfD (shaping)"].mean() / average["RL"].mean() - 1
print(f"\nshaping's gain over RL: {gain:+.0%} of RL's points per episode")


hat_above = np.flatnonzero(figure3["RLfD (HAT)/mean_curve"] > figure3["RL/mean_curve"]) + 1
print(f"HAT's mean curve is above RL's in episodes {hat_above.tolist()} "
      f"(episode 1: HAT {figure3['RLfD (HAT)/mean_curve'][0]:.0f}, RL {figure3['RL/mean_curve'][0]:.0f} points)")
hat_lead = int(np.argmin(hat_curve > rl_curve))  # HAT is above RL in episodes 1 to hat_lead
hat_later = hat_above[hat_lead:]  # and in these episodes after them
# the prose: shaping gains over RL and HAT, significantly but less than "much" (10%); neither final policy
# significantly ahead; HAT significantly below RL over learning; LfD poor; HAT above RL at the start, then below
# in all but a few isolated episodes
significant = {name: test["p_holm"] < 0.05 for name, test in tests3.items()}
head_start = figure3["RLfD (shaping)/mean_curve"][:early].mean() - figure3["RL/mean_curve"][:early].mean()
assert head_start > 2 * tests3["shaping > RL (average over learning)"]["difference"], "the head start is large"
assert 0 < gain < 0.10 and significant == {
    "shaping > RL (average over learning)": True, "shaping > 1.1 × RL (average, 'much')": False,
    "shaping > HAT (average over learning)": True, "RL > HAT (average over learning)": True,
    "RL > shaping (greedy final)": False, "shaping > RL (greedy final)": False,
    "RL > LfD (RL's final policy vs the tree)": True}
assert hat_lead >= 2 and hat_above[:hat_lead].tolist() == list(range(1, hat_lead + 1))
assert len(hat_later) <= 5 and np.all(np.diff(hat_later) > 1)  # a few, none of them next to another

# %% [markdown]
# What reproduces (`rlfd-teach reproduce mario-fig3` tests the paper's claims by criteria fixed before the
# paper-scale run and writes them with every number into its `summary.md`; the cell above makes the comparisons
# this section needs, with the demonstration as the unit):
#
# * **RLfD (shaping) learns faster than RL and than HAT**: significantly over the 1000 episodes, with the
#   demonstration as the unit (Holm-adjusted p = {{ tests3['shaping > RL (average over learning)']['p_holm']:.1g }}
#   against RL). But by about {{ 100 * gain:.0f }}%, not "much" (our criterion for "much" is 10% of RL's mean,
#   fixed in advance; its test gives p = {{ tests3["shaping > 1.1 × RL (average, 'much')"]['p_holm']:.2f }}), so the
#   first claim holds in its direction and misses its adverb. The head start is large (the first {{ early }}
#   episodes: {{ head_start:.0f }} points per episode ahead of RL), the rest is a slow approach of the same level;
#   after 1000 episodes neither learner's greedy policy is significantly ahead of the other's.
# * **HAT's "small initial improvement" lasts {{ hat_lead }} episodes, and then HAT is worse than RL.** HAT's mean
#   curve is above RL's in episodes 1 to {{ hat_lead }} ({{ hat_curve[0]:.0f }} against {{ rl_curve[0]:.0f }} points
#   in
#   episode 1) and below it from episode {{ hat_lead + 1 }} on, in all but {{ len(hat_later) }} isolated episodes;
#   over
#   the 1000 episodes it is significantly below RL (Holm-adjusted
#   p = {{ tests3['RL > HAT (average over learning)']['p_holm']:.1g }}), not "statistically the same". A
#   likely reason: its prior gives $B = 1$ to one action per state and 0 to the other eleven; the game's rewards are
#   mostly positive, so once tried the suggested action's value grows, and the agent keeps following the tree while
#   the other actions are tried only by the 5% exploration. A tree fitted to one suboptimal run suggests poor
#   actions in many of the states the learner meets.
# * **LfD is poor**, as in the paper: the tree of a single suboptimal run scores far below what RL learns (RL's
#   final policy scores {{ tests3["RL > LfD (RL's final policy vs the tree)"]['difference']:.0f }} points more per
#   episode).
#
# Each p-value here is a one-sided test on the ten demonstration means, Holm-adjusted over the {{ len(tests3) }}
# tests of the cell; the per-trial p beside it shows how much more certain counting the trials would pretend to be.
#
# ## 6 · Figure 4: the effect of the demonstrator
#
# (a) the average performance over the 1000 learning episodes, (b) the final performance, per demonstrator type;
# RL, which uses no demonstration, is the grey band, the demonstrators' own points the diamonds.
#
# **Predict, then run.** The paper found LfD best with the hand-coded agent, "the simple hand-coded policy
# demonstrations", and worst with the human. On MiniMario, with which demonstrator will LfD's tree be best?
#
# <details><summary>Answer (open after you have run the next two cells)</summary>
#
# With the **near-optimal RL agent** ({{ figure4['LfD/near-optimal RL/final'].mean():.0f }} points), not the
# hand-coded one ({{ figure4['LfD/hand-coded/final'].mean():.0f }}): the hand-coded agent chooses among its three
# actions at random, so its runs are consistent in *which* actions it uses but not in *where* it uses them, and a
# tree cannot summarise a coin toss. Worst, as in the paper, is the (simulated) human
# ({{ figure4['LfD/simulated human/final'].mean():.0f }}). Every LfD bar is far below RL's band.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
LEARNERS = ("RLfD (shaping)", "RLfD (HAT)", "LfD")


def bars(ax, metric, learners, title):
    width = 0.8 / len(learners)
    for k, label in enumerate(learners):
        stats = np.array([t_interval(figure4[f"{label}/{t}/{metric}"].astype(float)) for t in DEMONSTRATOR_TYPES])
        x = np.arange(len(DEMONSTRATOR_TYPES)) + (k - (len(learners) - 1) / 2) * width
        ax.bar(x, stats[:, 0], width, yerr=np.abs(stats[:, 1:].T - stats[:, 0]), capsize=3, label=label,
               color=colour(label), alpha=0.85)
    rl_mean, rl_low, rl_high = t_interval(figure4[f"RL/{metric}"].astype(float))
    ax.axhspan(rl_low, rl_high, color="0.5", alpha=0.25, lw=0)
    ax.axhline(rl_mean, color="0.4", lw=1.2, label="RL")
    ax.set_xticks(range(len(DEMONSTRATOR_TYPES)), DEMONSTRATOR_TYPES, fontsize=8)
    ax.set(ylabel="points", title=title)
    ax.grid(alpha=0.3, axis="y")


scale4 = figure4["meta"]["scale"]
fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(12, 4.2))
bars(ax_a, "average", LEARNERS[:2], "(a) average performance over learning")
bars(ax_b, "final", LEARNERS, f"(b) final performance (after {scale4['n_episodes']} episodes)")
ax_b.plot(range(len(DEMONSTRATOR_TYPES)), [figure4[f"demonstrator/{t}/points"].mean() for t in DEMONSTRATOR_TYPES],
          "kD", ms=5, label="demonstrator")
for ax in (ax_a, ax_b):
    ax.legend(frameon=False, fontsize=7, ncol=5, loc="upper center", bbox_to_anchor=(0.5, -0.1))
fig.suptitle(f"Figure 4 on MiniMario: {scale4['n_trials']} trials per bar, 95% CI")
plt.show()

# %% jupyter={"outputs_hidden": true}
print(f"{'average over learning':>48s}   {'final (greedy)':>16s}")
print(f"{'RL (no demonstration)':28s} {figure4['RL/average'].mean():8.1f} {'':9s} {figure4['RL/final'].mean():8.1f}")
for t in DEMONSTRATOR_TYPES:
    row = "   ".join(f"{figure4[f'{label}/{t}/average'].mean():6.0f} / {figure4[f'{label}/{t}/final'].mean():6.0f}"
                     for label in LEARNERS)
    print(f"{t:18s} shaping, HAT, LfD (average / final): {row}")
lfd_final = {t: figure4[f"LfD/{t}/final"].mean() for t in DEMONSTRATOR_TYPES}
print(f"\nLfD is best with the {max(lfd_final, key=lfd_final.get)} demonstrator and worst with the "
      f"{min(lfd_final, key=lfd_final.get)} one")


fig4 = {key: arm(figure4, key, key.split("/")[1]) for key in figure4 if key.endswith(("/average", "/final"))
        and not key.startswith("demonstrator/")}  # each type's arms share its demonstrations (paired)
comparisons = {}
for t in DEMONSTRATOR_TYPES:
    shaping, hat, rl_arm = (fig4[key] for key in (f"RLfD (shaping)/{t}/average", f"RLfD (HAT)/{t}/average",
                                                  "RL/average"))
    comparisons |= {f"shaping > RL, {t}": (shaping, rl_arm, {}), f"shaping > HAT, {t}": (shaping, hat, {}),
                    f"HAT > RL, {t}": (hat, rl_arm, {})}
    comparisons |= {f"{other} final > shaping's, {t}": (fig4["RL/final" if other == "RL" else f"{other}/{t}/final"],
                                                       fig4[f"RLfD (shaping)/{t}/final"], {})
                    for other in ("RL", "RLfD (HAT)", "LfD")}
print(f"\n{'one-sided test, per demonstration':44s} {'difference [95% CI]':>25s}  p, Holm-adjusted over these "
      f"{len(comparisons)}")
tests4 = tested(comparisons)
same_final = {f"{t}, shaping ≡ {other}": equivalent(fig4[f"RLfD (shaping)/{t}/final"],
                                                    fig4["RL/final" if other == "RL" else f"{other}/{t}/final"],
                                                    claims.EQUIVALENCE_MARGIN)["p"]
              for t in DEMONSTRATOR_TYPES for other in ("RL", "RLfD (HAT)")}
print(f"\nfinal policies equivalent within ±{claims.EQUIVALENCE_MARGIN:.0%} (TOST per demonstration): "
      f"smallest p = {min(same_final.values()):.2f}")


def significant_for(test_name):
    # The demonstrator types for which the test `test_name, <type>` is significant after Holm
    return [t for t in DEMONSTRATOR_TYPES if tests4[f"{test_name}, {t}"]["p_holm"] < 0.05]


# the prose below: shaping above RL for every type, above HAT for some; HAT above RL for none; no learner's final
# policy significantly better than shaping's, and none shown equivalent either
faster_than_hat = significant_for("shaping > HAT")
assert significant_for("shaping > RL") == list(DEMONSTRATOR_TYPES) and significant_for("HAT > RL") == []
assert 0 < len(faster_than_hat) < len(DEMONSTRATOR_TYPES) and "hand-coded" not in faster_than_hat
assert all(significant_for(f"{other} final > shaping's") == [] for other in ("RL", "RLfD (HAT)", "LfD"))
assert min(same_final.values()) > 0.05
hat_near_optimal = tests4["HAT > RL, near-optimal RL"]
assert hat_near_optimal["difference"] > 0
assert all(tests4[f"HAT > RL, {t}"]["difference"] < hat_near_optimal["difference"]
           for t in DEMONSTRATOR_TYPES if t != "near-optimal RL")
assert max(lfd_final, key=lfd_final.get) == "near-optimal RL" and min(lfd_final, key=lfd_final.get) == "simulated human"

# %% [markdown]
# Read against the paper's section 5.2:
#
# * "RLfD (shaping) shows a higher sample-efficiency while converging on equally good policies": **in part**.
#   For every demonstrator type shaping's average over learning is significantly above RL's (one-sided tests on
#   the demonstration means, Holm-adjusted over the cell's {{ len(tests4) }} tests); above HAT's significantly
#   only with the {{ ' and the '.join(faster_than_hat) }} demonstrations. No learner's final policy is
#   significantly better than shaping's, but that is not the same as *equally good* (notebook 05, section 0):
#   an equivalence test within ±{{ claims.EQUIVALENCE_MARGIN:.0% }} (TOST, per demonstration) cannot show it for any
#   type, even uncorrected (smallest p = {{ min(same_final.values()):.2f }}); ten demonstrations are too few.
#   Notice that shaping gains about as much from the simulated human, the weakest demonstrator, as from the
#   others: a demonstration used as a bias need not be good, only informative about where to look first.
# * "The consistency (or summarizability) of a demonstration clearly affects the LfD technique, with the simple
#   hand-coded policy demonstrations yielding the best LfD performance, while the very inconsistent human
#   demonstrations yield the worst": **half**. LfD is worst with the simulated human, whose demonstrations are the
#   most inconsistent, but best with the *near-optimal RL agent*, not the hand-coded one, and it is poor with
#   every demonstrator (all its bars are far below RL's band).
# * "using these low quality policies to bootstrap learning in RLfD (HAT) yields improved performance compared to
#   just RL": **no**, not significantly for any demonstrator. With the near-optimal one HAT is ahead of RL by
#   {{ hat_near_optimal['difference']:.0f }} points per episode (95% interval over the demonstrations
#   [{{ hat_near_optimal['ci95'][0]:.0f }}, {{ hat_near_optimal['ci95'][1]:.0f }}], not adjusted for the other
#   tests; Holm-adjusted over all {{ len(tests4) }}, p = {{ hat_near_optimal['p_holm']:.2f }}; counted per trial it
#   would look certain,
#   p = {{ hat_near_optimal['trial p']:.0e }}); with the other three it is no better than RL or worse, as in
#   Figure 3.
#
# The demonstrators' order differs from the paper's (section 4 above), so Figure 4 is not the same experiment with
# different numbers: the types are the paper's, their qualities are MiniMario's.

# %% [markdown]
# ## What you should now understand
#
# * The paper's Mario learner is tabular Q(λ) over six features: four booleans and the closest enemy's offset in a
#   21×21 window, $2^4 \times 442 = 7072$ states; $\Phi^D$ works on the same features scaled to $[0, 1]^6$.
# * The abstraction is not Markov (footnote 4): screens that need different actions share a state, so the best
#   policy over it is a compromise and constant-α learning keeps wandering.
# * With a table, initialising is literal, $Q_0(s, a) = \Phi^D(\bar s, a)$ for every state, and in Mario the paper
#   only initialises. With σ = 0.5 the potential is coarse (a boolean counts as much as the whole window) and small
#   next to the Q-values it biases.
# * On MiniMario at the paper's scale, RLfD (shaping) learns faster than RL and HAT (by about {{ 100 * gain:.0f }}%
#   over learning, not "much"); HAT's head start over RL lasts {{ hat_lead }} episodes and it then stays below RL
#   (but for {{ len(hat_later) }} isolated episodes); LfD is poor. The demonstrators'
#   order differs from the paper's, and LfD is worst with the (simulated) human but best with the near-optimal agent.
#
# **Now:** write the abstraction and the initial Q-table yourself in
# [exercises/09_mario](../exercises/09_mario.ipynb).
# **Next:** [10 · Beyond the paper](10_beyond_the_paper.ipynb): your own demonstrations, inconsistent teachers, and
# what section 6 of the paper proposes. Or first, if you have the time, the optional deep dives below.
#
# ---
#
# ## Optional deep dives
#
# Nothing in notebook 10 or in the exercise depends on these four sections; read them when you want to see more of
# MiniMario.
#
# ### A · The abstraction is not Markov (optional)
#
# Two screens from the same run that the learner cannot tell apart: Mario on solid ground, able to jump, facing
# right, no enemy in sight. One is the level's start, the other the same abstract state later in the run (the frames
# show where). What lies ahead differs, a pipe to jump over or open ground and a staircase; the abstract state does
# not.

# %%
hand_coded.reset(np.random.default_rng(1))
game = engine.new_game(LEVEL)
screens = {}  # abstract index -> the frames seen in that state, with Mario's x position
terminated = truncated = False
while not (terminated or truncated):
    screens.setdefault(int(abstraction.abstract_index(game)), []).append(
        (int(game.mario[engine.X]), render.draw_frame(LEVEL, game)))
    _, terminated, truncated = engine.step(LEVEL, game, hand_coded.act(LEVEL, game))

shared = int(abstraction.abstract_index(engine.new_game(LEVEL)))  # the state of the level's start
(x_first, first), (x_last, last) = min(screens[shared], key=lambda p: p[0]), max(screens[shared], key=lambda p: p[0])
print(f"one run visits {len(screens)} distinct abstract states; state {shared}, features "
      f"{abstract_features_of_index(shared).tolist()}, is {len(screens[shared])} of its ticks")
show_frames([first, last], [f"state {shared}, Mario at x = {x_first} px", f"state {shared}, Mario at x = {x_last} px"],
            width=3.6)
plt.show()

# %% [markdown]
# The abstraction forgets where Mario is in the level, what is in front of him (pipes, gaps, blocks) and whether
# he is big or small. A learner that must jump in one of these screens and not in the other cannot do both: its
# best policy is a compromise, and constant-α Q-learning on such a state never settles. That is why the
# near-optimal RL demonstrator of section 4 is the best of several checkpoints of a long run, not its last
# policy.

# %% [markdown]
# ### B · The landscape of $Q_0$ (optional)
#
# With the paper's σ the potential varies smoothly over the enemy window, falling to $e^{-2 (20/21)^2} \approx 0.16$
# from one corner to the opposite one. The landscape over the window, for Mario on the ground, able to jump, facing
# right (the booleans most of a run has), built from the suboptimal RL agent's run of section 3:

# %%
booleans = 442 * (8 + 4 + 2)  # can_jump, on_ground, facing_right; no fire
window = q0[booleans:booleans + 441].reshape(21, 21, 12)  # [dy + 10, dx + 10, a]
fig, (ax_value, ax_action) = plt.subplots(1, 2, figsize=(9.5, 3.6))
shown = ax_value.imshow(window.max(axis=2), origin="upper", extent=(-10.5, 10.5, 10.5, -10.5), cmap="viridis")
fig.colorbar(shown, ax=ax_value, shrink=0.85)
ax_value.set(title="max over a of Φᴰ(s, a)", xlabel="enemy dx (cells right)", ylabel="enemy dy (cells down)")
best = ax_action.imshow(window.argmax(axis=2), origin="upper", extent=(-10.5, 10.5, 10.5, -10.5), cmap="tab20",
                        vmin=0, vmax=11)
fig.colorbar(best, ax=ax_action, shrink=0.85, ticks=range(12)).ax.set_yticklabels(ACTION_MEANINGS, fontsize=6)
ax_action.set(title="argmax over a of Φᴰ(s, a)", xlabel="enemy dx (cells right)")
for ax in (ax_value, ax_action):
    ax.plot(0, 0, "w+", ms=10)  # Mario
plt.tight_layout()
plt.show()

# %% [markdown]
# A few broad regions, each the nearest demonstrated sample's action: a strong, *coarse* bias, as section 3 said.
#
# ### C · Figure 3 in miniature, live (optional)
#
# 10 trials of 300 episodes each, one method after the other; each trial learns from its own single-run
# demonstration of the suboptimal RL agent (this is `rlfd-teach reproduce mario-fig3 --trials 10 --episodes 300`
# without the files). A few seconds.

# %%
from rlfd_teach.demonstrators.mario import demonstrations

live_demos = [r.demonstration for r in demonstrations(demonstrators["suboptimal RL"], LEVEL, 10, seed=2015)]
live = {label: run_trials(MARIO, method, n_trials=10, n_episodes=300, seed=2015, demonstrations=live_demos,
                          progress=False)
        for label, method in methods.items()}
for label, results in live.items():
    print(f"{label:16s} average {ci_text(results.curves.mean(axis=1))}   final {ci_text(results.final)}")
fig, ax = plt.subplots(figsize=(7.5, 4))
plot_learning_curves({k: live[k] for k in ("RL", "RLfD (shaping)", "RLfD (HAT)")}, ax, window=20,
                     levels={"LfD": live["LfD"]}, ylabel="points",
                     title="live: 10 trials × 300 episodes, 95% CI (smoothed over 20 episodes)")
plt.show()

# %% [markdown]
# Ten trials give wide intervals: a live run shows the shape of Figure 3, and the shipped 100 trials decide.
#
# **Watching a learned policy.** One RLfD (shaping) agent learns for 300 episodes from the demonstration of
# section 3, then plays one episode greedily. Below, every 40th tick of it as one strip, then the whole episode as
# a small animation (every third tick at half resolution). For a player with a slider, run
# `render.animation_html(frames)` in a cell of your own (its page is too large to store in the notebook).

# %%
agent = make_agent(make_trial(MARIO, methods["RLfD (shaping)"], demo))
learned = agent.episodes(300, seed=1)
game = engine.new_game(LEVEL)
frames, terminated, truncated = [render.draw_frame(LEVEL, game)], False, False
while not (terminated or truncated):
    action = int(np.argmax(agent.q[abstraction.abstract_index(game)]))  # greedy on Q
    _, terminated, truncated = engine.step(LEVEL, game, action)
    frames.append(render.draw_frame(LEVEL, game))
print(f"last 20 learning episodes: {learned[-20:].mean():.0f} points on average; the greedy episode: "
      f"{game.game[engine.SCORE]} points, {engine.outcome_name(game)} after {len(frames) - 1} ticks")
ticks = list(range(0, len(frames), 40))
show_frames([frames[t] for t in ticks], [f"tick {t}" for t in ticks], width=1.9)
plt.show()

# %%
small = [PILImage.fromarray(frame[::2, ::2]) for frame in frames[::3]]
gif = io.BytesIO()
small[0].save(gif, format="GIF", save_all=True, append_images=small[1:], duration=200, loop=0)
Image(data=gif.getvalue(), format="gif")

# %% [markdown]
# ### D · Be the human demonstrator (optional)
#
# The player below is MiniMario tick by tick: each press of one of the 12 action buttons plays one (or, with the
# selector, 2, 4 or 8) ticks with that action, so your reaction time does not matter, only your decisions. Every
# tick is one recorded pair (s, a), s being the six features the learner sees. Play a run or two to the flag, then
# run the next cell. The player needs a live kernel; the still picture above it is its first screen, for readers of
# the stored notebook.

# %%
from rlfd_teach.widgets import mario_player, static_picture

player = mario_player()
display(static_picture(player))
plt.show()

# %% tags=["nbval-ignore-output"]
player.widget

# %% [markdown]
# The next cell scores your recording by replaying it on the level (`replay_points`: the game is deterministic, so
# the replay must visit exactly the recorded states) and learns from it: 10 trials of 300 episodes of RLfD
# (shaping), against the live RL curve of deep dive C. With fewer than 20 recorded ticks it uses a run of the
# simulated human instead, so the cell always runs. To put your recordings in Figure 4 in place of the simulated
# human: save them (the player's save button), load them with `Demonstration.load` and call
# `rlfd_teach.reproduce.mario.figure4(out, human_demonstrations=[...])`.

# %%
from rlfd_teach.demonstrators.mario import replay_points

if player.state.n_steps < 20:
    print(f"{player.state.n_steps} ticks recorded: learning from a run of the simulated human instead")
    mine = play_run(demonstrators["simulated human"], LEVEL, seed=0).demonstration
else:
    mine = player.demonstration()
    print(f"your {len(mine)} ticks in {mine.n_episodes} episode(s) scored {replay_points(mine, LEVEL)} points")
yours = {"RL": live["RL"],
         "RLfD (shaping)": run_trials(MARIO, methods["RLfD (shaping)"], n_trials=10, n_episodes=300, seed=2015,
                                      demonstrations=mine, progress=False)}
fig, ax = plt.subplots(figsize=(7, 3.6))
plot_learning_curves(yours, ax, window=20, ylabel="points",
                     title=f"learning from one {len(mine)}-tick demonstration, 10 trials")
plt.show()

# %% [markdown]
# **Next:** [10 · Beyond the paper](10_beyond_the_paper.ipynb).
