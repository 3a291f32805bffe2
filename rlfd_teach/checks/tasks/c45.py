"""Stage 06 tasks: C4.5's criteria, its thresholds, growing a tree, and pessimistic pruning (Quinlan 1993).

The paper's LfD baseline and HAT's classifier are C4.5 trees (section 5).  The
references are the library's :mod:`rlfd_teach.c45`: ``criteria`` (info, gain,
split info, gain ratio, U_CF), ``splits`` (the threshold of a continuous
attribute) and ``grow`` (divide and conquer), wrapped to take label vectors.
Quinlan's 14-case golf data (:func:`golf_data`) supplies the published numbers:
info(T) = 0.940 bits, gain(outlook) = 0.247, split info(outlook) = 1.577,
gain ratio(outlook) = 0.156, U₂₅%(0, 6) = 0.206.
"""

from __future__ import annotations

import math

import numpy as np

from ...c45.criteria import added_errors, estimated_errors, gain, info, split_info
from ...c45.criteria import gain_ratio as library_gain_ratio
from ...c45.golf import GOLF_ATTRIBUTES, golf_data
from ...c45.grow import grow_tree as library_grow_tree
from ...c45.splits import (
    admissible_cuts,
    best_split,
    branch_class_weights,
    continuous_split,
    make_search_space,
    minimum_split_weight,
    reported_threshold,
)
from ..task import Check, Mistake, Symptom, Task, different_shape

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "06_c45_decision_trees"

def _golf_name(values, labels) -> str | None:
    """'outlook on Quinlan's golf data' (etc.) when ``values, labels`` are a golf column, or one of its sunny days."""
    X, y = golf_data()
    sunny = np.flatnonzero(X[:, 0] == 0)
    for rows, days in ((np.arange(14), "Quinlan's golf data"), (sunny, "the sunny days of Quinlan's golf data")):
        if len(values) == len(rows) and np.array_equal(labels, y[rows]):
            for column, attribute in enumerate(GOLF_ATTRIBUTES):
                if np.array_equal(values, X[rows, column]):
                    return f"{attribute} on {days}"
    return None


# -- entropy -----------------------------------------------------------------------------------------------------------


def _has_absent_class(labels) -> bool:
    """Whether some class 0 … max(labels) has no case (``np.bincount`` then counts 0 for it)."""
    return bool(np.any(np.bincount(np.asarray(labels, dtype=np.int64)) == 0))


def _nan_with_absent_class(subsets):
    """A :class:`Symptom` test: the answer is NaN and one of ``subsets(*args)`` (label vectors) lacks a class."""
    def test(received, expected, *args):
        return bool(np.isnan(float(received))) and any(_has_absent_class(labels) for labels in subsets(*args))
    return test


_ZERO_LOG_ZERO = ("here a class between 0 and the largest label has no case, and 0 · log 0 is NaN in NumPy: a class "
                  "that does not occur contributes nothing (take the shares of the classes that occur, e.g. from "
                  "np.unique(labels, return_counts=True))")


def entropy_by_the_library(labels):
    """info(T) = −Σ_j p_j log₂ p_j of a label vector, in bits (:func:`rlfd_teach.c45.criteria.info`)."""
    return info(np.bincount(np.asarray(labels, dtype=np.int64)))


def _gini(labels):
    shares = np.bincount(np.asarray(labels, dtype=np.int64)) / len(labels)
    return 1.0 - float(np.sum(shares**2))


_NATURAL_LOG = Mistake(lambda labels: entropy_by_the_library(labels) * math.log(2),
                       "this is the entropy in nats: C4.5 measures information in bits, log₂ (np.log2), not ln")
_LOG_10 = Mistake(lambda labels: entropy_by_the_library(labels) * math.log10(2),
                  "this is the entropy with log₁₀: C4.5 measures information in bits, log₂")
_NOT_NORMALISED = Mistake(lambda labels: entropy_by_the_library(labels) * len(labels),
                          "use the class *proportions* p_j = |T_j| / |T|, not the counts |T_j|: this is |T|·info(T)")
_GINI = Mistake(_gini, "this is the Gini impurity 1 − Σ p_j² (CART's and scikit-learn's default); C4.5 uses the "
                       "entropy −Σ p_j log₂ p_j")
_ENTROPY_MISTAKES = (_NATURAL_LOG, _LOG_10, _NOT_NORMALISED, _GINI)
_ENTROPY_NAN = Symptom(_nan_with_absent_class(lambda labels: [labels]), _ZERO_LOG_ZERO)


def golf_labels(rng):
    """The 14 classes of Quinlan's golf data (9 Play, 5 Don't Play)."""
    return [(golf_data()[1],)]


