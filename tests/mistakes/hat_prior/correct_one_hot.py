"""A one-hot table of the tree's suggestions, scaled: C + (B − C)·onehot."""
import numpy as np

from rlfd_teach.c45 import C45Classifier


def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    suggested = C45Classifier().fit(demo_states, demo_actions).predict(states)
    onehot = np.eye(n_actions)[suggested]
    return C + (B - C) * onehot
