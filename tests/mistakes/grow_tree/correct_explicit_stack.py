"""Pre-order without recursion: an explicit stack, the > side pushed first so that the ≤ side comes out first."""
from collections import Counter

from rlfd_teach import choose_split


def grow_tree(X, y, rows):
    nodes, stack = [], [rows]
    while stack:
        here = stack.pop()
        split = choose_split(X, y, here)
        if split is None:
            counts = Counter(int(label) for label in y[here])
            nodes.append((-1, 0.0, min(counts, key=lambda label: (-counts[label], label))))
            continue
        feature, threshold = split
        nodes.append((feature, threshold, -1))
        stack.append(here[X[here, feature] > threshold])
        stack.append(here[X[here, feature] <= threshold])
    return nodes