def pure_and_uniform(rng):
    """One class (0 bits), two equal classes (1 bit), three equal classes (log₂ 3 bits), also without class 0."""
    return [(np.zeros(5, dtype=np.int64),), (np.array([0, 1, 1, 0]),), (np.repeat([0, 1, 2], 4),),
            (np.full(4, 2),), (np.array([2, 1, 1, 2, 1, 2]),)]


def random_labels(rng):
    """Random labels; the last two vectors have no case of class 0."""
    return [(rng.integers(0, k, n),) for k, n in ((2, 10), (3, 20), (4, 15), (2, 7))] + [
        (rng.integers(1, 4, 12),), (rng.integers(2, 4, 9),)]


def _where_labels(labels):
    if np.array_equal(labels, golf_data()[1]):
        return "for the classes of Quinlan's golf data (9 Play, 5 Don't Play)"
    counts = np.bincount(np.asarray(labels, dtype=np.int64))
    return f"for class counts {counts[counts > 0].tolist()}"


entropy = Task(
    name="entropy",
    reference=entropy_by_the_library,
    parameters=("labels",),
    quantity="entropy",
    where=_where_labels,
    checks=(
        Check("Quinlan's golf data: info(T) = 0.940 bits", golf_labels, mistakes=_ENTROPY_MISTAKES),
        Check("one class: 0 bits; k equal classes: log₂ k bits", pure_and_uniform, mistakes=_ENTROPY_MISTAKES,
              symptoms=(_ENTROPY_NAN,)),
        Check("random label vectors", random_labels, mistakes=_ENTROPY_MISTAKES, symptoms=(_ENTROPY_NAN,)),
    ),
)


# -- information_gain --------------------------------------------------------------------------------------------------


def _branch_counts(values, labels):
    """|T_ij|: the number of cases with value i and class j."""
    values, labels = np.asarray(values, dtype=np.int64), np.asarray(labels, dtype=np.int64)
    return branch_class_weights(values, labels, np.ones(len(labels)), int(values.max()) + 1, int(labels.max()) + 1)


def information_gain_by_the_library(values, labels):
    """gain(X) = info(T) − Σ_i |T_i|/|T| info(T_i) of a nominal attribute (:func:`rlfd_teach.c45.criteria.gain`)."""
    return float(gain(_branch_counts(values, labels), len(labels)))


def _remainder(values, labels):
    """Σ_i |T_i|/|T| info(T_i), the information still needed after the test."""
    return entropy_by_the_library(labels) - information_gain_by_the_library(values, labels)


def _unweighted_mean(values, labels):
    counts = _branch_counts(values, labels)
    return entropy_by_the_library(labels) - float(np.mean([info(row) for row in counts if row.sum() > 0]))


_REMAINDER = Mistake(_remainder, "this is the information still needed after the test, "
                                 "Σ_i |T_i|/|T| info(T_i); the gain is info(T) minus it")
_NEGATIVE = Mistake(lambda values, labels: -information_gain_by_the_library(values, labels),
                    "the gain is info(T) − Σ_i |T_i|/|T| info(T_i): what the test saves, never negative")
_UNWEIGHTED = Mistake(_unweighted_mean, "weight each subset's entropy by its share of the cases, |T_i|/|T|; "
                                        "a plain mean lets a small subset count as much as a large one")
_GAIN_IN_NATS = Mistake(lambda values, labels: information_gain_by_the_library(values, labels) * math.log(2),
                        "this is the gain in nats: measure information in bits, log₂")
_GAIN_MISTAKES = (_REMAINDER, _NEGATIVE, _UNWEIGHTED, _GAIN_IN_NATS)


def _subsets(values, labels):
    """T and its subsets T_i, as label vectors."""
    values, labels = np.asarray(values), np.asarray(labels)
    return [labels] + [labels[values == value] for value in np.unique(values)]


_SUBSET_NAN = Symptom(_nan_with_absent_class(_subsets), _ZERO_LOG_ZERO.replace("here a class", "here, in T or a "
                                                                                              "subset T_i, a class"))


def golf_nominal(rng):
    """The golf data's outlook (gain 0.247) and windy (gain 0.048)."""
    X, y = golf_data()
    return [(X[:, 0].astype(np.int64), y), (X[:, 3].astype(np.int64), y)]


def telling_and_useless(rng):
    """An attribute that is the class (gain = info(T)) and one that tells nothing (gain 0)."""
    labels = rng.integers(0, 3, 18)
    useless_labels = np.tile([0, 1, 1], 6)
    return [(labels.copy(), labels), (np.repeat([0, 1], 9), useless_labels)]


def random_attributes(rng):
    """Random nominal attributes in which every value occurs, with 2 or 3 classes."""
    cases = []
    for n_values, n_classes, n in ((2, 2, 12), (3, 2, 20), (4, 3, 25), (3, 3, 9)):
        values = np.append(np.arange(n_values), rng.integers(0, n_values, n - n_values))  # every value occurs
        cases.append((values, rng.integers(0, n_classes, n)))
    return cases


