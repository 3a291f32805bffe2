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
# *Generated from `tools/notebooks/lectures/00_welcome.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 00_welcome`; edits made only in this notebook are lost.*

# %% [markdown]
# # 00 · Welcome: Reinforcement Learning from Demonstration through Shaping
#
# This course teaches one paper, piece by piece, until you can rebuild its method and check its experiments
# yourself:
#
# > Tim Brys, Anna Harutyunyan, Halit Bener Suay, Sonia Chernova, Matthew E. Taylor and Ann Nowé.
# > *Reinforcement Learning from Demonstration through Shaping.* In *Proceedings of the Twenty-Fourth International
# > Joint Conference on Artificial Intelligence (IJCAI 2015)*, pages 3352–3358.
# > [Abstract](https://www.ijcai.org/Abstract/15/472) · [PDF](https://www.ijcai.org/Proceedings/15/Papers/472.pdf)
#
# This notebook says what the paper is about, draws its method in one picture, maps the course, and shows how the
# exercises, their checks and the reproduction commands work. It runs in a few seconds. The course's
# [glossary](../docs/glossary.md) explains every term it uses ($\Phi^D$, Q-value reuse, look-ahead advice, HAT's
# $B$ and $C$, ...); keep it open in a second tab.
#
# | | |
# |---|---|
# | **You will be able to** | say what RL, LfD and RLfD are; draw the paper's method (Φᴰ initialises and shapes a Q(λ) learner); name the four methods the paper compares; run an exercise's check and read what it says |
# | **Prerequisites** | Python and NumPy; the idea of a Markov decision process and of a reward helps but is not needed (notebook 01 starts from there) |
#
# **Study time:** about 20 minutes.

# %% [markdown]
# ## What RLfD is
#
# Two ways for an agent to learn a task:
#
# * **Reinforcement learning (RL)** learns from a *reward* signal that defines the task. Simple algorithms such as
#   Q-learning come with "strong theoretical guarantees for convergence to optimal behaviour", but "often require
#   (too) many experiences for learning" (section 1), especially when the reward is *sparse*: zero almost
#   everywhere, informative only at the goal or at failure.
# * **Learning from demonstration (LfD)** learns from a teacher's *demonstrations*, sequences of state-action pairs,
#   and derives a policy that mimics and generalises them. It can be fast, but "no guarantees can be provided for
#   the quality of the demonstrations, and thus the learned behavior" (abstract): demonstrations may be few, may
#   not cover the state space, and may be suboptimal.
#
# **RLfD** is the setting "where both the ground truth (reward) and demonstrations are available" (section 3). The
# paper's proposal: use the demonstrations "not to directly derive behaviour, but as a bias for the RL process"
# (section 1).
# The bias is a potential function built from the demonstrations, fed to the learner through potential-based
# **reward shaping**, which provably does not change the optimal policy (notebook 03 reads the fine print). So the
# agent keeps RL's guarantees, however poor the demonstrations, and uses them to explore where the teacher went.

# %%
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

plt.rcParams.update({"figure.dpi": 90})


# %% [markdown]
# ## The paper in one picture
#
# A teacher's demonstrated state-action pairs $(s^d, a^d)$ become the **demonstration potential**
# $\Phi^D(s, a)$ (section 3): high where the teacher took action $a$ in states similar to $s$, low far from them,
# and zero for an action it never took. $\Phi^D$ enters an ordinary Q(λ) learner twice: as the initial action
# values, $Q_0 = \Phi^D$, and as a shaping reward $F^D$ added to the environment's own reward $R$. The learner still
# learns from $R$, so in theory the demonstrations change *how fast* it learns, not *what* it converges to; the fine
# print (notebook 03), and what happens to the paper's recipe in practice (notebook 05), come later.

# %%
def box(ax, x, y, width, height, title, body, colour):
    ax.add_patch(FancyBboxPatch((x, y), width, height, boxstyle="round,pad=0.05,rounding_size=0.15",
                                facecolor=colour, edgecolor="0.25", lw=1.2))
    ax.text(x + width / 2, y + height * 0.72, title, ha="center", va="center", fontsize=11, weight="bold")
    ax.text(x + width / 2, y + height * 0.36, body, ha="center", va="center", fontsize=9.5, linespacing=1.4)


