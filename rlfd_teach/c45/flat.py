"""The fitted tree as flat arrays, and a numba kernel that evaluates it.

The LfD method executes the tree as its policy and HAT asks it for the suggested
action at every step of learning, inside numba kernels that cannot hold Python
objects.  :class:`FlatTree` is the tree as a NamedTuple of arrays (node 0 the
root) and :func:`flat_tree_predict_one` walks it.  Inputs must be free of missing
values: a NaN goes to the "greater" branch of a continuous test and follows no
nominal branch, unlike C4.5's fractional cases (use ``C45Classifier.predict``
for inputs with NaN).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .node import Node


class FlatTree(NamedTuple):
    """A C4.5 tree as arrays; the arrays indexed by node have length n_nodes, node 0 the root.

    Attributes
    ----------
    feature : ndarray of int64
        Column tested at each node; -1 for a leaf.
    threshold : ndarray of float64
        Continuous test: go to the first child when ``x[feature] <= threshold``, else
        to the second.  NaN for leaves and nominal tests.
    nominal : ndarray of bool
        True for a nominal test: go to the k-th child when ``int(x[feature])`` equals
        the k-th category (truncation, as ``int``).
    child_start, n_children : ndarray of int64
        The children of node i are ``children[child_start[i] : child_start[i] + n_children[i]]``.
    children : ndarray of int64
        Child node indices, grouped by parent.
    category : ndarray of float64
        Aligned with ``children``: the category value that leads to that child
        (NaN below a continuous test).
    leaf_class : ndarray of int64
        Index into ``classes_`` of the class the node predicts: its majority class
        (an empty leaf: its parent's).  Defined for every node; a test node uses it
        for a nominal value that no training case had.
    """

    feature: np.ndarray
    threshold: np.ndarray
    nominal: np.ndarray
    child_start: np.ndarray
    n_children: np.ndarray
    children: np.ndarray
    category: np.ndarray
    leaf_class: np.ndarray


def flatten_tree(root: Node) -> FlatTree:
    """Number the nodes in pre-order and write the tree into a :class:`FlatTree`."""
    order = list(root.nodes())
    index = {id(node): i for i, node in enumerate(order)}
    parent_class = {id(root): root.majority_class}
    feature, threshold, nominal, child_start, n_children, leaf_class = [], [], [], [], [], []
    children, category = [], []
    for node in order:
        predicted = parent_class[id(node)] if node.is_empty else node.majority_class
        leaf_class.append(predicted)
        child_start.append(len(children))
        n_children.append(len(node.children))
        split = node.split
        feature.append(-1 if split is None else split.feature)
        threshold.append(np.nan if split is None or split.nominal else split.threshold)
        nominal.append(split is not None and split.nominal)
        for branch, child in enumerate(node.children):
            parent_class[id(child)] = predicted
            children.append(index[id(child)])
            category.append(split.categories[branch] if split.nominal else np.nan)
    return make_flat_tree(feature, threshold, nominal, child_start, n_children, children, category, leaf_class)


def make_flat_tree(feature, threshold, nominal, child_start, n_children, children, category, leaf_class) -> FlatTree:
    """A :class:`FlatTree` with every array contiguous and of the dtype the kernels are compiled for."""
    return FlatTree(
        feature=np.ascontiguousarray(feature, dtype=np.int64),
        threshold=np.ascontiguousarray(threshold, dtype=np.float64),
        nominal=np.ascontiguousarray(nominal, dtype=np.bool_),
        child_start=np.ascontiguousarray(child_start, dtype=np.int64),
        n_children=np.ascontiguousarray(n_children, dtype=np.int64),
        children=np.ascontiguousarray(children, dtype=np.int64),
        category=np.ascontiguousarray(category, dtype=np.float64),
        leaf_class=np.ascontiguousarray(leaf_class, dtype=np.int64),
    )


def empty_flat_tree() -> FlatTree:
    """A one-leaf tree that predicts class index 0: a placeholder of the right types."""
    return make_flat_tree([-1], [np.nan], [False], [0], [0], [], [], [0])


@njit(cache=True, inline="always")
def flat_tree_predict_one(tree: FlatTree, x: np.ndarray) -> int:
    """The class index (into ``classes_``) the tree predicts for one input ``x``.

    Parameters
    ----------
    tree : FlatTree
        ``C45Classifier.flat_tree_``.
    x : ndarray of float64, shape (n_features,)
        One input without missing values.

    Returns
    -------
    int
        Index into ``classes_``.
    """
    node = 0
    while tree.feature[node] >= 0:
        value = x[tree.feature[node]]
        start = tree.child_start[node]
        if tree.nominal[node]:
            code = np.trunc(value)
            next_node = -1
            for k in range(tree.n_children[node]):
                if tree.category[start + k] == code:
                    next_node = tree.children[start + k]
                    break
            if next_node < 0:
                return tree.leaf_class[node]
            node = next_node
        elif value <= tree.threshold[node]:
            node = tree.children[start]
        else:
            node = tree.children[start + 1]
    return tree.leaf_class[node]


@njit(cache=True)
def flat_tree_predict(tree: FlatTree, X: np.ndarray) -> np.ndarray:
    """:func:`flat_tree_predict_one` for each row of ``X`` (n_samples, n_features); int64 class indices."""
    out = np.empty(X.shape[0], dtype=np.int64)
    for i in range(X.shape[0]):
        out[i] = flat_tree_predict_one(tree, X[i])
    return out
