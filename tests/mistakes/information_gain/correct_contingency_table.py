"""From the contingency table |T_ij| (values × classes) in one pass, with log₂ of non-zero cells only."""
import numpy as np


def information_gain(values, labels):
    _, v = np.unique(values, return_inverse=True)
    _, c = np.unique(labels, return_inverse=True)
    table = np.zeros((v.max() + 1, c.max() + 1))
    np.add.at(table, (v, c), 1)

    def info(counts):
        shares = counts[counts > 0] / counts.sum()
        return -np.sum(shares * np.log2(shares))

    n = table.sum()
    return float(info(table.sum(axis=0)) - sum(row.sum() / n * info(row) for row in table))
