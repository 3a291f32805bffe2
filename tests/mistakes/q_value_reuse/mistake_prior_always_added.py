"""Adds Φᴰ whatever `initialise` says.

Hint: the prior is part of Q only when the method initialises
"""


def q_value_reuse(weights, tiles, prior, initialise):
    return weights[:, tiles].sum(axis=1) + prior
