"""Ties shared correctly, but a greedy action gets (1 − ε)/|G| only, without its ε/|A| of the random move.

Hint: the greedy action also gets its share ε/|A| of the random move
"""
import numpy as np


def epsilon_greedy_policy(q_values, epsilon):
    q_values = np.asarray(q_values)
    greedy = q_values == np.max(q_values)
    return np.where(greedy, (1 - epsilon) / np.sum(greedy), epsilon / len(q_values))
