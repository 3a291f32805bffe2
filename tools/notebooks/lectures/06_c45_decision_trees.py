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
# *Generated from `tools/notebooks/lectures/06_c45_decision_trees.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 06_c45_decision_trees`; edits made only in this notebook are lost.*

# %% [markdown]
# # 06 · C4.5 decision trees: the LfD baseline
#
# The paper compares shaping with two methods that summarise the demonstrations with a classifier, "a C4.5 decision
# tree classifier [Quinlan, 1993]" (section 5): **LfD** executes the tree as the policy, and **RLfD (HAT)** gives the
# action the tree suggests a head start in $Q$. The paper credits the tree with a real strength: for the longest
# Cart Pole demonstrations LfD beats shaping, "explained by C4.5 smoothing out the inconsistencies present in the
# demonstrations (5% random moves), while RLfD (shaping) uses each sample individually" (section 5.1).
#
# **Learning objectives.** After this notebook you can
# - compute the class entropy, the information gain, the split information and the gain ratio of a test, and say
#   why C4.5 divides gain by split information;
# - find the threshold of a continuous attribute the way C4.5 does, and tell C4.5's tree from scikit-learn's;
# - fit the tree to a Cart Pole demonstration and run it as the paper's LfD policy.
#
# **Prerequisites.** Notebook [04](04_demonstrations_and_the_gaussian_potential.ipynb) (recorded demonstrations,
# normalised states); logarithms and a little probability. No earlier knowledge of decision trees. The
# [glossary](../docs/glossary.md) lists the course's terms; the paper is
# [Brys et al., IJCAI 2015](https://www.ijcai.org/Proceedings/15/Papers/472.pdf).
#
# **Study time:** about 40 minutes (+20 optional) of reading with the two predict-then-run questions. The two
# **optional deep dives**, the MDL correction of thresholds (in section 4) and pessimistic pruning (section 6), are
# the 20; the exercise does not need them, and you may skip them on a first pass. Run time: under a minute (the
# first run also trains the Cart Pole teacher, once).
#
# This notebook builds C4.5 piece by piece with Quinlan's own example, the golf data, and then puts it to work:
#
# 1. the class entropy $\mathrm{info}(T)$;
# 2. information gain, and why C4.5 divides it by the split information (gain ratio);
# 3. thresholds for continuous attributes;
# 4. the recursion that grows the tree;
# 5. *(optional deep dive)* pessimistic pruning with $U_{CF}$, and subtree raising;
# 6. C4.5 against scikit-learn's `DecisionTreeClassifier(criterion="entropy")`, on iris and on a Cart Pole
#    demonstration;
# 7. LfD: the tree as a Cart Pole policy, and how its quality grows with the demonstration's length.
#
# The library's C4.5 is `rlfd_teach.c45.C45Classifier`, a scikit-learn estimator that builds the trees Weka's J48
# (C4.5 release 8) builds. The exercise of this stage,
# [exercises/06_c45_decision_trees](../exercises/06_c45_decision_trees.ipynb), has you write the pieces yourself.

# %%
# %matplotlib inline
import inspect

import matplotlib.pyplot as plt
import numpy as np
from sklearn.datasets import load_iris
from sklearn.model_selection import cross_val_score
from sklearn.tree import DecisionTreeClassifier
from sklearn.tree import export_text as sklearn_export_text

from rlfd_teach import colour, episode_lengths, lfd, record, run_trials, t_interval, train_cartpole_demonstrator
from rlfd_teach.c45 import (GOLF_ATTRIBUTES, GOLF_CLASSES, GOLF_VALUES, C45Classifier, added_errors, admissible_cuts,
                            gain, gain_ratio, golf_data, grow_tree, info, mdl_penalty, minimum_split_weight, split_info)
from rlfd_teach import PAPER_RANDOM_MOVE_PROB
from rlfd_teach.domains.cartpole import CARTPOLE, SPEC

plt.rcParams.update({"figure.dpi": 90, "axes.grid": True, "grid.alpha": 0.3})
np.set_printoptions(precision=4, suppress=True)

