"""Stage 07 tasks: the HAT prior (paper, sections 4 and 5.1) and the 95% confidence interval of Figure 1.

- ``hat_prior``: fit C4.5 on the demonstration, then b(s, a) = B·[a = π_tree(s)] + C·[a ≠ π_tree(s)];
  the reference is the library's own path, :func:`~rlfd_teach.priors.build_prior` with
  :func:`~rlfd_teach.methods.rlfd_hat` (a :class:`~rlfd_teach.c45.C45Classifier` in a
  :class:`~rlfd_teach.priors.HATPrior`).
- ``t_confidence_interval``: mean ± t₍₁₊c₎/₂,ₙ₋₁ · s/√n over trials, the library's
  :func:`~rlfd_teach.experiments.t_interval`.
"""

from __future__ import annotations

import numpy as np
from scipy import stats

from ...demos import Demonstration
from ...experiments.results import t_interval
from ...methods import rlfd_hat
from ...priors import DemoPotential, build_prior
from ..task import Check, Mistake, Symptom, Task, different_shape

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "07_hat"

# -- hat_prior --------------------------------------------------------------------------------------------


def hat_prior_by_the_library(demo_states, demo_actions, states, B, C, n_actions):
    """b(s, ·) for each row of ``states``: the prior RLfD (HAT) builds from the demonstration."""
    demonstration = Demonstration(states=demo_states, actions=demo_actions, n_actions=int(n_actions))
    prior = build_prior(rlfd_hat(B, C), demonstration, lambda normalised: normalised)
    return prior.values(states)


def _noisy_demonstration(rng, n_samples=40, n_actions=2, noise=0.1):
    """Normalised 2-D states, the action set by which side of x₀ = 0.5 the state is on, 10% random moves."""
    states = np.round(rng.random((n_samples, 2)), 3)
    actions = (states[:, 0] > 0.5).astype(np.int64)
    moves = rng.random(n_samples) < noise
    actions[moves] = rng.integers(0, n_actions, int(moves.sum()))
    return states, actions


def paper_setting(rng):
    """B = 1, C = 0 (section 5.1)."""
    cases = []
    for _ in range(3):
        states, actions = _noisy_demonstration(rng)
        cases.append((states, actions, np.round(rng.random((6, 2)), 3), 1.0, 0.0, 2))
    return cases


def other_bonuses(rng):
    """B and C other than the paper's: C is the value of the actions the tree does not suggest."""
    cases = []
    for B, C in ((0.5, -0.25), (2.0, 0.5)):
        states, actions = _noisy_demonstration(rng)
        cases.append((states, actions, np.round(rng.random((6, 2)), 3), B, C))
    return [(*case, 2) for case in cases]


def never_demonstrated_action(rng):
    """Three actions, the demonstration shows two: the table still has a column for the third."""
    states, actions = _noisy_demonstration(rng, noise=0.0)
    return [(states, actions, np.round(rng.random((5, 2)), 3), 1.0, 0.0, 3)]


def next_to_random_moves(rng):
    """Queries next to the demonstration's random moves, where the tree and the nearest sample disagree."""
    cases = []
    while len(cases) < 3:
        states, actions = _noisy_demonstration(rng, n_samples=60, noise=0.15)
        odd = np.flatnonzero(actions != (states[:, 0] > 0.5))
        if len(odd):
            queries = np.clip(states[odd[:4]] + rng.normal(0.0, 0.002, (min(4, len(odd)), 2)), 0.0, 1.0)
            cases.append((states, actions, queries, 1.0, 0.0, 2))
    return cases


def _nearest_sample(demo_states, demo_actions, states, B, C, n_actions):
    nearest = DemoPotential(demo_states, demo_actions, 0.2, int(n_actions)).values(states).argmax(axis=1)
    return np.where(np.arange(int(n_actions)) == nearest[:, np.newaxis], B, C)


_SWAPPED = Mistake(lambda demo_states, demo_actions, states, B, C, n_actions: hat_prior_by_the_library(
    demo_states, demo_actions, states, C, B, n_actions),
    "B is the value of the action the tree suggests and C the value of the others, not the other way round")
_B_EVERYWHERE = Mistake(lambda demo_states, demo_actions, states, B, C, n_actions: np.full((len(states), n_actions),
                                                                                           float(B)),
                        "only the action π_tree(s) that the tree suggests gets B; b(s, a) = B·[a = π_tree(s)] + "
                        "C·[a ≠ π_tree(s)]")
_C_IGNORED = Mistake(lambda demo_states, demo_actions, states, B, C, n_actions: hat_prior_by_the_library(
    demo_states, demo_actions, states, B, 0.0, n_actions),
    "the actions the tree does not suggest get C, which is 0 only at the paper's setting")
_ADDED = Mistake(lambda demo_states, demo_actions, states, B, C, n_actions: hat_prior_by_the_library(
    demo_states, demo_actions, states, B + C, C, n_actions),
    "the suggested action gets B, not B + C: exactly one of the two indicators [a = π_tree(s)], [a ≠ π_tree(s)] is 1")
_NEAREST = Mistake(_nearest_sample,
                   "HAT asks the C4.5 tree fitted to the whole demonstration (C45Classifier().fit(demo_states, "
                   "demo_actions).predict(states)), not the nearest demonstrated sample: the tree summarises the "
                   "demonstration globally and smooths out its random moves")

