"""The trees C4.5/J48 grow and prune, against published trees and hand-derived numbers."""

import csv
from pathlib import Path

import numpy as np
import pytest
from sklearn.datasets import load_iris

from rlfd_teach.c45 import C45Classifier
from rlfd_teach.c45.criteria import estimated_errors, info
from rlfd_teach.c45.prune import estimated_errors_on, largest_branch, no_worse, redistribute, subtree_estimated_errors

GOLF_CSV = Path(__file__).parent / "data" / "golf.csv"
GOLF_FEATURES = ["outlook", "temperature", "humidity", "windy"]
OUTLOOK = ["sunny", "overcast", "rain"]
WINDY = ["true", "false"]
GOLF_NAMES = {0: OUTLOOK, 3: WINDY}

# Quinlan (1993), chapter 1: the tree C4.5 grows from the golf data (also J48's, on Weka's weather data).
GOLF_TREE = """\
outlook = sunny
|   humidity <= 75: Play (2.0)
|   humidity > 75: Don't Play (3.0)
outlook = overcast: Play (4.0)
outlook = rain
|   windy = true: Don't Play (2.0)
|   windy = false: Play (3.0)"""

# Weka's J48 with default settings on Fisher's iris data (iris.arff).
IRIS_TREE = """\
petalwidth <= 0.6: Iris-setosa (50.0)
petalwidth > 0.6
|   petalwidth <= 1.7
|   |   petallength <= 4.9: Iris-versicolor (48.0/1.0)
|   |   petallength > 4.9
|   |   |   petalwidth <= 1.5: Iris-virginica (3.0)
|   |   |   petalwidth > 1.5: Iris-versicolor (3.0/1.0)
|   petalwidth > 1.7: Iris-virginica (46.0/1.0)"""
IRIS_FEATURES = ["sepallength", "sepalwidth", "petallength", "petalwidth"]
IRIS_CLASSES = ["Iris-setosa", "Iris-versicolor", "Iris-virginica"]


def load_golf():
    """Quinlan's golf data with outlook and windy as integer codes (in the book's value order)."""
    with open(GOLF_CSV) as file:
        rows = [row for row in csv.reader(line for line in file if not line.startswith("#"))][1:]
    X = np.array([[OUTLOOK.index(o), float(t), float(h), WINDY.index(w)] for o, t, h, w, _ in rows])
    y = np.array([row[4] for row in rows])
    return X, y


def golf_tree(**params):
    return C45Classifier(nominal_features=[0, 3], **params)


def tree_body(text):
    """The tree lines of a J48 printout, without header and footer."""
    return text.split("------------------\n\n", 1)[1].split("\n\nNumber of Leaves", 1)[0]


def uci_iris():
    """Iris as in the UCI repository (and Weka's iris.arff): scikit-learn corrected two setosa rows."""
    X, y = load_iris(return_X_y=True)
    np.testing.assert_array_equal(X[[34, 37]], [[4.9, 3.1, 1.5, 0.2], [4.9, 3.6, 1.4, 0.1]])
    X = X.copy()
    X[[34, 37]] = [4.9, 3.1, 1.5, 0.1]
    return X, y


# --- Quinlan's golf data -------------------------------------------------------------------------------


def test_golf_root_test_is_outlook_with_quinlans_gain_and_gain_ratio():
    X, y = load_golf()
    root = golf_tree().fit(X, y).tree_
    assert root.split.feature == 0
    assert root.split.gain == pytest.approx(0.2467, abs=5e-5)
    assert root.split.gain_ratio == pytest.approx(0.1564, abs=5e-5)


@pytest.mark.parametrize("prune", [True, False])
def test_golf_tree_is_quinlans(prune):
    X, y = load_golf()
    tree = golf_tree(prune=prune).fit(X, y)
    assert tree_body(tree.export_text(GOLF_FEATURES, category_names=GOLF_NAMES)) == GOLF_TREE
    assert (tree.n_leaves_, tree.tree_size_) == (5, 8)
    np.testing.assert_array_equal(tree.predict(X), y)


def test_golf_threshold_is_the_largest_training_value_below_the_midpoint():
    X, y = load_golf()
    sunny_humidity = golf_tree().fit(X, y).tree_.children[0].split
    # Sunny cases have humidity 70, 70 | 85, 90, 95: midpoint 77.5; the largest value <= 77.5 among
    # *all* cases is 75 (an overcast case), which no sunny case has.
    assert sunny_humidity.feature == 2
    assert sunny_humidity.threshold == 75.0
    assert 75.0 not in X[X[:, 0] == 0, 2]


# --- Unknown values: fractional cases (Quinlan 1993, section 2.4) --------------------------------------


def golf_with_unknown_outlook():
    """The book's example: the outlook of case "overcast, 72, 90, true, Play" is unknown."""
    X, y = load_golf()
    X[5, 0] = np.nan
    return X, y


