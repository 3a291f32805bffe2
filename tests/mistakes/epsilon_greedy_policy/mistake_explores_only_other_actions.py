"""The random move picks one of the *other* actions: ε/(|A| − 1) each, 1 − ε for the greedy one.

Hint: the random move is uniform over *all* actions
"""
import numpy as np


def epsilon_greedy_policy(q_values, epsilon):
    best = np.argmax(q_values)
    pi = []
    for a in range(len(q_values)):
        if a == best:
            pi.append(1 - epsilon)
        else:
            pi.append(epsilon / (len(q_values) - 1))
    return np.array(pi)
