"""SciPy's Welch test, one-sided (the reference writes out the statistic and the degrees of freedom)."""
import warnings

from scipy import stats


def welch_p_value(a, b):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(stats.ttest_ind(a, b, equal_var=False, alternative="greater").pvalue)
