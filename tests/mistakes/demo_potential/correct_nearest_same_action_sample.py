"""The similarity falls with the distance, so Φᴰ is g of the *nearest* same-action sample: find it, then one exp."""
import numpy as np


def demo_potential(s, a, demo_states, demo_actions, sigma):
    mask = np.asarray(demo_actions) == a
    if not mask.any():
        return 0.0
    nearest = np.min(np.sum((np.asarray(demo_states)[mask] - s) ** 2, axis=1))
    return float(np.exp(-nearest / (2 * sigma)))
