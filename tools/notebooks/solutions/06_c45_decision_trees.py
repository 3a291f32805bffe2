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
# *Generated from `tools/notebooks/solutions/06_c45_decision_trees.py`. Course authors: edit that file, then run `python tools/notebooks/sync.py 06_c45_decision_trees`; edits made only in this notebook are lost.*

# %% [markdown]
# # 06 · Exercise: a C4.5 decision tree, piece by piece
#
# The paper's LfD baseline is "a C4.5 decision tree classifier [Quinlan, 1993]" trained on the demonstrated
# state-action pairs and executed as the policy; RLfD (HAT) biases learning with the same tree (section 5). Lecture
# notebook [06](../notebooks/06_c45_decision_trees.ipynb) built it piece by piece with Quinlan's numbers. Here you
# write the pieces:
#
# 1. `entropy`, the information of a set of labels, in bits;
# 2. `information_gain` and 3. `gain_ratio` of a test on a nominal attribute;
# 4. `best_threshold`, C4.5's binary test on a continuous attribute;
# 5. `grow_tree`, divide and conquer;
# 6. `pessimistic_error`, the upper confidence limit $U_{CF}$ that pruning rests on, and
# 7. `pruning_errors`, the comparison that decides whether a subtree is pruned.
#
# The running example is Quinlan's golf data (C4.5, Figure 1-2): 14 days, and whether golf was played.
#
# **Objectives.** After this exercise you can
#
# 1. compute entropy, information gain and gain ratio, and say why C4.5 divides the gain by the split information;
# 2. choose C4.5's threshold for a continuous attribute and grow a tree by divide and conquer;
# 3. decide with the pessimistic error estimate whether a subtree is pruned.
#
# | what you write | time | difficulty |
# |---|---|---|
# | `entropy` | about 5 minutes | easy |
# | `information_gain` | about 8 minutes | easy |
# | `gain_ratio` | about 7 minutes | easy |
# | `best_threshold` | about 12 minutes | medium |
# | `grow_tree` | about 12 minutes | hard |
# | `pessimistic_error` | about 8 minutes | medium |
# | `pruning_errors` | about 8 minutes | medium |
#
# **Prerequisites:** lecture [06](../notebooks/06_c45_decision_trees.ipynb) sections 2 to 5 (entropy, gain ratio,
# thresholds, divide and conquer), and its optional section 6 (pessimistic pruning) for tasks 6 and 7. Terms ([C4.5](../docs/glossary.md), [entropy, gain ratio,
# pruning](../docs/glossary.md), [LfD](../docs/glossary.md)) are explained in the course's
# [glossary](../docs/glossary.md).
#
# **Study time:** about 60 minutes.
#
# Fill in each cell marked `# YOUR CODE HERE` (delete the `raise NotImplementedError()` line), then run the check
# cell below it. A check calls your function on seeded inputs and edge cases and compares it with the library's own
# implementation (`rlfd_teach.c45`): it says ✓, or shows the first input where your answer differs, both values,
# and a hint.

# %%
from statistics import NormalDist

import numpy as np
from sklearn.datasets import load_iris

from rlfd_teach import checks as check
from rlfd_teach import choose_split
from rlfd_teach.c45 import GOLF_ATTRIBUTES, GOLF_CLASSES, GOLF_VALUES, golf_data

X_golf, y_golf = golf_data()
print(f"{'':4s}" + "".join(f"{name:>13s}" for name in GOLF_ATTRIBUTES) + "   class")
for day, (row, label) in enumerate(zip(X_golf, y_golf), start=1):
    outlook, temperature, humidity, windy = row
    print(f"{day:4d}{GOLF_VALUES['outlook'][int(outlook)]:>13s}{temperature:13.0f}{humidity:13.0f}"
          f"{GOLF_VALUES['windy'][int(windy)]:>13s}   {GOLF_CLASSES[label]}")


# %% [markdown]
# Outlook and windy are *nominal* attributes, stored as codes (outlook: 0 sunny, 1 overcast, 2 rain; windy: 0 false,
# 1 true); temperature and humidity are *continuous*. The class is 1 for Play, 0 for Don't Play.
#
# ## 1 · Entropy
#
# A set $T$ of cases whose classes have proportions $p_j = |T_j| / |T|$ needs, on average,
#
# $$\mathrm{info}(T) = -\sum_j p_j \log_2 p_j \quad \text{bits}$$
#
# to tell the class of one of its cases (Quinlan 1993, section 2.2). It is 0 for a set of one class, and
# $\log_2 k$ for $k$ equally frequent classes. The golf data has 9 Play and 5 Don't Play:
# $\mathrm{info}(T) = -\tfrac{9}{14}\log_2\tfrac{9}{14} - \tfrac{5}{14}\log_2\tfrac{5}{14} = 0.940$ bits.
#
# **Task 1** *(about 5 minutes, easy).* Write `entropy(labels)`: `labels` is an integer array of class labels; return $\mathrm{info}$ in bits
# as a number. (Classes that do not occur contribute nothing.)

