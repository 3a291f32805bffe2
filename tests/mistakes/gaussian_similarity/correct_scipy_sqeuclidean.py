"""SciPy's squared Euclidean distance and math.exp (the reference is the library's Φᴰ)."""
import math

from scipy.spatial.distance import sqeuclidean


def gaussian_similarity(s, s_d, sigma):
    return math.exp(-0.5 * sqeuclidean(s, s_d) / sigma)