# %% [markdown]
# ## 1 · Quinlan's golf data
#
# The running example of Quinlan's book (Figure 1-2): on 14 days, the weather and whether golf was played.
# Outlook and windy are **nominal** attributes (stored as codes), temperature and humidity **continuous**.

# %%
X, y = golf_data()
OUTLOOK, TEMPERATURE, HUMIDITY, WINDY = range(4)
GOLF_NAMES = {OUTLOOK: list(GOLF_VALUES["outlook"]), WINDY: list(GOLF_VALUES["windy"])}

print(f"{'day':>4s}" + "".join(f"{name:>13s}" for name in GOLF_ATTRIBUTES) + "   class")
for day, (row, label) in enumerate(zip(X, y), start=1):
    print(f"{day:4d}{GOLF_VALUES['outlook'][int(row[OUTLOOK])]:>13s}{row[TEMPERATURE]:13.0f}"
          f"{row[HUMIDITY]:13.0f}{GOLF_VALUES['windy'][int(row[WINDY])]:>13s}   {GOLF_CLASSES[label]}")

# %% [markdown]
# ## 2 · How much information is in the class?
#
# If the classes of a set of cases $T$ have proportions $p_j = |T_j| / |T|$, telling the class of one case takes on
# average
#
# $$\mathrm{info}(T) = -\sum_j p_j \log_2 p_j \ \text{ bits}$$
#
# (Quinlan 1993, section 2.2): 0 for a set of one class, 1 bit for two equally frequent classes. The golf data has
# 9 days of Play and 5 of Don't Play. scikit-learn's trees use the Gini impurity $1 - \sum_j p_j^2$ by default;
# `criterion="entropy"` selects this one. The two differ in scale, not much in shape:

# %%
counts = np.bincount(y)
print(f"class counts {dict(zip(GOLF_CLASSES, counts.tolist()))}:  info(T) = {info(counts):.4f} bits")

p = np.linspace(0.0, 1.0, 201)
fig, ax = plt.subplots(figsize=(5.5, 3.2))
ax.plot(p, [info([q, 1 - q]) for q in p], label=r"entropy $-\sum p_j \log_2 p_j$ (C4.5)")
ax.plot(p, 1 - p**2 - (1 - p) ** 2, label=r"Gini $1 - \sum p_j^2$ (CART)")
ax.plot(9 / 14, info(counts), "ko", ms=5)
ax.annotate("golf: 9 of 14 play", (9 / 14, info(counts)), xytext=(0.7, 0.62), fontsize=9,
            arrowprops={"arrowstyle": "->", "color": "0.3"})
ax.set(xlabel="share of the first class", ylabel="impurity", title="two classes")
ax.legend(frameon=False, fontsize=9, loc="lower center")
plt.show()


# %% [markdown]
# ## 3 · Information gain, split information and gain ratio
#
# A test $X$ with outcomes $1, \dots, n$ splits $T$ into $T_1, \dots, T_n$. Its **gain** is the information it
# saves:
#
# $$\mathrm{gain}(X) = \mathrm{info}(T) - \sum_i \frac{|T_i|}{|T|}\,\mathrm{info}(T_i).$$
#
# Gain alone favours tests with many outcomes, so C4.5 divides it by the **split information**, the information
# in the partition itself:
#
# $$\mathrm{split\ info}(X) = -\sum_i \frac{|T_i|}{|T|} \log_2 \frac{|T_i|}{|T|}, \qquad
#   \mathrm{gain\ ratio}(X) = \frac{\mathrm{gain}(X)}{\mathrm{split\ info}(X)}.$$
#
# The library's `criteria` functions take the class counts of each branch. Here are outlook and windy, and the
# extreme of a many-valued attribute: the day's number, which puts every case in a branch of its own.
#
# **Predict, then run.** Of the three tests outlook, windy and the day's number, which has the largest *gain*?
# Which the largest *gain ratio*? And which will C4.5 choose?
#
# <details><summary>Answer (open after you have run the next two cells)</summary>
#
# The day's number has both the largest gain (0.940 bits: every branch is pure) and the largest gain ratio (0.247
# against outlook's 0.156), yet C4.5 chooses outlook: a test must send at least 2 cases down at least two of its
# branches, which a branch per day cannot. The paragraph after the next cell explains.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cells;
# their outputs stay folded until you click them)*

