"""Decides whether a′ is greedy on the table *after* this step's update.

Hint: decide whether a′ is greedy on Q *before* this step's update
"""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = np.array(q, dtype=float)
    e = np.zeros_like(q)
    n = len(actions)
    for t in range(n):
        s, a, s_next = states[t], actions[t], states[t + 1]
        delta = rewards[t] - q[s, a] + (gamma * q[s_next].max() if t < n - 1 else 0.0)
        e[s, a] = 1.0
        q += alpha * delta * e
        if t < n - 1 and q[s_next, actions[t + 1]] == q[s_next].max():
            e *= gamma * lam
        else:
            e[:] = 0.0
    return q