def arrow(ax, start, end):
    ax.add_patch(FancyArrowPatch(start, end, arrowstyle="-|>", mutation_scale=16, lw=1.5, color="0.25"))


fig, ax = plt.subplots(figsize=(10, 4.4))
ax.set(xlim=(0, 10), ylim=(0, 4.4))
ax.axis("off")
box(ax, 0.1, 2.6, 2.5, 1.5, "teacher", "demonstrations\n(sᵈ₀, aᵈ₀), …, (sᵈₙ, aᵈₙ)", "#fde9c8")
box(ax, 3.5, 2.6, 3.6, 1.5, "demonstration potential", "Φᴰ(s, a) = max exp(−‖s − sᵈ‖² / 2σ)\n"
    "over the demonstrated (sᵈ, a)", "#dbe9f6")
box(ax, 3.5, 0.2, 3.6, 1.5, "Q(λ) learner", "starts from Q₀ = Φᴰ\nlearns from R + Fᴰ", "#dcefdc")
box(ax, 7.9, 0.2, 2.0, 1.5, "environment", "sparse reward R\n(−1 on failure)", "#eeeeee")
arrow(ax, (2.65, 3.35), (3.45, 3.35))
ax.text(3.05, 3.55, "Σ = σI", ha="center", fontsize=9)
arrow(ax, (4.3, 2.55), (4.3, 1.75))
ax.text(4.15, 2.15, "initialise  Q₀ = Φᴰ", ha="right", va="center", fontsize=9.5)
arrow(ax, (6.3, 2.55), (6.3, 1.75))
ax.text(6.45, 2.15, "shape  Fᴰ = γΦᴰ(s′, a′) − Φᴰ(s, a)", ha="left", va="center", fontsize=9.5)
arrow(ax, (7.15, 1.2), (7.85, 1.2))
ax.text(7.5, 1.32, "a", ha="center", fontsize=9.5)
arrow(ax, (7.85, 0.7), (7.15, 0.7))
ax.text(7.5, 0.48, "s′, R", ha="center", fontsize=9.5)
ax.text(8.65, 3.45, "the guarantee: shaping with\na potential keeps the optimal\npolicy, whatever the teacher\n"
        "did (Ng et al. 1999; Wiewiora\net al. 2003; the fine print:\nnotebook 03)", ha="center", va="center", fontsize=9, style="italic",
        color="0.3")
ax.set_title("RLfD through shaping (Brys et al. 2015, section 3)", fontsize=12)
plt.show()

# %% [markdown]
# In the paper's words (section 3): "This approach to learning, i.e. relying on the ground truth for learning and
# using demonstrations as a heuristic bias, has several advantages. Because we use RL on the true reward signal, we
# leverage the available theoretical guarantees for convergence and optimality. The potential sub-optimality of
# demonstrations will furthermore not compromise optimality, thanks to the theoretical guarantees of reward shaping.
# Finally, the problem of high sample complexity in RL without prior knowledge is mitigated thanks to the exploratory
# bias introduced by the demonstrations."
#
# The experiments (section 5) compare four methods that span the range from RL to LfD. In the course's library a
# method is *data*: a prior $b(s, a)$ built from the demonstrations, and the ways it enters learning. HAT (Taylor et
# al. 2011) is the earlier RLfD method the paper compares with; it summarises the demonstrations with a C4.5 decision
# tree and initialises $Q$ with a bonus for the tree's action.

# %%
from rlfd_teach import lfd, rl, rlfd_hat, rlfd_shaping

print(f"{'method':16s} {'prior b(s, a)':16s} {'initialise Q₀ = b':>18s} {'shape with F':>13s} {'learns':>7s}")
for method in (rl(), rlfd_shaping(sigma=0.2), rlfd_hat(), lfd()):
    yes = {True: "yes", False: "–"}
    print(f"{method.name:16s} {str(method.prior or '–'):16s} {yes[method.initialise]:>18s} "
          f"{yes[method.shape]:>13s} {yes[method.learn]:>7s}   {dict(method.prior_params) or ''}")