def _describe_attribute(values, labels):
    return _golf_name(values, labels) or (f"an attribute with {len(np.unique(values))} values and "
                                          f"{len(np.unique(labels))} classes on {len(labels)} cases")


information_gain = Task(
    name="information_gain",
    reference=information_gain_by_the_library,
    parameters=("values", "labels"),
    quantity="information gain",
    where=lambda values, labels: f"for {_describe_attribute(values, labels)}",
    checks=(
        Check("Quinlan's golf data: gain(outlook) = 0.247, gain(windy) = 0.048", golf_nominal,
              mistakes=_GAIN_MISTAKES, symptoms=(_SUBSET_NAN,)),
        Check("the class itself gains info(T); an unrelated attribute gains 0", telling_and_useless,
              mistakes=(_REMAINDER, _NEGATIVE, _GAIN_IN_NATS), symptoms=(_SUBSET_NAN,)),
        Check("random nominal attributes", random_attributes, mistakes=_GAIN_MISTAKES, symptoms=(_SUBSET_NAN,)),
    ),
)


# -- gain_ratio --------------------------------------------------------------------------------------------------------


def _split_info(values, labels):
    return float(split_info(_branch_counts(values, labels).sum(axis=1), len(labels)))


def gain_ratio_by_the_library(values, labels):
    """The gain ratio, gain(X) / split info(X), 0 when split info is 0 (:func:`rlfd_teach.c45.criteria.gain_ratio`)."""
    return float(library_gain_ratio(information_gain_by_the_library(values, labels), _split_info(values, labels)))


def _divided_by(denominator):
    def variant(values, labels):
        below = denominator(values, labels)
        return information_gain_by_the_library(values, labels) / below if below > 0 else 0.0
    return variant


_RETURNED_GAIN = Mistake(information_gain_by_the_library,
                         "this is the gain itself: divide it by the split information "
                         "−Σ_i |T_i|/|T| log₂(|T_i|/|T|), the entropy of the attribute's own values")
_BY_CLASS_ENTROPY = Mistake(_divided_by(lambda values, labels: entropy_by_the_library(labels)),
                            "this divides by the class entropy info(T); the split information is the entropy of the "
                            "attribute's *values*, −Σ_i |T_i|/|T| log₂(|T_i|/|T|)")
_BY_LOG_OF_VALUES = Mistake(_divided_by(lambda values, labels: math.log2(len(np.unique(values)))),
                            "this divides by log₂ of the number of values, the largest split information; use the "
                            "split information of the actual subsets, −Σ_i |T_i|/|T| log₂(|T_i|/|T|)")
_MIXED_BASES = Mistake(lambda values, labels: gain_ratio_by_the_library(values, labels) / math.log(2),
                       "the gain is in bits but the split information in nats: use log₂ in both (then the base "
                       "cancels)")
_RATIO_MISTAKES = (_RETURNED_GAIN, _BY_CLASS_ENTROPY, _BY_LOG_OF_VALUES, _MIXED_BASES)


def golf_outlook(rng):
    """Outlook on Quinlan's golf data: gain ratio 0.156."""
    X, y = golf_data()
    return [(X[:, 0].astype(np.int64), y)]


def identifiers(rng):
    """A different value for every case: maximal gain, but a large split information (section 2.2)."""
    labels = rng.integers(0, 2, 12)
    return [(np.arange(12), labels), (rng.permutation(8), rng.integers(0, 3, 8))]


def single_value(rng):
    """An attribute with one value, which does not split the cases."""
    return [(np.zeros(6, dtype=np.int64), rng.integers(0, 2, 6))]


def _where_ratio(values, labels):
    return (f"for {_describe_attribute(values, labels)} (gain {information_gain_by_the_library(values, labels):.4f}, "
            f"split info {_split_info(values, labels):.4f})")


gain_ratio = Task(
    name="gain_ratio",
    reference=gain_ratio_by_the_library,
    parameters=("values", "labels"),
    quantity="gain ratio",
    where=_where_ratio,
    checks=(
        Check("Quinlan's outlook: 0.2467 / 1.5774 = 0.1564", golf_outlook, mistakes=_RATIO_MISTAKES,
              symptoms=(_SUBSET_NAN,)),
        Check("an identifier attribute has a large split information", identifiers,
              mistakes=(_RETURNED_GAIN, _BY_CLASS_ENTROPY, _MIXED_BASES), symptoms=(_SUBSET_NAN,)),
        Check("a single-valued attribute has gain ratio 0", single_value, mistakes=(),
              hint="an attribute with one value does not split the cases: its split information is 0, and C4.5 "
                   "gives it gain ratio 0 (never 0/0)"),
        Check("random nominal attributes", random_attributes, mistakes=_RATIO_MISTAKES, symptoms=(_SUBSET_NAN,)),
    ),
)


