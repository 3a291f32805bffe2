"""Φ(s, a) − γΦ(s′, a′): the sign reversed.

Hint: the sign is reversed
"""


def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    if next_is_terminal:
        return potential
    return potential - gamma * next_potential
