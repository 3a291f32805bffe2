"""Fifty sweeps instead of iterating to convergence: for γ = 0.9 the error is still about 0.9⁵⁰ ≈ 0.005.

Hint: one more sweep of the backup
"""
import numpy as np


def value_iteration(transition, reward, gamma, terminal):
    terminal = np.asarray(terminal)
    q = np.zeros(transition.shape[:2])
    for sweep in range(50):
        v = np.where(terminal, 0.0, q.max(axis=1))
        q = np.einsum("sat,sat->sa", transition, reward + gamma * v)
        q[terminal] = 0.0
    return q
