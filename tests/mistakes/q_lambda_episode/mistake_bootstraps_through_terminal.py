"""Every step, the last one included, bootstraps: δ = r + γ max_b Q(s_T, b) − Q(s, a) at the end too.

Hint: s_T is terminal: the last step's target is r alone
"""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = q.astype(float)
    e = np.zeros_like(q)
    for t in range(len(actions)):
        s, a, s2 = states[t], actions[t], states[t + 1]
        delta = rewards[t] + gamma * q[s2].max() - q[s, a]
        greedy = t + 1 < len(actions) and q[s2, actions[t + 1]] == q[s2].max()
        e[s, a] = 1
        q = q + alpha * delta * e
        if greedy:
            e = e * gamma * lam
        else:
            e = np.zeros_like(e)
    return q
