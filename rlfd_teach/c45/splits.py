"""Finding the best test at a node (Quinlan 1993, chapter 2; J48's ``C45ModelSelection``).

C4.5 considers one test per attribute:

- a **nominal** attribute A with values a₁ … a_m gives the test "A = ?" with one
  branch per value;
- a **continuous** attribute A gives a binary test "A ≤ t": the cases are sorted on
  A and every cut between two distinct neighbouring values (further apart than
  1e-5) that leaves at least ``min_split`` weight on each side is a candidate; the
  one of largest gain wins and pays the MDL correction log₂(#cuts)/|T|.  The
  threshold reported (and used) is the largest training value ≤ the midpoint of the
  cut, so that the tree only mentions values seen in the data (section 2.3).

Among the tests whose gain is at least the average gain of all tests, the one of
largest gain ratio is chosen (section 2.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .criteria import SMALL, gain, gain_ratio, mdl_penalty, split_info

MISSING = -1
"""Branch index of a case whose test outcome is unknown (NaN)."""
UNSEEN = -2
"""Branch index of a nominal value that no training case had."""

DISTINCT = 1e-5
"""Two sorted values closer than this are not cut between (as in C4.5 and J48)."""

AVERAGE_GAIN_SLACK = 1e-3
"""J48 accepts a test whose gain is within this of the average gain."""

MANY_VALUES = 0.3
"""J48 leaves a nominal attribute with at least 0.3·|T| values out of the average gain."""


@dataclass(frozen=True, eq=False)
class Split:
    """A test on one attribute, and how good it is.

    Attributes
    ----------
    feature : int
        Column of X the test reads.
    threshold : float
        Continuous test: branch 0 when ``x <= threshold``, else branch 1. NaN for a nominal test.
    categories : ndarray of float64 or None
        Nominal test: branch k when ``int(x) == categories[k]``. None for a continuous test.
    gain, gain_ratio : float
        The criteria the test was chosen by (gain after the MDL correction, if continuous).
    """

    feature: int
    threshold: float
    categories: np.ndarray | None
    gain: float
    gain_ratio: float

    @property
    def nominal(self) -> bool:
        """Whether the test is "A = ?" on a nominal attribute (else "A ≤ t")."""
        return self.categories is not None

    @property
    def n_branches(self) -> int:
        """Number of outcomes: one per category of a nominal test, 2 for "A ≤ t"."""
        return 2 if self.categories is None else len(self.categories)

    def branch_of(self, values: np.ndarray) -> np.ndarray:
        """The branch each value goes down: 0 … n_branches − 1, ``MISSING`` or ``UNSEEN``."""
        values = np.asarray(values, dtype=np.float64)
        missing = np.isnan(values)
        if self.categories is None:
            branch = np.where(values <= self.threshold, 0, 1)
        else:
            codes = np.trunc(np.where(missing, self.categories[0], values))
            position = np.minimum(np.searchsorted(self.categories, codes), len(self.categories) - 1)
            branch = np.where(self.categories[position] == codes, position, UNSEEN)
        return np.where(missing, MISSING, branch).astype(np.int64)


@dataclass(frozen=True)
class SearchSpace:
    """What the split search must know about the whole training set.

    Attributes
    ----------
    n_classes : int
        Number of classes of the training set (J48's ``numClasses``).
    min_instances : int
        At least two branches of a test must each hold this much weight (J48's ``-M``).
    categories : tuple of (ndarray or None)
        Per feature: the sorted values of a nominal attribute, None for a continuous one.
    training_values : tuple of (ndarray or None)
        Per continuous feature: its sorted distinct known training values, from which
        the reported threshold is taken.
    in_average : ndarray of bool
        Per feature: does its gain count towards the average gain?  J48 leaves out
        nominal attributes with at least 0.3·|T| values unless every attribute is such.
    """

    n_classes: int
    min_instances: int
    categories: tuple
    training_values: tuple
    in_average: np.ndarray


def make_search_space(
    X: np.ndarray, weights: np.ndarray, nominal: np.ndarray, n_classes: int, min_instances: int
) -> SearchSpace:
    """Collect the categories and training values of each feature, and who counts in the average gain.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
        Training inputs, NaN for unknown values; nominal columns hold integer codes.
    weights : ndarray of shape (n_samples,)
        Case weights; |T| is their sum.
    nominal : ndarray of bool, shape (n_features,)
        Which columns are nominal attributes.
    n_classes, min_instances : int
        As in :class:`SearchSpace`.

    Returns
    -------
    SearchSpace
    """
    distinct = [np.unique(column[~np.isnan(column)]) for column in X.T]
    categories = tuple(values if is_nominal else None for values, is_nominal in zip(distinct, nominal))
    training_values = tuple(None if is_nominal else values for values, is_nominal in zip(distinct, nominal))
    many_valued = np.array([c is not None and len(c) >= MANY_VALUES * weights.sum() - SMALL for c in categories])
    in_average = np.full(len(categories), True) if many_valued.all() else ~many_valued
    return SearchSpace(n_classes, min_instances, categories, training_values, in_average)


def branch_class_weights(
    branch: np.ndarray, y: np.ndarray, weights: np.ndarray, n_branches: int, n_classes: int
) -> np.ndarray:
    """Weight of each class in each branch, for the cases whose branch is known.

    Parameters
    ----------
    branch : ndarray of int64
        Each case's branch (:meth:`Split.branch_of`); ``MISSING`` and ``UNSEEN`` are left out.
    y, weights : ndarray
        Each case's class index and weight.
    n_branches, n_classes : int

    Returns
    -------
    ndarray of shape (n_branches, n_classes)
        |T_i| split by class: the argument of :func:`~rlfd_teach.c45.criteria.gain`.
    """
    known = branch >= 0
    flat = np.bincount(branch[known] * n_classes + y[known], weights[known], minlength=n_branches * n_classes)
    return flat.reshape(n_branches, n_classes)


def nominal_split(feature: int, x: np.ndarray, y: np.ndarray, weights: np.ndarray, space: SearchSpace) -> Split | None:
    """The test "A = ?" on a nominal attribute, or None if fewer than two branches hold ``min_instances``.

    Parameters
    ----------
    feature : int
        Column index of A.
    x, y, weights : ndarray
        A's values (NaN when unknown), class indices and weights of the cases at the node.
    space : SearchSpace

    Returns
    -------
    Split or None
        A test of gain 0 is still returned: J48 counts it in the average gain.
    """
    categories = space.categories[feature]
    if len(categories) < 2:
        return None
    test = Split(feature, np.nan, categories, 0.0, 0.0)
    per_branch = branch_class_weights(test.branch_of(x), y, weights, len(categories), space.n_classes)
    branch_weights = per_branch.sum(axis=1)
    if np.count_nonzero(branch_weights > space.min_instances - SMALL) < 2:
        return None
    total_weight = float(weights.sum())
    test_gain = float(gain(per_branch, total_weight))
    ratio = float(gain_ratio(test_gain, split_info(branch_weights, total_weight)))
    return Split(feature, np.nan, categories, test_gain, ratio)


def minimum_split_weight(known_weight: float, n_classes: int, min_instances: int) -> float:
    """The least weight each side of a threshold must hold (C4.5 release 8, J48).

    10% of the known weight per class, but at least ``min_instances`` and at most 25:
    ``min_instances`` if 0.1·|T_K|/n_classes ≤ ``min_instances``, else min(0.1·|T_K|/n_classes, 25).
    """
    share = 0.1 * known_weight / n_classes
    if share < min_instances + SMALL:
        return float(min_instances)
    return min(share, 25.0)


def best_threshold(cut_gains: np.ndarray) -> int | None:
    """Index of the first cut whose gain beats every earlier one by more than ``SMALL``."""
    best, best_gain = None, 0.0
    for index, cut_gain in enumerate(cut_gains):
        if cut_gain > best_gain + SMALL:
            best, best_gain = index, cut_gain
    return best


def admissible_cuts(values: np.ndarray, one_hot: np.ndarray, min_split: float):
    """The cuts C4.5 considers on sorted values, with the class weights on either side.

    Cut i lies between ``values[i]`` and ``values[i + 1]``; it is admissible when the two
    values are more than ``DISTINCT`` apart and each side holds at least ``min_split``.

    Parameters
    ----------
    values : ndarray of shape (n,)
        Known values, sorted.
    one_hot : ndarray of shape (n, n_classes)
        Row i: the weight of case i in the column of its class.
    min_split : float
        The least weight each side must hold (:func:`minimum_split_weight`).

    Returns
    -------
    cuts : ndarray of int
        The admissible cut indices.
    below, above : ndarray of shape (n - 1, n_classes)
        Class weights of the cases up to and after each cut.
    """
    below = np.cumsum(one_hot, axis=0)[:-1]
    above = one_hot.sum(axis=0) - below
    distinct = values[:-1] + DISTINCT < values[1:]
    enough = (below.sum(axis=1) > min_split - SMALL) & (above.sum(axis=1) > min_split - SMALL)
    return np.flatnonzero(distinct & enough), below, above


def continuous_split(
    feature: int, x: np.ndarray, y: np.ndarray, weights: np.ndarray, space: SearchSpace
) -> Split | None:
    """The binary test "A ≤ t" of largest gain on a continuous attribute (section 2.3).

    Parameters
    ----------
    feature : int
        Column index of A.
    x, y, weights : ndarray
        A's values (NaN when unknown), class indices and weights of the cases at the node.
    space : SearchSpace

    Returns
    -------
    Split or None
        None when too little weight is known, no cut is admissible, or the gain does
        not survive the MDL correction.  The threshold is still the cut's midpoint;
        :func:`reported_threshold` moves it onto a training value.
    """
    known = ~np.isnan(x)
    order = np.argsort(x[known], kind="stable")
    values = x[known][order]
    one_hot = np.zeros((len(values), space.n_classes))
    one_hot[np.arange(len(values)), y[known][order]] = weights[known][order]
    known_weight = float(one_hot.sum())
    min_split = minimum_split_weight(known_weight, space.n_classes, space.min_instances)
    if known_weight < 2 * min_split - SMALL:
        return None
    cuts, below, above = admissible_cuts(values, one_hot, min_split)
    if len(cuts) == 0:
        return None
    total_weight = float(weights.sum())
    cut_gains = gain(np.stack([below[cuts], above[cuts]], axis=1), total_weight)
    chosen = best_threshold(cut_gains)
    if chosen is None:
        return None
    corrected_gain = float(cut_gains[chosen]) - mdl_penalty(len(cuts), total_weight)
    if corrected_gain < SMALL:
        return None
    cut = cuts[chosen]
    midpoint = (values[cut] + values[cut + 1]) / 2
    threshold = values[cut] if midpoint == values[cut + 1] else midpoint  # J48's guard against rounding
    ratio = float(gain_ratio(corrected_gain, split_info([below[cut].sum(), above[cut].sum()], total_weight)))
    return Split(feature, float(threshold), None, corrected_gain, ratio)


def reported_threshold(split: Split, space: SearchSpace) -> Split:
    """Move a continuous test's threshold to the largest training value ≤ the midpoint.

    C4.5 (section 2.3) and J48 (``setSplitPoint``) search *all* training cases, not
    only those at the node, so the tree mentions only values that occur in the data.
    The comparison is J48's plain ``value <= midpoint``, without tolerance: on
    breast cancer the cut between 14.95 and 14.99 has the midpoint
    14.969999999999999, so the threshold is 14.96 even though 14.97 is a training value.
    """
    if split.nominal:
        return split
    training_values = space.training_values[split.feature]
    largest_below = np.searchsorted(training_values, split.threshold, side="right") - 1
    return Split(split.feature, float(training_values[largest_below]), None, split.gain, split.gain_ratio)


def best_split(X: np.ndarray, y: np.ndarray, rows: np.ndarray, weights: np.ndarray, space: SearchSpace) -> Split | None:
    r"""C4.5's choice of test at a node, or None for a leaf (J48's ``C45ModelSelection``).

    The node becomes a leaf when it holds less than 2·``min_instances`` weight, when
    all its cases are of one class, or when no attribute gives an admissible test.
    Otherwise, with gain′ the average gain of the admissible tests, C4.5 picks

    .. math:: \arg\max_{X:\ \mathrm{gain}(X) \ge \mathrm{gain}' - 10^{-3}} \mathrm{gain\ ratio}(X)

    (the first such attribute on ties); a best gain ratio of 0 also makes a leaf.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
        All training inputs, NaN for unknown values.
    y : ndarray of int64
        All training class indices.
    rows, weights : ndarray
        The cases at the node (row indices into X, repeated for fractional cases) and their weights.
    space : SearchSpace

    Returns
    -------
    Split or None
    """
    class_weights = np.bincount(y[rows], weights, minlength=space.n_classes)
    total_weight = float(class_weights.sum())
    if total_weight < 2 * space.min_instances - SMALL or total_weight - class_weights.max() < SMALL:
        return None
    node_y = y[rows]
    tests = [
        (nominal_split if space.categories[f] is not None else continuous_split)(f, X[rows, f], node_y, weights, space)
        for f in range(X.shape[1])
    ]
    averaged = [test.gain for f, test in enumerate(tests) if test is not None and space.in_average[f]]
    if not averaged:
        return None
    average_gain = sum(averaged) / len(averaged)
    best, best_ratio = None, 0.0
    for test in tests:
        if test is not None and test.gain >= average_gain - AVERAGE_GAIN_SLACK and test.gain_ratio > best_ratio + SMALL:
            best, best_ratio = test, test.gain_ratio
    return None if best is None else reported_threshold(best, space)
