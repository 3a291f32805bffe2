"""The potential term outside the max: max_a′ Φ(s′, a′) + max_a′ Q(s′, a′).

Hint: takes two maxes over different a′
"""
import numpy as np


def shaped_q_star(transition, reward, gamma, terminal, potential):
    phi = np.where(np.asarray(terminal)[:, None], 0.0, potential)
    q = np.zeros(phi.shape)
    while True:
        continuation = phi.max(axis=1) + q.max(axis=1)
        continuation[terminal] = 0.0
        new_q = np.einsum("sat,sat->sa", transition, reward + gamma * continuation) - phi
        new_q[terminal] = 0.0
        if np.max(np.abs(new_q - q)) < 1e-10:
            return new_q
        q = new_q
