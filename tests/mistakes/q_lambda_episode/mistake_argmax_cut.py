"""Cuts the traces when a′ differs from `np.argmax(q[s′])`: an a′ that ties for the max but is not the first cuts.

Hint: a′ that *ties* for the max is greedy
"""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = np.array(q, dtype=float)
    traces = np.zeros_like(q)
    for t in range(len(actions)):
        s, a, s_next = states[t], actions[t], states[t + 1]
        terminal = t == len(actions) - 1
        target = rewards[t] if terminal else rewards[t] + gamma * q[s_next].max()
        cut = terminal or actions[t + 1] != np.argmax(q[s_next])
        delta = target - q[s, a]
        traces[s, a] = 1.0
        q += alpha * delta * traces
        traces = np.zeros_like(q) if cut else traces * gamma * lam
    return q
