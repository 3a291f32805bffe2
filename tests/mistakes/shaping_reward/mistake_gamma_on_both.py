"""γ(Φ(s′, a′) − Φ(s, a)): the discount on both potentials.

Hint: only the next potential is discounted
"""


def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    if next_is_terminal:
        next_potential = 0
    return gamma * (next_potential - potential)
