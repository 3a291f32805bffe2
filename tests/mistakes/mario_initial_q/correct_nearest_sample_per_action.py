"""Per query and action, g of the nearest demonstrated sample of that action, with SciPy's cdist."""
import numpy as np
from scipy.spatial.distance import cdist


def mario_initial_q(demo_features, demo_actions, query_features, sigma):
    def normalise(features):
        features = np.asarray(features, dtype=float)
        return np.hstack([features[:, :4], (features[:, 4:] + 10) / 21])

    squared = cdist(normalise(query_features), normalise(demo_features), "sqeuclidean")
    q0 = np.zeros((len(query_features), 12))
    for action in set(np.asarray(demo_actions).tolist()):
        q0[:, action] = np.exp(-squared[:, np.asarray(demo_actions) == action].min(axis=1) / (2 * sigma))
    return q0
