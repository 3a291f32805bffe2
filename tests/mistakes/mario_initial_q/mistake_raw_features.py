"""Φᴰ on the raw features: dx and dy in cells dominate every distance.

Hint: these are similarities of the *raw* features
"""
import numpy as np


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.asarray(demo_features, dtype=float)
    queries = np.asarray(query_features, dtype=float)
    q0 = np.zeros((len(queries), 12))
    for a in range(12):
        samples = demo[demo_actions == a]
        if len(samples):
            squared = ((queries[:, None, :] - samples[None, :, :]) ** 2).sum(axis=2)
            q0[:, a] = np.exp(-squared / (2 * sigma)).max(axis=1)
    return q0
