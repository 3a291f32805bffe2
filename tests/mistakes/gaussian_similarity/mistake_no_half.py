"""exp(−d²/σ): the ½ of the exponent forgotten.

Hint: divide ‖s − sᵈ‖² by 2σ, not by σ
"""
import math


def gaussian_similarity(s, s_d, sigma):
    squared = sum((a - b) ** 2 for a, b in zip(s, s_d))
    return math.exp(-squared / sigma)
