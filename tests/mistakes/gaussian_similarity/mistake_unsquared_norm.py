"""exp(−‖s − sᵈ‖/(2σ)) with `np.linalg.norm`, which is the distance, not its square.

Hint: the exponent holds the *squared* distance
"""
import numpy as np


def gaussian_similarity(s, s_d, sigma):
    return float(np.exp(-np.linalg.norm(s - s_d) / (2 * sigma)))
