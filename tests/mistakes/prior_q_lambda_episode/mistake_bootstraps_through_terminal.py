"""Treats the last state like any other: bootstraps from max_b Q(s_T, b) (and b(s_T) is zeroed, so F is right).

Hint: s_T is terminal: the last target bootstraps nothing
"""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    q = np.array(q, dtype=float)
    e = np.zeros(q.shape)
    n = len(actions)
    for t in range(n):
        s, a, r, s2 = states[t], actions[t], rewards[t], states[t + 1]
        last = t == n - 1
        b_next = 0.0 if last else prior[s2][actions[t + 1]]
        F = gamma * b_next - prior[s][a] if shape else 0.0
        acting = q[s2] + prior[s2] if (look_ahead and not last) else q[s2]
        if last:
            best, keep = int(np.argmax(acting)), False
        else:
            a2 = actions[t + 1]
            keep = acting[a2] == np.max(acting)
            best = a2 if keep else int(np.argmax(acting))
        delta = r + F + gamma * q[s2, best] - q[s, a]
        e[s, a] = 1.0
        q += alpha * delta * e
        e = e * gamma * lam if keep else np.zeros(q.shape)
    return q
