"""mean ± 1.96 · s/√n: the normal quantile typed in, whatever the number of trials and the level.

Hint: not the normal's z = 1.96
"""
import numpy as np


def t_confidence_interval(samples, confidence):
    mean = np.mean(samples)
    half = 1.96 * np.std(samples, ddof=1) / np.sqrt(len(samples))
    return mean, mean - half, mean + half
