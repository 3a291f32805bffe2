"""The next potential is read with this step's action a_t: Φ(s_{t+1}, a_t).

Hint: the next potential is that of the next pair
"""
import numpy as np


def episode_shaping_rewards(potential, states, actions, gamma):
    rewards = []
    T = len(states) - 1
    for t in range(T):
        next_phi = 0.0 if t == T - 1 else potential[states[t + 1], actions[t]]
        rewards.append(gamma * next_phi - potential[states[t], actions[t]])
    return np.array(rewards)
