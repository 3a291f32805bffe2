"""argmax_a Φ(s, a): the advice replaces Q.

Hint: the advice is added to Q, it does not replace it
"""
import numpy as np


def look_ahead_action(q_s, phi_s):
    return int(np.argmax(phi_s))