# %% [markdown]
# ## The course map
#
# Each stage is a lecture notebook in `notebooks/` (read it, run it, change it) and, for most stages, an exercise in
# `exercises/` in which you build the stage's piece yourself. The capstone exercise
# [10_capstone_rlfd](../exercises/10_capstone_rlfd.ipynb) comes after lecture 05 (or at the end): you assemble the
# whole method in a learner of your own and test it with an ablation.
#
# | stage | notebook | paper | you learn |
# |---|---|---|---|
# | 00 | this notebook | 1, 3 | what RLfD is, how the course works |
# | 01 | [MDPs and Q-learning](01_mdps_and_q_learning.ipynb) | 2.1 | MDPs, value iteration as ground truth, ε-greedy Q-learning, learning curves with 95% confidence intervals |
# | 02 | [Tile coding and Watkins's Q(λ)](02_tile_coding_and_q_lambda.ipynb) | 5.1 | function approximation for Cart Pole, eligibility traces, the RL baseline |
# | 03 | [Reward shaping](03_reward_shaping.ipynb) | 2.2 | potential-based shaping and why it is safe, what breaks it, look-ahead advice, shaping = initialisation |
# | 04 | [Demonstrations and the Gaussian potential](04_demonstrations_and_the_gaussian_potential.ipynb) | 2.3, 3, 6 | recording demonstrations, $\Phi^D$ and its "mountain ranges", σ as a variance, the k-d tree |
# | 05 | [RLfD by shaping on Cart Pole](05_rlfd_shaping_on_cartpole.ipynb) | 3, 5.1 | how a claim is tested; Figure 1's RL vs shaping; initialise, shape or both; why the paper's recipe falls behind RL; look-ahead advice |
# | 06 | [C4.5 decision trees](06_c45_decision_trees.ipynb) | 5 | entropy, gain ratio, thresholds, pruning; the tree as an LfD policy |
# | 07 | [HAT](07_hat.ipynb) | 4, 5.1 | HAT's value bonus; Figure 1 complete |
# | 08 | [How much demonstration is enough?](08_how_much_demonstration.ipynb) | 5.1 | Figure 2: 1 to 4096 demonstrated steps; local vs global use of demonstrations |
# | 09 | [Mario](09_mario.ipynb) | 5.2 | MiniMario, the state abstraction, four demonstrators, Figures 3 and 4 |
# | 10 | [Beyond the paper](10_beyond_the_paper.ipynb) | 6, 7 | your own demonstrations, inconsistent teachers, the scale of Φ, ensembles, which unstated choices decide the Cart Pole results, dynamic potentials, reading list |
# | 10 | capstone exercise [10_capstone_rlfd](../exercises/10_capstone_rlfd.ipynb) | 3, 5.1 | build RLfD yourself: your own Q(λ) with a prior (initialise, shape, look-ahead), your $\Phi^D$ over a gridworld, an ablation with an optimistic and a pessimistic start |
#
# Each lecture's first cell states its learning objectives, prerequisites and study time; the table of study times
# below is read from those headers (and from the exercises' headers), so it says what the notebooks say. The times
# are for a student who reads the prose, answers the predict-then-run questions and does the exercise; optional
# deep dives come on top.

# %%
import json
import re
from pathlib import Path

#: the one format of every notebook's study time: a line of its header that starts
#: **Study time:** about N minutes, optionally followed by (+M optional)
STUDY_TIME = re.compile(r"^\*\*Study time:\*\* about (\d+) minutes(?: \(\+(\d+) optional\))?", re.M)


def header_text(notebook):
    "The first markdown cell after the generated-from banner of a notebook file: its header."
    cells = [cell for cell in json.loads(Path(notebook).read_text(encoding="utf-8"))["cells"]
             if cell["cell_type"] == "markdown"]
    return "".join(cells[1]["source"])


