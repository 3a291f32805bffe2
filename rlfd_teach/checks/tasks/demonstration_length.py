"""Stage 08 tasks: reading Figure 2 (paper, section 5.1) with the statistics of the reproduction.

- ``average_performance``: each trial's mean over its learning episodes, then the 95% t interval over
  trials, the library's :meth:`~rlfd_teach.experiments.Results.average_performance` (Figure 2a);
- ``smallest_sufficient_length``: the smallest demonstration length whose value reaches a threshold,
  :func:`~rlfd_teach.reproduce.claims.smallest_length` (claims 3 and 5);
- ``welch_p_value``: the one-sided Welch t-test of mean(a) > mean(b),
  :func:`~rlfd_teach.reproduce.claims.welch_greater` (claims 1, 2 and 6).
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy import stats

from ...experiments.results import Results, t_interval
from ...reproduce.claims import smallest_length, welch_greater
from ..task import Check, Mistake, Task
from .hat import normal_interval, population_std_interval, z_196_interval

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "08_how_much_demonstration"

FIGURE2_LENGTHS = [2**k for k in range(13)]  # 1, 2, 4, ..., 4096

# -- average_performance -------------------------------------------------------------------------------------


def average_by_the_library(curves, confidence):
    """Mean over each trial's episodes, then (mean, low, high) over trials: Results.average_performance."""
    curves = np.asarray(curves, dtype=np.float64)
    return Results(curves=curves, final=np.zeros(len(curves))).average_performance(confidence)


def _learning_curves(rng, n_trials, n_episodes, cap=500):
    """Cart Pole-like curves: each trial learns at its own pace, episodes vary around its trend."""
    pace = rng.uniform(0.02, 0.2, (n_trials, 1))
    trend = cap * (1.0 - np.exp(-pace * np.arange(1, n_episodes + 1)))
    return np.clip(np.round(trend + rng.normal(0.0, 40.0, (n_trials, n_episodes))), 1, cap)


def trials_not_episodes(rng):
    """10 trials of 30 episodes: the trials are the independent samples."""
    return [(_learning_curves(rng, 10, 30), 0.95) for _ in range(2)]


def few_trials(rng):
    """3 and 5 trials, where t and z differ most."""
    return [(_learning_curves(rng, n, 20), 0.95) for n in (3, 5)]


def other_level(rng):
    """8 trials at the 90% level."""
    return [(_learning_curves(rng, 8, 25), 0.9)]


def _per_trial(function):
    return lambda curves, confidence: function(np.asarray(curves).mean(axis=1), confidence)


def _averaged_band(curves, confidence):
    mean, low, high = t_interval(np.asarray(curves, dtype=np.float64), confidence)
    return mean.mean(), low.mean(), high.mean()


_EPISODES_AS_SAMPLES = Mistake(lambda curves, confidence: t_interval(np.asarray(curves).ravel(), confidence),
                               "the episodes of one trial are not independent samples (they share one learner): "
                               "average each trial over its episodes first, then take the interval over the trials")
_CURVE_AS_SAMPLES = Mistake(lambda curves, confidence: t_interval(np.asarray(curves).mean(axis=0), confidence),
                            "the interval is over trials, not over the episodes of the mean curve: average each "
                            "trial over its episodes (axis=1), then take the interval of those n_trials numbers")
_AVERAGED_BAND = Mistake(_averaged_band,
                         "averaging the learning curve's per-episode band is not the interval of the average: "
                         "average each trial first, then take one interval over the trials")
_AVERAGE_Z = Mistake(_per_trial(normal_interval), "with n trials use Student's t with n − 1 degrees of freedom, "
                                                  "not the normal's z")
_AVERAGE_Z_196 = Mistake(_per_trial(z_196_interval), _AVERAGE_Z.hint)
_AVERAGE_POPULATION = Mistake(_per_trial(population_std_interval),
                              "use the sample standard deviation (ddof=1) of the trials' averages")

average_performance = Task(
    name="average_performance",
    reference=average_by_the_library,
    parameters=("curves", "confidence"),
    quantity="(mean, low, high)",
    where=lambda curves, confidence: (f"for {np.shape(curves)[0]} trials × {np.shape(curves)[1]} episodes at "
                                      f"confidence {confidence:g}"),
    checks=(
        Check("the trials are the samples, not the episodes", trials_not_episodes,
              mistakes=(_EPISODES_AS_SAMPLES, _CURVE_AS_SAMPLES, _AVERAGED_BAND, _AVERAGE_Z, _AVERAGE_Z_196,
                        _AVERAGE_POPULATION),
              weight=2.0),
        Check("a few trials: Student's t", few_trials,
              mistakes=(_AVERAGE_Z, _AVERAGE_Z_196, _AVERAGE_POPULATION, _EPISODES_AS_SAMPLES, _CURVE_AS_SAMPLES)),
        Check("another confidence level", other_level, mistakes=(_EPISODES_AS_SAMPLES, _CURVE_AS_SAMPLES)),
    ),
)


