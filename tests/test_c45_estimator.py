"""C45Classifier as a scikit-learn estimator: the library's own checks, input validation, weights, speed."""


import numpy as np
import pytest
from sklearn.base import clone
from sklearn.datasets import load_iris
from sklearn.exceptions import NotFittedError
from sklearn.utils.estimator_checks import parametrize_with_checks

from rlfd_teach.c45 import C45Classifier


# Skipped by scikit-learn itself, not by us: the pandas checks (pandas is not a dependency) and the
# array-API check (needs SCIPY_ARRAY_API=1 and an array-API library).
@parametrize_with_checks(
    [C45Classifier(), C45Classifier(prune=False), C45Classifier(subtree_raising=False, min_instances=5)]
)
def test_scikit_learn_estimator_checks(estimator, check):
    check(estimator)


def test_parameters_are_stored_verbatim_and_validated_in_fit():
    tree = C45Classifier(confidence_factor=-1, min_instances="two")
    assert tree.get_params()["confidence_factor"] == -1
    with pytest.raises(ValueError, match=r"confidence_factor must be in \(0, 0.5\] \(got -1\)"):
        tree.fit([[0.0], [1.0]], [0, 1])


@pytest.mark.parametrize(
    "params, error, message",
    [
        ({"confidence_factor": 0.0}, ValueError, r"confidence_factor must be in \(0, 0.5\]"),
        ({"confidence_factor": 0.75}, ValueError,
         r"confidence_factor must be in \(0, 0.5\] \(got 0.75\); C4.5's default"),
        ({"confidence_factor": "high"}, TypeError, "confidence_factor must be a real number"),
        ({"min_instances": 0}, ValueError, r"min_instances must be an integer in \[1, inf\] \(got 0\)"),
        ({"min_instances": 2.5}, TypeError, "min_instances must be an integer"),
        ({"subtree_raising": "yes"}, ValueError, "subtree_raising must be one of True, False"),
        ({"prune": None}, ValueError, "prune must be one of True, False"),
        ({"nominal_features": [True]}, ValueError, r"one entry per feature, shape \(2,\) \(got \(1,\)\)"),
        ({"nominal_features": [3]}, ValueError, r"nominal_features indices must be in \[0, 1\] \(got \[3\]\)"),
        ({"nominal_features": ["a"]}, TypeError, "nominal_features must be a boolean mask or a list of column indices"),
        ({"nominal_features": [1]}, ValueError, r"nominal feature 1 must hold integer category codes \(got 0.5\)"),
    ],
)
def test_bad_parameters_raise_errors_that_name_them(params, error, message):
    X = np.array([[0.0, 0.5], [1.0, 1.0], [2.0, 2.0], [3.0, 3.0]])
    with pytest.raises(error, match=message):
        C45Classifier(**params).fit(X, [0, 0, 1, 1])


@pytest.mark.parametrize(
    "weights, message",
    [
        ([1.0, -1.0, 1.0, 1.0], r"sample_weight must be >= 0 \(got -1\)"),
        ([0.0, 0.0, 0.0, 0.0], "sample_weight must contain at least one non-zero weight"),
        ([1.0, 1.0], r"sample_weight must have shape \(4,\)"),
    ],
)
def test_bad_sample_weights_are_rejected(weights, message):
    with pytest.raises(ValueError, match=message):
        C45Classifier().fit([[0.0], [1.0], [2.0], [3.0]], [0, 0, 1, 1], sample_weight=weights)


def test_infinite_inputs_are_rejected_but_nan_means_unknown():
    X = np.array([[0.0], [1.0], [np.nan], [3.0]])
    tree = C45Classifier().fit(X, [0, 0, 1, 1])
    assert tree.predict([[np.nan]]).shape == (1,)
    with pytest.raises(ValueError, match="infinity"):
        C45Classifier().fit(np.array([[0.0], [np.inf], [2.0], [3.0]]), [0, 0, 1, 1])
    with pytest.raises(ValueError, match="infinity"):
        tree.predict([[np.inf]])


def test_predict_before_fit_and_with_wrong_width_fail_clearly():
    with pytest.raises(NotFittedError):
        C45Classifier().predict([[0.0]])
    X, y = load_iris(return_X_y=True)
    with pytest.raises(ValueError, match="4 features"):
        C45Classifier().fit(X, y).predict(X[:, :3])


def test_export_text_checks_its_names():
    X, y = load_iris(return_X_y=True)
    tree = C45Classifier().fit(X, y)
    with pytest.raises(ValueError, match="feature_names must have 4 entries"):
        tree.export_text(["a"])
    with pytest.raises(ValueError, match="category_names has names for feature 0, which is not nominal"):
        tree.export_text(category_names={0: ["x"]})
    assert "feature_3 <= 0.6: 0 (50.0)" in tree.export_text()


def test_integer_sample_weights_equal_repeated_cases():
    X, y = load_iris(return_X_y=True)
    rng = np.random.default_rng(0)
    weights = rng.integers(0, 4, len(y))
    X[rng.random(X.shape) < 0.05] = np.nan  # fractional cases too
    weighted = C45Classifier().fit(X, y, sample_weight=weights)
    repeated = C45Classifier().fit(np.repeat(X, weights, axis=0), np.repeat(y, weights))
    assert weighted.export_text() == repeated.export_text()
    assert weighted.n_leaves_ > 2
    np.testing.assert_allclose(weighted.predict_proba(X), repeated.predict_proba(X))


def test_refitting_a_clone_gives_the_same_tree():
    X, y = load_iris(return_X_y=True)
    tree = C45Classifier(confidence_factor=0.1).fit(X, y)
    assert clone(tree).fit(X, y).export_text() == tree.export_text()


def test_fits_4096_cart_pole_like_samples_with_5_percent_random_labels():
    """The size of the paper's longest demonstration (its fit time is measured by `rlfd-teach bench --suite c45`)."""
    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, (4096, 4)) * [2.4, 3.0, 0.21, 3.5]
    y = (X[:, 2] + 0.3 * X[:, 3] + 0.05 * X[:, 1] > 0).astype(int)
    random_moves = rng.random(4096) < 0.05
    y[random_moves] = rng.integers(0, 2, random_moves.sum())
    tree = C45Classifier().fit(X, y)
    assert (tree.predict(X) == y).mean() > 0.95