def study_time(notebook):
    "The minutes of a notebook's header, (core, optional), read from its one **Study time:** line."
    found = STUDY_TIME.findall(header_text(notebook))
    if len(found) != 1:
        raise ValueError(f"{notebook}: its header must state its study time once, on a line starting "
                         f"'**Study time:** about N minutes' (optionally '(+M optional)'); it has {len(found)}")
    core, optional = found[0]
    return int(core), int(optional or 0)


def minutes(core, optional):
    "45, or 40 (+20 optional)."
    return f"{core}" + (f" (+{optional} optional)" if optional else "")


lectures = {path.stem[:2]: path for path in sorted(Path(".").glob("[0-9][0-9]_*.ipynb"))}
exercises = {path.stem[:2]: path for path in sorted(Path("../exercises").glob("[0-9][0-9]_*.ipynb"))}
rows, course = [], [0, 0]
for stage in sorted(lectures.keys() | exercises.keys()):
    times = {kind: study_time(found[stage]) for kind, found in (("lecture", lectures), ("exercise", exercises))
             if stage in found}
    total = [sum(time[part] for time in times.values()) for part in (0, 1)]
    course = [course[0] + total[0], course[1] + total[1]]
    cells = [f"[{found[stage].stem}]({'' if kind == 'lecture' else '../exercises/'}{found[stage].name}) | "
             f"{minutes(*times[kind])}" if kind in times else "– | –"
             for kind, found in (("lecture", lectures), ("exercise", exercises))]
    rows.append(f"| {stage} | {' | '.join(cells)} | {minutes(*total)} |")
study_table = "\n".join([
    "| stage | lecture | minutes | exercise | minutes | stage, minutes |", "|---|---|---|---|---|---|", *rows,
    f"| all | | | | | {minutes(*course)}: about {course[0] / 60:.0f} hours, "
    f"{course[1] / 60:.1f} more with every optional part |"])
print(f"{len(lectures)} lectures and {len(exercises)} exercises state their study time in one format: "
      f"{course[0]} minutes in all (+{course[1]} optional)")

# %% [markdown]
# {{ study_table }}
#
# One stage a week makes a one-semester module. Stuck on a term? The
# [glossary](../docs/glossary.md) defines each one and says which notebook introduces it.
#
# Each exercise in `exercises/` has the stage's number, e.g.
# [exercises/04_demo_potential](../exercises/04_demo_potential.ipynb) (write $g$, $\Phi^D$ and $F$).
#
# ## How the exercises and their checks work
#
# An exercise notebook explains a piece of the method with the paper's equations, then asks you to write it: a cell
# with a function stub and `# YOUR CODE HERE`. The cell after it checks your function:
#
# ```python
# from rlfd_teach import checks as check
#
# check.gaussian_similarity(gaussian_similarity)
# ```
#
# `check.<task>(your_function)` calls your function on seeded inputs and edge cases and compares the answers with
# the library's own implementation. It either passes, or shows the first input where your answer differs, the
# expected and the received value, and a hint when your answer matches a known mistake. For example, here is a
# similarity $g(s, s^d) = \exp(-\lVert s - s^d \rVert^2 / 2\sigma)$ written with $\sigma^2$ where the paper's
# $\Sigma = \sigma I$ puts $\sigma$ (notebook 04 explains the difference), and then the correct one:

# %%
from rlfd_teach import checks as check


def gaussian_similarity(s, s_d, sigma):  # a common mistake: σ read as a standard deviation
    return float(np.exp(-np.sum((np.asarray(s) - np.asarray(s_d)) ** 2) / (2 * sigma**2)))


check.gaussian_similarity(gaussian_similarity)


# %%
def gaussian_similarity(s, s_d, sigma):  # g = exp(−‖s − sᵈ‖² / 2σ), Σ = σI
    return float(np.exp(-np.sum((np.asarray(s) - np.asarray(s_d)) ** 2) / (2 * sigma)))


check.gaussian_similarity(gaussian_similarity)

# %% [markdown]
# The same checks grade your submission: the instructor runs `rlfd-teach grade`, which executes your notebook in a
# fresh kernel and compares your functions' answers with the reference in the grader's own process, on the same
# kinds of inputs (possibly with a secret seed). If the checks pass in your notebook, your code does what the task
# asks. `check.all_tasks()` lists every task of the course.

