"""Uses Φ(s_T, a_T) from the table on the last step instead of 0.

Hint: s_T is terminal, so Φ(s_T, ·) = 0
"""


def episode_shaping_rewards(potential, states, actions, gamma):
    phi = potential[states, actions]
    return gamma * phi[1:] - phi[:-1]
