"""F = γ b(s′, a′) − b(s, a) on every step, the last one too, reading the terminal row of b as it is.

Hint: b(terminal) = 0: on the last step F = −b(s, a)
"""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    q = q.copy()
    e = np.zeros_like(q)
    for t in range(len(actions)):
        s, a, r, s2 = states[t], actions[t], rewards[t], states[t + 1]
        done = t == len(actions) - 1
        a2 = actions[t + 1] if not done else 0
        F = gamma * prior[s2, a2] - prior[s, a] if shape else 0.0
        values = q[s2] + prior[s2] if look_ahead else q[s2]
        greedy = (not done) and values[a2] == values.max()
        best = a2 if greedy else np.argmax(values)
        target = r + F + (0.0 if done else gamma * q[s2, best])
        delta = target - q[s, a]
        e[s, a] = 1.0
        q += alpha * delta * e
        if greedy:
            e *= gamma * lam
        else:
            e[:] = 0
    return q