# %% [markdown]
# ## Running things
#
# * **Set-up.** `make lab` creates the environment and opens JupyterLab on `notebooks/`; `make test` runs every test,
#   including every notebook through nbval.
# * **Seeds.** Every random number comes from a seed, so every result in the notebooks (timings aside) comes out
#   the same on every run. Trial $i$ of an experiment uses `numpy.random.SeedSequence(seed).spawn(n)[i]`, so results do not depend on
#   how many parallel jobs run them.
# * **Speed.** The learners are plain Python loops compiled by numba. The first run of a notebook compiles them (a
#   few seconds to half a minute); later runs reuse the compiled code. To step through a learner with a debugger,
#   set `NUMBA_DISABLE_JIT=1` before starting the kernel: the same code then runs as ordinary Python and gives
#   bit-identical numbers, only slower.
# * **Scale.** The notebooks run small experiments (10 or 20 trials in most, a handful in some; a hundred to a few
#   hundred episodes) so that they finish in seconds; each says how to run at the paper's scale (100 trials, 1000 episodes). Results of trials are cached
#   under `~/.cache/rlfd-teach` (or `$RLFD_TEACH_CACHE`), keyed by their whole configuration and the library's
#   source, so repeating an experiment is instant.
#
# **Reproducing the paper's figures** is one command per figure, at the paper's scale by default:
#
# ```bash
# rlfd-teach reproduce cartpole-fig1       # Figure 1: RL, RLfD (shaping), RLfD (HAT), LfD with 128-step demonstrations
# rlfd-teach reproduce cartpole-fig2       # Figure 2: demonstration lengths 1 ... 4096
# rlfd-teach reproduce cartpole-ablation   # how Φᴰ should enter Q(λ): initialise, shape, both, look-ahead advice
# rlfd-teach reproduce cartpole-fig1 --trials 20 --episodes 300 --n-jobs 2 --out results/quick   # a quick look
# ```
#
# Each writes the figure, the raw per-trial curves, CSV tables and a `summary.md` that states each of the paper's
# claims, the criterion it is tested with, the measured numbers and whether the claim held. Not all of them do;
# finding out which, and why, is part of the course (`docs/reproduction.md`).
#
# ## What you should now understand
#
# * RL learns from reward with guarantees but slowly; LfD learns from demonstrations quickly but without
#   guarantees; RLfD uses demonstrations as a *bias* for RL.
# * The paper's bias is the demonstration potential $\Phi^D(s, a)$, used to initialise $Q_0 = \Phi^D$ and to shape
#   the reward with $F^D = \gamma\Phi^D(s', a') - \Phi^D(s, a)$; potential-based shaping keeps the optimal policy
#   (for a state-action potential, provided the agent acts on $Q + \Phi$: notebook 03).
# * In the library a method is data: a prior, *initialise*, *shape*. RL, RLfD (shaping), RLfD (HAT) and LfD are four
#   rows of one table.
# * Exercises end in `check.<task>(your_function)`, which compares your function with the library's on seeded
#   inputs and explains the first difference; `rlfd-teach reproduce NAME` regenerates a figure of the paper and
#   tests its claims.
#
# **Predict first** (a warm-up for the predict-then-run questions of every lecture: think, then open the answer).
# The paper's RLfD (shaping) starts the learner from $Q_0 = \Phi^D$ *and* adds the shaping reward $F^D$. If the
# teacher demonstrated badly, can the agent still end up with the optimal policy?
#
# <details><summary>Answer</summary>
#
# With potential-based shaping, yes: it changes how fast the agent learns, not what it converges to. But the fine
# print matters: for a state-action potential like $\Phi^D$ the guarantee holds only for an agent that acts on
# $Q + \Phi^D$ (notebook 03), and notebook 05 shows what happens to the paper's recipe, which acts on $Q$.
# </details>
#
# **Next:** [01 · MDPs and Q-learning](01_mdps_and_q_learning.ipynb), the learner everything else is built on.