# %% jupyter={"outputs_hidden": true}
def branch_counts(values):
    "|T_ij|: the number of days with value i and class j."
    return np.array([np.bincount(y[values == value], minlength=2) for value in np.unique(values)])

day_number = np.arange(14)
scores = {}  # test -> (gain, split info, gain ratio), as printed
print(f"{'test':10s} {'gain':>7s} {'split info':>11s} {'gain ratio':>11s}")
for name, values in (("outlook", X[:, OUTLOOK]), ("windy", X[:, WINDY]), ("day", day_number)):
    per_branch = branch_counts(values)
    test_gain = float(gain(per_branch, 14))
    test_split = float(split_info(per_branch.sum(axis=1), 14))
    print(f"{name:10s} {test_gain:7.3f} {test_split:11.3f} {float(gain_ratio(test_gain, test_split)):11.3f}")
    scores[name] = round(test_gain, 3), round(test_split, 3), round(float(gain_ratio(test_gain, test_split)), 3)
assert scores["outlook"] == (0.247, 1.577, 0.156) and scores["day"] == (0.940, 3.807, 0.247)  # Quinlan's, the prose

# %% [markdown]
# Outlook gains 0.247 bits and its 5/4/5 partition costs 1.577, so its gain ratio is 0.156 (Quinlan's numbers).
# The day number gains everything, 0.940 bits, but its split information, $\log_2 14 = 3.807$, cuts that to
# 0.247: still above outlook's ratio. C4.5 has two more safeguards. It only considers tests whose gain is at least
# the *average* gain of all tests (so a test cannot win by a tiny split information alone), and it only admits a
# test that sends at least 2 cases (`min_instances`) down at least two of its branches, which the day number
# cannot. Given the day number as a nominal attribute, C4.5 still chooses outlook:

# %% jupyter={"outputs_hidden": true}
with_days = C45Classifier(nominal_features=[OUTLOOK, WINDY, 4]).fit(np.column_stack([X, day_number]), y)
print(with_days.export_text([*GOLF_ATTRIBUTES, "day"], GOLF_CLASSES, {**GOLF_NAMES, 4: list(map(str, day_number))}))


# %% [markdown]
# ## 4 · Thresholds for continuous attributes
#
# A continuous attribute $A$ gets a binary test $A \le t$ (section 2.3). C4.5 sorts the cases on $A$ and tries
# every cut between two neighbouring *different* values that leaves enough cases on each side (at least 2 here;
# release 8 asks for 10% of the cases per class, between 2 and 25). The cut of largest gain wins.
#
# > **Optional deep dive: the MDL correction.** Picking the best of many cuts is itself a choice that costs
# > information, so the winning cut's gain pays Quinlan's (1996) MDL correction $\log_2(\#\text{cuts}) / |T|$.
# > The plot's dashed line is that correction; the rest of the notebook and the exercise only need to know that
# > a continuous test must beat it.
#
# On all 14 days, humidity's cuts gain little, and none survives the correction, so humidity offers no test at the
# root, where outlook wins:

# %%
def cut_gains(values, labels):
    "The admissible cuts of a continuous attribute: their midpoints and gains (the library's split search)."
    order = np.argsort(values, kind="stable")
    sorted_values, one_hot = values[order], np.eye(2)[labels[order]]
    cuts, below, above = admissible_cuts(sorted_values, one_hot, minimum_split_weight(len(labels), 2, 2))
    midpoints = (sorted_values[cuts] + sorted_values[cuts + 1]) / 2
    return midpoints, gain(np.stack([below[cuts], above[cuts]], axis=1), len(labels))

