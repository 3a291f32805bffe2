"""Natural logarithms throughout: the base cancels in the ratio, so nats give the same gain ratio as bits."""
import math
from collections import Counter


def gain_ratio(values, labels):
    n = len(labels)

    def info(items):
        return -sum(c / len(items) * math.log(c / len(items)) for c in Counter(items).values())

    groups = {}
    for value, label in zip(values.tolist(), labels.tolist()):
        groups.setdefault(value, []).append(label)
    gain = info(labels.tolist()) - sum(len(g) / n * info(g) for g in groups.values())
    split = info(values.tolist())
    return gain / split if split > 0 else 0.0
