"""Returns max_a Q(s, a) + Φ(s, a), the value, instead of the action.

Hint: return the action (an index, np.argmax), not the largest value
"""
import numpy as np


def look_ahead_action(q_s, phi_s):
    return np.max(q_s + phi_s)
