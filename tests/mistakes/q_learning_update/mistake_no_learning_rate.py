"""Q(s, a) is set to the target: α is never used.

Hint: Q(s, a) moved all the way to the target
"""
import numpy as np


def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    new_q = np.copy(q)
    if next_is_terminal:
        new_q[state][action] = reward
    else:
        new_q[state][action] = reward + gamma * max(q[next_state])
    return new_q
