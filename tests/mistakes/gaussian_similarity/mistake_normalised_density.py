"""SciPy's multivariate normal density with covariance σI: normalised, so g(sᵈ, sᵈ) ≠ 1.

Hint: the paper's Gaussian is not normalised
"""
import numpy as np
from scipy.stats import multivariate_normal


def gaussian_similarity(s, s_d, sigma):
    return float(multivariate_normal(mean=s_d, cov=sigma * np.eye(len(s))).pdf(s))
