"""Sets the terminal state's row of the caller's `potential` table to 0, so the numbers are right but the table changed.

Hint: changed the contents of its argument `potential`
"""


def episode_shaping_rewards(potential, states, actions, gamma):
    potential[states[-1], :] = 0.0
    phi = potential[states, actions]
    return gamma * phi[1:] - phi[:-1]
