"""Normalised features, but the distance itself in the exponent instead of its square.

Hint: the exponent holds the *squared* distance
"""
# `mario_state_vector` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    q0 = np.zeros((len(query_features), 12))
    for i, f in enumerate(query_features):
        distances = np.linalg.norm(demo - mario_state_vector(f), axis=1)
        for a in set(demo_actions.tolist()):
            q0[i, a] = np.exp(-distances[demo_actions == a] / (2 * sigma)).max()
    return q0
