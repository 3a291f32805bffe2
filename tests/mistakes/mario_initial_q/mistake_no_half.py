"""exp(−‖s̄ − s̄ᵈ‖²/σ): the ½ forgotten.

Hint: divide ‖s̄ − s̄ᵈ‖² by 2σ, not by σ
"""
import numpy as np


def mario_state_vector(features):
    v = np.array(features, dtype=float)
    v[4:] = (v[4:] + 10) / 21
    return v


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    queries = np.array([mario_state_vector(f) for f in query_features])
    similarity = np.exp(-((queries[:, None] - demo[None]) ** 2).sum(-1) / sigma)
    q0 = np.zeros((len(queries), 12))
    for a in range(12):
        if np.any(demo_actions == a):
            q0[:, a] = similarity[:, demo_actions == a].max(axis=1)
    return q0
