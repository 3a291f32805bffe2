"""SciPy's Welch test with its default two-sided alternative.

Hint: the claim is one-sided
"""
from scipy import stats


def welch_p_value(a, b):
    return stats.ttest_ind(a, b, equal_var=False).pvalue
