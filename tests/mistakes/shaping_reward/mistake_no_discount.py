"""F = Φ(s′, a′) − Φ(s, a) without γ.

Hint: γ multiplies the next potential
"""


def shaping_reward(potential, next_potential, gamma, next_is_terminal):
    return (0.0 if next_is_terminal else next_potential) - potential
