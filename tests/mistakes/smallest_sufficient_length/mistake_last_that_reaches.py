"""Overwrites the answer at every length that reaches the threshold, so the longest one is returned.

Hint: the smallest length that reaches the threshold, not the largest
"""


def smallest_sufficient_length(lengths, values, threshold):
    answer = None
    for length, value in zip(lengths, values):
        if value >= threshold:
            answer = length
    return answer
