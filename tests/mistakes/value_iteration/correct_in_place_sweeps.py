"""Gauss–Seidel sweeps: each Q(s, a) is updated in place, state by state (the reference updates all at once)."""
import numpy as np


def value_iteration(transition, reward, gamma, terminal):
    n_states, n_actions, _ = transition.shape
    q = np.zeros((n_states, n_actions))
    while True:
        largest_change = 0.0
        for s in range(n_states):
            if terminal[s]:
                continue
            for a in range(n_actions):
                v = np.array([0.0 if terminal[t] else q[t].max() for t in range(n_states)])
                new = float(np.sum(transition[s, a] * (reward[s, a] + gamma * v)))
                largest_change = max(largest_change, abs(new - q[s, a]))
                q[s, a] = new
        if largest_change < 1e-10:
            return q
