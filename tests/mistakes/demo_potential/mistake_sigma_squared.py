"""The brute force is right but the Gaussian divides by 2σ².

Hint: Σ = σI makes σ the variance
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    best = 0.0
    for i in np.flatnonzero(demo_actions == a):
        best = max(best, np.exp(-np.sum((s - demo_states[i]) ** 2) / (2 * sigma * sigma)))
    return best
