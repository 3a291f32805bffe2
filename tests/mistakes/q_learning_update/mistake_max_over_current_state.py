"""The bootstrap reads the row of the current state s instead of the next state s′.

Hint: the target bootstraps from the *next* state
"""
import numpy as np


def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    q = np.array(q, dtype=float)
    future = 0.0 if next_is_terminal else gamma * q[state].max()
    q[state, action] += alpha * (reward + future - q[state, action])
    return q