sunny = X[:, OUTLOOK] == 0
fig, axes = plt.subplots(1, 2, figsize=(10, 3.2), sharey=True)
best_against_correction = {}  # does the best cut's gain beat the MDL correction?
for ax, rows, title in ((axes[0], np.ones(14, dtype=bool), "all 14 days"), (axes[1], sunny, "the 5 sunny days")):
    midpoints, gains = cut_gains(X[rows, HUMIDITY], y[rows])
    penalty = mdl_penalty(len(midpoints), rows.sum())
    ax.plot(midpoints, gains, "o-", label="gain of the cut")
    ax.axhline(penalty, color="tab:red", ls="--", label="MDL correction log₂(#cuts) / |T|")
    ax.set(xlabel="cut of humidity (midpoint)", title=title)
    print(f"{title}: {len(midpoints)} cuts, best gain {gains.max():.3f} at {midpoints[np.argmax(gains)]:g}, "
          f"correction {penalty:.3f}")
    best_against_correction[title] = gains.max() > penalty
assert best_against_correction == {"all 14 days": False, "the 5 sunny days": True}  # the prose, before and after
axes[0].set_ylabel("bits")
axes[1].legend(frameon=False, fontsize=9)
fig.tight_layout()
plt.show()

# %% [markdown]
# On the sunny days, humidity 70, 70 | 85, 90, 95 separates Play from Don't Play perfectly, and the cut's midpoint
# is 77.5. C4.5 does not report the midpoint: it reports **the largest value in the whole training set that is at
# most the midpoint**, so that the tree only mentions values it has seen. That is 75 (day 9, an overcast day),
# which is why Quinlan's tree reads "humidity ≤ 75", a value no sunny day has. scikit-learn reports midpoints.
#
# ## 5 · Growing the tree: divide and conquer
#
# The tree grows recursively (section 2.1): a node whose cases are too few, of one class, or offer no admissible
# test becomes a leaf labelled with the majority class; otherwise the best test splits the cases, and a subtree
# grows from each part. Among the attributes' tests, C4.5 picks the largest gain ratio among those with at least
# the average gain. The library's recursion reads like that sentence:

# %%
quotes = '"' * 3
head, _, rest = inspect.getsource(grow_tree).partition(quotes)  # leave out the docstring
print(head + quotes + "..." + quotes + rest.split(quotes, 1)[1])

# %% [markdown]
# (Cases with an unknown value go down every branch with a share of their weight; the golf data has none.)
# Here is Quinlan's tree of the golf data, as the library prints it, J48's format: a leaf shows its class and, in
# brackets, the number of training cases that reach it (and, after a slash, how many of them it misclassifies).

# %%
golf_tree = C45Classifier(nominal_features=[OUTLOOK, WINDY]).fit(X, y)
print(golf_tree.export_text(GOLF_ATTRIBUTES, GOLF_CLASSES, GOLF_NAMES))


# %% [markdown]
# ## 6 · Pessimistic pruning (optional deep dive)
#
# *This section is optional: the exercise does not need it, and section 7 uses only its conclusion, that C4.5
# prunes by default and its trees are much smaller than scikit-learn's. Skip to section 7 on a first pass.*
#
# A tree grown until its leaves are pure fits its training cases, noise included. C4.5 prunes it by *predicting*
# the errors of each leaf on new cases (section 4.2): a leaf that misclassifies $E$ of its $N$ training cases is
# charged $N \cdot U_{CF}(E, N)$ errors, where $U_{CF}$ is the upper limit of a one-sided binomial confidence
# interval on its error rate at level $CF$ (25% by default). J48, whose numbers the library follows, computes it
# exactly for $E = 0$, $U_{CF}(0, N) = 1 - CF^{1/N}$, and otherwise with the normal approximation
#
# $$U_{CF}(E, N) = \frac{f + \frac{z^2}{2N} + z\sqrt{\frac{f}{N} - \frac{f^2}{N} + \frac{z^2}{4N^2}}}{1 + \frac{z^2}{N}},
#   \qquad f = \frac{E + 0.5}{N}, \quad z = \Phi^{-1}(1 - CF).$$
#
# A leaf with few cases is charged heavily even when it makes no training error:

# %%
def pessimistic_rate(n_cases, n_errors, confidence_factor=0.25):
    "U_CF(E, N), from the library's added errors N·U_CF(E, N) − E."
    return (n_errors + added_errors(n_cases, n_errors, confidence_factor)) / n_cases

