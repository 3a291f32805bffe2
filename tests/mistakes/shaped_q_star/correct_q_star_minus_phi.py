"""Uses the theorem instead of shaping the backup: Q*_Φ = Q* − Φ, with Q* from plain value iteration."""
import numpy as np


def shaped_q_star(transition, reward, gamma, terminal, potential):
    terminal = np.asarray(terminal, dtype=bool)
    q = np.zeros(np.shape(potential))
    while True:
        v = np.where(terminal, 0.0, q.max(axis=1))
        new_q = np.einsum("sat,sat->sa", transition, reward + gamma * v)
        new_q[terminal] = 0.0
        if np.max(np.abs(new_q - q)) < 1e-12:
            break
        q = new_q
    return np.where(terminal[:, None], 0.0, new_q - potential)
