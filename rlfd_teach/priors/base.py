"""What every prior b(s, a) offers: Python evaluation, a numba spec, and a table."""

from __future__ import annotations

import hashlib
from abc import ABC, abstractmethod

import numpy as np

from ..validation import check_array, check_int
from .kernel import prior_table_into, prior_values_for_python
from .spec import PriorSpec

NORMALISE_HINT = "states must be normalised to [0, 1] first, e.g. with domain.normalise(states)"


class Prior(ABC):
    """A prior b(s, a) over states normalised to [0, 1] and ``n_actions`` discrete actions.

    Subclasses set ``n_actions`` and ``n_dims`` and implement :meth:`values` (readable
    NumPy) and :meth:`spec` (the same prior for the numba kernel
    :func:`~rlfd_teach.priors.kernel.prior_values`).  Tests hold the two equal.
    """

    n_actions: int
    n_dims: int
    _compiled_prior_values = None  # prior_values for this prior's spec, made on the first call

    @abstractmethod
    def values(self, states) -> np.ndarray:
        """b(s, a) for a batch of states: shape (n, d) in, (n, n_actions) out."""

    @abstractmethod
    def spec(self) -> PriorSpec:
        """The prior as a :class:`PriorSpec`, for learners' kernels."""

    def digest(self) -> str:
        """SHA-256 (hex) of :meth:`spec`: equal for priors a kernel cannot tell apart (a trial's cache key uses it)."""
        return spec_digest(self.spec())

    def __call__(self, state, action) -> float:
        """b(state, action) for one normalised state of shape (n_dims,).

        Evaluated by :func:`~rlfd_teach.priors.kernel.prior_values`, the very function the
        learners' kernels call, after checking the arguments once.
        """
        state = self.check_state(state)
        action = check_int("action", action, 0, self.n_actions - 1)
        if self._compiled_prior_values is None:
            self._compiled_prior_values = prior_values_for_python(self.spec())
        out = np.empty(self.n_actions)
        self._compiled_prior_values(self.spec(), state, out, None)
        return float(out[action])

    def table(self, states) -> np.ndarray:
        """The prior on a finite list of normalised states, as the learners' kernel sees it.

        For tabular domains (MiniMario's abstract states): Q₀ = ``prior.table(states)``.

        Parameters
        ----------
        states : array_like of shape (n_states, n_dims)

        Returns
        -------
        ndarray of shape (n_states, n_actions)
            Row i is :func:`~rlfd_teach.priors.kernel.prior_values` of ``states[i]``.
        """
        states = self.check_states(states)
        out = np.empty((len(states), self.n_actions))
        prior_table_into(self.spec(), states, out)
        return out

    def check_state(self, state) -> np.ndarray:
        """One state as a new float64 array of shape (n_dims,), finite, inside [0, 1].

        A few microseconds for a good state (one look at each variable, which also catches
        NaN and ±inf); a bad one gets :meth:`check_states`'s message.
        """
        try:
            array = np.array(state, dtype=np.float64)
        except (TypeError, ValueError):
            array = None
        if array is None or array.shape != (self.n_dims,) or not all(0.0 <= x <= 1.0 for x in array.tolist()):
            return self.check_states(state, name="state", shape=(self.n_dims,))  # raises, naming the problem
        return array

    def check_states(self, states, name: str = "states", shape: tuple | None = None) -> np.ndarray:
        """``states`` as a C-contiguous float64 array of ``shape`` (default (n, n_dims)), finite, inside [0, 1]."""
        shape = (None, self.n_dims) if shape is None else shape
        hint = (f"pass a batch of shape (n, {self.n_dims})" if len(shape) == 2
                else f"one state has {self.n_dims} variables")
        states = np.require(check_array(name, states, shape=shape, hint=hint), requirements=["C", "W"])
        if states.size and (states.min() < 0.0 or states.max() > 1.0):
            raise ValueError(
                f"{name} must lie in [0, 1] (got values in [{states.min():g}, {states.max():g}]); {NORMALISE_HINT}"
            )
        return states


def spec_digest(spec) -> str:
    """SHA-256 (hex) of a :class:`PriorSpec`: its field names, scalars, and arrays (dtype, shape, bytes)."""
    digest = hashlib.sha256()

    def add(name: str, value) -> None:
        digest.update(name.encode() + b"\0")
        if hasattr(value, "_fields"):  # a NamedTuple: the k-d forest, the flat tree
            for field in value._fields:
                add(f"{name}.{field}", getattr(value, field))
        elif isinstance(value, np.ndarray):
            array = np.ascontiguousarray(value)
            digest.update(f"{array.dtype.str}{array.shape}".encode() + array.tobytes())
        else:
            digest.update(repr(value).encode())

    add("spec", spec)
    return digest.hexdigest()