sizes = np.arange(1, 101)
fig, ax = plt.subplots(figsize=(6.5, 3.4))
for share, style in ((0.0, "-"), (0.1, "--")):
    for confidence_factor, line_colour in ((0.25, "tab:blue"), (0.05, "tab:orange")):
        rates = [pessimistic_rate(n, share * n, confidence_factor) for n in sizes]  # E may be fractional
        ax.plot(sizes, rates, style, color=line_colour, label=f"E/N = {share:.0%}, CF = {confidence_factor:.0%}")
ax.set(xscale="log", xlabel="N, cases at the leaf", ylabel=r"$U_{CF}(E, N)$",
       title="the predicted error rate of a leaf")
ax.legend(frameon=False, fontsize=9)
plt.show()

# %% [markdown]
# Working bottom-up, a subtree is replaced by a leaf when the leaf is predicted to make no more errors (J48 allows
# 0.1 more). Quinlan's example (section 4.2): a subtree with three leaves of 6, 9 and 1 cases, none misclassified,
# against one leaf of 16 cases with one error:

# %%
leaves = [(6, 0), (9, 0), (1, 0)]
for n, e in leaves:
    print(f"leaf of N = {n:2d}, E = {e}: U_25% = {pessimistic_rate(n, e):.3f}, "
          f"predicted errors {n * pessimistic_rate(n, e):.3f}")
subtree = sum(n * pessimistic_rate(n, e) for n, e in leaves)
leaf = 16 * pessimistic_rate(16, 1)
print(f"\nas a subtree: {subtree:.3f} errors;  as one leaf: {leaf:.3f}  →  {'prune' if leaf <= subtree + 0.1 else 'keep'}")
assert round(pessimistic_rate(16, 1), 3) == 0.155 and round(leaf, 3) == 2.476 and leaf <= subtree + 0.1  # the prose

# %% [markdown]
# (Quinlan's book reads $U_{25\%}(1, 16) = 0.157$ from a table, 2.512 errors; J48 computes $z$ exactly and gets
# 0.155, 2.476. Either way the leaf wins.)
#
# Pruning matters on noisy data, and a demonstration with 5% random moves is noisy data. Here is the paper's Cart
# Pole teacher, a near-optimal Q(λ) agent (trained once and cached), recorded for 2048 steps with 5% random moves;
# the tree learns the action from the normalised state $(x, \dot x, \theta, \dot\theta)$, as the paper's LfD does.
# How does the tree's size depend on $CF$? To judge the trees, a second demonstration gives new states, labelled
# with the action the teacher itself would choose there (no random moves):

# %%
teacher = train_cartpole_demonstrator()
demo = record(CARTPOLE, teacher, n_steps=2048, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=1)
fresh = record(CARTPOLE, teacher, n_steps=2048, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=2)
X_demo, y_demo = CARTPOLE.normalise(demo.states), demo.actions
X_fresh = CARTPOLE.normalise(fresh.states)
teacher_choice = np.array([teacher(state) for state in fresh.states])
print(f"{np.mean(y_demo != [teacher(state) for state in demo.states]):.1%} of the recorded actions are not "
      "the teacher's choice (random moves that happened to differ)\n")

pruning = {}  # tree -> (leaves, fit to the demonstration, agreement with the teacher)
print(f"{'tree':28s} {'leaves':>6s} {'fit to the demonstration':>25s} {'agrees with the teacher':>24s}")
for name, tree in (("unpruned", C45Classifier(prune=False)), ("CF = 50%", C45Classifier(confidence_factor=0.5)),
                   ("CF = 25% (default)", C45Classifier()), ("CF = 5%", C45Classifier(confidence_factor=0.05)),
                   ("CF = 25%, no subtree raising", C45Classifier(subtree_raising=False))):
    tree.fit(X_demo, y_demo)
    pruning[name] = (tree.n_leaves_, np.mean(tree.predict(X_demo) == y_demo),
                     np.mean(tree.predict(X_fresh) == teacher_choice))
    print(f"{name:28s} {tree.n_leaves_:6d} {np.mean(tree.predict(X_demo) == y_demo):25.3f} "
          f"{np.mean(tree.predict(X_fresh) == teacher_choice):24.3f}")
