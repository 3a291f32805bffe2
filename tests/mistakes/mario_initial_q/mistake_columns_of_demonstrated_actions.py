"""One column per action that occurs in the demonstration (`np.unique(demo_actions)`), not MiniMario's 12.

Hint: return one row per queried state and one column per action
"""
# `mario_state_vector` is the student's own correct function of an earlier task of the exercise, which the
# test defines first, as the notebook does.
# ruff: noqa: F821

import numpy as np


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    demo = np.array([mario_state_vector(f) for f in demo_features])
    queries = np.array([mario_state_vector(f) for f in query_features])
    columns = []
    for a in np.unique(demo_actions):
        samples = demo[demo_actions == a]
        columns.append(np.exp(-((queries[:, None] - samples[None]) ** 2).sum(-1) / (2 * sigma)).max(axis=1))
    return np.stack(columns, axis=1)
