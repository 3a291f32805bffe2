"""The next potential is max_a Φ(s_{t+1}, a), as in a Q-learning target.

Hint: not max_a Φ(s_{t+1}, a)
"""
import numpy as np


def episode_shaping_rewards(potential, states, actions, gamma):
    T = len(states) - 1
    out = np.zeros(T)
    for t in range(T):
        future = 0.0 if t + 1 == T else potential[states[t + 1]].max()
        out[t] = gamma * future - potential[states[t], actions[t]]
    return out
