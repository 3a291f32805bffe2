"""The tree as C4.5 builds and prunes it: nodes that keep their training cases.

A :class:`Node` is a leaf or a test with one child per outcome.  Every node keeps
the weight of each class among the training cases that reach it, and, until
pruning is over, those cases themselves (row indices and weights), because
subtree raising sends a node's cases down another subtree (section 4.2).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np

from .criteria import SMALL
from .splits import MISSING, Split


@dataclass(eq=False)
class Node:
    """One node of a C4.5 tree.

    Attributes
    ----------
    class_weights : ndarray of shape (n_classes,)
        Weight of each class among the training cases at the node.
    split : Split or None
        The node's test; None for a leaf.
    branch_weights : ndarray of shape (n_branches,) or None
        Weight sent down each branch, unknown outcomes included.  A case whose
        outcome is unknown at prediction time follows every branch i with weight
        ``branch_weights[i] / branch_weights.sum()``.
    children : list of Node
        One per branch (empty for a leaf).
    rows, weights : ndarray or None
        The training cases at the node (kept only while the tree is being pruned).
    """

    class_weights: np.ndarray
    split: Split | None = None
    branch_weights: np.ndarray | None = None
    children: list[Node] = field(default_factory=list)
    rows: np.ndarray | None = None
    weights: np.ndarray | None = None

    @property
    def is_leaf(self) -> bool:
        """Whether the node has no test (and so no children)."""
        return self.split is None

    @property
    def total_weight(self) -> float:
        """|T|, the weight of the training cases at the node."""
        return float(self.class_weights.sum())

    @property
    def is_empty(self) -> bool:
        """No training case reaches the node (a branch for a value absent at its parent)."""
        return self.total_weight < SMALL

    @property
    def class_probabilities(self) -> np.ndarray:
        """The share of each class among the node's cases (all 0 for an empty node)."""
        total = self.total_weight
        return self.class_weights / total if total >= SMALL else np.zeros_like(self.class_weights)

    @property
    def majority_class(self) -> int:
        """Index of the most probable class, by J48's rule (see :func:`first_maximum`)."""
        return int(first_maximum(self.class_probabilities[None, :])[0])

    @property
    def training_errors(self) -> float:
        """Weight of the cases not of the majority class: E of a leaf."""
        return self.total_weight - float(self.class_weights.max())

    def make_leaf(self) -> None:
        """Replace the subtree below this node by a leaf."""
        self.split, self.branch_weights, self.children = None, None, []

    def nodes(self) -> Iterator[Node]:
        """Iterate over the node and all below it, in pre-order (node before children, children in branch order)."""
        yield self
        for child in self.children:
            yield from child.nodes()

    @property
    def n_leaves(self) -> int:
        """Number of leaves of the subtree (J48's "Number of Leaves")."""
        return sum(1 for node in self.nodes() if node.is_leaf)

    @property
    def size(self) -> int:
        """Number of nodes, leaves included (J48's "Size of the tree")."""
        return sum(1 for _ in self.nodes())


def first_maximum(scores: np.ndarray) -> np.ndarray:
    """Per row, the first column that beats every earlier one by more than ``SMALL``.

    This is how J48 picks a class from probabilities (``classifyInstance``): among
    near-equal maxima the first class wins, so sums of fractional weights that
    differ only by rounding do not decide the prediction.

    Parameters
    ----------
    scores : ndarray of shape (n_rows, n_columns)

    Returns
    -------
    ndarray of int64, shape (n_rows,)
    """
    best = np.full(scores.shape[0], -1.0)
    chosen = np.zeros(scores.shape[0], dtype=np.int64)
    for column in range(scores.shape[1]):
        better = scores[:, column] > best + SMALL
        chosen[better] = column
        best[better] = scores[better, column]
    return chosen


def class_weights_of(y: np.ndarray, rows: np.ndarray, weights: np.ndarray, n_classes: int) -> np.ndarray:
    """Weight of each class among the cases ``rows`` (weighted by ``weights``)."""
    return np.bincount(y[rows], weights, minlength=n_classes).astype(np.float64)


def partition(split: Split, X: np.ndarray, rows: np.ndarray, weights: np.ndarray):
    """Send cases down the branches of a test, sharing out the unknown outcomes (section 2.4).

    A case of weight w whose outcome is unknown goes down every branch i with weight
    ``w · |T_i| / |T_K|``, the share of the known weight that takes branch i (all
    branches alike when no outcome is known).  As in J48, a branch whose share is at
    most ``SMALL`` gets no copy.

    Parameters
    ----------
    split : Split
    X : ndarray of shape (n_samples, n_features)
    rows, weights : ndarray
        The cases to send down (row indices into X) and their weights.

    Returns
    -------
    subsets : list of (rows, weights)
        The cases of each branch.
    branch_weights : ndarray of shape (n_branches,)
        Total weight of each branch, unknown outcomes included.
    """
    branch = split.branch_of(X[rows, split.feature])
    unknown = branch == MISSING
    known_weights = np.bincount(branch[~unknown], weights[~unknown], minlength=split.n_branches).astype(np.float64)
    known_total = known_weights.sum()
    shares = known_weights / known_total if known_total > SMALL else np.full(split.n_branches, 1.0 / split.n_branches)
    subsets = []
    for i, share in enumerate(shares):
        taken = branch == i
        branch_rows, branch_weights = rows[taken], weights[taken]
        if share > SMALL and unknown.any():
            branch_rows = np.concatenate([branch_rows, rows[unknown]])
            branch_weights = np.concatenate([branch_weights, weights[unknown] * share])
        subsets.append((branch_rows, branch_weights))
    return subsets, known_weights + shares * weights[unknown].sum()
