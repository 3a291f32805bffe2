"""Argument checks that fail early with a message a student can act on.

Every public function of the library validates its arguments with these helpers,
so that a bad value produces one ``ValueError``/``TypeError`` that names the
argument, the value received, what is allowed and, where we know it, the likely
fix -- never a NumPy broadcasting traceback five frames deep.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from numbers import Integral, Real

import numpy as np


def _with_hint(message: str, hint: str | None) -> str:
    return f"{message}; {hint}" if hint else message


def check_real(name: str, value, hint: str | None = None) -> float:
    """Return ``value`` as a finite float, or raise ``TypeError``/``ValueError``."""
    if isinstance(value, bool) or not isinstance(value, (Real, np.floating, np.integer)):
        raise TypeError(_with_hint(f"{name} must be a real number (got {value!r} of type {type(value).__name__})", hint))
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
        interval = f"{'(' if low_open or low is None else '['}{left}, {right}{')' if high_open or high is None else ']'}"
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
        raise TypeError(_with_hint(f"{name} must be convertible to a {np.dtype(dtype).name} array ({error})", hint)) from None
    if ndim is not None and array.ndim != ndim:
        raise ValueError(_with_hint(f"{name} must be {ndim}-dimensional (got shape {array.shape})", hint))
    if shape is not None:
        expected = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"
        if array.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, array.shape)):
            raise ValueError(_with_hint(f"{name} must have shape {expected} (got {array.shape})", hint))
    if finite and np.issubdtype(array.dtype, np.floating) and not np.all(np.isfinite(array)):
        raise ValueError(_with_hint(f"{name} contains NaN or infinite values", hint))
    return array
