"""Right numbers, but sets b(terminal) = 0 by writing into the caller's prior (its Φᴰ table is then changed).

Hint: changed the contents of its argument `prior`
"""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    prior[states[-1]] = 0.0
    e = np.zeros_like(q)
    for t in range(len(actions)):
        s, a, r, s2 = states[t], actions[t], rewards[t], states[t + 1]
        last = t == len(actions) - 1
        a2 = 0 if last else actions[t + 1]
        v = q[s2] + prior[s2] if look_ahead else q[s2]
        keep = (not last) and v[a2] == v.max()
        best = a2 if keep else int(np.argmax(v))
        delta = r + (0.0 if last else gamma * q[s2, best]) - q[s, a]
        if shape:
            delta += gamma * prior[s2, a2] - prior[s, a]
        e[s, a] = 1.0
        q += alpha * delta * e
        e = gamma * lam * e if keep else 0.0 * e
    return q
