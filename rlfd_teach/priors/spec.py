"""``PriorSpec``: everything a numba kernel needs to evaluate a prior b(s, a).

A learner's kernel cannot hold a Python object, so each prior object hands it a
``PriorSpec`` -- a NamedTuple of numbers and arrays -- through ``prior.spec()``, and
the kernel calls :func:`rlfd_teach.priors.kernel.prior_values`.  Every kind of prior fills
the same fields (the ones it does not use are empty arrays of the right dtype), so
one compiled signature serves them all:

=====  ====================  ============================================  ===================================
kind   prior                 b(s, a)                                       fields used
=====  ====================  ============================================  ===================================
0      none (RL)             0                                             --
1      Φᴰ (RLfD, shaping)    exp(−min_{(sᵈ, a)} ‖s − sᵈ‖² / 2σ)            ``forest``, ``inv_two_sigma``
2      tree (RLfD, HAT)      B if a = π_tree(s) else C                     ``tree``, ``class_to_action``, B, C
=====  ====================  ============================================  ===================================
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..c45 import FlatTree, empty_flat_tree
from ..validation import check_int
from .kdtree import KDForest, empty_forest

KIND_NONE = 0
KIND_DEMO_POTENTIAL = 1
KIND_TREE = 2


class PriorSpec(NamedTuple):
    """A prior b(s, a) as plain numbers and arrays, for :func:`~rlfd_teach.priors.kernel.prior_values`.

    Attributes
    ----------
    kind : int
        0 none, 1 demonstration potential Φᴰ, 2 decision tree (HAT).
    n_actions, n_dims : int
        Number of actions and of (normalised) state variables.
    forest : KDForest
        Kind 1: one k-d tree of demonstrated states per action.
    inv_two_sigma : float
        Kind 1: 1 / (2σ), σ the variance of Σ = σI.
    tree : rlfd_teach.c45.FlatTree
        Kind 2: the fitted C4.5 tree, as ``C45Classifier.flat_tree_``.
    class_to_action : ndarray of int64
        Kind 2: the action of each class index the tree predicts.
    B, C : float
        Kind 2: the value of the action the tree suggests, and of the others.
    """

    kind: int
    n_actions: int
    n_dims: int
    forest: KDForest
    inv_two_sigma: float
    tree: FlatTree
    class_to_action: np.ndarray
    B: float
    C: float


def make_spec(
    kind: int,
    n_actions: int,
    n_dims: int,
    *,
    forest: KDForest | None = None,
    inv_two_sigma: float = 0.0,
    tree: FlatTree | None = None,
    class_to_action: np.ndarray | None = None,
    B: float = 0.0,
    C: float = 0.0,
) -> PriorSpec:
    """Assemble a ``PriorSpec``, casting every field to the one type the kernels are compiled for."""
    return PriorSpec(
        kind=int(kind),
        n_actions=int(n_actions),
        n_dims=int(n_dims),
        forest=empty_forest(n_actions, n_dims) if forest is None else forest,
        inv_two_sigma=float(inv_two_sigma),
        tree=empty_flat_tree() if tree is None else tree,
        class_to_action=(np.zeros(0, np.int64) if class_to_action is None
                         else np.ascontiguousarray(class_to_action, np.int64)),
        B=float(B),
        C=float(C),
    )


def no_prior_spec(n_actions: int, n_dims: int) -> PriorSpec:
    """The spec of "no prior" (plain RL): b(s, a) = 0 for every state and action.

    Examples
    --------
    >>> spec = no_prior_spec(n_actions=2, n_dims=4)
    >>> spec.kind
    0
    """
    n_actions = check_int("n_actions", n_actions, 1)
    n_dims = check_int("n_dims", n_dims, 1)
    return make_spec(KIND_NONE, n_actions, n_dims)
