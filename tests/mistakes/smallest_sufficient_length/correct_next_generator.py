"""`next` over a generator with a default of None."""


def smallest_sufficient_length(lengths, values, threshold):
    return next((int(n) for n, v in zip(lengths, values) if v >= threshold), None)
