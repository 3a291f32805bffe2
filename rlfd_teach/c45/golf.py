"""Quinlan's golf data (C4.5: Programs for Machine Learning, 1993, Figure 1-2): the book's worked example.

Fourteen days, four attributes (two nominal, two continuous), play or not; lecture 06 and the C4.5 checks
compute info, gain and gain ratio on it and compare with the book's numbers.
"""

from __future__ import annotations

import numpy as np

GOLF_ATTRIBUTES = ("outlook", "temperature", "humidity", "windy")
GOLF_VALUES = {"outlook": ("sunny", "overcast", "rain"), "windy": ("false", "true")}
GOLF_CLASSES = ("Don't Play", "Play")
_GOLF = np.array([
    # outlook, temperature, humidity, windy, class   (Quinlan 1993, Figure 1-2)
    [0, 75, 70, 1, 1], [0, 80, 90, 1, 0], [0, 85, 85, 0, 0], [0, 72, 95, 0, 0], [0, 69, 70, 0, 1],
    [1, 72, 90, 1, 1], [1, 83, 78, 0, 1], [1, 64, 65, 1, 1], [1, 81, 75, 0, 1],
    [2, 71, 80, 1, 0], [2, 65, 70, 1, 0], [2, 75, 80, 0, 1], [2, 68, 80, 0, 1], [2, 70, 96, 0, 1],
])


def golf_data() -> tuple[np.ndarray, np.ndarray]:
    """Quinlan's golf data (C4.5, Figure 1-2): 14 days, 4 attributes, play or not.

    Returns
    -------
    X : ndarray of float64, shape (14, 4)
        Columns :data:`GOLF_ATTRIBUTES`; outlook and windy are codes into :data:`GOLF_VALUES`.
    y : ndarray of int64, shape (14,)
        Index into :data:`GOLF_CLASSES` (1 = Play).

    Examples
    --------
    >>> X, y = golf_data()
    >>> X.shape, int(y.sum())
    ((14, 4), 9)
    """
    return _GOLF[:, :4].astype(np.float64), _GOLF[:, 4].astype(np.int64)