unpruned, default = pruning["unpruned"], pruning["CF = 25% (default)"]
no_raising = pruning["CF = 25%, no subtree raising"]
# the prose: about a third of the leaves go, the fit drops by under 1%, agreement with the teacher does not drop
assert 0.25 <= 1 - default[0] / unpruned[0] <= 0.45 and unpruned[1] - default[1] < 0.01
assert all(agrees >= unpruned[2] for _, _, agrees in pruning.values()), "every pruned tree agrees at least as well"
assert no_raising[0] - default[0] == 1

# %% [markdown]
# Pruning removes a third of the leaves at almost no cost on the training data, and the pruned trees agree with the
# teacher on new states at least as well. (The teacher's own policy is intricate near the balance point, where
# pushing left or right matters little, so no small tree matches it everywhere.)
#
# **Subtree raising** is C4.5's second pruning operation: a test node may be replaced by its *largest branch*,
# whose subtree is lifted one level up and made to classify all of the node's cases, when that is predicted to make
# no more errors than the node's subtree. The cases of the other branches are sent down the raised subtree, which is
# then pruned again. In J48 it is on by default (`-S` turns it off); here it saves one leaf. The library's
# `rlfd_teach.c45.prune` implements both operations and the collapsing that precedes them.
#
# ## 7 · C4.5 and scikit-learn's entropy tree
#
# scikit-learn's `DecisionTreeClassifier(criterion="entropy")` uses the same entropy but is CART at heart:
#
# | | C4.5 (J48) | scikit-learn |
# |---|---|---|
# | test choice | gain ratio, among tests with at least average gain | gain (impurity decrease) |
# | nominal attributes | one branch per value | none: binary tests on numbers only |
# | threshold | largest training value ≤ the cut's midpoint | the midpoint |
# | MDL correction for a continuous test | yes | no |
# | pruning | pessimistic ($U_{CF}$), subtree raising; on by default | none by default; cost-complexity (`ccp_alpha`) |
#
# On Fisher's iris flowers the two trees start alike (their first thresholds differ only as a data value differs
# from the midpoint next to it), but scikit-learn grows until every leaf is pure:

# %%
iris = load_iris()
names = ["sepal length", "sepal width", "petal length", "petal width"]
c45_iris = C45Classifier().fit(iris.data, iris.target)
sklearn_iris = DecisionTreeClassifier(criterion="entropy", random_state=0).fit(iris.data, iris.target)
print(c45_iris.export_text(names, list(iris.target_names)))
print("scikit-learn, criterion='entropy':")
print(sklearn_export_text(sklearn_iris, feature_names=names))

# %%
iris_results = {}  # tree -> (leaves, mean 10-fold accuracy)
print(f"{'':32s} {'leaves':>6s} {'10-fold accuracy':>17s}")
for name, tree in (("C4.5 (J48 defaults)", C45Classifier()),
                   ("scikit-learn entropy", DecisionTreeClassifier(criterion="entropy", random_state=0)),
                   ("scikit-learn entropy, leaf ≥ 5", DecisionTreeClassifier(criterion="entropy", min_samples_leaf=5,
                                                                            random_state=0))):
    scores = cross_val_score(tree, iris.data, iris.target, cv=10)
    leaves = tree.fit(iris.data, iris.target)
    n_leaves = leaves.n_leaves_ if hasattr(leaves, "n_leaves_") else leaves.get_n_leaves()
    print(f"{name:32s} {n_leaves:6d} {scores.mean():11.3f} ± {scores.std():.3f}")
    iris_results[name] = n_leaves, scores.mean()
accuracies = [accuracy for _, accuracy in iris_results.values()]
assert max(accuracies) - min(accuracies) < 0.02  # "both classify about as well"
assert iris_results["C4.5 (J48 defaults)"][0] <= 0.6 * iris_results["scikit-learn entropy"][0]  # "about half"


