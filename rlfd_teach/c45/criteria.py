"""Quinlan's split criteria and pessimistic error estimate (C4.5, chapters 2 and 4).

Every quantity is computed from *weights*, not counts: C4.5 sends a case with an
unknown test outcome down every branch with a fraction of its weight (section
2.4), so the "number of cases" in a subset T is the total weight |T| of the cases
in it.  The functions broadcast: the last axis of ``class_weights`` runs over the
classes and the one before it over the branches of a test, so one call evaluates
all candidate thresholds of a continuous attribute at once.

Comparisons use Weka's tolerance ``SMALL = 1e-6`` (``weka.core.Utils``) wherever
J48 does, so that ties are broken as J48 breaks them.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np

SMALL = 1e-6
"""Weka's tolerance for comparing weights and criteria (``Utils.SMALL``)."""


def _x_log_x(weights: np.ndarray) -> np.ndarray:
    """``w ln w``, taken as 0 for ``w < SMALL`` (the limit at 0, and J48's cut-off)."""
    weights = np.asarray(weights, dtype=np.float64)
    safe = np.where(weights < SMALL, 1.0, weights)
    return np.where(weights < SMALL, 0.0, weights * np.log(safe))


def total_info(class_weights: np.ndarray) -> np.ndarray:
    r"""|T| · info(T) in bits: the information of a set of cases, times its weight.

    .. math:: |T| \cdot \mathrm{info}(T) = -\sum_j |T_j| \log_2 \frac{|T_j|}{|T|}
              = \frac{|T| \ln |T| - \sum_j |T_j| \ln |T_j|}{\ln 2}

    where |T_j| is the weight of the cases of class j.  C4.5 and J48 work with this
    unnormalised form; :func:`info` divides it by |T|.

    Parameters
    ----------
    class_weights : array_like of shape (..., n_classes)
        Weight of each class in each set.

    Returns
    -------
    ndarray of shape (...)
    """
    class_weights = np.asarray(class_weights, dtype=np.float64)
    return (_x_log_x(class_weights.sum(axis=-1)) - _x_log_x(class_weights).sum(axis=-1)) / math.log(2.0)


def info(class_weights: np.ndarray) -> float:
    r"""The entropy of the class distribution, in bits (Quinlan 1993, section 2.2).

    .. math:: \mathrm{info}(T) = -\sum_j \frac{|T_j|}{|T|} \log_2 \frac{|T_j|}{|T|}

    Quinlan: info(T) "measures the average amount of information needed to
    identify the class of a case in T", with |T_j| the weight of the cases of class j.

    Parameters
    ----------
    class_weights : array_like of shape (n_classes,)
        |T_j|, the weight of each class in T.

    Returns
    -------
    float
        info(T) in bits; 0 for an empty set.

    Examples
    --------
    Quinlan's golf data has 9 cases of *Play* and 5 of *Don't Play*:

    >>> round(info([9, 5]), 4)
    0.9403
    """
    class_weights = np.asarray(class_weights, dtype=np.float64)
    total = class_weights.sum()
    return float(total_info(class_weights) / total) if total > 0 else 0.0


