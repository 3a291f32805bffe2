"""ε-greedy with `np.argmax`: the whole 1 − ε goes to the first of several tied greedy actions.

Hint: `np.argmax` gives the whole 1 − ε to the first of them
"""
import numpy as np


def epsilon_greedy_policy(q_values, epsilon):
    n = len(q_values)
    probabilities = np.ones(n) * epsilon / n
    probabilities[np.argmax(q_values)] += 1 - epsilon
    return probabilities
