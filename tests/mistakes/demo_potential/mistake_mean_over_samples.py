"""The mean similarity of the same-action samples.

Hint: not their mean
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    same = demo_states[demo_actions == a]
    if len(same) == 0:
        return 0.0
    return float(np.mean(np.exp(-np.sum((same - s) ** 2, axis=1) / (2 * sigma))))