# -- best_threshold ----------------------------------------------------------------------------------------------------


def _threshold_split(values, labels):
    """The library's binary test "A ≤ t" on one continuous attribute (all cases at one node), and its search space."""
    x = np.asarray(values, dtype=np.float64)
    y = np.asarray(labels, dtype=np.int64)
    space = make_search_space(x[:, None], np.ones(len(y)), np.zeros(1, dtype=bool), int(y.max()) + 1, 2)
    return continuous_split(0, x, y, np.ones(len(y)), space), space


def best_threshold_by_the_library(values, labels):
    """C4.5's threshold t of "A ≤ t": the cut of largest gain, moved down to the data value below it.

    :func:`~rlfd_teach.c45.splits.continuous_split` then
    :func:`~rlfd_teach.c45.splits.reported_threshold`; the inputs of this task always
    admit a test (the gain survives C4.5's MDL correction).
    """
    split, space = _threshold_split(values, labels)
    return reported_threshold(split, space).threshold


def _cut_gains(values, labels, between_equal_values=False):
    """Sorted values, the admissible cuts and their gains and split informations (for the mistakes).

    ``between_equal_values`` also admits cuts between two equal values (a mistake's).
    """
    x, y = np.asarray(values, dtype=np.float64), np.asarray(labels, dtype=np.int64)
    order = np.argsort(x, kind="stable")
    one_hot = np.eye(int(y.max()) + 1)[y[order]]
    sorted_values = np.arange(len(y), dtype=np.float64) if between_equal_values else x[order]
    cuts, below, above = admissible_cuts(sorted_values, one_hot, minimum_split_weight(len(y), one_hot.shape[1], 2))
    gains = gain(np.stack([below[cuts], above[cuts]], axis=1), len(y))
    split_infos = split_info(np.stack([below[cuts].sum(axis=1), above[cuts].sum(axis=1)], axis=1), len(y))
    return x[order], cuts, gains, split_infos


def _by_gain_ratio(values, labels):
    sorted_values, cuts, gains, split_infos = _cut_gains(values, labels)
    return float(sorted_values[cuts[int(np.argmax(library_gain_ratio(gains, split_infos)))]])


def _first_best(gains) -> int:
    """The first cut of largest gain, as C4.5 takes it (a later cut must beat it by more than rounding)."""
    return int(np.flatnonzero(gains >= np.max(gains) - 1e-12)[0])


def _ignoring_ties(values, labels):
    sorted_values, cuts, gains, _ = _cut_gains(values, labels, between_equal_values=True)
    return float(np.sort(np.asarray(values, dtype=np.float64))[cuts[_first_best(gains)]])


def _last_of_equal_cuts(values, labels):
    sorted_values, cuts, gains, _ = _cut_gains(values, labels)
    return float(sorted_values[cuts[int(np.flatnonzero(gains >= np.max(gains) - 1e-12)[-1])]])


def _edge_cuts_skipped(values, labels):
    sorted_values, cuts, gains, _ = _cut_gains(values, labels)
    inner = (cuts > cuts.min()) & (cuts < cuts.max())
    return float(sorted_values[cuts[inner][_first_best(gains[inner])]]) if inner.any() else np.nan


def _midpoint(values, labels):
    return _threshold_split(values, labels)[0].threshold


def _value_above(values, labels):
    sorted_values = np.sort(np.asarray(values, dtype=np.float64))
    return float(sorted_values[np.searchsorted(sorted_values, _midpoint(values, labels), side="right")])


_MIDPOINT = Mistake(_midpoint, "this is the midpoint of the cut (scikit-learn's choice); C4.5 reports the largest "
                               "value in the data that is ≤ the midpoint, so the tree only mentions values it has seen")
_VALUE_ABOVE = Mistake(_value_above, "this is the value just above the cut; the test is A ≤ t with t the largest "
                                     "value on the left-hand side of the cut")
_BY_RATIO = Mistake(_by_gain_ratio, "C4.5 picks the threshold by *gain*; the gain ratio only compares this "
                                    "attribute's best test with the other attributes' tests")
_BETWEEN_EQUAL_VALUES = Mistake(_ignoring_ties,
                                "a cut lies between two neighbouring *different* values only: cases with equal values "
                                "always go to the same side of A ≤ t, so skip the positions where x[i − 1] == x[i]")
_LAST_OF_EQUAL_CUTS = Mistake(_last_of_equal_cuts,
                              "two cuts have exactly the same gain here, and C4.5 keeps the *first* (lowest) one: "
                              "replace a cut only by one of strictly larger gain (>, not >=)")
