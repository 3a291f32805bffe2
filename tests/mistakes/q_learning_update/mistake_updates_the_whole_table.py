"""(1 − α) Q + α target applied to the whole table instead of the entry Q(s, a).

Hint: entries other than Q(s, a) changed
"""
import numpy as np


def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    target = reward if next_is_terminal else reward + gamma * np.max(q[next_state])
    return (1 - alpha) * np.asarray(q, dtype=float) + alpha * target