# -- smallest_sufficient_length -------------------------------------------------------------------------------


def smallest_by_the_library(lengths, values, threshold):
    """The smallest length whose value reaches (≥) the threshold, the claims' smallest_length."""
    return smallest_length(lengths, values, threshold)


def _rising(rng, start=150.0, top=495.0):
    """Figure 2-like values: rising with the length, with noise."""
    k = np.arange(len(FIGURE2_LENGTHS))
    middle = rng.uniform(3.0, 8.0)
    return np.round(start + (top - start) / (1.0 + np.exp(middle - k)) + rng.normal(0.0, 5.0, k.size), 1)


def threshold_reached_exactly(rng):
    """One length's value equals the threshold: "reaches" means ≥."""
    cases = []
    for _ in range(2):
        values = np.sort(_rising(rng))
        i = int(rng.integers(3, 9))
        cases.append((FIGURE2_LENGTHS, values, float(values[i])))
    return cases


def falls_back(rng):
    """Values that reach the threshold, dip below it at a longer length, then recover (shaping in Figure 2a)."""
    cases = []
    for _ in range(2):
        values = np.sort(_rising(rng, top=480.0))
        threshold = float(values[5]) - 0.5
        values[8] = threshold - 20.0  # a longer demonstration does worse
        values[-1] = values.max() + 10.0  # and the best value is at the longest length
        cases.append((FIGURE2_LENGTHS, values, threshold))
    return cases


def lengths_of_any_kind(rng):
    """Lengths other than powers of two, so that the length and its position differ."""
    lengths = [10, 25, 50, 100, 250, 500, 1000]
    return [(lengths, np.round(np.sort(rng.uniform(100.0, 500.0, len(lengths))), 1), 300.0)]


def figure2_like(rng):
    """Values rising with the length as in Figure 2, with the threshold at 90% of the best."""
    cases = []
    for _ in range(4):
        values = _rising(rng)
        cases.append((FIGURE2_LENGTHS, values, float(np.round(0.9 * values.max(), 1))))
    return cases


def _strictly_above(lengths, values, threshold):
    return smallest_length(lengths, values, np.nextafter(threshold, np.inf))


def _longest(lengths, values, threshold):
    return smallest_length(list(lengths)[::-1], list(values)[::-1], threshold)


def _from_then_on(lengths, values, threshold):
    below = [i for i, value in enumerate(values) if value < threshold]
    start = below[-1] + 1 if below else 0
    return int(list(lengths)[start]) if start < len(lengths) else None


def _position(lengths, values, threshold):
    return list(lengths).index(smallest_length(lengths, values, threshold))


def _best(lengths, values, threshold):
    return int(list(lengths)[int(np.argmax(values))])


_STRICT = Mistake(_strictly_above, "a value equal to the threshold reaches it: compare with ≥, not >")
_LONGEST = Mistake(_longest, "the question is how *little* demonstration is enough: the smallest length that "
                             "reaches the threshold, not the largest")
_FROM_THEN_ON = Mistake(_from_then_on, "the claims take the first length that reaches the threshold, even if a "
                                       "longer demonstration later falls below it again")
_POSITION = Mistake(_position, "return the length itself (lengths[i]), not its position i in the list")
_BEST = Mistake(_best, "the smallest length that reaches the threshold, not the length with the best value")

smallest_sufficient_length = Task(
    name="smallest_sufficient_length",
    reference=smallest_by_the_library,
    parameters=("lengths", "values", "threshold"),
    quantity="length",
    where=lambda lengths, values, threshold: f"for threshold {threshold:g} and {len(lengths)} lengths",
    checks=(
        Check("reaching the threshold means ≥", threshold_reached_exactly, mistakes=(_STRICT, _LONGEST, _BEST)),
        Check("the first length that reaches it, even if a longer one falls back", falls_back,
              mistakes=(_FROM_THEN_ON, _LONGEST, _BEST)),
        Check("the length, not its position", lengths_of_any_kind, mistakes=(_POSITION,)),
        Check("Figure 2-like values", figure2_like, mistakes=(_LONGEST, _POSITION, _BEST)),
    ),
)


