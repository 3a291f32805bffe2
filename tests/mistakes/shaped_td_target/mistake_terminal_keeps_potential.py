"""No bootstrap at a terminal s′, but γΦ(s′, a′) is still added there.

Hint: the potential of a terminal state is 0
"""


def shaped_td_target(q, phi, s, a, r, s_next, a_next, terminal, gamma):
    target = r + gamma * phi[s_next, a_next] - phi[s, a]
    if not terminal:
        target += gamma * q[s_next].max()
    return target
