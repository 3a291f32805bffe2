"""The Gini impurity 1 − Σ p², scikit-learn's default criterion.

Hint: this is the Gini impurity
"""
from collections import Counter


def entropy(labels):
    n = len(labels)
    return 1.0 - sum((count / n) ** 2 for count in Counter(labels.tolist()).values())
