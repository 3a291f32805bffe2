"""Asks the nearest demonstrated sample (1-nearest neighbour) instead of the C4.5 tree.

Hint: HAT asks the C4.5 tree fitted to the whole demonstration
"""
import numpy as np


def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    distances = ((states[:, None, :] - demo_states[None, :, :]) ** 2).sum(axis=2)
    suggestion = demo_actions[distances.argmin(axis=1)]
    return np.where(np.arange(n_actions)[None, :] == suggestion[:, None], B, C)
