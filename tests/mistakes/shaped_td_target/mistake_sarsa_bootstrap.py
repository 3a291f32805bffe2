"""Bootstraps from Q(s′, a′) of the action taken next (Sarsa) instead of max_b Q(s′, b).

Hint: Q-learning bootstraps from max_b Q(s′, b)
"""


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    if terminal:
        return r - phi[s, a]
    return r + gamma * phi[s_next, a_next] - phi[s, a] + gamma * q[s_next, a_next]
