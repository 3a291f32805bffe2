"""The update ignores `next_is_terminal`: it always adds γ max_a′ Q(s′, a′), also after the last step.

Hint: s′ is terminal, so the target is r alone
"""
import numpy as np


def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    q = q.copy()
    td_error = reward + gamma * np.max(q[next_state]) - q[state, action]
    q[state, action] = q[state, action] + alpha * td_error
    return q