_EDGE_CUTS_SKIPPED = Mistake(_edge_cuts_skipped,
                             "the best cut here leaves exactly 2 cases on one side, which is admissible: try every "
                             "cut from 2 cases on the left to 2 cases on the right (an off-by-one in the range of "
                             "cuts skips an edge)")
_THRESHOLD_MISTAKES = (_MIDPOINT, _VALUE_ABOVE, _BETWEEN_EQUAL_VALUES, _LAST_OF_EQUAL_CUTS, _EDGE_CUTS_SKIPPED)


def _has_clear_best_cut(values, labels, margin=1e-4):
    """The library finds a test, and its best cut beats every other by ``margin`` (no near-ties)."""
    if _threshold_split(values, labels)[0] is None:
        return False
    _, _, gains, _ = _cut_gains(values, labels)
    ordered = np.sort(gains)
    return len(ordered) == 1 or ordered[-1] - ordered[-2] > margin


def _noisy_concept(rng, n, distinct_values, accept=lambda values, labels: True):
    """Values with a noisy threshold concept (class 1 above some quantile), drawn until the best cut is clear.

    ``accept(values, labels)`` may ask for more (e.g. that a mistake finds another threshold).
    """
    for _ in range(10_000):
        values = rng.choice(distinct_values, n)
        labels = (values > np.quantile(values, rng.uniform(0.2, 0.7))).astype(np.int64)
        noisy = rng.random(n) < 0.15
        labels[noisy] = rng.integers(0, 2, np.count_nonzero(noisy))
        if len(np.unique(labels)) > 1 and _has_clear_best_cut(values, labels) and accept(values, labels):
            return values, labels
    raise RuntimeError("no attribute with a clear best cut was drawn; relax the conditions")


def _differs_from_reference(variant):
    """``accept`` for inputs on which ``variant`` finds another threshold than the reference (and finds one)."""
    def differs(values, labels):
        threshold = variant(values, labels)
        return np.isfinite(threshold) and not np.isclose(threshold, best_threshold_by_the_library(values, labels))
    return differs


def golf_sunny_days(rng):
    """The sunny days: humidity 70, 70 | 85, 90, 95 (t = 70) and temperature (t = 75)."""
    X, y = golf_data()
    sunny = X[:, 0] == 0
    return [(X[sunny, 2], y[sunny]), (X[sunny, 1], y[sunny])]


def spread_values(rng):
    """Values with gaps between them, so that the midpoint of a cut is no data value."""
    return [_noisy_concept(rng, n, np.round(rng.uniform(0, 10, 2 * n), 1)) for n in (12, 20, 30)]


def gain_not_ratio(rng):
    """Attributes whose cut of best gain ratio is not the cut of best gain."""
    return [_noisy_concept(rng, n, np.round(rng.uniform(0, 10, 2 * n), 1), _differs_from_reference(_by_gain_ratio))
            for n in (12, 20)]


def repeated_values(rng):
    """Few distinct values, each repeated: a cut lies between two *different* values only.

    The last two attributes are drawn so that a cut between equal values would win.
    """
    return [_noisy_concept(rng, n, np.arange(0.0, 6.0)) for n in (15, 24, 30)] + [
        _noisy_concept(rng, n, np.arange(0.0, 6.0), _differs_from_reference(_ignoring_ties)) for n in (20, 30)]


def edges_and_ties(rng):
    """The best cut leaves 2 cases on its left, or on its right; two cuts of exactly equal gain (the first wins).

    The values come shuffled, as an attribute's column does.
    """
    n = 12
    values = np.round(np.sort(rng.uniform(0, 10, n)), 2)
    cases = [(values, np.array([0, 0] + [1] * (n - 2))), (values, np.array([0] * (n - 2) + [1, 1])),
             (values, np.array([0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0])),
             (values, np.array([1, 1, 1] + [0] * 6 + [1] * 3))]
    shuffled = []
    for x, y in cases:
        order = rng.permutation(n)
        shuffled.append((x[order], y[order]))
    return shuffled


def _where_threshold(values, labels):
    name = _golf_name(values, labels)
    if name:
        return f"for {name}"
    return f"for {len(labels)} cases of {len(np.unique(labels))} classes and {len(np.unique(values))} distinct values"


