"""From a :class:`~rlfd_teach.methods.Method` and a demonstration to the method's prior b(s, a)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..demos import Demonstration
from ..methods import Method
from .base import Prior
from .demo_potential import DemoPotential
from .hat import HATPrior


def build_prior(method: Method, demonstration: Demonstration | None,
                domain_normalise: Callable[[np.ndarray], np.ndarray]) -> Prior | None:
    """The prior of ``method``, built from ``demonstration``.

    - ``prior="demo_potential"``: :class:`DemoPotential` Φᴰ over the normalised
      demonstrated states, with the method's ``sigma``;
    - ``prior="hat"``: a :class:`~rlfd_teach.c45.C45Classifier` with default
      parameters fitted on the normalised demonstrated states and actions, wrapped
      in a :class:`HATPrior` with the method's ``B`` and ``C``;
    - ``prior=None`` (plain RL): ``None``; its kernel spec is
      ``no_prior_spec(n_actions, n_dims)``.

    Parameters
    ----------
    method : Method
    demonstration : Demonstration or None
        Raw demonstrated states and actions (``None`` only for a method without a prior).
    domain_normalise : callable
        Maps raw states (n, d) to [0, 1], e.g. ``domain.normalise``.

    Returns
    -------
    Prior or None

    Examples
    --------
    >>> from rlfd_teach.methods import rlfd_shaping
    >>> demo = Demonstration(states=[[0.0], [2.0]], actions=[0, 1], n_actions=2)
    >>> phi = build_prior(rlfd_shaping(sigma=0.2), demo, lambda states: states / 2.0)
    >>> phi([1.0], 1)
    1.0
    """
    if not isinstance(method, Method):
        raise TypeError(f"method must be a rlfd_teach.methods.Method (got {method!r}), e.g. methods.rlfd_shaping(0.2)")
    if method.prior is None:
        return None
    if not isinstance(demonstration, Demonstration):
        raise TypeError(f"method {method.name!r} needs a Demonstration (got {demonstration!r}); "
                        "record one with demos.record")
    params = method.params  # checked against methods.PRIOR_PARAMETERS when the method was made
    states = _normalised(demonstration, domain_normalise)
    if method.prior == "demo_potential":
        return DemoPotential(states, demonstration.actions, params["sigma"], demonstration.n_actions)
    from ..c45 import C45Classifier  # scikit-learn loads only when a tree is needed

    classifier = C45Classifier().fit(states, demonstration.actions)
    return HATPrior(classifier, B=params["B"], C=params["C"], n_actions=demonstration.n_actions)


def _normalised(demonstration: Demonstration, domain_normalise) -> np.ndarray:
    states = np.asarray(domain_normalise(demonstration.states), dtype=np.float64)
    if states.shape != demonstration.states.shape:
        raise ValueError(
            f"domain_normalise turned states of shape {demonstration.states.shape} into {states.shape}; "
            "it must map each state to a normalised state of the same length"
        )
    return states