hat_prior = Task(
    name="hat_prior",
    reference=hat_prior_by_the_library,
    parameters=("demo_states", "demo_actions", "states", "B", "C", "n_actions"),
    quantity="prior table",
    where=lambda demo_states, demo_actions, states, B, C, n_actions: (
        f"for {len(states)} states, {n_actions} actions, B = {B:g}, C = {C:g}, from {len(demo_states)} samples"),
    checks=(
        Check("the paper's B = 1, C = 0", paper_setting, mistakes=(_SWAPPED, _B_EVERYWHERE, _NEAREST)),
        Check("other B and C", other_bonuses, mistakes=(_SWAPPED, _C_IGNORED, _ADDED, _B_EVERYWHERE)),
        Check("one column per action, also for an action never demonstrated", never_demonstrated_action,
              symptoms=(Symptom(different_shape, "the table has n_actions columns even when the demonstration "
                                "never shows the last action: compare np.arange(n_actions) with the suggestion, "
                                "not the tree's classes_"),)),
        Check("the tree's suggestion, not the nearest sample's", next_to_random_moves, mistakes=(_NEAREST,)),
    ),
)


# -- t_confidence_interval -----------------------------------------------------------------------------------


def _rescaled(samples, confidence, quantile):
    """The library's interval with its t quantile replaced by ``quantile`` (for the likely mistakes)."""
    mean, low, high = t_interval(samples, confidence)
    t = stats.t.ppf(0.5 + confidence / 2, len(samples) - 1)
    half = (high - mean) * quantile / t
    return mean, mean - half, mean + half


def normal_interval(samples, confidence):
    """The likely mistake of using z = Φ⁻¹((1 + c)/2) instead of Student's t (also used by stage 08)."""
    return _rescaled(samples, confidence, stats.norm.ppf(0.5 + confidence / 2))


def z_196_interval(samples, confidence):
    """The same mistake with the rounded z = 1.96 typed in (also used by stage 08)."""
    return _rescaled(samples, confidence, 1.96)


def _n_degrees(samples, confidence):
    return _rescaled(samples, confidence, stats.t.ppf(0.5 + confidence / 2, len(samples)))


def _one_sided(samples, confidence):
    return _rescaled(samples, confidence, stats.t.ppf(confidence, len(samples) - 1))


def population_std_interval(samples, confidence):
    """The likely mistake of NumPy's default ddof=0 (also used by stage 08)."""
    n = len(samples)
    return _rescaled(samples, confidence, stats.t.ppf(0.5 + confidence / 2, n - 1) * np.sqrt((n - 1) / n))


def _no_root_n(samples, confidence):
    n = len(samples)
    return _rescaled(samples, confidence, stats.t.ppf(0.5 + confidence / 2, n - 1) * np.sqrt(n))


def few_trials(rng):
    """3 to 10 trials: here Student's t and the normal distribution differ most."""
    return [(np.round(rng.normal(400.0, 60.0, n), 1), 0.95) for n in (3, 5, 10)]


def paper_trials(rng):
    """100 trials, many at the 500-step cap, as Cart Pole's final performance."""
    return [(np.minimum(np.round(rng.normal(480.0, 40.0, 100)), 500.0), 0.95) for _ in range(2)]


def other_levels(rng):
    """90% and 99% intervals."""
    return [(np.round(rng.normal(300.0, 80.0, n), 1), level) for n, level in ((8, 0.9), (20, 0.99))]


_Z = Mistake(normal_interval, "with n trials the interval uses Student's t with n − 1 degrees of freedom, "
                      "t₀.₉₇₅,ₙ₋₁ (2.78 for n = 5), not the normal's z = 1.96: s/√n is itself estimated")
_Z_196 = Mistake(z_196_interval, _Z.hint)
_DF = Mistake(_n_degrees, "the t distribution has n − 1 degrees of freedom, not n")
_ONE_SIDED = Mistake(_one_sided, "a two-sided 95% interval uses the 97.5% quantile, t.ppf(0.5 + confidence / 2, "
                                 "n − 1), not t.ppf(confidence, n − 1)")
_POPULATION = Mistake(population_std_interval, "use the sample standard deviation s (np.std(samples, ddof=1)), not the "
                                       "population one (NumPy's default ddof=0)")
_STD_NOT_ERROR = Mistake(_no_root_n, "the interval is about the mean: its width uses the standard error s/√n, "
                                     "not the standard deviation s")
_LEVEL_IGNORED = Mistake(lambda samples, confidence: t_interval(samples, 0.95),
                         "use the confidence level you are given, not always 0.95")

t_confidence_interval = Task(
    name="t_confidence_interval",
    reference=t_interval,
    parameters=("samples", "confidence"),
    quantity="(mean, low, high)",
    where=lambda samples, confidence: f"for {len(samples)} trials at confidence {confidence:g}",
    checks=(
        Check("a few trials: Student's t with n − 1 degrees of freedom", few_trials,
              mistakes=(_Z, _Z_196, _DF, _ONE_SIDED, _POPULATION, _STD_NOT_ERROR), weight=2.0),
        Check("the paper's 100 trials", paper_trials,
              mistakes=(_Z, _Z_196, _ONE_SIDED, _POPULATION, _STD_NOT_ERROR)),
        Check("other confidence levels", other_levels, mistakes=(_LEVEL_IGNORED, _Z, _Z_196, _ONE_SIDED)),
    ),
)