# %% nbgrader={"grade": false, "grade_id": "entropy", "locked": false, "schema_version": 3, "solution": true, "task": false}
def entropy(labels):
    ### BEGIN SOLUTION
    _, counts = np.unique(labels, return_counts=True)
    shares = counts / counts.sum()
    return float(-np.sum(shares * np.log2(shares)))
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_entropy", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.entropy(entropy)


# %% [markdown]
# ## 2 · Information gain
#
# A test $X$ with outcomes $1, \dots, n$ partitions $T$ into $T_1, \dots, T_n$. What is still needed to tell a case's
# class once its outcome is known is the weighted mean of the subsets' entropies; what the test *gains* is the
# difference:
#
# $$\mathrm{gain}(X) = \mathrm{info}(T) - \sum_{i=1}^{n} \frac{|T_i|}{|T|}\,\mathrm{info}(T_i).$$
#
# On the golf data, outlook splits the days into sunny (2 Play, 3 Don't), overcast (4, 0) and rain (3, 2):
# $\mathrm{gain} = 0.940 - \tfrac{5}{14}0.971 - \tfrac{4}{14}0 - \tfrac{5}{14}0.971 = 0.247$ bits.
#
# **Task 2** *(about 8 minutes, easy).* Write `information_gain(values, labels)` for a nominal attribute: `values` holds each case's value
# (an integer code), `labels` its class. Use your `entropy`.

# %% nbgrader={"grade": false, "grade_id": "information_gain", "locked": false, "schema_version": 3, "solution": true, "task": false}
def information_gain(values, labels):
    ### BEGIN SOLUTION
    values, labels = np.asarray(values), np.asarray(labels)
    remainder = sum(np.mean(values == value) * entropy(labels[values == value]) for value in np.unique(values))
    return entropy(labels) - remainder
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_information_gain", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.information_gain(information_gain)


# %% [markdown]
# ## 3 · Gain ratio
#
# Gain favours tests with many outcomes: a test on a day's date would put each case in a subset of its own, with
# entropy 0, and gain all of $\mathrm{info}(T)$ while telling nothing about a new day. C4.5 divides the gain by the
# information of the partition itself, the **split information**, the entropy of the attribute's values:
#
# $$\mathrm{split\ info}(X) = -\sum_{i=1}^{n} \frac{|T_i|}{|T|} \log_2 \frac{|T_i|}{|T|}, \qquad
#   \mathrm{gain\ ratio}(X) = \frac{\mathrm{gain}(X)}{\mathrm{split\ info}(X)}.$$
#
# Outlook's 5/4/5 split has split information 1.577 bits, so its gain ratio is $0.247 / 1.577 = 0.156$. A test
# with a single outcome does not split anything: its split information is 0 and C4.5 gives it gain ratio 0.
#
# **Task 3** *(about 7 minutes, easy).* Write `gain_ratio(values, labels)`, with the same arguments as `information_gain`.

# %% nbgrader={"grade": false, "grade_id": "gain_ratio", "locked": false, "schema_version": 3, "solution": true, "task": false}
def gain_ratio(values, labels):
    ### BEGIN SOLUTION
    _, counts = np.unique(values, return_counts=True)
    shares = counts / counts.sum()
    split_info = -np.sum(shares * np.log2(shares))
    return information_gain(values, labels) / split_info if split_info > 0 else 0.0
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_gain_ratio", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.gain_ratio(gain_ratio)

# %%
for column in (0, 3):
    values = X_golf[:, column].astype(int)
    print(f"{GOLF_ATTRIBUTES[column]:8s} gain {information_gain(values, y_golf):.3f} bits, "
          f"gain ratio {gain_ratio(values, y_golf):.3f}")


# %% [markdown]
# ## 4 · A threshold for a continuous attribute
#
# A continuous attribute $A$ gets a binary test $A \le t$ (section 2.3). Sort the cases on $A$; every cut between
# two neighbouring **different** values is a candidate (cases with equal values always go the same way). C4.5
# (release 8) only considers cuts that leave **at least 2 cases on each side**, and takes the cut of largest
# **gain** (the first one on ties; the gain ratio only compares attributes). The threshold it reports is not the
# midpoint of the cut but the largest value in the data below it, so that the tree only mentions values it has
# seen.
#
# On the sunny days, humidity is 70, 70 | 85, 90, 95 (Play, Play | Don't, Don't, Don't): the best cut is between 70
# and 85, and $t = 70$.
#
# **Task 4** *(about 12 minutes, medium).* Write `best_threshold(values, labels)`: `values` is a float array (the attribute, unsorted),
# `labels` the classes. Return $t$, the largest value on the left-hand side of the best admissible cut. (The checks
# only use attributes that have such a cut.)