# %% [markdown]
# Iris is clean, so pruning hardly matters: both classify about
# {{ iris_results['C4.5 (J48 defaults)'][1]:.0% }} of unseen flowers correctly, the pruned tree
# with about half the leaves. What counts for LfD is how a tree does *as a policy*: the number of steps it keeps
# the pole up (500 at most). Here are both kinds of tree fitted on 5 demonstrations of 1024 steps by the teacher
# (5% random moves), each executed for 5 episodes without random moves.
#
# **Predict, then run.** On these noisy demonstrations scikit-learn's unpruned tree will have about ten times as
# many leaves as C4.5's. Will it balance the pole longer, shorter, or about as long?
#
# <details><summary>Answer (open after you have run the next cell)</summary>
#
# About as long: the two intervals overlap widely. The random moves are only a few percent of the labels, and the
# extra leaves mostly split regions where either push will do; the pruned tree is the readable one.
# </details>

# %% [markdown]
# **Your prediction:** *(double-click this cell and write it down before you run the next cell;
# its output stays folded until you click it)*

# %% jupyter={"outputs_hidden": true}
def as_policy(tree):
    return lambda observation: int(tree.predict(CARTPOLE.normalise(observation)[np.newaxis])[0])

def n_leaves(tree):
    return tree.n_leaves_ if hasattr(tree, "n_leaves_") else tree.get_n_leaves()

demos_1024 = [record(CARTPOLE, teacher, n_steps=1024, random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=100 + i)
              for i in range(5)]
as_policies = {}  # tree -> (mean leaves, 95% CI of the steps balanced)
print(f"{'tree, per demonstration of 1024 steps':40s} {'leaves':>8s} {'steps balanced [95% CI]':>26s}")
for name, make_tree in (("C4.5 (J48 defaults)", C45Classifier),
                        ("scikit-learn entropy", lambda: DecisionTreeClassifier(criterion="entropy",
                                                                                random_state=0))):
    trees = [make_tree().fit(CARTPOLE.normalise(d.states), d.actions) for d in demos_1024]
    steps = [episode_lengths(CARTPOLE, as_policy(tree), n_episodes=5, seed=3).mean() for tree in trees]
    mean, low, high = t_interval(steps)
    print(f"{name:40s} {np.mean([n_leaves(tree) for tree in trees]):8.1f} {mean:12.1f} [{low:.0f}, {high:.0f}]")
    as_policies[name] = np.mean([n_leaves(tree) for tree in trees]), low, high
(c45_leaves, c45_low, c45_high), (sk_leaves, sk_low, sk_high) = as_policies.values()
assert c45_low <= sk_high and sk_low <= c45_high and sk_leaves > 10 * c45_leaves  # overlap; ten times smaller

# %% [markdown]
# As policies the two are about equally good (the intervals overlap widely): the random moves are only a few
# percent of the labels, and scikit-learn's many extra leaves mostly split regions where either push will do.
# C4.5's tree is more than ten times smaller, a readable summary of the teacher. Both are *global* summaries of
# the demonstration; the "smoothing out" the paper credits C4.5 with is the contrast with $\Phi^D$, which keeps
# every demonstrated sample, random moves included, as a mountain of its own (notebook 04).
#
# ## 8 · LfD: the tree as the policy, and the length of the demonstration
#
# The paper's LfD method is exactly this: fit C4.5 on the demonstration and execute its policy, no learning. In the
# library it is the method `lfd()` (a tree-based prior that is executed, see notebook 00's table), run like every
# other method with `run_trials`, which builds the tree from the normalised demonstrated states. The paper's
# Figure 2(b) varies the demonstration from 1 to 4096 steps. We do the same at a smaller scale, with these settings:

# %%
LENGTHS = 4 ** np.arange(7)  # 1, 4, 16, ..., 4096 steps
N_DEMOS, N_TRIALS, N_EPISODES = 5, 10, 10  # per length: demonstrations, trials (cycling over them), episodes each
assert N_TRIALS % N_DEMOS == 0  # every demonstration is used in the same number of trials

