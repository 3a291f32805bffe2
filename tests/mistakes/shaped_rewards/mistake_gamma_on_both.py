"""γ(Φ(s′) − Φ(s)): the discount applied to both potentials.

Hint: only the next potential is discounted
"""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    phi = np.where(np.asarray(terminal), 0.0, np.asarray(potential, dtype=float))
    return reward + gamma * (phi[None, None, :] - phi[:, None, None])
