"""The Gaussian divides by 2σ².

Hint: Σ = σI makes σ the variance
"""
import numpy as np


def mario_state_vector(features):
    v = np.array(features, dtype=float)
    v[4:] = (v[4:] + 10) / 21
    return v


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    out = np.zeros((len(query_features), 12))
    for i, f in enumerate(query_features):
        s = mario_state_vector(f)
        for d, a in zip(demo, demo_actions):
            out[i, a] = max(out[i, a], np.exp(-np.sum((s - d) ** 2) / (2 * sigma**2)))
    return out
