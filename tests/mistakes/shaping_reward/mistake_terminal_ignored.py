"""`next_is_terminal` unused: the terminal state's potential still counts.

Hint: the potential of a terminal state is 0
"""


def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    return gamma * next_potential - potential
