"""exp(−‖s̄ − s̄ᵈ‖²/σ): the ½ forgotten.

Hint: divide ‖s̄ − s̄ᵈ‖² by 2σ, not by σ
"""
# `mario_state_vector` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    queries = np.array([mario_state_vector(f) for f in query_features])
    similarity = np.exp(-((queries[:, None] - demo[None]) ** 2).sum(-1) / sigma)
    q0 = np.zeros((len(queries), 12))
    for a in range(12):
        if np.any(demo_actions == a):
            q0[:, a] = similarity[:, demo_actions == a].max(axis=1)
    return q0
