"""Φ of the greedy next action, Φ(s′, argmax_b Q(s′, b)), instead of the action a′ taken.

Hint: F uses Φ(s′, a′) of the action a′ actually taken next
"""
import numpy as np


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    if terminal:
        return r - phi[s, a]
    best = int(np.argmax(q[s_next]))
    return r + gamma * phi[s_next, best] - phi[s, a] + gamma * q[s_next, best]
