"""SciPy's entropy of the class counts, base 2 (SciPy normalises the counts itself)."""
import numpy as np
from scipy.stats import entropy as scipy_entropy


def entropy(labels):
    return float(scipy_entropy(np.unique(labels, return_counts=True)[1], base=2))
