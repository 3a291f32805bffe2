"""Φ(s) put on the last axis and Φ(s′) on the first: F(s, a, s′) = γΦ(s) − Φ(s′).

Hint: reward[s, a, s′] has s on its first axis and s′ on its last
"""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    phi = np.where(terminal, 0.0, potential)
    return reward + gamma * phi.reshape(-1, 1, 1) - phi.reshape(1, 1, -1)