best_threshold = Task(
    name="best_threshold",
    reference=best_threshold_by_the_library,
    parameters=("values", "labels"),
    quantity="threshold",
    where=_where_threshold,
    checks=(
        Check("Quinlan's sunny days: humidity ≤ 70, temperature ≤ 75", golf_sunny_days,
              mistakes=(_MIDPOINT, _VALUE_ABOVE)),
        Check("t is the data value just below the best cut", spread_values, mistakes=_THRESHOLD_MISTAKES),
        Check("the cut of largest gain, not of largest gain ratio", gain_not_ratio, mistakes=(_BY_RATIO,)),
        Check("repeated values are never separated", repeated_values,
              mistakes=(_BETWEEN_EQUAL_VALUES, _MIDPOINT, _VALUE_ABOVE)),
        Check("the best cut at an edge (2 cases on one side), and the first of two equal cuts", edges_and_ties,
              mistakes=(_EDGE_CUTS_SKIPPED, _LAST_OF_EQUAL_CUTS, _BETWEEN_EQUAL_VALUES, _MIDPOINT, _VALUE_ABOVE)),
    ),
)


# -- grow_tree ---------------------------------------------------------------------------------------------------------

LEAF = -1
"""The feature column of a leaf's row (and the class column of a test's row) in a grown tree."""


def _node_rows(node, swap_branches=False) -> list:
    """A library :class:`~rlfd_teach.c45.node.Node` as pre-order rows (feature, threshold, class)."""
    if node.is_leaf:
        return [(LEAF, 0.0, node.majority_class)]
    children = node.children[::-1] if swap_branches else node.children
    return [(node.split.feature, node.split.threshold, LEAF)] + [
        row for child in children for row in _node_rows(child, swap_branches)]


def _search_space(X, y):
    """What C4.5's split search knows about the whole training set: continuous features, min_instances = 2."""
    return make_search_space(X, np.ones(len(y)), np.zeros(X.shape[1], dtype=bool), int(y.max()) + 1, 2)


def choose_split(X, y, rows):
    """C4.5's test for the cases ``rows`` of (X, y): ``(feature, threshold)``, or ``None`` when they make a leaf.

    The library's :func:`~rlfd_teach.c45.splits.best_split` (continuous features,
    unit weights, at least 2 cases on each side): among the attributes whose best
    threshold gains at least the average gain, the one of largest gain ratio.  The
    exercise of stage 06 gives it to the student's ``grow_tree``.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
    y : ndarray of int, shape (n_samples,)
        Class indices 0, 1, ...
    rows : ndarray of int
        The cases at the node (row indices into X and y).

    Returns
    -------
    tuple of (int, float) or None

    Examples
    --------
    >>> X = np.array([[1.0], [2.0], [3.0], [10.0], [11.0], [12.0]])
    >>> choose_split(X, np.array([0, 0, 0, 1, 1, 1]), np.arange(6))
    (0, 3.0)
    """
    X, y, rows = np.asarray(X, dtype=np.float64), np.asarray(y, dtype=np.int64), np.asarray(rows, dtype=np.int64)
    split = best_split(X, y, rows, np.ones(len(rows)), _search_space(X, y))
    return None if split is None else (split.feature, split.threshold)


def _library_tree(X, y, rows):
    X, y, rows = np.asarray(X, dtype=np.float64), np.asarray(y, dtype=np.int64), np.asarray(rows, dtype=np.int64)
    return library_grow_tree(X, y, rows, np.ones(len(rows)), _search_space(X, y))


def grow_tree_by_the_library(X, y, rows):
    """The unpruned tree of :func:`rlfd_teach.c45.grow.grow_tree` over the cases ``rows``, as pre-order rows.

    Each node is a row (feature, threshold, class): a test "X[:, feature] ≤ threshold"
    is (feature, threshold, −1) followed by its ≤ subtree, then its > subtree; a leaf
    is (−1, 0, majority class).
    """
    return np.array(_node_rows(_library_tree(X, y, rows)), dtype=np.float64)


_SWAPPED = Mistake(lambda X, y, rows: np.array(_node_rows(_library_tree(X, y, rows), swap_branches=True)),
                   "after a test comes its ≤ subtree (the cases with x ≤ t), then its > subtree")
def _leaves_of_all_cases(X, y, rows):
    tree = grow_tree_by_the_library(X, y, rows)
    tree[tree[:, 0] == LEAF, 2] = np.argmax(np.bincount(np.asarray(y, dtype=np.int64)))
    return tree


_GLOBAL_MAJORITY = Mistake(_leaves_of_all_cases,
                           "a leaf predicts the majority class of *its own* cases, np.bincount(y[rows]), not of all "
                           "the cases in y")
_TREE_HINT = ("with choose_split given, a tree differs only by these rules: make a leaf exactly when choose_split "
              "returns None, with the majority class of its own rows; send a case left when X[row, feature] ≤ "
              "threshold; grow both sides from their own rows, the ≤ side first")
_OTHER_SIZE = Symptom(different_shape, f"a tree of another size: {_TREE_HINT}")


def _concept_data(rng, n, n_features, n_classes):
    """Points in [0, 10]^d whose class follows two axis-aligned thresholds, with a little noise."""
    X = np.round(rng.uniform(0, 10, (n, n_features)), 1)
    y = (X[:, 0] > 5).astype(np.int64) + ((X[:, 1] > 3) & (n_classes > 2))
    noisy = rng.random(n) < 0.1
    y[noisy] = rng.integers(0, n_classes, np.count_nonzero(noisy))
    return X, y


