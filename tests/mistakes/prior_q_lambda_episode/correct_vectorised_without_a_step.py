"""One loop over the episode, the shaping reward and the acting values computed inline, the traces a fresh array."""
import numpy as np


def prior_q_lambda_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    q = np.array(q, dtype=float)
    b = np.array(prior, dtype=float)
    b[states[-1]] = 0.0  # b(terminal) = 0, on my own copy
    e = np.zeros(q.shape)
    for t, (s, a, r) in enumerate(zip(states[:-1], actions, rewards)):
        s2 = states[t + 1]
        last = t == len(actions) - 1
        f = (gamma * (0.0 if last else b[s2, actions[t + 1]]) - b[s, a]) if shape else 0.0
        if last:
            delta, keep = r + f - q[s, a], False
        else:
            v = q[s2] + b[s2] if look_ahead else q[s2]
            a2 = actions[t + 1]
            keep = v[a2] >= v.max()
            a_star = a2 if keep else int(v.argmax())
            delta = r + f + gamma * q[s2, a_star] - q[s, a]
        e[s, a] = 1.0
        q = q + alpha * delta * e
        e = e * gamma * lam if keep else e * 0.0
    return q
