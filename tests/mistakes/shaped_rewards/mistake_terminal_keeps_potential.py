"""R + γΦ(s′) − Φ(s) by broadcasting, without setting the terminal state's potential to 0.

Hint: the potential of a terminal state is 0
"""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    phi = np.asarray(potential, dtype=float)
    return reward + gamma * phi[None, None, :] - phi[:, None, None]