# %% nbgrader={"grade": false, "grade_id": "best_threshold", "locked": false, "schema_version": 3, "solution": true, "task": false}
def best_threshold(values, labels):
    ### BEGIN SOLUTION
    order = np.argsort(values, kind="stable")
    x, y = np.asarray(values)[order], np.asarray(labels)[order]
    n, best_gain, threshold = len(x), -np.inf, None
    for i in range(2, n - 1):  # the cut between x[i - 1] and x[i]: i cases on the left, n - i on the right
        if x[i - 1] == x[i]:
            continue
        cut_gain = entropy(y) - i / n * entropy(y[:i]) - (n - i) / n * entropy(y[i:])
        if cut_gain > best_gain:
            best_gain, threshold = cut_gain, x[i - 1]
    return threshold
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_best_threshold", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.best_threshold(best_threshold)
### BEGIN HIDDEN TESTS
check.best_threshold(best_threshold, seed=606)
### END HIDDEN TESTS

# %%
sunny = X_golf[:, 0] == 0
for column in (1, 2):
    print(f"sunny days: {GOLF_ATTRIBUTES[column]} ≤ {best_threshold(X_golf[sunny, column], y_golf[sunny]):g}")


# %% [markdown]
# ## 5 · Growing the tree
#
# C4.5 grows a tree by divide and conquer (section 2.1): at a node holding the cases $T$, either $T$ becomes a
# **leaf**, labelled with its most frequent class, or C4.5 chooses a test, splits $T$ by its outcomes, and grows a
# subtree from each part. Here all attributes are continuous, so every test is binary: the cases with
# $x_f \le t$ go left, the others right.
#
# Choosing the test combines your functions: every attribute offers its best threshold; among the attributes whose
# test gains at least the average gain, the one of largest gain ratio wins, and a node with fewer than 4 cases, a
# pure node, or one where no test gains enough (C4.5 charges a continuous test $\log_2(\#\text{cuts})/|T|$ bits for
# choosing among its cuts) becomes a leaf. That choice is given to you as `choose_split(X, y, rows)` (the library's
# own): it returns `(feature, threshold)`, or `None` for a leaf.
#
# The tree is a list of nodes in **pre-order**: a node, then its left (≤) subtree, then its right (>) subtree. A test
# node is the tuple `(feature, threshold, -1)`, a leaf is `(-1, 0.0, label)`. For example,
# `[(0, 2.5, -1), (-1, 0.0, 0), (1, 7.0, -1), (-1, 0.0, 1), (-1, 0.0, 0)]` reads "if $x_0 \le 2.5$ then class 0,
# else if $x_1 \le 7$ then class 1 else class 0".
#
# **Task 5** *(about 12 minutes, hard).* Write `grow_tree(X, y, rows)`: `X` has shape `(n_cases, n_features)`, `y` holds the class labels
# $0, 1, \dots$ and `rows` the row indices of the cases at this node (`np.arange(len(y))` at the root). Return the
# list of the subtree's nodes. A leaf's label is its most frequent class, the smallest label on ties
# (`np.argmax(np.bincount(...))`).

# %% nbgrader={"grade": false, "grade_id": "grow_tree", "locked": false, "schema_version": 3, "solution": true, "task": false}
def grow_tree(X, y, rows):
    ### BEGIN SOLUTION
    split = choose_split(X, y, rows)
    if split is None:
        return [(-1, 0.0, int(np.argmax(np.bincount(y[rows]))))]
    feature, threshold = split
    left, right = rows[X[rows, feature] <= threshold], rows[X[rows, feature] > threshold]
    return [(feature, threshold, -1)] + grow_tree(X, y, left) + grow_tree(X, y, right)
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_grow_tree", "locked": true, "points": 2, "schema_version": 3, "solution": false, "task": false}
check.grow_tree(grow_tree)
### BEGIN HIDDEN TESTS
check.grow_tree(grow_tree, seed=605)
### END HIDDEN TESTS

# %% [markdown]
# To read and use a pre-order tree, skip a subtree by walking past its nodes: a leaf ends where it starts, a test
# after both its subtrees. Here is your tree on Fisher's iris flowers (petal length and width, three species),
# printed as Weka's J48 prints a tree, with its accuracy on the flowers it learned from:

# %%
def subtree_end(tree, i):
    "The index just past the subtree that starts at node i."
    return i + 1 if tree[i][0] == -1 else subtree_end(tree, subtree_end(tree, i + 1))


def predict(tree, x):
    i = 0
    while tree[i][0] != -1:
        feature, threshold, _ = tree[i]
        i = i + 1 if x[feature] <= threshold else subtree_end(tree, i + 1)
    return tree[i][2]


def tree_lines(tree, names, classes, i=0, depth=0):
    feature, threshold, _ = tree[i]
    left, lines = i + 1, []
    for sign, start in (("<=", left), (">", subtree_end(tree, left))):
        text = "|   " * depth + f"{names[feature]} {sign} {threshold:g}"
        if tree[start][0] == -1:
            lines.append(f"{text}: {classes[tree[start][2]]}")
        else:
            lines += [text] + tree_lines(tree, names, classes, start, depth + 1)
    return lines


iris = load_iris()
X_iris, y_iris = iris.data[:, 2:], iris.target  # petal length and width
tree = grow_tree(X_iris, y_iris, np.arange(len(y_iris)))
print("\n".join(tree_lines(tree, ["petal length", "petal width"], iris.target_names)))
accuracy = np.mean([predict(tree, x) == label for x, label in zip(X_iris, y_iris)])
print(f"\n{len(tree)} nodes; training accuracy {accuracy:.3f}")


# %% [markdown]
# ## 6 · The pessimistic error of a leaf
#
# A fully grown tree fits its training cases, noise included: two tests of the iris tree above end in two leaves of
# the same class, and others split off a handful of flowers. C4.5 prunes it by predicting how many errors each
# leaf will make on *new* cases (section 4.2). A leaf that misclassifies $E$ of its $N$ training cases has an
# observed error rate $E/N$; C4.5 takes instead the upper limit $U_{CF}(E, N)$ of a one-sided confidence interval
# on that rate, at confidence level $CF$ (25% by default): a leaf with few cases gets a pessimistic estimate.
# Weka's J48, whose numbers the library follows, computes it as
#
# * $E = 0$: the exact limit, $U_{CF}(0, N) = 1 - CF^{1/N}$ (Quinlan's $U_{25\%}(0, 6) = 0.206$);
# * $E + \tfrac12 \ge N$: $U_{CF} = 1$;
# * otherwise the normal approximation with continuity correction, with $f = (E + 0.5)/N$ and
#   $z = \Phi^{-1}(1 - CF)$ (`NormalDist().inv_cdf(1 - CF)`, {{ NormalDist().inv_cdf(1 - 0.25):.3f }} for CF = 25%):
#
# $$U_{CF}(E, N) = \frac{f + \frac{z^2}{2N} + z\sqrt{\frac{f}{N} - \frac{f^2}{N} + \frac{z^2}{4N^2}}}{1 + \frac{z^2}{N}}.$$
#
# **Task 6** *(about 8 minutes, medium).* Write `pessimistic_error(n_cases, n_errors, confidence_factor)` for integers $N \ge 1$ and
# $0 \le E \le N$, returning the rate $U_{CF}(E, N)$.

# %% nbgrader={"grade": false, "grade_id": "pessimistic_error", "locked": false, "schema_version": 3, "solution": true, "task": false}
def pessimistic_error(n_cases, n_errors, confidence_factor):
    ### BEGIN SOLUTION
    n = n_cases
    if n_errors == 0:
        return 1.0 - confidence_factor ** (1.0 / n)
    if n_errors + 0.5 >= n:
        return 1.0
    z = NormalDist().inv_cdf(1.0 - confidence_factor)
    f = (n_errors + 0.5) / n
    spread = z * np.sqrt(f / n - f * f / n + z * z / (4 * n * n))
    return (f + z * z / (2 * n) + spread) / (1 + z * z / n)
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_pessimistic_error", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.pessimistic_error(pessimistic_error)


# %% [markdown]
# ## 7 · Prune or keep?
#
# A leaf of $N$ cases is predicted to make $N \cdot U_{CF}(E, N)$ errors, a subtree the sum over its leaves. Working
# bottom-up, C4.5 replaces a subtree by a single leaf (labelled with the majority class of all its cases) when the
# leaf is predicted to make no more errors. Quinlan's example (section 4.2): a subtree with leaves of 6, 9 and 1
# cases, none misclassified, is predicted to make $6 \times 0.206 + 9 \times 0.143 + 1 \times 0.750 = 3.273$
# errors; one leaf in its place holds 16 cases of which 1 is of another class, and $16 \cdot U_{25\%}(1, 16)$ is
# smaller (Quinlan's table gives 2.512; J48's exact $z$ gives 2.476), so the subtree is pruned.
#
# **Task 7** *(about 8 minutes, medium).* Write `pruning_errors(leaf_class_counts, confidence_factor)`: row $\ell$ of `leaf_class_counts` holds
# the number of training cases of each class at leaf $\ell$ of a subtree. Return the array
# `[errors as a subtree, errors as one leaf]` of the predicted numbers of errors. Use your `pessimistic_error`.