def test_unknown_outlook_is_shared_out_in_proportion_to_known_cases():
    X, y = golf_with_unknown_outlook()
    tree = golf_tree().fit(X, y)
    assert list(tree.classes_) == ["Don't Play", "Play"]
    sunny, overcast, rain = tree.tree_.children
    # The Play case goes 5/13 to sunny, 3/13 to overcast, 5/13 to rain; with humidity 90 and windy true
    # it is an error in the sunny "> 75" leaf and in the rain "windy = true" leaf.
    np.testing.assert_allclose(sunny.children[1].class_weights, [3, 5 / 13])
    np.testing.assert_allclose(overcast.class_weights, [0, 3 + 3 / 13])
    np.testing.assert_allclose(rain.children[0].class_weights, [2, 5 / 13])
    assert "humidity > 75: Don't Play (3.38/0.38)" in tree.export_text(GOLF_FEATURES, category_names=GOLF_NAMES)


def test_unknown_value_at_prediction_follows_every_branch():
    X, y = golf_with_unknown_outlook()
    tree = golf_tree().fit(X, y)
    sunny_humidity_unknown = np.array([[0, 70, np.nan, 1]])
    # Branch weights 2 and 3 + 5/13; the "> 75" leaf has 5/13 Play of its 3 + 5/13.
    p_play = (2 * 1 + 5 / 13) / (2 + 3 + 5 / 13)
    np.testing.assert_allclose(tree.predict_proba(sunny_humidity_unknown), [[1 - p_play, p_play]])


def test_fractional_cases_conserve_weight_and_probabilities_sum_to_one():
    rng = np.random.default_rng(0)
    X = rng.uniform(size=(300, 4))
    y = (X[:, 0] + X[:, 1] > 1).astype(int) + (X[:, 2] > 0.7)
    X[rng.random(X.shape) < 0.2] = np.nan
    tree = C45Classifier(prune=False).fit(X, y)
    leaves = [node for node in tree.tree_.nodes() if node.is_leaf]
    assert sum(leaf.total_weight for leaf in leaves) == pytest.approx(300, rel=1e-6)
    assert any(leaf.total_weight != round(leaf.total_weight) for leaf in leaves)
    np.testing.assert_allclose(tree.predict_proba(X).sum(axis=1), 1.0)


# --- Pruning -------------------------------------------------------------------------------------------


def test_quinlans_pruning_example_replaces_the_subtree_by_a_leaf():
    # Section 4.2: education spending = n: democrat (6), = y: democrat (9), = u: republican (1).
    X = np.array([[0]] * 6 + [[1]] * 9 + [[2]] * 1, dtype=float)
    y = np.array(["democrat"] * 15 + ["republican"])
    unpruned = C45Classifier(prune=False, nominal_features=[0]).fit(X, y)
    assert unpruned.n_leaves_ == 3
    assert subtree_estimated_errors(unpruned.tree_, 0.25) == pytest.approx(3.273, abs=5e-4)
    pruned = C45Classifier(nominal_features=[0]).fit(X, y)
    assert pruned.export_text(["education"]).splitlines()[2] == ": democrat (16.0/1.0)"
    assert pruned.n_leaves_ == pruned.tree_size_ == 1


def test_collapse_removes_a_test_that_does_not_reduce_training_errors():
    # x = 0: 3 A, 1 B; x = 1: 3 A, 3 B -- positive gain, but A is the majority on both sides.
    X = np.array([[0]] * 4 + [[1]] * 6, dtype=float)
    y = np.array(list("AAAB") + list("AAABBB"))
    tree = C45Classifier(prune=False, nominal_features=[0]).fit(X, y)
    assert tree.tree_.is_leaf
    assert tree.export_text().splitlines()[2] == ": A (10.0/4.0)"


def noisy_three_class_data(seed=11, n=600):
    """Three classes on a 3 x 2 grid with 20% label noise: a tree that pruning and raising both reshape."""
    rng = np.random.default_rng(seed)
    X = rng.uniform(size=(n, 4))
    y = (np.floor(X[:, 0] * 3) + np.floor(X[:, 1] * 2)).astype(int) % 3
    noisy = rng.random(n) < 0.2
    y[noisy] = rng.integers(0, 3, noisy.sum())
    return X, y


def test_pruning_shrinks_the_tree_and_lower_confidence_prunes_more():
    X, y = noisy_three_class_data()
    sizes = [C45Classifier(prune=False).fit(X, y).tree_size_]
    sizes += [C45Classifier(confidence_factor=cf).fit(X, y).tree_size_ for cf in (0.5, 0.25, 0.05, 0.001)]
    assert sizes == sorted(sizes, reverse=True)
    assert sizes[0] > sizes[-1]


def test_subtree_raising_changes_the_tree_on_noisy_data():
    X, y = noisy_three_class_data()
    raised = C45Classifier().fit(X, y).export_text()
    not_raised = C45Classifier(subtree_raising=False).fit(X, y).export_text()
    assert raised != not_raised


