"""Right values, but Φ(terminal, ·) = 0 is written into the caller's `potential` table.

Hint: changed the contents of its argument `potential`
"""
import numpy as np


def shaped_q_star(transition, reward, gamma, terminal, potential):
    potential[terminal] = 0.0
    q = np.zeros_like(potential)
    while True:
        continuation = np.where(terminal, 0.0, np.max(potential + q, axis=1))
        new_q = np.einsum("sat,sat->sa", transition, reward + gamma * continuation) - potential
        new_q[terminal] = 0.0
        if np.max(np.abs(new_q - q)) < 1e-10:
            return new_q
        q = new_q
