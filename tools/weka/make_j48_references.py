"""Write the J48 reference trees of tests/data/j48/ with Weka's own J48 (run by hand, not by the suite).

For each of four data sets -- iris, wine, breast cancer (scikit-learn's copies) and a seeded noisy
4-D set of 4096 cases -- and each of J48's pruned (default ``-C 0.25 -M 2``) and unpruned (``-U``)
trees, this script stores as JSON

* the tree exactly as J48 prints it (``str(classifier)``), every threshold included;
* held-out points that reach each test of the tree and lie just below, at and just above its
  threshold, halfway to the next larger training value of the attribute and at that value (where a
  split point moved up to the next value would classify differently), each with J48's prediction.

The noisy data set is stored as CSV next to the references, so the tests read exactly what J48 read.

Needs python-weka-wrapper3 (it bundles weka.jar; Weka 3.9.7 when these files were made) and a Java
runtime (``JAVA_HOME=/usr/lib/jvm/java-17-openjdk-amd64``)::

    .venv/bin/pip install python-weka-wrapper3
    .venv/bin/python tools/weka/make_j48_references.py
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
from sklearn.datasets import load_breast_cancer, load_iris, load_wine

from rlfd_teach.c45.export import format_value  # Weka's Utils.doubleToString(x, 6), checked by the tests

OUT = Path(__file__).resolve().parents[2] / "tests" / "data" / "j48"
NOISY_SEED = 2015
TREE_OPTIONS = {"pruned": ["-C", "0.25", "-M", "2"], "unpruned": ["-U", "-M", "2"]}
LINE = re.compile(r"^(?P<depth>(?:\|   )*)(?P<name>\S+) (?P<op><=|>|=) (?P<value>[^:]+?)(?:: .*)?$")


def noisy_data(n: int = 4096) -> tuple[np.ndarray, np.ndarray]:
    """Four uniform features on a 1e-4 grid; three classes from two oblique cuts and 20% label noise."""
    rng = np.random.default_rng(NOISY_SEED)
    X = np.array([[float(f"{v:.4f}") for v in row] for row in rng.random((n, 4))])  # as the CSV reads back
    y = np.where(X[:, 0] + 0.5 * X[:, 1] > 0.8, 2, np.where(X[:, 2] < 0.35 + 0.3 * X[:, 3], 1, 0))
    noisy = rng.random(n) < 0.2
    y[noisy] = rng.integers(0, 3, noisy.sum())
    return X, y


def data_sets() -> dict:
    sets = {name: loader(return_X_y=True) for name, loader in
            (("iris", load_iris), ("wine", load_wine), ("breast_cancer", load_breast_cancer))}
    sets["noisy4d"] = noisy_data()
    return sets


def digest(X: np.ndarray, y: np.ndarray) -> str:
    """sha256 of the training set as float64 and int64 bytes (the tests check they read the same data)."""
    return hashlib.sha256(np.ascontiguousarray(X, np.float64).tobytes() + np.asarray(y, np.int64).tobytes()).hexdigest()


def write_arff(path: Path, X: np.ndarray, y: np.ndarray | None, classes) -> None:
    """An ARFF file with numeric attributes x0 ... and a nominal class (``?`` when y is None)."""
    lines = ["@relation data"]
    lines += [f"@attribute x{j} numeric" for j in range(X.shape[1])]
    lines.append("@attribute class {" + ",".join(str(c) for c in classes) + "}")
    lines.append("@data")
    for i, row in enumerate(X):
        label = "?" if y is None else str(y[i])
        lines.append(",".join(repr(float(v)) for v in row) + "," + label)
    path.write_text("\n".join(lines) + "\n")


def continuous_tests(tree_text: str, X: np.ndarray) -> list[tuple[list, int, float]]:
    """Every test ``xj <= t`` of a printout: (conditions on the path to it, attribute j, split point).

    J48 prints a split point (always a training value) with at most 6 decimals; the training value
    of that attribute that prints the same is the split point itself.  A condition is
    (attribute, "<=" or ">", split point).
    """
    tests, path = [], []
    for line in tree_text.splitlines():
        match = LINE.match(line)
        if not match:
            continue
        depth, feature = len(match["depth"]) // 4, int(match["name"][1:])
        matches = [v for v in np.unique(X[:, feature]) if format_value(v) == match["value"]]
        if len(matches) != 1:
            raise RuntimeError(f"{line!r}: {len(matches)} training values of x{feature} print like this")
        del path[depth:]
        if match["op"] == "<=":
            tests.append((list(path), feature, matches[0]))
        path.append((feature, match["op"], matches[0]))
    return tests


def held_out_points(X: np.ndarray, tree_text: str) -> np.ndarray:
    """Points that reach every test and lie below, at, just above it, halfway to and at the next value.

    The other coordinates are those of a training case that reaches the test (the one closest to
    the split point on the tested attribute), so J48 and C4.5 must both decide at that very test.
    """
    points = []
    for path, feature, split in continuous_tests(tree_text, X):
        reaches = np.ones(len(X), dtype=bool)
        for other, op, value in path:
            reaches &= (X[:, other] <= value) if op == "<=" else (X[:, other] > value)
        column = X[:, feature]
        larger = np.unique(column[column > split])
        candidates = [np.nextafter(split, -np.inf), split, np.nextafter(split, np.inf)]
        if len(larger):
            candidates += [(split + larger[0]) / 2, larger[0]]
        cases = np.flatnonzero(reaches)
        base = X[cases[np.argmin(np.abs(column[cases] - split))]]
        for value in candidates:
            point = base.copy()
            point[feature] = value
            points.append(point)
    return np.array(points).reshape(-1, X.shape[1])


def j48_reference(jvm_modules, X, y, options, folder: Path) -> dict:
    loader_cls, classifier_cls = jvm_modules
    classes = sorted(set(int(c) for c in y))
    train_file, test_file = folder / "train.arff", folder / "test.arff"
    write_arff(train_file, X, y, classes)
    loader = loader_cls(classname="weka.core.converters.ArffLoader")
    train = loader.load_file(str(train_file))
    train.class_is_last()
    classifier = classifier_cls(classname="weka.classifiers.trees.J48", options=list(options))
    classifier.build_classifier(train)
    text = str(classifier)
    points = held_out_points(X, text)
    write_arff(test_file, points, None, classes)
    test = loader.load_file(str(test_file))
    test.class_is_last()
    predictions = [classes[int(classifier.classify_instance(instance))] for instance in test]
    for row, instance in zip(points, test):  # Weka read exactly the points we meant
        assert np.array_equal(np.array(instance.values[:-1]), row)
    return {"options": list(options), "tree": text, "points": points.tolist(), "predictions": predictions}


def main() -> int:
    import weka.core.jvm as jvm
    from weka.classifiers import Classifier
    from weka.core.converters import Loader

    OUT.mkdir(parents=True, exist_ok=True)
    jvm.start(packages=False)
    try:
        from jpype import JClass

        version = str(JClass("weka.core.Version").VERSION)
        with tempfile.TemporaryDirectory() as folder:
            for name, (X, y) in data_sets().items():
                X, y = np.asarray(X, np.float64), np.asarray(y, np.int64)
                if name == "noisy4d":
                    np.savetxt(OUT / "noisy4d.csv", np.column_stack([X, y]), fmt=["%.4f"] * 4 + ["%d"], delimiter=",")
                reference = {"data": name, "weka_version": version, "sha256": digest(X, y), "trees": {}}
                for kind, options in TREE_OPTIONS.items():
                    reference["trees"][kind] = j48_reference((Loader, Classifier), X, y, options, Path(folder))
                (OUT / f"{name}.json").write_text(json.dumps(reference, indent=1) + "\n")
                print(name, {k: len(v["points"]) for k, v in reference["trees"].items()})
    finally:
        jvm.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
