"""Tests mean(b) > mean(a): the arguments in the wrong order.

Hint: you tested mean(b) > mean(a)
"""
from scipy import stats


def welch_p_value(a, b):
    return float(stats.ttest_ind(b, a, equal_var=False, alternative="greater").pvalue)
