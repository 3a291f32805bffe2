"""Returns the index of the first sufficient length instead of the length.

Hint: return the length itself (lengths[i]), not its position i
"""
import numpy as np


def smallest_sufficient_length(lengths, values, threshold):
    return int(np.argmax(np.asarray(values) >= threshold))
