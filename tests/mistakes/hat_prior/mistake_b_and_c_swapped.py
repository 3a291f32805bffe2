"""C for the suggested action and B for the others.

Hint: B is the value of the action the tree suggests and C the value of the others
"""
import numpy as np

from rlfd_teach.c45 import C45Classifier


def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    suggestion = C45Classifier().fit(demo_states, demo_actions).predict(states)
    prior = np.full((len(states), n_actions), float(B))
    prior[np.arange(len(states)), suggestion] = C
    return prior
