"""Drops Φ(s′, ·) at a terminal s′ but still adds γ max_b Q(s′, b).

Hint: a terminal s′ has no future: Q(s′, ·) = 0
"""
import numpy as np


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    next_phi = 0.0 if terminal else phi[s_next, a_next]
    return r + gamma * next_phi - phi[s, a] + gamma * np.max(q[s_next])
