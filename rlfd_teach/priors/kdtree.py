"""Exact nearest-neighbour search with a k-d forest: one k-d tree per action.

Section 6 of the paper: "Instead of calculating the Gaussian for each demonstrated
state-action pair, one can store the demonstrations in a k-d tree and quickly find
the closest demonstration."  Because the Gaussian is monotone in distance,

    Φᴰ(s, a) = max_{(sᵈ, a)} exp(−‖s − sᵈ‖² / 2σ) = exp(−min_{(sᵈ, a)} ‖s − sᵈ‖² / 2σ),

so one nearest-neighbour search among the samples demonstrated with action a gives
Φᴰ(s, a) exactly.  We keep one tree per action (a *forest*) in flat arrays.

Layout of one tree (a perfect binary tree in heap order, leaf buckets)
-----------------------------------------------------------------------
Node 0 is the root; node i has children 2i + 1 and 2i + 2.  Every node owns the
contiguous block ``points[node_start[i]:node_stop[i]]``.  An inner node splits its
block at the median of its widest coordinate ``split_dim[i]``: the left child holds
the points with that coordinate ≤ ``split_value[i]``, the right child those ≥ it.
The tree is as deep as needed for every leaf to hold at most ``leaf_size`` points
(SciPy's ``cKDTree`` default of 16); a leaf's points are compared one by one.

Each node also keeps the bounding box of its points, ``cell_low[i]`` to ``cell_high[i]``.

The search walks the tree without recursion or a stack (so it allocates nothing):
from each node it goes down the *near* child first, visits the *far* child only when
both the splitting plane and the far child's bounding box are closer than the best
distance so far, and climbs back to the parent otherwise.  Which child it came from
tells it what to do next.  (The box test matters for queries far from every
demonstration, where the plane test alone would visit nearly every leaf.)  The near
child is skipped too when its box is no closer than the best distance so far.

A search may start from a known point (``start_row``): its distance is the first
"best so far".  Along a trajectory the nearest sample of the previous state is close
to the nearest sample of this one, so the search starts with a tight bound and prunes
more cells.  The start changes how much is visited, never the result: the answer is
the minimum of the same sums of squares, and a cell is only skipped when no point in
it can be strictly closer (its box distance, computed with the same roundings, is a
lower bound of every point's).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

LEAF_SIZE = 16


class KDForest(NamedTuple):
    """One k-d tree per label, in flat arrays (see the module docstring for the layout).

    The nodes of tree ``t`` are ``tree_start[t] : tree_start[t + 1]`` of the node
    arrays; ``node_start``/``node_stop`` index rows of ``points``.  A label with no
    points has an empty tree.
    """

    points: np.ndarray  # (m, d) float64, grouped by label and ordered by the trees
    split_dim: np.ndarray  # (n_nodes,) int64
    split_value: np.ndarray  # (n_nodes,) float64
    node_start: np.ndarray  # (n_nodes,) int64
    node_stop: np.ndarray  # (n_nodes,) int64
    cell_low: np.ndarray  # (n_nodes, d) float64, the smallest coordinates of the node's points
    cell_high: np.ndarray  # (n_nodes, d) float64, the largest
    tree_start: np.ndarray  # (n_trees + 1,) int64


def empty_forest(n_trees: int, n_dims: int) -> KDForest:
    """A forest of ``n_trees`` empty trees over ``n_dims``-dimensional points."""
    no_index = np.zeros(0, dtype=np.int64)
    return KDForest(
        points=np.zeros((0, n_dims)),
        split_dim=no_index,
        split_value=np.zeros(0),
        node_start=no_index,
        node_stop=no_index,
        cell_low=np.zeros((0, n_dims)),
        cell_high=np.zeros((0, n_dims)),
        tree_start=np.zeros(n_trees + 1, dtype=np.int64),
    )


def tree_depth(n_points: int, leaf_size: int = LEAF_SIZE) -> int:
    """The smallest depth at which halving ``n_points`` leaves at most ``leaf_size`` per leaf."""
    depth = 0
    while n_points > leaf_size << depth:
        depth += 1
    return depth


def build_kd_forest(points: np.ndarray, labels: np.ndarray, n_trees: int, leaf_size: int = LEAF_SIZE) -> KDForest:
    """Build one k-d tree over the points of each label ``0 .. n_trees - 1``.

    Parameters
    ----------
    points : ndarray of shape (m, d), float64
        Finite points (the callers validate them).
    labels : ndarray of shape (m,), int
        The tree each point belongs to (for Φᴰ: the demonstrated action).
    n_trees : int, >= 1
        Number of trees; labels outside ``0 .. n_trees - 1`` are ignored.
    leaf_size : int, default 16
        Largest number of points in a leaf.

    Returns
    -------
    KDForest

    Examples
    --------
    >>> forest = build_kd_forest(np.array([[0.0, 0.0], [1.0, 1.0]]), np.array([0, 1]), n_trees=2)
    >>> float(nearest_squared_distance(forest, 1, np.array([0.5, 0.0])))
    1.25
    """
    trees = []
    tree_start = np.zeros(n_trees + 1, dtype=np.int64)
    first_row = 0
    for tree in range(n_trees):
        block = np.array(points[labels == tree], dtype=np.float64)  # a copy, reordered by _build_tree
        n_nodes = (2 << tree_depth(len(block), leaf_size)) - 1 if len(block) else 0
        built = _build_tree(block, n_nodes)
        trees.append(built._replace(node_start=built.node_start + first_row, node_stop=built.node_stop + first_row))
        tree_start[tree + 1] = tree_start[tree] + n_nodes
        first_row += len(block)
    joined = {field: np.ascontiguousarray(np.concatenate([getattr(t, field) for t in trees]))
              for field in KDForest._fields if field != "tree_start"}
    return KDForest(**joined, tree_start=tree_start)


def _build_tree(block: np.ndarray, n_nodes: int) -> KDForest:
    """Arrange ``block`` (in place) into a tree of ``n_nodes`` heap-ordered nodes (rows local to ``block``)."""
    n_dims = block.shape[1]
    split_dim = np.zeros(n_nodes, dtype=np.int64)
    split_value = np.zeros(n_nodes)
    start = np.zeros(n_nodes, dtype=np.int64)
    stop = np.zeros(n_nodes, dtype=np.int64)
    cell_low = np.zeros((n_nodes, n_dims))
    cell_high = np.zeros((n_nodes, n_dims))
    if n_nodes:
        stop[0] = len(block)
    for node in range(n_nodes):
        low, high = start[node], stop[node]
        cell = block[low:high]
        cell_low[node], cell_high[node] = cell.min(axis=0), cell.max(axis=0)
        left = 2 * node + 1
        if left >= n_nodes:
            continue  # a leaf keeps its block as it is
        dim = int(np.argmax(cell_high[node] - cell_low[node]))  # the widest coordinate
        middle = (high - low) // 2
        cell[:] = cell[np.argpartition(cell[:, dim], middle)]
        split_dim[node] = dim
        split_value[node] = cell[middle, dim]  # max of the left half ≤ this ≤ min of the right half
        start[left], stop[left] = low, low + middle
        start[left + 1], stop[left + 1] = low + middle, high
    return KDForest(block, split_dim, split_value, start, stop, cell_low, cell_high, np.array([0, n_nodes]))


@njit(cache=True, inline="always")
def _box_squared_distance(forest: KDForest, node: int, query: np.ndarray) -> float:
    """Squared distance from ``query`` to the bounding box of ``node``'s points (0 inside it)."""
    squared = 0.0
    for k in range(query.shape[0]):
        below = forest.cell_low[node, k] - query[k]
        above = query[k] - forest.cell_high[node, k]
        if below > 0.0:
            squared += below * below
        elif above > 0.0:
            squared += above * above
    return squared


