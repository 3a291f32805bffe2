"""Argument checks that fail early with a message a student can act on.

Every public function of the library validates its arguments with these helpers,
so that a bad value produces one ``ValueError``/``TypeError`` that names the
argument, the value received, what is allowed and, where we know it, the likely
fix -- never a NumPy broadcasting traceback five frames deep.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from numbers import Integral, Real

import numpy as np


def _with_hint(message: str, hint: str | None) -> str:
    return f"{message}; {hint}" if hint else message


def check_real(name: str, value, hint: str | None = None) -> float:
    """Return ``value`` as a finite float, or raise ``TypeError``/``ValueError``."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise TypeError(_with_hint(f"{name} must be a real number (got {value!r} of type {type(value).__name__})",
                                   hint))
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(_with_hint(f"{name} must be finite (got {value})", hint))
    return value


def check_interval(
    name: str,
    value,
    low: float | None = None,
    high: float | None = None,
    *,
    low_open: bool = False,
    high_open: bool = False,
    hint: str | None = None,
) -> float:
    """Check that ``value`` lies in the interval between ``low`` and ``high``.

    ``low_open``/``high_open`` exclude the end points, so ``(0, 1]`` is
    ``check_interval(name, v, 0, 1, low_open=True)``.
    """
    value = check_real(name, value, hint)
    too_low = low is not None and (value <= low if low_open else value < low)
    too_high = high is not None and (value >= high if high_open else value > high)
    if too_low or too_high:
        left = "-inf" if low is None else f"{low:g}"
        right = "inf" if high is None else f"{high:g}"
        opening = "(" if low_open or low is None else "["
        closing = ")" if high_open or high is None else "]"
        interval = f"{opening}{left}, {right}{closing}"
        raise ValueError(_with_hint(f"{name} must be in {interval} (got {value:g})", hint))
    return value


def check_positive(name: str, value, hint: str | None = None) -> float:
    """A real number > 0."""
    return check_interval(name, value, 0.0, None, low_open=True, hint=hint)


def check_probability(name: str, value, hint: str | None = None) -> float:
    """A real number in [0, 1]."""
    return check_interval(name, value, 0.0, 1.0, hint=hint)


def check_int(name: str, value, low: int | None = None, high: int | None = None, hint: str | None = None) -> int:
    """An integer (not a bool) in ``[low, high]``."""
    if isinstance(value, bool) or not isinstance(value, (Integral, np.integer)):
        raise TypeError(_with_hint(f"{name} must be an integer (got {value!r} of type {type(value).__name__})", hint))
    value = int(value)
    if (low is not None and value < low) or (high is not None and value > high):
        left = "-inf" if low is None else str(low)
        right = "inf" if high is None else str(high)
        raise ValueError(_with_hint(f"{name} must be an integer in [{left}, {right}] (got {value})", hint))
    return value


