"""One column per class the tree knows (`tree.classes_`), so an action never demonstrated has no column.

Hint: the table has n_actions columns even when the demonstration never shows the last action
"""
import numpy as np

from rlfd_teach.c45 import C45Classifier


def hat_prior(demo_states, demo_actions, states, B, C, n_actions):
    tree = C45Classifier().fit(demo_states, demo_actions)
    suggested = tree.predict(states)
    return np.where(tree.classes_[None, :] == suggested[:, None], float(B), float(C))
