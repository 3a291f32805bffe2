"""Φ(s′) = 0 for a terminal s′, but −Φ(s) keeps the terminal state's potential on transitions out of it.

Hint: the potential of a terminal state is 0 wherever it appears, also as s
"""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    next_phi = np.where(terminal, 0.0, potential)
    return reward + gamma * next_phi[np.newaxis, np.newaxis, :] - np.asarray(potential)[:, np.newaxis, np.newaxis]
