"""Walks over consecutive (s, a) pairs with zip, the terminal pair's potential taken as 0."""


def episode_shaping_rewards(potential, states, actions, gamma):
    pairs = list(zip(states, actions))
    values = [potential[s][a] for s, a in pairs[:-1]] + [0.0]
    return [gamma * after - before for before, after in zip(values, values[1:])]
