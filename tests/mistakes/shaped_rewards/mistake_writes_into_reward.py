"""The right numbers, but added into the caller's `reward` table in place (`+=`), which changes it.

Hint: changed the contents of its argument `reward`
"""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    phi = np.where(terminal, 0.0, potential)
    reward += gamma * phi[None, None, :] - phi[:, None, None]
    return reward