@njit(cache=True, inline="always")
def _squared_distance(forest: KDForest, row: int, query: np.ndarray) -> float:
    """``‖query − points[row]‖²``, summed coordinate by coordinate from 0."""
    squared = 0.0
    for k in range(query.shape[0]):
        difference = query[k] - forest.points[row, k]
        squared += difference * difference
    return squared


@njit(cache=True, inline="always")
def nearest_point(forest: KDForest, tree: int, query: np.ndarray, start_row: int = -1) -> tuple[float, int]:
    """``(min ‖query − p‖², row of such a p)`` over the points p of tree ``tree``; ``(inf, -1)`` if it is empty.

    ``start_row``, when it is a row of this tree (e.g. the answer for the previous state of a
    trajectory), gives the first bound; any other value starts from ``inf``.  Exact either
    way: the same sums of squares as a brute-force scan, found by visiting only the cells that
    can hold a strictly closer point.
    """
    first = forest.tree_start[tree]
    n_nodes = forest.tree_start[tree + 1] - first
    best, best_row = np.inf, -1
    if n_nodes > 0 and forest.node_start[first] <= start_row < forest.node_stop[first]:
        best, best_row = _squared_distance(forest, start_row, query), start_row
    node = 0 if n_nodes > 0 else -1  # -1: above the root, the search is over
    came_from = -1
    while node >= 0:
        parent = (node - 1) // 2 if node > 0 else -1
        here = first + node
        left = 2 * node + 1
        if left >= n_nodes:  # a leaf: compare with each of its points, then climb
            for row in range(forest.node_start[here], forest.node_stop[here]):
                squared = _squared_distance(forest, row, query)
                if squared < best:
                    best, best_row = squared, row
            came_from = node
            node = parent
            continue
        gap = query[forest.split_dim[here]] - forest.split_value[here]
        near = left if gap < 0.0 else left + 1
        if came_from == parent:  # arriving from above: search the near side first, unless its box is too far
            if _box_squared_distance(forest, first + near, query) < best:
                came_from = node
                node = near
            else:
                came_from = near  # as if the near side were searched: next, the far side's turn
            continue
        far = 2 * left + 1 - near
        # The far box lies beyond the plane, so its distance is at least gap²: test the cheap bound first.
        if came_from == near and gap * gap < best and _box_squared_distance(forest, first + far, query) < best:
            came_from = node  # the far side may hold a closer point
            node = far
            continue
        came_from = node  # both sides done, or the far side is too far: climb
        node = parent
    return best, best_row


@njit(cache=True, inline="always")
def nearest_squared_distance(forest: KDForest, tree: int, query: np.ndarray) -> float:
    """``min ‖query − p‖²`` over the points p of tree ``tree``; ``inf`` for an empty tree.

    See :func:`nearest_point`.
    """
    return nearest_point(forest, tree, query, -1)[0]
