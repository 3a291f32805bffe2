"""A loop over the actions, counting the greedy ones first (the reference is vectorised)."""


def epsilon_greedy_policy(q_values, epsilon):
    best = max(q_values)
    n_greedy = sum(1 for value in q_values if value == best)
    return [epsilon / len(q_values) + ((1 - epsilon) / n_greedy if value == best else 0.0) for value in q_values]
