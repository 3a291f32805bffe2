"""V(s′) is the mean of Q(s′, ·) over the actions instead of the max.

Hint: these are the values of the uniformly random policy
"""
import numpy as np


def value_iteration(transition, reward, gamma, terminal):
    q = np.zeros(transition.shape[:2])
    for _ in range(100_000):
        v = np.where(terminal, 0.0, q.mean(axis=1))
        new_q = np.einsum("sat,sat->sa", transition, reward + gamma * v)
        new_q[terminal] = 0.0
        if np.max(np.abs(new_q - q)) < 1e-10:
            break
        q = new_q
    return new_q
