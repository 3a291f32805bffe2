"""The Gaussian divides by 2σ².

Hint: Σ = σI makes σ the variance
"""
# `mario_state_vector` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    out = np.zeros((len(query_features), 12))
    for i, f in enumerate(query_features):
        s = mario_state_vector(f)
        for d, a in zip(demo, demo_actions):
            out[i, a] = max(out[i, a], np.exp(-np.sum((s - d) ** 2) / (2 * sigma**2)))
    return out
