"""A zero table with B at the suggested action: the other actions get 0 whatever C is.

Hint: the actions the tree does not suggest get C
"""
import numpy as np

from rlfd_teach.c45 import C45Classifier


def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    tree = C45Classifier()
    tree.fit(demo_states, demo_actions)
    prior = np.zeros((len(states), n_actions))
    for row, action in enumerate(tree.predict(states)):
        prior[row, action] = B
    return prior
