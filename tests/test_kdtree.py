"""The k-d forest behind Φᴰ (paper, section 6): exact nearest neighbours, checked against brute force."""

import numpy as np
import pytest

from rlfd_teach.priors.kdtree import (
    LEAF_SIZE,
    build_kd_forest,
    empty_forest,
    nearest_point,
    nearest_squared_distance,
    tree_depth,
)


def brute_force_squared_distance(points, query):
    return np.min(np.sum((points - query) ** 2, axis=1)) if len(points) else np.inf


def search(forest, tree, queries, function=nearest_squared_distance):
    return np.array([function(forest, tree, query) for query in queries])


@pytest.mark.parametrize("n_points", [1, 2, 15, 16, 17, 33, 100, 1000])
@pytest.mark.parametrize("n_dims", [1, 2, 4, 6])
def test_nearest_squared_distance_equals_brute_force_on_random_data(n_points, n_dims):
    rng = np.random.default_rng(n_points * 10 + n_dims)
    points = rng.random((n_points, n_dims))
    labels = rng.integers(0, 3, n_points)
    forest = build_kd_forest(points, labels, n_trees=3)
    queries = np.vstack([rng.random((200, n_dims)), points[:20]])  # random queries and exact hits
    for tree in range(3):
        expected = np.array([brute_force_squared_distance(points[labels == tree], q) for q in queries])
        np.testing.assert_allclose(search(forest, tree, queries), expected, rtol=0, atol=1e-12)


def test_queries_far_from_a_clustered_demonstration_are_exact():
    """A trajectory-like cluster and queries all around it: the case where the bounding boxes prune."""
    rng = np.random.default_rng(5)
    points = 0.5 + 0.02 * np.cumsum(rng.normal(size=(2000, 4)), axis=0) / 10
    forest = build_kd_forest(points, np.zeros(len(points), dtype=np.int64), n_trees=1)
    queries = rng.uniform(-1.0, 2.0, size=(300, 4))
    expected = [brute_force_squared_distance(points, q) for q in queries]
    np.testing.assert_allclose(search(forest, 0, queries), expected, rtol=0, atol=1e-12)


def test_duplicated_and_tied_points_are_found_exactly():
    grid = np.array([[x, y] for x in (0.0, 0.5, 1.0) for y in (0.0, 0.5, 1.0)] * 5)  # every point 5 times
    forest = build_kd_forest(grid, np.zeros(len(grid), dtype=np.int64), n_trees=1)
    queries = np.array([[0.25, 0.25], [0.5, 0.5], [0.75, 0.0], [1.0, 1.0], [0.1, 0.9]])
    expected = [brute_force_squared_distance(grid, q) for q in queries]
    np.testing.assert_allclose(search(forest, 0, queries), expected, rtol=0, atol=1e-12)


def test_a_label_without_points_has_an_empty_tree_at_infinite_distance():
    forest = build_kd_forest(np.array([[0.1, 0.2]]), np.array([1]), n_trees=3)
    assert nearest_squared_distance(forest, 0, np.array([0.1, 0.2])) == np.inf
    assert nearest_squared_distance(forest, 1, np.array([0.1, 0.2])) == 0.0
    assert nearest_squared_distance(forest, 2, np.array([0.1, 0.2])) == np.inf
    assert nearest_squared_distance(empty_forest(2, 4), 1, np.zeros(4)) == np.inf


def test_interpreted_search_gives_the_same_numbers_as_the_compiled_one():
    rng = np.random.default_rng(1)
    points = rng.random((300, 4))
    forest = build_kd_forest(points, rng.integers(0, 2, 300), n_trees=2)
    queries = rng.random((50, 4))
    for tree in range(2):
        compiled = search(forest, tree, queries)
        interpreted = search(forest, tree, queries, nearest_squared_distance.py_func)
        np.testing.assert_array_equal(compiled, interpreted)


@pytest.mark.parametrize("n_points", [1, 16, 17, 100, 513])
def test_tree_layout_keeps_every_point_once_and_respects_the_splits(n_points):
    rng = np.random.default_rng(n_points)
    points = rng.random((n_points, 3))
    forest = build_kd_forest(points, np.zeros(n_points, dtype=np.int64), n_trees=1)
    n_nodes = forest.tree_start[1]
    assert n_nodes == 2 ** (tree_depth(n_points) + 1) - 1
    np.testing.assert_array_equal(np.sort(forest.points, axis=0), np.sort(points, axis=0))
    for node in range(n_nodes):
        block = forest.points[forest.node_start[node] : forest.node_stop[node]]
        np.testing.assert_array_equal(forest.cell_low[node], block.min(axis=0))
        np.testing.assert_array_equal(forest.cell_high[node], block.max(axis=0))
        left = 2 * node + 1
        if left >= n_nodes:
            assert 1 <= len(block) <= LEAF_SIZE
            continue
        dim, value = forest.split_dim[node], forest.split_value[node]
        left_block = forest.points[forest.node_start[left] : forest.node_stop[left]]
        right_block = forest.points[forest.node_start[left + 1] : forest.node_stop[left + 1]]
        assert len(left_block) + len(right_block) == len(block)
        assert np.all(left_block[:, dim] <= value) and np.all(right_block[:, dim] >= value)


def test_a_search_from_any_start_row_finds_the_same_nearest_point():
    """The start row only gives the first bound: any row of the tree, or none, or a row of another tree, same answer."""
    rng = np.random.default_rng(11)
    points = 0.5 + 0.05 * np.cumsum(rng.normal(size=(700, 4)), axis=0) / 5
    labels = rng.integers(0, 2, len(points))
    forest = build_kd_forest(points, labels, n_trees=2)
    queries = np.vstack([rng.uniform(-0.5, 1.5, size=(100, 4)), points[:10]])
    for tree in range(2):
        rows = range(forest.node_start[forest.tree_start[tree]], forest.node_stop[forest.tree_start[tree]])
        foreign = forest.node_start[forest.tree_start[1 - tree]]  # a row of the other tree: ignored
        for query in queries:
            expected = brute_force_squared_distance(points[labels == tree], query)
            answers = {nearest_point(forest, tree, query, start)[0]
                       for start in (-1, rows[0], rows[-1], int(rng.integers(rows[0], rows[-1] + 1)), foreign, 10**9)}
            assert answers == {nearest_squared_distance(forest, tree, query)}
            assert answers.pop() == pytest.approx(expected, abs=1e-12)
            squared, row = nearest_point(forest, tree, query, -1)
            assert row in rows and float(np.sum((forest.points[row] - query) ** 2)) == pytest.approx(squared, abs=1e-15)


def test_an_empty_tree_has_no_nearest_row():
    assert nearest_point(empty_forest(2, 3), 0, np.zeros(3), 0) == (np.inf, -1)
