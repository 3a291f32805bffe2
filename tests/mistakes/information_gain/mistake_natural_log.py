"""The gain with entropies in nats.

Hint: this is the gain in nats
"""
import math
from collections import Counter


def entropy(labels):
    n = len(labels)
    return -sum(c / n * math.log(c / n) for c in Counter(labels).values())


def information_gain(values, labels):
    n = len(labels)
    groups = {}
    for v, y in zip(values, labels):
        groups.setdefault(v, []).append(y)
    return entropy(list(labels)) - sum(len(g) / n * entropy(g) for g in groups.values())
