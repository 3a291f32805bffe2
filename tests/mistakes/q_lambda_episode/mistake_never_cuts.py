"""Naive Q(λ): the traces only decay, they are never cut after an exploratory action.

Hint: after an exploratory (non-greedy) a′ the traces are cut
"""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = np.array(q, dtype=float)
    e = np.zeros_like(q)
    for t, (a, r) in enumerate(zip(actions, rewards)):
        s, s_next = states[t], states[t + 1]
        bootstrap = 0.0 if t == len(actions) - 1 else gamma * q[s_next].max()
        delta = r + bootstrap - q[s, a]
        e[s, a] = 1.0
        q += alpha * delta * e
        e *= gamma * lam
    return q
