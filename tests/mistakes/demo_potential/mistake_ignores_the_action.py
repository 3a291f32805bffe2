"""The max over every demonstrated sample, whatever its action.

Hint: only samples demonstrated with the same action a count
"""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    distances = np.sum((demo_states - s) ** 2, axis=1)
    return float(np.max(np.exp(-distances / (2 * sigma))))
