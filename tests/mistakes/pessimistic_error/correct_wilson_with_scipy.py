"""The same Wilson upper limit, written around the centre and half-width with SciPy's normal quantile."""
import numpy as np
from scipy.special import ndtri


def pessimistic_error(n_cases, n_errors, confidence_factor):
    if n_errors == 0:
        return float(1 - np.exp(np.log(confidence_factor) / n_cases))
    f = (n_errors + 0.5) / n_cases
    if f >= 1:
        return 1.0
    z2 = ndtri(1 - confidence_factor) ** 2
    centre = f + z2 / (2 * n_cases)
    half = np.sqrt(z2 * (f * (1 - f) / n_cases + z2 / (4 * n_cases**2)))
    return float((centre + half) / (1 + z2 / n_cases))
