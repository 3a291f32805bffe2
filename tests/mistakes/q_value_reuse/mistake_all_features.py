"""Sums every weight of each action, as if every feature were active.

Hint: sum θ[a, i] over the active tiles i only
"""


def q_value_reuse(weights, tiles, prior, initialise):
    q = weights.sum(axis=1)
    if initialise:
        q = q + prior
    return q
