"""Plain value iteration: `terminal` is never used, so terminal states keep their rows' futures.

Hint: a terminal state has no future
"""
import numpy as np


def value_iteration(transition, reward, gamma, terminal):
    q = np.zeros(transition.shape[:2])
    while True:
        v = q.max(axis=1)
        new_q = (transition * (reward + gamma * v[None, None, :])).sum(axis=2)
        if np.abs(new_q - q).max() < 1e-10:
            return new_q
        q = new_q
