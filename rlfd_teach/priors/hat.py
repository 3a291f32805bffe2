"""The HAT prior: a value bonus for the action the LfD policy suggests (paper, sections 4 and 5.1).

HAT (Taylor et al. 2011b) "derives a policy from the demonstrated samples using a
simple classifier [...]. Transfer is achieved by either initializing Q-values, or
probabilistically reusing the classifier's policy.  We compare our technique with
value-based HAT" (section 4).  The classifier is a C4.5 tree, π_tree, and the prior is

    b(s, a) = B  if a = π_tree(s),   C  otherwise.

Reading of B and C
------------------
Section 5.1: "With HAT, parameters are B = 1, meaning that the Q-values of the actions
suggested by the LfD policy are initialized to 1 (and the others to 0), and C = 0, i.e.
the LfD policy is not exclusively executed during the initial phases of learning."

- **B** is unambiguous: the initial Q-value of the suggested action.
- **C** in the paper (and in HAT) is not a Q-value: it sets how long the LfD policy is
  executed *exclusively* at the start of learning, and C = 0 switches that phase off.
  With it off, value-based HAT is the bonus alone, and the paper fixes the other
  actions' initial value by "(and the others to 0)".
- We implement the value bonus and name the value of the other actions ``C``, so that
  the library's table of methods reads b = B·[a = π_tree(s)] + C·[a ≠ π_tree(s)].  At the
  paper's setting, B = 1 and C = 0, both readings give the same Q₀ and the same run (no
  exclusive phase, suggested action 1, others 0).  An exclusive-execution phase (C > 0
  in HAT's sense) is not implemented; a ``C`` other than 0 here changes the others' value.
"""

from __future__ import annotations

import numpy as np

from ..demos.demonstration import check_actions
from ..validation import check_int, check_real
from .base import Prior
from .spec import KIND_TREE, PriorSpec, make_spec


class HATPrior(Prior):
    """b(s, a) = B if a is the action the fitted classifier suggests in s, else C.

    Parameters
    ----------
    classifier : fitted classifier
        A fitted :class:`rlfd_teach.c45.C45Classifier` (or any classifier with
        ``predict``, ``classes_``, ``n_features_in_`` and a ``flat_tree_`` of type
        :class:`rlfd_teach.c45.FlatTree`), trained on normalised states -> actions.
    B : float, default 1.0
        Initial value of the suggested action (the paper: 1).
    C : float, default 0.0
        Initial value of the other actions (the paper: 0); see the module docstring
        for how this reading relates to HAT's C.
    n_actions : int, optional
        Size of the action set.  Defaults to the largest class + 1, which is too small
        when the demonstration never shows the last action: pass it.

    References
    ----------
    Taylor, Suay and Chernova, "Integrating reinforcement learning with human
    demonstrations of varying ability", AAMAS 2011.  Brys et al., IJCAI 2015, section 5.1.

    Examples
    --------
    >>> from rlfd_teach.c45 import C45Classifier
    >>> states = np.array([[0.1], [0.2], [0.8], [0.9]])
    >>> tree = C45Classifier(min_instances=1).fit(states, [0, 0, 1, 1])
    >>> hat = HATPrior(tree, B=1.0, C=0.0, n_actions=2)
    >>> hat.values([[0.15], [0.85]]).tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    """

    def __init__(self, classifier, B: float = 1.0, C: float = 0.0, *, n_actions: int | None = None):
        missing = [name for name in ("predict", "classes_", "n_features_in_", "flat_tree_")
                   if not hasattr(classifier, name)]
        if missing:
            raise TypeError(
                f"classifier must be a fitted C45Classifier (got {type(classifier).__name__} without {missing}); "
                "fit it on the normalised demonstrated states and actions first"
            )
        self.classifier = classifier
        self.B = check_real("B", B, hint="B is the initial Q-value of the suggested action (the paper: 1)")
        self.C = check_real("C", C, hint="C is the initial Q-value of the other actions (the paper: 0)")
        classes = np.asarray(classifier.classes_)
        if n_actions is None:
            n_actions = int(classes.max()) + 1 if np.issubdtype(classes.dtype, np.integer) else 0
        self.n_actions = check_int("n_actions", n_actions, 1)
        self.class_to_action = check_actions(classes, self.n_actions, name="classifier.classes_")
        self.n_dims = check_int("classifier.n_features_in_", classifier.n_features_in_, 1)
        self._spec = make_spec(
            KIND_TREE, self.n_actions, self.n_dims,
            tree=classifier.flat_tree_, class_to_action=self.class_to_action, B=self.B, C=self.C,
        )

    def values(self, states) -> np.ndarray:
        """B·[a = π_tree(s)] + C·[a ≠ π_tree(s)] for a batch of normalised states: shape (n, n_actions)."""
        states = self.check_states(states)
        if len(states) == 0:  # scikit-learn's predict refuses an empty batch
            return np.zeros((0, self.n_actions))
        suggested = np.asarray(self.classifier.predict(states))  # π_tree(s), an action per state
        return np.where(np.arange(self.n_actions) == suggested[:, np.newaxis], self.B, self.C)

    def spec(self) -> PriorSpec:
        """Kind 2: the flat C4.5 tree, the class -> action map, B and C."""
        return self._spec

    def __repr__(self) -> str:
        return f"HATPrior({type(self.classifier).__name__}, B={self.B}, C={self.C}, n_actions={self.n_actions})"