def small_trees(rng):
    """Noisy two-threshold concepts of 25 to 40 cases, grown from all of them."""
    cases = []
    for n, n_features, n_classes in ((30, 2, 2), (40, 3, 3), (25, 2, 2)):
        X, y = _concept_data(rng, n, n_features, n_classes)
        cases.append((X, y, np.arange(n)))
    return cases


def subsets_of_rows(rng):
    """``rows`` selects the cases at the node: grow from those only."""
    cases = []
    for n in (40, 50):
        X, y = _concept_data(rng, n, 2, 3)
        cases.append((X, y, np.sort(rng.choice(n, n // 2, replace=False))))
    return cases


def _where_tree(X, y, rows):
    return f"for {len(rows)} cases with {np.shape(X)[1]} features and {len(np.unique(np.asarray(y)[rows]))} classes"


grow_tree = Task(
    name="grow_tree",
    reference=grow_tree_by_the_library,
    parameters=("X", "y", "rows"),
    quantity="tree",
    where=_where_tree,
    checks=(
        Check("small trees, all cases", small_trees, mistakes=(_SWAPPED, _GLOBAL_MAJORITY), symptoms=(_OTHER_SIZE,),
              hint=_TREE_HINT),
        Check("grown from a subset of rows", subsets_of_rows, mistakes=(_SWAPPED, _GLOBAL_MAJORITY),
              symptoms=(_OTHER_SIZE,), hint=_TREE_HINT),
    ),
)


# -- pessimistic_error -------------------------------------------------------------------------------------------------


def pessimistic_error_by_the_library(n_cases, n_errors, confidence_factor):
    """U_CF(E, N), the upper confidence limit of a leaf's error rate, as J48 computes it (section 4.2).

    (E + :func:`~rlfd_teach.c45.criteria.added_errors`) / N.
    """
    return (n_errors + added_errors(n_cases, n_errors, confidence_factor)) / n_cases


_NO_CONTINUITY_CORRECTION = Mistake(lambda n, e, cf: pessimistic_error_by_the_library(n, e - 0.5, cf),
                                    "use the continuity correction f = (E + 0.5)/N, not f = E/N")
_TWO_SIDED = Mistake(lambda n, e, cf: pessimistic_error_by_the_library(n, e, cf / 2),
                     "U_CF is a one-sided limit: z = Φ⁻¹(1 − CF) (0.674 for CF = 0.25), not Φ⁻¹(1 − CF/2)")
_LOWER_LIMIT = Mistake(lambda n, e, cf: pessimistic_error_by_the_library(n, e, 1 - cf),
                       "this is the *lower* limit: z = Φ⁻¹(1 − CF) is positive for CF < 0.5, and the pessimistic "
                       "estimate adds z·√(…)")
_ERROR_COUNT = Mistake(lambda n, e, cf: n * pessimistic_error_by_the_library(n, e, cf),
                       "return the error *rate* U_CF(E, N); N·U_CF(E, N) is the predicted number of errors")
_ZERO_ERRORS_HINT = "for E = 0 C4.5 uses the exact limit U_CF(0, N) = 1 − CF^(1/N)"


def quinlans_leaves(rng):
    """Quinlan's example (section 4.2): U₂₅%(0, 6) = 0.206, U₂₅%(0, 9) = 0.143, U₂₅%(0, 1) = 0.750."""
    return [(6, 0, 0.25), (9, 0, 0.25), (1, 0, 0.25), (16, 0, 0.1)]


def leaves_with_errors(rng):
    """Leaves of 5 to 99 cases with 2 or more errors (below half of them)."""
    cases = []
    for _ in range(8):
        n = int(rng.integers(5, 100))
        cases.append((n, int(rng.integers(2, n // 2 + 1)), float(rng.choice([0.25, 0.1, 0.4]))))
    return cases


def all_wrong(rng):
    """E = N: U = 1 (the normal approximation would exceed it)."""
    return [(1, 1, 0.25), (4, 4, 0.25), (7, 7, 0.1)]


def _where_leaf(n_cases, n_errors, confidence_factor):
    return f"for a leaf of N = {n_cases} cases with E = {n_errors} errors and CF = {confidence_factor:g}"


pessimistic_error = Task(
    name="pessimistic_error",
    reference=pessimistic_error_by_the_library,
    parameters=("n_cases", "n_errors", "confidence_factor"),
    quantity="U_CF",
    where=_where_leaf,
    checks=(
        Check("no errors: U_CF(0, N) = 1 − CF^(1/N) (Quinlan's 0.206 for N = 6)", quinlans_leaves,
              mistakes=(_ERROR_COUNT, _LOWER_LIMIT, _TWO_SIDED), hint=_ZERO_ERRORS_HINT),
        Check("E ≥ 2: the normal approximation with continuity correction", leaves_with_errors,
              mistakes=(_NO_CONTINUITY_CORRECTION, _TWO_SIDED, _LOWER_LIMIT, _ERROR_COUNT)),
        Check("every case wrong: U_CF = 1", all_wrong, mistakes=(_ERROR_COUNT,),
              hint="when E + 0.5 ≥ N the limit is 1: a rate cannot exceed it"),
    ),
)


# -- pruning_errors ----------------------------------------------------------------------------------------------------


def pruning_errors_by_the_library(leaf_class_counts, confidence_factor):
    """[Σ over the leaves of N·U_CF(E, N), N·U_CF(E, N) of one leaf in their place] (section 4.2).

    Both from :func:`~rlfd_teach.c45.criteria.estimated_errors`: a leaf's E is the
    number of its cases that are not of its majority class.
    """
    counts = np.asarray(leaf_class_counts, dtype=np.float64)
    as_subtree = sum(estimated_errors(leaf, confidence_factor) for leaf in counts)
    return np.array([as_subtree, estimated_errors(counts.sum(axis=0), confidence_factor)])


def _training_errors(counts):
    counts = np.asarray(counts, dtype=np.float64)
    return counts.sum(axis=-1) - counts.max(axis=-1)


def _rates(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts, dtype=np.float64)
    return np.array([sum(estimated_errors(leaf, confidence_factor) / leaf.sum() for leaf in counts),
                     estimated_errors(counts.sum(axis=0), confidence_factor) / counts.sum()])


def _leaf_errors_summed(leaf_class_counts, confidence_factor):
    counts = np.asarray(leaf_class_counts, dtype=np.float64)
    n, e = counts.sum(), float(_training_errors(counts).sum())
    return np.array([pruning_errors_by_the_library(counts, confidence_factor)[0],
                     e + added_errors(n, e, confidence_factor)])


_TRAINING_ONLY = Mistake(lambda counts, cf: np.array([_training_errors(counts).sum(),
                                                      _training_errors(np.sum(counts, axis=0))]),
                         "these are the training errors, which a subtree never exceeds; pessimistic pruning predicts "
                         "N·U_CF(E, N) errors for each leaf")
_RATES = Mistake(_rates, "add up predicted error *counts*, N·U_CF(E, N) per leaf, not the rates U_CF(E, N)")
_LEAF_AS_RATE = Mistake(lambda counts, cf: pruning_errors_by_the_library(counts, cf)
                        / np.array([1.0, np.asarray(counts).sum()]),
                        "both numbers are predicted error *counts*: the leaf's is N·U_CF(E, N) too, with N all the "
                        "subtree's cases, not the rate U_CF(E, N)")
_SUMMED_LEAF_ERRORS = Mistake(_leaf_errors_summed,
                              "the leaf that replaces the subtree predicts its majority class for all the cases: its "
                              "E counts the cases not of the *overall* majority class")


def quinlans_subtree(rng):
    """Section 4.2: leaves of 6, 9 and 1 cases without error predict 3.273 errors; one leaf (16, 1) fewer."""
    return [(np.array([[6, 0], [9, 0], [0, 1]]), 0.25)]


def random_subtrees(rng):
    """Subtrees of 2 to 4 leaves, each leaf with a clear majority class."""
    cases = []
    for n_leaves, n_classes in ((2, 2), (3, 2), (4, 3), (3, 3)):
        counts = rng.integers(0, 12, (n_leaves, n_classes))
        counts[np.arange(n_leaves), rng.integers(0, n_classes, n_leaves)] += 6  # each leaf has a clear majority
        cases.append((counts, float(rng.choice([0.25, 0.1]))))
    return cases


def _where_subtree(leaf_class_counts, confidence_factor):
    return f"for leaves with class counts {np.asarray(leaf_class_counts).tolist()} and CF = {confidence_factor:g}"


pruning_errors = Task(
    name="pruning_errors",
    reference=pruning_errors_by_the_library,
    parameters=("leaf_class_counts", "confidence_factor"),
    quantity="predicted errors [subtree, leaf]",
    where=_where_subtree,
    checks=(
        Check("Quinlan's example: 3.273 errors as a subtree", quinlans_subtree,
              mistakes=(_TRAINING_ONLY, _RATES, _LEAF_AS_RATE, _SUMMED_LEAF_ERRORS)),
        Check("random subtrees", random_subtrees,
              mistakes=(_TRAINING_ONLY, _RATES, _LEAF_AS_RATE, _SUMMED_LEAF_ERRORS)),
    ),
)
