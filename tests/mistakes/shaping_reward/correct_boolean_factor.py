"""Multiplies by (1 − terminal) instead of branching."""


def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    return gamma * next_potential * (1 - int(next_is_terminal)) - potential