# %% nbgrader={"grade": false, "grade_id": "pruning_errors", "locked": false, "schema_version": 3, "solution": true, "task": false}
def pruning_errors(leaf_class_counts, confidence_factor):
    ### BEGIN SOLUTION
    counts = np.asarray(leaf_class_counts)

    def predicted_errors(class_counts):
        n = class_counts.sum()
        return n * pessimistic_error(n, n - class_counts.max(), confidence_factor)

    as_subtree = sum(predicted_errors(leaf) for leaf in counts)
    return np.array([as_subtree, predicted_errors(counts.sum(axis=0))])
    ### END SOLUTION


# %% nbgrader={"grade": true, "grade_id": "check_pruning_errors", "locked": true, "points": 1, "schema_version": 3, "solution": false, "task": false}
check.pruning_errors(pruning_errors)

# %%
for counts in ([[6, 0], [9, 0], [0, 1]], [[20, 1], [2, 15]], [[3, 1], [1, 2], [4, 0]]):
    subtree, leaf = pruning_errors(np.array(counts), 0.25)
    verdict = "prune" if leaf <= subtree else "keep"
    print(f"leaves {counts}: {subtree:.3f} errors as a subtree, {leaf:.3f} as one leaf → {verdict}")

# %% [markdown]
# (J48 also allows the leaf 0.1 more predicted errors than the subtree, and tries *subtree raising*, replacing a
# node by its largest branch; lecture notebook 06 shows both.)
#
# ## Summary
#
# * $\mathrm{info}(T) = -\sum_j p_j \log_2 p_j$; a test gains $\mathrm{info}(T) - \sum_i \frac{|T_i|}{|T|}
#   \mathrm{info}(T_i)$, and its gain ratio divides that by the entropy of its own partition.
# * A continuous attribute gets a test $A \le t$ at the cut of largest gain, between different values, with at least
#   2 cases on each side; $t$ is the data value below the cut.
# * The tree grows by divide and conquer, and is pruned where a leaf's pessimistic error count
#   $N \cdot U_{CF}(E, N)$ is no larger than its subtree's.
#
# The library's versions, in the order of Quinlan's book: `rlfd_teach.c45.criteria` (info, gain, split info, gain
# ratio, $U_{CF}$), `rlfd_teach.c45.splits`, `rlfd_teach.c45.grow` and `rlfd_teach.c45.prune`;
# `rlfd_teach.c45.C45Classifier` puts them together as a scikit-learn estimator.

# %%
# for the concept question below: a test on the day, every case in a subset of its own
date = np.arange(len(y_golf))
date_gain, date_ratio = information_gain(date, y_golf), gain_ratio(date, y_golf)
outlook_ratio = gain_ratio(X_golf[:, 0].astype(int), y_golf)
assert np.isclose(date_gain, entropy(y_golf))  # every subset is pure: the date gains all of info(T)
assert date_ratio > outlook_ratio  # on 14 days the gain ratio still ranks the date above outlook

# %% [markdown]
# **Concept question.** A test on the day's date puts every case of the golf data in a subset of its own. Which
# test would plain information gain choose then, and what does the gain ratio do about it?
#
# <details><summary>Answer</summary>
#
# Plain gain would choose the date: every subset is pure, so the test gains all of $\mathrm{info}(T)$,
# {{ date_gain:.3f }} bits, the most any test can gain, while it tells nothing about a new day. The gain ratio divides
# that by the date's split information, $\log_2 {{ len(y_golf) }} = {{ date_gain / date_ratio:.3f }}$ bits, the largest
# of any partition of these {{ len(y_golf) }} cases, and brings the date down to {{ date_ratio:.3f }}. On so few days
# that is still more than outlook's {{ outlook_ratio:.3f }}: the gain ratio penalises a test with many outcomes, the
# more so the more cases there are (its split information grows as $\log_2 |T|$), but it does not rule one out. An
# identifier such as the date has to be left out of the attributes.
# </details>
#
# **Next:** [exercises/07_hat](07_hat.ipynb), where the tree becomes HAT's prior.

