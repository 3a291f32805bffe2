"""Returns T + 1 numbers, one per state, with a trailing shaping reward for the terminal state.

Hint: return one shaping reward per transition
"""
import numpy as np


def episode_shaping_rewards(potential, states, actions, gamma):
    phi = np.append(potential[states, actions][:-1], [0.0, 0.0])
    return gamma * phi[1:] - phi[:-1]
