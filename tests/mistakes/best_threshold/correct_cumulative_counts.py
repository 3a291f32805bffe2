"""All cuts at once from cumulative class counts; minimising the weighted entropy is maximising the gain."""
import numpy as np


def best_threshold(values, labels):
    order = np.argsort(values, kind="stable")
    x = np.asarray(values)[order]
    onehot = np.eye(int(np.max(labels)) + 1)[np.asarray(labels)[order]]
    left = np.cumsum(onehot, axis=0)[:-1]
    right = onehot.sum(axis=0) - left
    n = len(x)

    def weighted_info(counts):
        total = counts.sum(axis=1, keepdims=True)
        shares = np.divide(counts, total, out=np.zeros_like(counts), where=counts > 0)
        logs = np.log2(shares, out=np.zeros_like(shares), where=shares > 0)
        return -(shares * logs).sum(axis=1) * total[:, 0] / n

    remainder = weighted_info(left) + weighted_info(right)
    sizes = np.arange(1, n)
    allowed = (x[:-1] < x[1:]) & (sizes >= 2) & (n - sizes >= 2)
    remainder[~allowed] = np.inf
    best = np.flatnonzero(remainder <= remainder.min() + 1e-12)[0]
    return float(x[best])
