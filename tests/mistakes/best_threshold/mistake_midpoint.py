"""Returns the midpoint between the two values around the best cut (scikit-learn's threshold).

Hint: this is the midpoint of the cut
"""
import numpy as np


def entropy(y):
    _, counts = np.unique(y, return_counts=True)
    p = counts / counts.sum()
    return -np.sum(p * np.log2(p))


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x, y = values[order], labels[order]
    n = len(x)
    best, t = -1.0, None
    for i in range(2, n - 1):
        if x[i] == x[i - 1]:
            continue
        g = entropy(y) - (i * entropy(y[:i]) + (n - i) * entropy(y[i:])) / n
        if g > best:
            best, t = g, (x[i - 1] + x[i]) / 2
    return t