def gain(branch_class_weights: np.ndarray, total_weight: float) -> np.ndarray:
    r"""Information gain of a test, with C4.5's treatment of unknown outcomes.

    Quinlan (section 2.2): gain(X) = info(T) − info_X(T), with
    info_X(T) = Σ_i |T_i|/|T| · info(T_i), "measures the information that is
    gained by partitioning T in accordance with the test X".  With unknown
    outcomes (section 2.4) the gain is taken over the known cases and scaled down:

    .. math:: \mathrm{gain}(X) = F \cdot \Big(\mathrm{info}(T_K) -
              \sum_i \frac{|T_i|}{|T_K|}\, \mathrm{info}(T_i)\Big)

    T_K are the cases whose outcome of X is known, T_i those with outcome i, and
    F = |T_K| / |T| the fraction of known outcomes (section 2.4).  As in J48, a
    gain whose numerator is within ``SMALL`` of 0 is returned as exactly 0.

    Parameters
    ----------
    branch_class_weights : array_like of shape (..., n_branches, n_classes)
        Weight of each class in each outcome, for cases with a known outcome.
    total_weight : float
        |T|, the weight of all cases at the node, including unknown outcomes.

    Returns
    -------
    ndarray of shape (...)
        gain(X) in bits.

    Examples
    --------
    *outlook* on the golf data (sunny 2/3, overcast 4/0, rain 3/2 Play/Don't):

    >>> round(float(gain([[2, 3], [4, 0], [3, 2]], 14)), 4)
    0.2467
    """
    branch_class_weights = np.asarray(branch_class_weights, dtype=np.float64)
    known_weight = branch_class_weights.sum(axis=(-2, -1))
    before = total_info(branch_class_weights.sum(axis=-2))
    after = total_info(branch_class_weights).sum(axis=-1)
    numerator = (known_weight / total_weight) * (before - after)
    return np.where(np.abs(numerator) < SMALL, 0.0, numerator / np.where(known_weight > 0, known_weight, 1.0))


def split_info(branch_weights: np.ndarray, total_weight: float) -> np.ndarray:
    r"""The potential information of a test itself (section 2.2), unknowns a branch of their own.

    .. math:: \mathrm{split\ info}(X) = -\sum_i \frac{|T_i|}{|T|} \log_2 \frac{|T_i|}{|T|}
              - \frac{|T_?|}{|T|} \log_2 \frac{|T_?|}{|T|}

    with T_? the cases whose outcome is unknown (section 2.4).

    Parameters
    ----------
    branch_weights : array_like of shape (..., n_branches)
        |T_i|, the weight of the known cases with each outcome.
    total_weight : float
        |T|, including the cases with an unknown outcome.

    Returns
    -------
    ndarray of shape (...)

    Examples
    --------
    >>> round(float(split_info([5, 4, 5], 14)), 4)
    1.5774
    """
    branch_weights = np.asarray(branch_weights, dtype=np.float64)
    unknown_weight = total_weight - branch_weights.sum(axis=-1)
    with_unknown = np.concatenate([branch_weights, unknown_weight[..., None]], axis=-1)
    return total_info(with_unknown) / total_weight


def gain_ratio(test_gain: np.ndarray, test_split_info: np.ndarray) -> np.ndarray:
    r"""The gain ratio of a test (Quinlan 1993, section 2.2); 0 for a trivial test.

    .. math:: \mathrm{gain\ ratio}(X) = \frac{\mathrm{gain}(X)}{\mathrm{split\ info}(X)}

    Quinlan: split info(X) "represents the potential information generated by
    dividing T into n subsets, whereas the information gain measures the
    information relevant to classification that arises from the same division",
    so the gain ratio "expresses the proportion of information generated by the
    split that is useful".  Because a near-trivial split makes the ratio unstable,
    C4.5 maximises it only over tests whose gain is at least the average gain
    (:func:`~rlfd_teach.c45.splits.best_split`).  A test whose split info is within
    ``SMALL`` of 0 (one outcome takes every case) has gain ratio 0, as in J48.

    Parameters
    ----------
    test_gain : array_like
        gain(X), from :func:`gain` (after the MDL correction for a continuous attribute).
    test_split_info : array_like
        split info(X), from :func:`split_info`; broadcast against ``test_gain``.

    Returns
    -------
    ndarray
        gain ratio(X), of the broadcast shape.

    Examples
    --------
    >>> round(float(gain_ratio(gain([[2, 3], [4, 0], [3, 2]], 14), split_info([5, 4, 5], 14))), 4)
    0.1564
    """
    test_gain = np.asarray(test_gain, dtype=np.float64)
    test_split_info = np.asarray(test_split_info, dtype=np.float64)
    trivial = test_split_info < SMALL
    return np.where(trivial, 0.0, test_gain / np.where(trivial, 1.0, test_split_info))


