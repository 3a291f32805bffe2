"""Shapes correctly but decides the cut and the bootstrap action on Q alone, even with look_ahead=True.

Hint: with look_ahead the agent acts on Q + b
"""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    e = np.zeros_like(q)
    n = len(actions)
    for t in range(n):
        s, a, r, s2 = states[t], actions[t], rewards[t], states[t + 1]
        if t == n - 1:
            delta = r - q[s, a] - (prior[s, a] if shape else 0)
            keep = False
        else:
            a2 = actions[t + 1]
            keep = q[s2, a2] == q[s2].max()
            delta = r + gamma * q[s2].max() - q[s, a]
            if shape:
                delta += gamma * prior[s2, a2] - prior[s, a]
        e[s, a] = 1
        q += alpha * delta * e
        e = gamma * lam * e if keep else np.zeros_like(e)
    return q
