"""Keeps the traces in a dict of the visited pairs, and writes the terminal step as its own case after the loop."""
import numpy as np


def q_lambda_episode(q, states, actions, rewards, alpha, gamma, lam):
    q = np.array(q, dtype=float)
    traces = {}
    last = len(actions) - 1
    for t in range(last):
        s, a, s_next, a_next = states[t], actions[t], states[t + 1], actions[t + 1]
        best = q[s_next].max()
        greedy = q[s_next, a_next] >= best
        delta = rewards[t] + gamma * best - q[s, a]
        traces[(s, a)] = 1.0
        for (ts, ta), e in traces.items():
            q[ts, ta] += alpha * delta * e
        traces = {pair: gamma * lam * e for pair, e in traces.items()} if greedy else {}
    s, a = states[last], actions[last]
    delta = rewards[last] - q[s, a]
    traces[(s, a)] = 1.0
    for (ts, ta), e in traces.items():
        q[ts, ta] += alpha * delta * e
    return q
