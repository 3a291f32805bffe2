"""``prior_values``: the one function a learner's kernel calls to read the prior b(s, ·).

It runs at every environment step, so it is compiled without numba's reference-counting
runtime (``_nrt=False``).  The function only reads arrays its caller keeps alive, so no
reference counts are needed, and numba refuses to compile any allocation in it: being
allocation-free is checked by the compiler.  With the runtime on, numba would increment and
decrement the count of each of the spec's ~15 arrays on every call (about 0.2 µs).

For the same reason ``prior_values`` checks nothing: its callers are the learners' kernels,
which pass states of the prior's dimension and an ``out`` of length n_actions.  It is not part
of the public API (``rlfd_teach.priors.__all__``); from Python, ``prior(s, a)``,
``prior.values(states)`` and ``prior.table(states)`` check their arguments once and call it.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import njit

from ..c45 import flat_tree_predict_one
from .kdtree import nearest_point
from .spec import KIND_DEMO_POTENTIAL, KIND_TREE, PriorSpec


@njit(cache=True, _nrt=False, inline="always")
def prior_values(spec: PriorSpec, state: np.ndarray, out: np.ndarray, nearest=None) -> None:
    """Fill ``out[a] = b(state, a)`` for every action a (allocation-free).

    - kind 1, Φᴰ (section 3): ``Φᴰ(s, a) = max_{(sᵈ, a)} exp(−‖s − sᵈ‖² / 2σ)``, computed
      as ``exp(−min_{(sᵈ, a)} ‖s − sᵈ‖² / 2σ)`` with one k-d tree search per action
      (section 6); 0 for an action never demonstrated.
    - kind 2, HAT's value bonus: ``B`` for the action the C4.5 tree suggests, ``C`` for the others.
    - kind 0: 0.

    Parameters
    ----------
    spec : PriorSpec
        From ``prior.spec()`` or :func:`~rlfd_teach.priors.no_prior_spec`.
    state : ndarray of shape (n_dims,)
        The state, normalised to [0, 1] as for the prior's demonstration.
    out : ndarray of shape (n_actions,)
        Receives the values.
    nearest : ndarray of int64, shape (n_actions,), optional
        Kind 1, for a learner that walks a trajectory: ``nearest[a]`` is the row of the
        demonstrated sample found nearest to the previous state for action a (−1: none yet).
        Each search starts from it and stores its own answer there.  It makes the searches
        cheaper, never their results (:func:`~rlfd_teach.priors.kdtree.nearest_point`).
    """
    if spec.kind == KIND_DEMO_POTENTIAL:
        for action in range(spec.n_actions):
            start = -1 if nearest is None else nearest[action]
            squared, row = nearest_point(spec.forest, action, state, start)
            if nearest is not None:
                nearest[action] = row
            out[action] = math.exp(-squared * spec.inv_two_sigma)
    elif spec.kind == KIND_TREE:
        suggested = spec.class_to_action[flat_tree_predict_one(spec.tree, state)]
        for action in range(spec.n_actions):
            out[action] = spec.B if action == suggested else spec.C
    else:
        for action in range(spec.n_actions):
            out[action] = 0.0


@njit(cache=True)
def prior_table_into(spec: PriorSpec, states: np.ndarray, out: np.ndarray) -> None:
    """``out[i, a] = b(states[i], a)``: :func:`prior_values` row by row."""
    for i in range(states.shape[0]):
        prior_values(spec, states[i], out[i])


def prior_values_for_python(spec: PriorSpec):
    """:func:`prior_values` compiled for ``spec``'s types, to call from Python once per state.

    Calling a numba function from Python first works out the numba type of every argument, and
    for a ``PriorSpec`` (a NamedTuple of some 20 arrays) that costs more than the search itself.
    The compiled entry point for those types skips it; it still checks and unboxes each argument.
    Pass it a float64 state of shape (n_dims,), a float64 ``out`` of shape (n_actions,), both
    writable and C-contiguous, and ``None``, as :meth:`Prior.__call__ <rlfd_teach.priors.Prior.__call__>` does.
    With ``NUMBA_DISABLE_JIT=1`` it is :func:`prior_values` itself.
    """
    if not isinstance(prior_values, numba.core.dispatcher.Dispatcher):
        return prior_values
    example_state, example_out = np.zeros(spec.n_dims), np.zeros(spec.n_actions)
    types = tuple(numba.typeof(value) for value in (spec, example_state, example_out))
    return prior_values.compile(types + (numba.types.none,))  # ``nearest=None``: one state at a time
