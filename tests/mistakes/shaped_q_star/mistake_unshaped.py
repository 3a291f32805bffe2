"""Value iteration of exercise 01 with `potential` never used.

Hint: this is Q* of the unshaped problem
"""
import numpy as np


def shaped_q_star(transition, reward, gamma, terminal, potential):
    q = np.zeros(transition.shape[:2])
    while True:
        v = np.where(terminal, 0.0, q.max(axis=1))
        new_q = np.einsum("sat,sat->sa", transition, reward + gamma * v)
        new_q[terminal] = 0.0
        if np.abs(new_q - q).max() < 1e-10:
            return new_q
        q = new_q
