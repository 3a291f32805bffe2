"""Comparing a student's answer with the reference answer, and showing both.

A comparison answers one question: is ``received`` the ``expected`` number (or
array) up to a tolerance?  When it is not, :meth:`Tolerance.problem` says *what*
differs (nothing returned, a wrong type, a wrong shape, or a wrong value), and
:func:`format_pair` prints the two values with just enough digits to tell them
apart (0.3679 vs 0.3697, never 0.37 vs 0.37).
"""

from __future__ import annotations

from dataclasses import dataclass
from numbers import Integral, Real

import numpy as np

#: ``problem`` returns this when only the value is wrong (type and shape are fine).
WRONG_VALUE = "wrong value"


def _numbers(value) -> np.ndarray | None:
    """``value`` as an int or float array, or ``None`` if it is not a number or array of numbers."""
    if value is None or isinstance(value, (bool, np.bool_, str, bytes)):
        return None
    if isinstance(value, Real):
        return np.asarray(int(value) if isinstance(value, Integral) else float(value))
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        return None
    return array if array.dtype.kind in "iuf" else None


def as_numeric_array(value) -> np.ndarray | None:
    """``value`` as a float array, or ``None`` if it is not a number or array of numbers."""
    array = _numbers(value)
    return None if array is None else array.astype(np.float64)


def describe_kind(value) -> str:
    """A few words for what a value is: 'None', 'a str', 'an array of shape (3,)'."""
    if value is None:
        return "None"
    array = as_numeric_array(value)
    if array is None:
        name = type(value).__name__
        return f"{'an' if name[:1].lower() in 'aeiou' else 'a'} {name}"
    return "a single number" if array.ndim == 0 else f"an array of shape {array.shape}"


@dataclass(frozen=True)
class Tolerance:
    """Equality of numbers and arrays up to ``|received − expected| ≤ atol + rtol·|expected|``.

    Parameters
    ----------
    rtol, atol : float
        Relative and absolute tolerance, as in :func:`numpy.isclose`.

    Examples
    --------
    >>> Tolerance().problem(0.36787944, 0.36787944117) is None
    True
    >>> Tolerance().problem(0.3679, None)
    'returned None (what a function returns when it reaches no `return` statement)'
    """

    rtol: float = 1e-6
    atol: float = 1e-9

    def matches(self, expected, received) -> bool:
        """True when ``received`` equals ``expected`` within the tolerance."""
        return self.problem(expected, received) is None

    def problem(self, expected, received) -> str | None:
        """``None`` if ``received`` is right, else what is wrong with it (or :data:`WRONG_VALUE`)."""
        if received is None:
            return "returned None (what a function returns when it reaches no `return` statement)"
        want = np.asarray(expected, dtype=np.float64)
        got = as_numeric_array(received)
        if got is None:
            return f"returned {describe_kind(received)}, but the answer is {describe_kind(want)}"
        if got.shape != want.shape:
            return f"returned {describe_kind(got)}, but the answer is {describe_kind(want)}"
        if np.allclose(got, want, rtol=self.rtol, atol=self.atol, equal_nan=True):
            return None
        if np.isnan(got).any() and not np.isnan(want).any():
            return "returned NaN where the answer is a number (NaN comes from 0/0, ∞ − ∞, 0 · log 0, ...)"
        return WRONG_VALUE


def format_value(value, digits: int = 4) -> str:
    """A short text for a value: numbers with ``digits`` significant digits, arrays abbreviated."""
    array = _numbers(value)
    if array is None:
        text = repr(value)
        return text if len(text) <= 80 else text[:77] + "..."
    if array.ndim == 0:
        return str(int(array)) if array.dtype.kind in "iu" else f"{float(array):.{digits}g}"
    rows = [format_value(row, digits) for row in (array if len(array) <= 6 else (*array[:3], *array[-3:]))]
    return "[" + ", ".join(rows if len(array) <= 6 else [*rows[:3], "...", *rows[3:]]) + "]"


def format_pair(expected, received, digits: int = 4) -> tuple[str, str]:
    """``(expected, received)`` as texts with enough digits (from ``digits``) to differ when they do."""
    for precision in range(digits, 17):
        pair = format_value(expected, precision), format_value(received, precision)
        if pair[0] != pair[1]:
            return pair
    return format_value(expected, digits), format_value(received, digits)