# -- welch_p_value ------------------------------------------------------------------------------------------------


def p_by_the_library(a, b):
    """The p-value of the one-sided Welch t-test of H₁: mean(a) > mean(b)."""
    return welch_greater(a, b)["p"]


def _welch_statistic(a, b, ddof=1):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    error_a, error_b = np.var(a, ddof=ddof) / len(a), np.var(b, ddof=ddof) / len(b)
    t = (a.mean() - b.mean()) / np.sqrt(error_a + error_b)
    df = (error_a + error_b) ** 2 / (error_a**2 / (len(a) - 1) + error_b**2 / (len(b) - 1))
    return t, df


def _scipy_p(a, b, **options):
    with warnings.catch_warnings():  # a sample of identical values (all 500) is fine for a t-test
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(stats.ttest_ind(a, b, **options).pvalue)


def _two_sided(a, b):
    return _scipy_p(a, b, equal_var=False)


def _student(a, b):
    return _scipy_p(a, b, equal_var=True, alternative="greater")


def _normal_p(a, b):
    return float(stats.norm.sf(_welch_statistic(a, b)[0]))


def _population_p(a, b):
    t, df = _welch_statistic(a, b, ddof=0)
    return float(stats.t.sf(t, df))


def _pooled_df(a, b):
    return float(stats.t.sf(_welch_statistic(a, b)[0], len(a) + len(b) - 2))


def one_sided(rng):
    """Trials a better than b by a little: the one-sided p is half the two-sided one."""
    return [(np.round(rng.normal(470.0, 30.0, 12), 1), np.round(rng.normal(450.0, 30.0, 12), 1)) for _ in range(2)]


def unequal_variances(rng):
    """Few noisy trials against many steady ones: Welch's t, with the Welch–Satterthwaite degrees of freedom."""
    return [(np.round(rng.normal(430.0, 90.0, 6), 1), np.round(rng.normal(400.0, 10.0, 40), 1)),
            (np.round(rng.normal(480.0, 5.0, 30), 1), np.round(rng.normal(450.0, 60.0, 5), 1))]


def small_samples(rng):
    """4 and 6 trials: t, not the normal; the sample variance, not the population's."""
    return [(np.round(rng.normal(400.0, 50.0, n), 1), np.round(rng.normal(360.0, 50.0, n), 1)) for n in (4, 6)]


def at_the_cap(rng):
    """Every trial of a balances the whole 500 steps (zero variance), as final performances often do."""
    return [(np.full(10, 500.0), np.minimum(np.round(rng.normal(470.0, 40.0, 10)), 500.0))]


_TWO_SIDED = Mistake(_two_sided, "the claim is one-sided (\"a is greater than b\"): use alternative='greater', "
                                 "whose p is half the two-sided p when a's mean is larger")
_DIRECTION = Mistake(lambda a, b: p_by_the_library(b, a), "the alternative is mean(a) > mean(b): you tested "
                                                          "mean(b) > mean(a)")
_STUDENT = Mistake(_student, "Welch's test does not assume equal variances: equal_var=False (Student's pooled t "
                             "does)")
_NORMAL = Mistake(_normal_p, "the p-value comes from Student's t distribution with the Welch–Satterthwaite degrees "
                             "of freedom, not from the normal")
_POPULATION_P = Mistake(_population_p, "use the sample variances (ddof=1), not the population ones")
_POOLED_DF = Mistake(_pooled_df, "Welch's t has the Welch–Satterthwaite degrees of freedom, not n_a + n_b − 2")

welch_p_value = Task(
    name="welch_p_value",
    reference=p_by_the_library,
    parameters=("a", "b"),
    quantity="p-value",
    where=lambda a, b: (f"for {len(a)} trials with mean {np.mean(a):.1f} against {len(b)} trials with mean "
                        f"{np.mean(b):.1f}"),
    checks=(
        Check("one-sided: H₁ is mean(a) > mean(b)", one_sided, mistakes=(_TWO_SIDED, _DIRECTION, _NORMAL)),
        Check("unequal variances and sizes: Welch, not Student", unequal_variances,
              mistakes=(_STUDENT, _POOLED_DF, _TWO_SIDED, _DIRECTION)),
        Check("a few trials: the t distribution and the sample variance", small_samples,
              mistakes=(_NORMAL, _POPULATION_P, _TWO_SIDED, _DIRECTION)),
        Check("a sample at the step cap (zero variance)", at_the_cap, mistakes=(_STUDENT, _NORMAL, _TWO_SIDED)),
    ),
)
