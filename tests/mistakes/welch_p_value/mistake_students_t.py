"""SciPy's default t-test, Student's pooled one (equal_var=True), one-sided.

Hint: Welch's test does not assume equal variances
"""
from scipy import stats


def welch_p_value(a, b):
    return stats.ttest_ind(a, b, alternative="greater").pvalue
