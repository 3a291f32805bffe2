"""Three loops over s, a, s′ into a new table, the terminal potential zeroed in a helper."""
import numpy as np


def shaped_rewards(reward, potential, gamma, terminal):
    def phi(state):
        return 0.0 if terminal[state] else potential[state]

    n_states, n_actions, _ = np.shape(reward)
    shaped = np.empty((n_states, n_actions, n_states))
    for s in range(n_states):
        for a in range(n_actions):
            for s_next in range(n_states):
                shaped[s, a, s_next] = reward[s, a, s_next] + gamma * phi(s_next) - phi(s)
    return shaped
