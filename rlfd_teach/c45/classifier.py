"""``C45Classifier``: Quinlan's C4.5 (release 8) as Weka's J48 implements it, as a scikit-learn estimator."""

from __future__ import annotations

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, validate_data

from ..validation import check_array, check_choice, check_int, check_interval
from .export import export_text
from .flat import flatten_tree
from .grow import grow_tree
from .node import first_maximum
from .predict import class_probabilities
from .prune import collapse, forget_training_cases, prune
from .splits import make_search_space


class C45Classifier(ClassifierMixin, BaseEstimator):
    """A C4.5 decision tree (Quinlan 1993, release 8), as Weka's J48 builds it.

    The tree is grown by divide and conquer.  At a node holding the cases T (of
    total weight |T|) each attribute X offers one test, judged by

    - the class entropy ``info(T) = −Σ_j p_j log₂ p_j``, p_j the weight share of class j;
    - the information gain
      ``gain(X) = F · (info(T_K) − Σ_i |T_i|/|T_K| · info(T_i))``, with T_K the cases
      whose outcome of X is known, T_i those with outcome i and F = |T_K|/|T|;
    - the split information ``split info(X) = −Σ_i |T_i|/|T| log₂(|T_i|/|T|)``, the
      cases of unknown outcome counting as one more outcome;
    - the gain ratio ``gain(X) / split info(X)``.

    A nominal attribute tests "X = ?" with one branch per value.  A continuous one
    tests "X ≤ t": the cut between two neighbouring distinct values of largest gain,
    among the cuts leaving at least min(max(0.1·|T_K|/n_classes, min_instances), 25)
    weight on each side; its gain then pays the MDL correction
    ``log₂(#cuts) / |T|``, and t is the largest training value ≤ the cut's midpoint.
    The test of largest gain ratio among those with at least the average gain is
    chosen.  A case with an unknown value goes down every branch, its weight split in
    proportion to the known cases (fractional cases), when learning and predicting.

    Then J48 *collapses* subtrees that do not reduce the training error and, with
    ``prune=True``, prunes pessimistically: a leaf of N cases and E errors is
    predicted to make N·U_CF(E, N) errors, U_CF the upper limit of the binomial
    confidence interval at level CF, with J48's normal approximation

    ``U_CF(E, N) = (f + z²/2N + z·√(f/N − f²/N + z²/4N²)) / (1 + z²/N)``,
    ``f = (E + 0.5)/N``, ``z = Φ⁻¹(1 − CF)``

    (exactly 1 − CF^(1/N) for E = 0).  A subtree is replaced by a leaf, or by its
    largest branch (*subtree raising*), when that predicts no more errors.

    Parameters
    ----------
    confidence_factor : float, default=0.25
        CF in (0, 0.5]; smaller values prune more (J48's ``-C``).
    min_instances : int, default=2
        Least weight in at least two branches of a test (J48's ``-M``).
    subtree_raising : bool, default=True
        Consider replacing a test by its largest branch when pruning (J48's ``-S`` off).
    prune : bool, default=True
        Prune pessimistically (J48's ``-U`` off).  Collapsing happens either way.
    nominal_features : array-like of bool or int, default=None
        Which features are nominal: a mask of length n_features or column indices.
        Their values must be integer category codes (NaN for unknown).  None: all
        features are continuous.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        The class labels.
    n_features_in_ : int
        Number of features seen in ``fit``.
    feature_names_in_ : ndarray of str
        Column names, when X had them.
    nominal_features_ : ndarray of bool, shape (n_features,)
        The nominal-feature mask used.
    categories_ : list of (ndarray or None)
        Per feature: the sorted category codes of a nominal feature, None otherwise.
    tree_ : Node
        The root of the fitted tree (see :class:`rlfd_teach.c45.node.Node`).
    flat_tree_ : FlatTree
        The same tree as arrays, for :func:`flat_tree_predict_one` in numba kernels
        (inputs must be free of missing values there).
    n_leaves_ : int
        J48's "Number of Leaves".
    tree_size_ : int
        J48's "Size of the tree": number of nodes, leaves included.

    Notes
    -----
    Where J48 compares counts of cases (the known cases of a continuous attribute
    against 2·min_split; the training-set size in the 0.3·|T| rule) we compare their
    weights, as Quinlan's C4.5 does; the two agree for unit weights without missing
    values, and this makes an integer ``sample_weight`` equivalent to repeating
    cases.  Cases of zero weight are dropped before learning.  An empty leaf (a
    nominal value absent at its parent) predicts, and is printed with, its parent's
    majority class; a nominal value never seen in training is classified by the
    majority class of the node that tests it.

    References
    ----------
    .. [1] J. R. Quinlan, *C4.5: Programs for Machine Learning*, Morgan Kaufmann, 1993.
    .. [2] J. R. Quinlan, "Improved use of continuous attributes in C4.5", *JAIR* 4, 77–90, 1996.
    .. [3] I. H. Witten, E. Frank, M. A. Hall, *Data Mining*, 3rd ed., Morgan Kaufmann, 2011 (J48).

    Examples
    --------
    >>> from sklearn.datasets import load_iris
    >>> X, y = load_iris(return_X_y=True)
    >>> tree = C45Classifier().fit(X, y)
    >>> tree.n_leaves_, tree.tree_size_
    (5, 9)
    >>> names = ["sepallength", "sepalwidth", "petallength", "petalwidth"]
    >>> species = ["Iris-setosa", "Iris-versicolor", "Iris-virginica"]
    >>> print(tree.export_text(names, species))  # doctest: +NORMALIZE_WHITESPACE
    J48 pruned tree
    ------------------
    <BLANKLINE>
    petalwidth <= 0.6: Iris-setosa (50.0)
    petalwidth > 0.6
    |   petalwidth <= 1.7
    |   |   petallength <= 4.9: Iris-versicolor (48.0/1.0)
    |   |   petallength > 4.9
    |   |   |   petalwidth <= 1.5: Iris-virginica (3.0)
    |   |   |   petalwidth > 1.5: Iris-versicolor (3.0/1.0)
    |   petalwidth > 1.7: Iris-virginica (46.0/1.0)
    <BLANKLINE>
    Number of Leaves  : 	5
    <BLANKLINE>
    Size of the tree : 	9
    <BLANKLINE>
    """

    def __init__(
        self, confidence_factor=0.25, min_instances=2, subtree_raising=True, prune=True, nominal_features=None
    ):
        self.confidence_factor = confidence_factor
        self.min_instances = min_instances
        self.subtree_raising = subtree_raising
        self.prune = prune
        self.nominal_features = nominal_features

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.allow_nan = True
        return tags

    def fit(self, X, y, sample_weight=None):
        """Grow, collapse and (unless ``prune=False``) prune the tree on (X, y).

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)
            Training inputs; NaN marks an unknown value.
        y : array-like of shape (n_samples,)
            Class labels.
        sample_weight : array-like of shape (n_samples,), default=None
            Non-negative case weights (1 each by default).

        Returns
        -------
        self
        """
        confidence_factor, min_instances = self._checked_parameters()
        X, y = validate_data(self, X, y, dtype=np.float64, ensure_all_finite="allow-nan")
        check_classification_targets(y)
        self.classes_, y_index = np.unique(y, return_inverse=True)
        weights = self._sample_weight(sample_weight, len(y))
        self.nominal_features_ = self._nominal_mask(X)
        kept = np.flatnonzero(weights > 0)
        X, y_index, weights = X[kept], y_index[kept], weights[kept]
        space = make_search_space(X, weights, self.nominal_features_, len(self.classes_), min_instances)
        self.categories_ = list(space.categories)

        root = grow_tree(X, y_index, np.arange(len(y_index)), weights, space)
        collapse(root)
        if self.prune:
            prune(root, X, y_index, confidence_factor, self.subtree_raising)
        forget_training_cases(root)
        self.tree_ = root
        self.flat_tree_ = flatten_tree(root)
        self.n_leaves_ = root.n_leaves
        self.tree_size_ = root.size
        return self

    def predict_proba(self, X):
        """Class probabilities: the training class shares of the leaf each case reaches.

        A case with an unknown value follows every branch of that test, weighted by
        the share of training weight that took it, and gets the weighted mean of the
        leaves' probabilities (C4.5, section 2.4).

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)

        Returns
        -------
        ndarray of shape (n_samples, n_classes)
            Columns in the order of ``classes_``.
        """
        check_is_fitted(self)
        X = validate_data(self, X, reset=False, dtype=np.float64, ensure_all_finite="allow-nan")
        return class_probabilities(self.tree_, X, len(self.classes_))

    def predict(self, X):
        """The most probable class of each case (the first of near-equal ones, as J48).

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)

        Returns
        -------
        ndarray of shape (n_samples,)
        """
        probabilities = self.predict_proba(X)
        return self.classes_[first_maximum(probabilities)]

    def export_text(self, feature_names=None, class_names=None, category_names=None) -> str:
        """The tree as Weka's J48 prints it.

        Parameters
        ----------
        feature_names : sequence of str, optional
            Defaults to ``feature_names_in_`` or ``feature_0``, ``feature_1``, ...
        class_names : sequence of str, optional
            Defaults to the labels in ``classes_``.
        category_names : dict, optional
            ``{feature index: names}``, one name per code in ``categories_[feature]``
            (e.g. ``{0: ["sunny", "overcast", "rain"]}``); other nominal features print their codes.

        Returns
        -------
        str
        """
        check_is_fitted(self)
        if feature_names is None:
            feature_names = getattr(self, "feature_names_in_", [f"feature_{i}" for i in range(self.n_features_in_)])
        if class_names is None:
            class_names = [str(label) for label in self.classes_]
        self._check_names("feature_names", feature_names, self.n_features_in_)
        self._check_names("class_names", class_names, len(self.classes_))
        for feature, names in (category_names or {}).items():
            if self.categories_[feature] is None:
                raise ValueError(f"category_names has names for feature {feature}, which is not nominal")
            self._check_names(f"category_names[{feature}]", names, len(self.categories_[feature]))
        return export_text(self.tree_, list(feature_names), list(class_names), category_names, pruned=self.prune)

    def _checked_parameters(self):
        confidence_factor = check_interval(
            "confidence_factor", self.confidence_factor, 0.0, 0.5, low_open=True,
            hint="C4.5's default is 0.25; smaller values prune more",
        )
        min_instances = check_int("min_instances", self.min_instances, 1, hint="J48's default is 2")
        check_choice("subtree_raising", self.subtree_raising, (True, False))
        check_choice("prune", self.prune, (True, False))
        return confidence_factor, min_instances

    @staticmethod
    def _check_names(name, names, expected):
        if len(names) != expected:
            raise ValueError(f"{name} must have {expected} entries (got {len(names)})")

    @staticmethod
    def _sample_weight(sample_weight, n_samples):
        if sample_weight is None:
            return np.ones(n_samples)
        weights = check_array("sample_weight", sample_weight, shape=(n_samples,))
        if np.any(weights < 0):
            raise ValueError(
                f"sample_weight must be >= 0 (got {weights.min():g}); weights count cases, so they cannot be negative"
            )
        if not np.any(weights > 0):
            raise ValueError(
                "sample_weight must contain at least one non-zero weight (got all zeros); "
                "there is nothing to learn from"
            )
        return weights.copy()

    def _nominal_mask(self, X):
        """``nominal_features`` as a boolean mask, after checking that those columns hold integer codes."""
        n_features = X.shape[1]
        given = np.asarray([] if self.nominal_features is None else self.nominal_features)
        if given.size == 0:
            return np.zeros(n_features, dtype=bool)
        if given.dtype == bool:
            if given.shape != (n_features,):
                raise ValueError(
                    f"nominal_features as a mask must have one entry per feature, shape ({n_features},) "
                    f"(got {given.shape})"
                )
            mask = given.copy()
        elif given.ndim == 1 and np.issubdtype(given.dtype, np.integer):
            if np.any((given < 0) | (given >= n_features)):
                raise ValueError(f"nominal_features indices must be in [0, {n_features - 1}] (got {given.tolist()})")
            mask = np.zeros(n_features, dtype=bool)
            mask[given] = True
        else:
            raise TypeError(
                f"nominal_features must be a boolean mask or a list of column indices (got {self.nominal_features!r})"
            )
        for feature in np.flatnonzero(mask):
            values = X[:, feature]
            fractional = values[~np.isnan(values) & (values != np.trunc(values))]
            if len(fractional):
                raise ValueError(
                    f"nominal feature {feature} must hold integer category codes (got {fractional[0]:g}); "
                    "encode the categories as 0, 1, 2, ... e.g. with sklearn.preprocessing.OrdinalEncoder"
                )
        return mask
