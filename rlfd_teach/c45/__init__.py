"""C4.5 decision trees (Quinlan 1993, release 8) as Weka's J48 builds them.

The paper's LfD baseline (Brys et al. 2015, section 5) is a C4.5 tree trained on
the demonstrated state-action pairs and executed as the policy; RLfD (HAT) uses
the same tree to bias Q-learning.  :class:`C45Classifier` is a scikit-learn
estimator; its ``flat_tree_`` (a :class:`FlatTree`) is what numba kernels
evaluate with :func:`flat_tree_predict_one`.

Modules, in the order of Quinlan's book: ``criteria`` (info, gain, split info,
gain ratio, MDL correction, U_CF), ``splits`` (choosing a test), ``node`` and
``grow`` (divide and conquer, fractional cases), ``prune`` (collapsing,
pessimistic pruning, subtree raising), ``predict``, ``export`` (J48's printout),
``flat`` (the numba view).
"""

from ..lazy import lazy_getattr
from .flat import FlatTree, empty_flat_tree, flat_tree_predict, flat_tree_predict_one

#: Names loaded on first use, by the module they live in: the estimator needs scikit-learn (about 2 s to
#: import), while the numba view of a tree, which every learner's kernel imports through the priors, does not.
#: Lecture 06 builds the tree from the criteria, the split search and Quinlan's golf data.
LAZY = {
    "C45Classifier": "classifier",
    **dict.fromkeys(("info", "gain", "split_info", "gain_ratio", "mdl_penalty", "added_errors"), "criteria"),
    **dict.fromkeys(("admissible_cuts", "minimum_split_weight"), "splits"),
    "grow_tree": "grow",
    **dict.fromkeys(("GOLF_ATTRIBUTES", "GOLF_CLASSES", "GOLF_VALUES", "golf_data"), "golf"),
}

__all__ = ["FlatTree", "empty_flat_tree", "flat_tree_predict", "flat_tree_predict_one", *LAZY]


__getattr__ = lazy_getattr(globals(), {name: f"{__name__}.{module}" for name, module in LAZY.items()})
