"""argmax_a Q(s, a): the advice ignored.

Hint: look-ahead advice acts on Q(s, a) + Φ(s, a)
"""
import numpy as np


def look_ahead_action(q_s, phi_s):
    return int(np.argmax(q_s))
