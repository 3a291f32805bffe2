"""value > threshold: a value equal to the threshold does not count.

Hint: a value equal to the threshold reaches it
"""


def smallest_sufficient_length(lengths, values, threshold):
    for length, value in zip(lengths, values):
        if value > threshold:
            return length
