"""Adds F on every step, also when shape=False (the switch is read only for the acting values).

Hint: with shape=False the prior does not enter the update
"""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    e = np.zeros_like(q)
    T = len(actions)
    for t in range(T):
        s, a, r, s2 = states[t], actions[t], rewards[t], states[t + 1]
        if t == T - 1:
            delta, keep = r - prior[s, a] - q[s, a], False
        else:
            a2 = actions[t + 1]
            v = q[s2] + prior[s2] if look_ahead else q[s2]
            keep = v[a2] == v.max()
            best = a2 if keep else int(np.argmax(v))
            delta = r + gamma * prior[s2, a2] - prior[s, a] + gamma * q[s2, best] - q[s, a]
        e[s, a] = 1.0
        q += alpha * delta * e
        e = gamma * lam * e if keep else np.zeros_like(e)
    return q