# %% [markdown]
# For each length, {{ N_DEMOS }} demonstrations of the teacher with 5% random moves, each used in
# {{ N_TRIALS // N_DEMOS }} trials (the paper: 10 and 10), and the tree's policy measured over {{ N_EPISODES }}
# episodes per trial, with 95% confidence intervals over the {{ N_TRIALS }} trials:

# %%
final = {}
print("demonstration length: steps balanced by the tree's policy [95% CI]")
for length in LENGTHS:
    demos = [record(CARTPOLE, teacher, n_steps=int(length), random_move_prob=PAPER_RANDOM_MOVE_PROB, seed=100 + i)
             for i in range(N_DEMOS)]
    results = run_trials("cartpole", lfd(), n_trials=N_TRIALS, n_episodes=N_EPISODES, seed=2015,
                         demonstrations=demos, progress=False)
    final[int(length)] = results.final_performance()

    mean, low, high = final[int(length)]
    print(f"{int(length):5d} steps: {mean:6.1f} [{low:6.1f}, {high:6.1f}]")
# the prose: a few dozen steps from a handful of samples, growing with the length, most of the episode at 4096
assert final[1][0] < 50 and final[4][0] < 50 and final[4096][0] > 0.8 * SPEC.max_steps
assert np.all(np.diff([final[int(length)][0] for length in LENGTHS]) > 0), "grows with every step up in length"
assert [int(n) for n in LENGTHS if final[int(n)][0] > 0.8 * SPEC.max_steps] == [4096], "only the longest near the cap"

means, lows, highs = (np.array([final[int(n)][k] for n in LENGTHS]) for k in range(3))
fig, ax = plt.subplots(figsize=(6.5, 3.6))
ax.plot(LENGTHS, means, "o-", color=colour("LfD"), label="LfD (C4.5 policy)")
ax.fill_between(LENGTHS, lows, highs, color=colour("LfD"), alpha=0.25, lw=0)
ax.axhline(SPEC.max_steps, color="k", ls="--", lw=1, label=f"the cap ({SPEC.max_steps} steps)")
ax.set(xscale="log", xlabel="demonstration length (steps)", ylabel="steps balanced",
       title=f"LfD on Cart Pole: mean of {N_TRIALS} trials, 95% CI")
ax.legend(frameon=False, loc="upper left")
plt.show()

# %% [markdown]
# With a handful of samples the tree is a single leaf or a single test, and the pole falls within a few dozen
# steps. Its quality grows with every step up in length, and only the longest demonstration comes near the cap
# ({{ final[4096][0]:.0f }} of {{ SPEC.max_steps }} steps with 4096 samples, {{ final[1024][0]:.0f }} with 1024): as in
# the paper, "LfD on its own manages to build near-optimal policies only with the longest of demonstrations"
# (section 5.1). Shaping (notebooks 04 and 05) needs
# demonstrations orders of magnitude shorter, because the learner still learns from the true reward; HAT sits in
# between, because it starts from this tree and then learns.
#
# For the paper's scale, use 10 demonstrations per length, `n_trials=100`, and add `n_jobs=2` (or
# `rlfd-teach reproduce cartpole-fig2`, which runs all four methods).
#
# ## What you should now understand
#
# * C4.5 measures impurity by entropy, scores a test by its gain ratio, $\mathrm{gain} / \mathrm{split\ info}$,
#   among the tests with at least average gain, and admits only tests that send enough cases down two branches.
# * A continuous attribute gets a binary test at the cut of largest gain, corrected by $\log_2(\#\text{cuts})/|T|$;
#   the threshold is the training value just below the cut.
# * The tree grows by divide and conquer and is pruned pessimistically: a leaf of $N$ cases and $E$ errors counts
#   $N \cdot U_{CF}(E, N)$ errors; subtree raising lifts a node's largest branch.
# * Unlike scikit-learn's entropy tree, C4.5 prunes by default: on noisy demonstrations its trees are more than ten
#   times smaller and act about as well.
# * As an LfD policy, the tree needs long demonstrations; that is the baseline the paper's shaping improves on.
#
# **Now:** write the pieces yourself in [exercises/06_c45_decision_trees](../exercises/06_c45_decision_trees.ipynb).
