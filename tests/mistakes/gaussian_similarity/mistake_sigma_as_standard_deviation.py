"""The textbook Gaussian exp(−d²/(2σ²)): σ read as a standard deviation.

Hint: Σ = σI makes σ the variance, not the standard deviation
"""
import numpy as np


def gaussian_similarity(s, s_d, sigma):
    d2 = np.sum((s - s_d) ** 2)
    return np.exp(-d2 / (2 * sigma**2))