@pytest.mark.parametrize("subtree_raising", [True, False])
def test_no_node_of_the_pruned_tree_would_be_replaced_again(subtree_raising):
    """J48's pruning is a fixpoint: no surviving test predicts more errors than a leaf or its largest branch."""
    X, y = noisy_three_class_data()
    tree = C45Classifier(subtree_raising=subtree_raising).fit(X, y)
    root = tree.tree_
    redistribute(root, X, y, np.arange(len(y)), np.ones(len(y)))
    tests = [node for node in root.nodes() if not node.is_leaf]
    assert tests
    for node in tests:
        errors_subtree = subtree_estimated_errors(node, 0.25)
        errors_leaf = estimated_errors(node.class_weights, 0.25)
        errors_largest = np.inf
        if subtree_raising:
            largest = node.children[largest_branch(node)]
            errors_largest = estimated_errors_on(largest, X, y, node.rows, node.weights, 0.25)
            assert not no_worse(errors_largest, errors_subtree)
        assert not (no_worse(errors_leaf, errors_subtree) and no_worse(errors_leaf, errors_largest))


# --- Weka's J48 on iris ----------------------------------------------------------------------------------


@pytest.mark.parametrize("load", [uci_iris, lambda: load_iris(return_X_y=True)], ids=["uci", "sklearn"])
def test_iris_tree_is_wekas(load):
    X, y = load()
    tree = C45Classifier().fit(X, y)
    text = tree.export_text(IRIS_FEATURES, IRIS_CLASSES)
    assert text.startswith("J48 pruned tree\n------------------\n\n")
    assert tree_body(text) == IRIS_TREE
    assert text.endswith("\n\nNumber of Leaves  : \t5\n\nSize of the tree : \t9\n")
    assert (tree.n_leaves_, tree.tree_size_) == (5, 9)
    assert (tree.predict(X) == y).sum() == 147  # J48: 147 of 150 correctly classified on the training data


# --- Nominal attributes: empty branches and unseen values -----------------------------------------------


def nominal_data():
    """f1 = 1 is all B; under f1 = 0, f0 = 0 is A and f0 = 1 is B, and f0 = 2 never occurs."""
    X = np.array([[0, 0]] * 5 + [[1, 0]] * 3 + [[0, 1]] * 4 + [[1, 1]] * 4 + [[2, 1]] * 4, dtype=float)
    y = np.array(["A"] * 5 + ["B"] * 3 + ["B"] * 12)
    return X, y


def test_empty_branch_predicts_its_parents_majority():
    X, y = nominal_data()
    tree = C45Classifier(nominal_features=[True, True]).fit(X, y)
    text = tree.export_text(["f0", "f1"])
    assert "|   f0 = 2: A (0.0)" in text  # parent f1 = 0 holds 5 A and 3 B
    np.testing.assert_array_equal(tree.predict([[2, 0]]), ["A"])
    np.testing.assert_allclose(tree.predict_proba([[2, 0]]), [[5 / 8, 3 / 8]])


def test_unseen_nominal_value_is_classified_by_the_node_that_tests_it():
    X, y = nominal_data()
    tree = C45Classifier(nominal_features=[0, 1]).fit(X, y)
    np.testing.assert_array_equal(tree.predict([[7, 0], [7, 1], [0, 9]]), ["A", "B", "B"])
    np.testing.assert_allclose(tree.predict_proba([[0, 9]]), [[5 / 20, 15 / 20]])


def test_nominal_codes_need_not_be_contiguous():
    X, y = nominal_data()
    shifted = C45Classifier(nominal_features=[0, 1]).fit(X * 10 - 5, y)
    assert shifted.categories_[0].tolist() == [-5.0, 5.0, 15.0]
    unshifted = C45Classifier(nominal_features=[0, 1]).fit(X, y)
    np.testing.assert_array_equal(shifted.predict(X * 10 - 5), unshifted.predict(X))


def test_a_nominal_attribute_with_many_values_does_not_raise_the_average_gain():
    # "pair" has 10 values for 20 cases (>= 0.3 |T|) and each pair is pure: gain = info(T) = 0.971 bits,
    # against 0.361 for the noisy binary "x".  Counted in the average (0.666), it would leave x below
    # average and win; J48 leaves it out, and x's larger gain ratio wins.
    rng = np.random.default_rng(0)
    y = np.repeat(rng.integers(0, 2, 10), 2)
    x = y.copy()
    x[[0, 5, 11]] ^= 1
    X = np.column_stack([np.repeat(np.arange(10), 2), x]).astype(float)
    root = C45Classifier(nominal_features=[0, 1], prune=False).fit(X, y).tree_
    pair_gain = info(np.bincount(y))
    assert root.split.feature == 1
    assert root.split.gain < (pair_gain + root.split.gain) / 2