def check_flag(name: str, value) -> bool:
    """``True`` or ``False`` (a NumPy bool too), else ``TypeError``."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False (got {value!r} of type {type(value).__name__})")
    return bool(value)


def check_choice(name: str, value, allowed: Iterable, hint: str | None = None):
    """One of a fixed set of values (e.g. a domain name)."""
    allowed = tuple(allowed)
    if value not in allowed:
        listed = ", ".join(repr(a) for a in allowed)
        raise ValueError(_with_hint(f"{name} must be one of {listed} (got {value!r})", hint))
    return value


def check_array(
    name: str,
    value,
    *,
    ndim: int | None = None,
    shape: tuple | None = None,
    dtype=np.float64,
    finite: bool = True,
    hint: str | None = None,
) -> np.ndarray:
    """Convert ``value`` to an array of ``dtype`` and check its shape.

    ``shape`` may contain ``None`` for a free axis, e.g. ``(None, 4)`` for a batch
    of Cart Pole states.
    """
    try:
        array = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError) as error:
        raise TypeError(_with_hint(f"{name} must be convertible to a {np.dtype(dtype).name} array ({error})",
                                   hint)) from None
    if ndim is not None and array.ndim != ndim:
        raise ValueError(_with_hint(f"{name} must be {ndim}-dimensional (got shape {array.shape})", hint))
    if shape is not None:
        expected = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        if array.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, array.shape)):
            raise ValueError(_with_hint(f"{name} must have shape {expected} (got {array.shape})", hint))
    if finite and np.issubdtype(array.dtype, np.floating) and not np.all(np.isfinite(array)):
        raise ValueError(_with_hint(f"{name} contains NaN or infinite values", hint))
    return array


def check_learning_parameters(alpha: float, gamma: float, epsilon: float, lam: float) -> None:
    """α > 0, γ ∈ (0, 1], ε ∈ [0, 1], λ ∈ [0, 1], each a ``ValueError`` naming the argument otherwise."""
    check_positive("alpha", alpha, hint="alpha is the step size of Q ← Q + αδ; the paper uses 0.25/16 (Cart Pole) "
                                        "and 0.01 (Mario)")
    check_interval("gamma", gamma, 0.0, 1.0, low_open=True, hint="gamma is the discount factor")
    check_probability("epsilon", epsilon, hint="epsilon is the exploration probability of ε-greedy")
    check_probability("lam", lam, hint="lam is λ, the trace-decay parameter of Q(λ)")


def check_n_jobs(n_jobs) -> int:
    """The number of parallel worker processes: a positive integer, or -1 for all cores."""
    n_jobs = check_int("n_jobs", n_jobs, -1, hint="n_jobs is the number of parallel worker processes, -1 for all cores")
    if n_jobs == 0:
        raise ValueError("n_jobs must be a positive number of processes or -1 for all cores (got 0)")
    return n_jobs


# --------------------------------------------------------------------------------------------
# Declarative constraints (scikit-learn's ``_parameter_constraints`` is the model): a table
# name -> constraint is checked in one call, and each failure names the parameter and the fix.
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Interval:
    """A finite real number between ``low`` and ``high`` (None: unbounded); ``*_open`` excludes the end."""

    low: float | None
    high: float | None
    low_open: bool = False
    high_open: bool = False
    hint: str | None = None

    def check(self, name: str, value) -> float:
        """``value`` as a float, or a ``TypeError``/``ValueError`` naming ``name``."""
        return check_interval(name, value, self.low, self.high, low_open=self.low_open, high_open=self.high_open,
                              hint=self.hint)


class Options:
    """One of the given values, or (for a type such as ``bool`` or ``str``) any value of that type."""

    def __init__(self, *allowed, hint: str | None = None):
        self.allowed, self.hint = allowed, hint

    def check(self, name: str, value):
        """``value`` itself, or a ``TypeError``/``ValueError`` naming ``name``."""
        types = tuple(option for option in self.allowed if isinstance(option, type))
        if types:
            if bool in types and not isinstance(value, (bool, np.bool_)):
                raise TypeError(_with_hint(f"{name} must be True or False (got {value!r})", self.hint))
            if not isinstance(value, types):
                expected = " or ".join(t.__name__ for t in types)
                raise TypeError(_with_hint(f"{name} must be a {expected} (got {value!r} of type "
                                           f"{type(value).__name__})", self.hint))
            return bool(value) if bool in types else value
        return check_choice(name, value, self.allowed, self.hint)


def check_constraints(values: dict, constraints: dict) -> dict:
    """Check every ``values[name]`` against ``constraints[name]`` (an :class:`Interval` or :class:`Options`).

    Returns the checked values (Interval → float, Options(bool) → bool).

    >>> check_constraints({"sigma": 0.2}, {"sigma": Interval(0, None, low_open=True)})
    {'sigma': 0.2}
    """
    return {name: constraints[name].check(name, value) for name, value in values.items()}