def mdl_penalty(n_thresholds: int, total_weight: float) -> float:
    r"""The MDL correction of a continuous attribute's gain (Quinlan 1996, release 8).

    Choosing a threshold among the ``n_thresholds`` admissible cut points costs
    log₂(n_thresholds) bits, spread over the |T| cases:

    .. math:: \mathrm{gain}'(X) = \mathrm{gain}(X) - \frac{\log_2(\#\mathrm{cuts})}{|T|}

    Examples
    --------
    >>> mdl_penalty(8, 16.0)
    0.1875
    """
    return math.log2(n_thresholds) / total_weight


def added_errors(n_cases: float, n_errors: float, confidence_factor: float) -> float:
    r"""N · U_CF(E, N) − E: the errors pessimistic pruning adds to a leaf (section 4.2).

    U_CF(E, N) is the upper limit of the binomial confidence interval, at level
    CF, on the error rate of a leaf that misclassifies E of its N training cases.
    Quinlan (section 4.2) pessimistically takes this upper limit as the leaf's
    error rate on unseen cases: "a leaf covering N training cases with a predicted
    error rate of U_CF(E, N) would give N × U_CF(E, N) predicted errors".  The
    confidence factor CF (C4.5's default 25%) sets how pessimistic: the smaller
    CF, the higher U_CF and the more the tree is pruned.  As J48
    (``weka.classifiers.trees.j48.Stats.addErrs``) computes it:

    - E = 0: the exact limit, U = 1 − CF^(1/N);
    - 0 < E < 1: linear interpolation between E = 0 and E = 1;
    - E + 0.5 ≥ N: U = 1, so N·U − E = N − E;
    - otherwise the normal approximation with continuity correction,

    .. math:: U_{CF}(E, N) = \frac{f + \frac{z^2}{2N} + z\sqrt{\frac{f}{N} - \frac{f^2}{N}
              + \frac{z^2}{4N^2}}}{1 + \frac{z^2}{N}},
              \qquad f = \frac{E + 0.5}{N},\quad z = \Phi^{-1}(1 - CF).

    Parameters
    ----------
    n_cases : float
        N, the (possibly fractional) weight of the training cases at the leaf; > 0.
    n_errors : float
        E, the weight of those the leaf misclassifies.
    confidence_factor : float
        CF in (0, 0.5].

    Returns
    -------
    float

    Examples
    --------
    Quinlan's example: a leaf of 6 cases with no error predicts 6 × 0.206 errors.

    >>> round(added_errors(6, 0, 0.25) / 6, 3)
    0.206
    """
    if n_errors < 1:
        no_error = n_cases * (1.0 - confidence_factor ** (1.0 / n_cases))
        if n_errors == 0:
            return no_error
        return no_error + n_errors * (added_errors(n_cases, 1.0, confidence_factor) - no_error)
    if n_errors + 0.5 >= n_cases:
        return max(n_cases - n_errors, 0.0)
    z = NormalDist().inv_cdf(1.0 - confidence_factor)
    f = (n_errors + 0.5) / n_cases
    upper = (
        f + z * z / (2 * n_cases) + z * math.sqrt(f / n_cases - f * f / n_cases + z * z / (4 * n_cases * n_cases))
    ) / (1 + z * z / n_cases)
    return upper * n_cases - n_errors


def estimated_errors(class_weights: np.ndarray, confidence_factor: float) -> float:
    """The predicted errors of a leaf: E + N·U_CF(E, N) − E = N·U_CF(E, N) (section 4.2).

    E is the weight of the cases that are not of the leaf's majority class; a leaf
    without cases predicts no errors.  Summed over a subtree's leaves this is the
    pessimistic error estimate that :mod:`~rlfd_teach.c45.prune` compares.

    Parameters
    ----------
    class_weights : array_like of shape (n_classes,)
        Weight of each class among the leaf's training cases; N is their sum.
    confidence_factor : float
        CF in (0, 0.5], as in :func:`added_errors`.

    Returns
    -------
    float
        N·U_CF(E, N), in (fractional) cases.
    """
    class_weights = np.asarray(class_weights, dtype=np.float64)
    n_cases = float(class_weights.sum())
    if n_cases < SMALL:
        return 0.0
    n_errors = n_cases - float(class_weights.max())
    return n_errors + added_errors(n_cases, n_errors, confidence_factor)
