"""C4.5 against Weka's J48 itself: whole printed trees and predictions next to every threshold.

The references in tests/data/j48/ were written by Weka 3.9.7's J48 through python-weka-wrapper3
(tools/weka/make_j48_references.py, run by hand).  Each holds J48's printout of its pruned and its
unpruned tree and J48's predictions on held-out points just below, at and just above every printed
threshold and halfway to the next training value -- where a split point that differs from J48's
by any amount classifies differently.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest
from sklearn.datasets import load_breast_cancer, load_iris, load_wine

from rlfd_teach.c45 import C45Classifier
from rlfd_teach.c45.export import format_value

REFERENCES = Path(__file__).parent / "data" / "j48"
LOADERS = {"iris": load_iris, "wine": load_wine, "breast_cancer": load_breast_cancer}
PARAMETERS = {"pruned": {"prune": True}, "unpruned": {"prune": False}}


def training_data(name: str) -> tuple[np.ndarray, np.ndarray]:
    if name in LOADERS:
        X, y = LOADERS[name](return_X_y=True)
    else:
        table = np.loadtxt(REFERENCES / f"{name}.csv", delimiter=",")
        X, y = table[:, :-1], table[:, -1]
    return np.asarray(X, np.float64), np.asarray(y, np.int64)


def reference(name: str) -> dict:
    return json.loads((REFERENCES / f"{name}.json").read_text())


CASES = [(name, kind) for name in ("iris", "wine", "breast_cancer", "noisy4d") for kind in PARAMETERS]


@pytest.fixture(scope="module", params=CASES, ids=[f"{name}-{kind}" for name, kind in CASES])
def fitted(request):
    name, kind = request.param
    X, y = training_data(name)
    stored = reference(name)
    digest = hashlib.sha256(X.tobytes() + y.tobytes()).hexdigest()
    assert digest == stored["sha256"], f"{name}: the training data differ from the data J48 was given"
    tree = C45Classifier(**PARAMETERS[kind]).fit(X, y)
    return tree, stored["trees"][kind]


def test_whole_printed_tree_is_j48s(fitted):
    tree, j48 = fitted
    names = [f"x{j}" for j in range(tree.n_features_in_)]
    assert tree.export_text(names, [str(c) for c in tree.classes_]) == j48["tree"]


def test_predictions_next_to_every_threshold_are_j48s(fitted):
    tree, j48 = fitted
    points = np.array(j48["points"])
    assert len(points) >= 4  # every reference tree has at least one threshold
    predicted = tree.predict(points)
    disagree = np.flatnonzero(predicted != np.array(j48["predictions"]))
    assert disagree.size == 0, (
        f"{disagree.size} of {len(points)} points differ from J48, first {points[disagree[0]].tolist()}"
    )


def test_breast_cancer_split_is_the_largest_training_value_not_above_the_midpoint():
    """The issue's case: midpoint (14.95 + 14.99)/2 is 14.969999999999999 < 14.97, so J48 uses 14.96."""
    X, y = training_data("breast_cancer")
    tree = C45Classifier().fit(X, y)
    thresholds = [
        node.split.threshold for node in tree.tree_.nodes() if node.split is not None and node.split.feature == 0
    ]
    assert 14.96 in thresholds and 14.97 not in thresholds


# Weka 3.9.7's weka.core.Utils.doubleToString(v, 6), printed by jshell with weka.jar on the class path.
WEKA_DOUBLE_TO_STRING = [
    (-1e-7, "-0"), (-0.0, "-0"), (0.0, "0"), (0.0078125, "0.007813"), (1.5e-7, "0"), (1234567.5, "1234567.5"),
    (1e20, "100000000000000000000"), (2.5e-6, "0.000003"), (0.1 + 0.2, "0.3"), (14.969999999999999, "14.97"),
    (0.3511, "0.3511"), (-2.0000005, "-2.000001"), (5e-7, "0.000001"), (1e30, "1" + "0" * 30),
    (123.4564995, "123.4565"),
]


@pytest.mark.parametrize("value, printed", WEKA_DOUBLE_TO_STRING)
def test_thresholds_print_as_wekas_double_to_string(value, printed):
    assert format_value(value) == printed
