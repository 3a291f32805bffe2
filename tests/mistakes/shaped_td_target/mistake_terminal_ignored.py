"""`terminal` unused: bootstraps and keeps the potential at a terminal s′.

Hint: a terminal s′ is not like other states
"""


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    return r + gamma * phi[s_next][a_next] - phi[s][a] + gamma * max(q[s_next])
