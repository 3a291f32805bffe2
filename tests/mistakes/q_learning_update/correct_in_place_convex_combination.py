"""Updates `q` in place (the exercise allows it) as the convex combination (1 − α) Q(s, a) + α target."""


def q_learning_update(q, state, action, reward, next_state, next_is_terminal, alpha, gamma):
    target = reward
    if not next_is_terminal:
        target += gamma * max(q[next_state])
    q[state][action] = (1 - alpha) * q[state][action] + alpha * target
    return q
