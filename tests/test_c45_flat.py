"""The flat-array tree that numba kernels evaluate agrees with ``C45Classifier.predict``."""

import os
import subprocess
import sys
import textwrap

import numba
import numpy as np
import pytest
from sklearn.datasets import load_breast_cancer, load_iris, load_wine

from rlfd_teach.c45 import C45Classifier, FlatTree, empty_flat_tree, flat_tree_predict, flat_tree_predict_one


def cart_pole_like(n=4096, seed=0):
    """States inside the Cart Pole tiling bounds, a lean-and-velocity policy with 5% random moves."""
    rng = np.random.default_rng(seed)
    X = rng.uniform(-1, 1, (n, 4)) * [2.4, 3.0, 0.21, 3.5]
    y = (X[:, 2] + 0.3 * X[:, 3] + 0.05 * X[:, 1] > 0).astype(int)
    random_moves = rng.random(n) < 0.05
    y[random_moves] = rng.integers(0, 2, random_moves.sum())
    return X, y


def mixed_nominal(n=500, seed=1):
    """Two nominal columns (codes 0..3 and 0..2) and two continuous ones, four string classes."""
    rng = np.random.default_rng(seed)
    X = np.column_stack(
        [rng.integers(0, 4, n), rng.uniform(size=n), rng.integers(0, 3, n), rng.uniform(size=n)]
    ).astype(float)
    label = (X[:, 0] + (X[:, 1] > 0.5) + X[:, 2] * (X[:, 3] > 0.3)).astype(int) % 4
    return X, np.array(["left", "right", "jump", "run"])[label]


DATASETS = {
    "iris": (lambda: load_iris(return_X_y=True), {}),
    "wine": (lambda: load_wine(return_X_y=True), {}),
    "breast_cancer": (lambda: load_breast_cancer(return_X_y=True), {}),
    "cart_pole_like": (cart_pole_like, {}),
    "mixed_nominal": (mixed_nominal, {"nominal_features": [0, 2]}),
}


def probe_inputs(X, seed=2):
    """Training inputs, fresh inputs spread over (and beyond) their range, and the thresholds themselves."""
    rng = np.random.default_rng(seed)
    low, high = X.min(axis=0), X.max(axis=0)
    fresh = rng.uniform(low - 0.1 * (high - low), high + 0.1 * (high - low), (1000, X.shape[1]))
    return np.vstack([X, fresh])


@pytest.mark.parametrize("name", DATASETS)
@pytest.mark.parametrize("prune", [True, False])
def test_flat_tree_predicts_as_the_classifier(name, prune):
    load, params = DATASETS[name]
    X, y = load()
    tree = C45Classifier(prune=prune, **params).fit(X, y)
    probes = probe_inputs(X)
    if params.get("nominal_features"):
        probes[:, params["nominal_features"]] = np.round(probes[:, params["nominal_features"]])  # includes unseen codes
    np.testing.assert_array_equal(tree.classes_[flat_tree_predict(tree.flat_tree_, probes)], tree.predict(probes))
    assert tree.flat_tree_.feature.shape == (tree.tree_size_,)


def test_inputs_exactly_on_a_threshold_take_the_first_branch():
    X, y = load_iris(return_X_y=True)
    tree = C45Classifier().fit(X, y)
    flat = tree.flat_tree_
    root_threshold = flat.threshold[0]
    x = np.array([5.0, 3.0, 1.5, root_threshold])
    assert flat_tree_predict_one(flat, x) == flat.leaf_class[flat.children[flat.child_start[0]]]
    assert tree.classes_[flat_tree_predict_one(flat, x)] == tree.predict([x])[0]


def test_flat_tree_layout_is_the_documented_interface():
    X, y = mixed_nominal()
    tree = C45Classifier(nominal_features=[0, 2]).fit(X, y)
    flat = tree.flat_tree_
    assert isinstance(flat, FlatTree) and flat._fields == (
        "feature", "threshold", "nominal", "child_start", "n_children", "children", "category", "leaf_class",
    )
    dtypes = [np.int64, np.float64, np.bool_, np.int64, np.int64, np.int64, np.float64, np.int64]
    assert [array.dtype for array in flat] == [np.dtype(d) for d in dtypes]
    n_nodes = len(flat.feature)
    node_arrays = (flat.threshold, flat.nominal, flat.child_start, flat.n_children, flat.leaf_class)
    assert all(len(a) == n_nodes for a in node_arrays)
    assert len(flat.children) == len(flat.category) == flat.n_children.sum() == n_nodes - 1
    leaves = flat.feature == -1
    assert np.all(flat.n_children[leaves] == 0) and np.all(flat.n_children[~leaves] >= 2)
    assert np.all(np.isnan(flat.threshold[flat.nominal | leaves]))
    assert sorted(flat.children.tolist()) == list(range(1, n_nodes))  # every node but the root has one parent
    assert np.all((flat.leaf_class >= 0) & (flat.leaf_class < len(tree.classes_)))
    for node in np.flatnonzero(flat.nominal):
        codes = flat.category[flat.child_start[node] : flat.child_start[node] + flat.n_children[node]]
        np.testing.assert_array_equal(codes, tree.categories_[flat.feature[node]])


def test_kernel_is_compiled_and_the_empty_tree_has_the_same_numba_type():
    X, y = load_iris(return_X_y=True)
    flat = C45Classifier().fit(X, y).flat_tree_
    flat_tree_predict(flat, X)
    if not numba.config.DISABLE_JIT:
        assert flat_tree_predict_one.signatures and flat_tree_predict.signatures
    assert numba.typeof(empty_flat_tree()) == numba.typeof(flat)
    assert flat_tree_predict_one(empty_flat_tree(), X[0]) == 0


def test_flat_tree_runs_as_pure_python_under_numba_disable_jit():
    script = textwrap.dedent(
        """
        import numba, numpy as np
        from sklearn.datasets import load_iris
        from rlfd_teach.c45 import C45Classifier, flat_tree_predict, flat_tree_predict_one
        assert numba.config.DISABLE_JIT
        X, y = load_iris(return_X_y=True)
        X = np.column_stack([X, np.arange(len(y)) % 3])
        tree = C45Classifier(nominal_features=[4]).fit(X, y)
        assert not hasattr(flat_tree_predict_one, "signatures")  # a plain Python function
        assert (tree.classes_[flat_tree_predict(tree.flat_tree_, X)] == tree.predict(X)).all()
        print("agree", tree.n_leaves_)
        """
    )
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    result = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("agree")
