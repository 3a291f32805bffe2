"""Accumulating traces: e(s, a) += 1 on every visit, so a revisited pair counts double.

Hint: replacing traces set e(s, a) ← 1 on a visit, not e(s, a) + 1
"""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = np.array(q, dtype=float)
    e = np.zeros(q.shape)
    T = len(actions)
    for t in range(T):
        s, a, r, s_next = states[t], actions[t], rewards[t], states[t + 1]
        if t == T - 1:
            delta = r - q[s, a]
        else:
            delta = r + gamma * np.max(q[s_next]) - q[s, a]
        keep = t < T - 1 and q[s_next, actions[t + 1]] == np.max(q[s_next])
        e[s, a] += 1
        q += alpha * delta * e
        e = gamma * lam * e if keep else 0 * e
    return q
