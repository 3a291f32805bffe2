"""F = γΦ(s′, a) − Φ(s, a) with this step's action a at s′, and max_b Q(s′, b) on its own.

Hint: Φ(s′, a) uses this step's action at s′
"""
import numpy as np


def shaped_q_star(transition, reward, gamma, terminal, potential):
    terminal = np.asarray(terminal)
    n_states, n_actions = potential.shape
    phi = potential.copy()
    phi[terminal] = 0.0
    q = np.zeros((n_states, n_actions))
    while True:
        new_q = np.zeros_like(q)
        for s in range(n_states):
            for a in range(n_actions):
                for s2 in range(n_states):
                    future = 0.0 if terminal[s2] else gamma * (phi[s2, a] + q[s2].max())
                    new_q[s, a] += transition[s, a, s2] * (reward[s, a, s2] + future)
                new_q[s, a] -= phi[s, a]
        new_q[terminal] = 0.0
        if np.abs(new_q - q).max() < 1e-10:
            return new_q
        q = new_q
