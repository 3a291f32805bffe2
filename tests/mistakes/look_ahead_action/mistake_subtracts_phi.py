"""argmax_a Q(s, a) − Φ(s, a).

Hint: add the potential, don't subtract it
"""
import numpy as np


def look_ahead_action(q_s, phi_s):
    return int(np.argmax(np.asarray(q_s) - np.asarray(phi_s)))
