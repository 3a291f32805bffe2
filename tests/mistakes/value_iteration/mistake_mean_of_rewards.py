"""The expected reward is taken as the plain mean of R(s, a, ·), not weighted by T(s′ | s, a).

Hint: weight each reward by the probability of its transition
"""
import numpy as np


def value_iteration(transition, reward, gamma, terminal):
    n_states, n_actions, _ = transition.shape
    q = np.zeros((n_states, n_actions))
    while True:
        v = np.where(terminal, 0.0, q.max(axis=1))
        new_q = reward.mean(axis=2) + gamma * transition @ v
        new_q[terminal] = 0.0
        if np.max(np.abs(new_q - q)) < 1e-10:
            return new_q
        q = new_q
