"""One expression with a continuation factor (0 at a terminal s′) instead of two branches."""
import numpy as np


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    going_on = 0.0 if terminal else 1.0
    return float(r - phi[s, a] + going_on * gamma * (phi[s_next, a_next] + np.max(q[s_next])))
