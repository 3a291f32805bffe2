"""Statistics at the unit of the design: the demonstration, not the trial that reuses it.

"For each type, we generated 10 distinct demonstrations, each of which is used in 10 distinct
trials. All experiments are therefore averaged over 100 trials" (paper, section 5).  Trial i of an
arm uses demonstration i mod k (k = min(10, n_trials)), and most of the variance lies *between*
demonstrations, so 100 trials are about 10 independent observations, not 100.  Every test here
works on **cluster means**: one number per demonstration (the mean of its trials).  An arm that uses
no demonstration (RL) has independent trials, and each trial is its own cluster.

* :func:`contrast` tests mean(a) − ratio · mean(b) − shift against 0 (a one-sided t-test).  When both
  arms used the *same* demonstrations (the same ``source``), the test is paired by demonstration: a
  one-sample t-test of the k per-demonstration differences (k − 1 degrees of freedom).  Otherwise it
  is Welch's t-test on the two arms' cluster means (Welch–Satterthwaite degrees of freedom).
  ``ratio`` and ``shift`` express a smallest effect of interest or an equivalence margin as a
  linear contrast, so the test is exact for it.
* :func:`non_inferior` and :func:`equivalent` are the one-sided and two one-sided (TOST) tests of a
  relative margin; :func:`holm` is Holm's (1979) step-down adjustment for a family of tests.
* :func:`resample_clusters` is the cluster bootstrap (demonstrations drawn with replacement, fixed
  seed), for the probability that a threshold verdict holds.

Pure NumPy and SciPy: nothing of the package is imported here.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy import stats

#: Every test's level, and the two-sided confidence of every interval (1 − α).
ALPHA = 0.05


def demonstration_of(n_trials: int, n_demos: int = 10) -> np.ndarray:
    """Which demonstration each trial used: trial i used demonstration i mod min(n_demos, n_trials)."""
    if n_trials < 1 or n_demos < 1:
        raise ValueError(f"n_trials and n_demos must be at least 1 (got n_trials={n_trials!r}, "
                         f"n_demos={n_demos!r})")
    return np.arange(n_trials) % min(n_demos, n_trials)


@dataclass(frozen=True)
class Sample:
    """One arm's per-trial values, the cluster (demonstration) of each trial and which demonstrations.

    ``source`` names the demonstrations (e.g. ``"cartpole, 128 steps"``): two samples with the same
    source and the same clusters used the same demonstrations, and are compared paired.  ``None``
    means independent trials (each its own cluster).
    """

    values: np.ndarray
    clusters: np.ndarray
    source: object = None

    @classmethod
    def by_demonstration(cls, values, n_demos: int = 10, source=None) -> Sample:
        """Trials of an arm that used demonstration i mod n_demos in trial i."""
        values = np.asarray(values, dtype=float).ravel()
        return cls(values, demonstration_of(values.size, n_demos), source)

    @classmethod
    def independent(cls, values) -> Sample:
        """Trials that share nothing (an arm without demonstrations, or a demonstrator's own runs)."""
        values = np.asarray(values, dtype=float).ravel()
        return cls(values, np.arange(values.size), None)

    def means(self) -> np.ndarray:
        """One mean per cluster, in the order of the cluster ids."""
        ids, inverse = np.unique(self.clusters, return_inverse=True)
        return np.bincount(inverse, weights=self.values) / np.bincount(inverse)

    @property
    def mean(self) -> float:
        """The mean of the cluster means (the trial mean when every cluster has as many trials)."""
        return float(self.means().mean())

    def trial_level(self) -> Sample:
        """The same values with every trial its own cluster: the pseudo-replicated analysis, for comparison."""
        return Sample.independent(self.values)


def _paired(a: Sample, b: Sample | None) -> bool:
    return (b is not None and a.source is not None and a.source == b.source
            and np.array_equal(a.clusters, b.clusters))


def _t_parts(a: Sample, b: Sample | None, ratio: float, shift: float) -> tuple[float, float, float]:
    """The estimate of mean(a) − ratio·mean(b) − shift, its standard error and degrees of freedom."""
    if b is None:
        means = a.means()
        return float(means.mean() - shift), float(means.std(ddof=1) / np.sqrt(means.size)), means.size - 1.0
    if _paired(a, b):
        differences = a.means() - ratio * b.means() - shift
        return (float(differences.mean()), float(differences.std(ddof=1) / np.sqrt(differences.size)),
                differences.size - 1.0)
    ma, mb = a.means(), ratio * b.means()
    va, vb = ma.var(ddof=1) / ma.size, mb.var(ddof=1) / mb.size
    se2 = va + vb
    df = se2**2 / (va**2 / (ma.size - 1) + vb**2 / (mb.size - 1)) if se2 > 0 else np.inf
    return float(ma.mean() - mb.mean() - shift), float(np.sqrt(se2)), float(df)


def contrast(a: Sample, b: Sample | None = None, *, ratio: float = 1.0, shift: float = 0.0,
             alternative: str = "greater") -> dict:
    """One-sided t-test of mean(a) − ratio · mean(b) − shift > 0 (or < 0), on cluster means.

    Parameters
    ----------
    a, b : Sample
        The two arms (``b=None``: a one-sample test of mean(a) − shift; ``mean_b`` is then ``shift``).
    ratio, shift : float
        The contrast: ``ratio = 1.1`` asks whether a beats b by 10% of b's mean, ``shift = 5``
        whether a beats b by 5 units (a smallest effect of interest).
    alternative : {"greater", "less"}
        The direction the claim asserts.

    Returns
    -------
    dict
        ``mean_a``, ``mean_b``, ``difference`` (mean_a − mean_b) and its two-sided ``ci95``
        (same pairing and degrees of freedom), ``t``, ``df``, one-sided ``p``, ``clusters`` (per arm),
        ``paired``.  With no variance at all, p is 0 or 1 by the sign of the contrast; with a single
        cluster in an arm (one demonstration) p is 1 and the interval unbounded: nothing can be shown.
    """
    if alternative not in ("greater", "less"):
        raise ValueError(f"alternative must be 'greater' or 'less' (got {alternative!r})")
    mean_b = float(b.mean) if b is not None else shift
    clusters = [int(a.means().size), int(b.means().size) if b is not None else 0]
    if min(clusters[:2 if b is not None else 1]) < 2:
        # One demonstration (e.g. a single human's): no test at the demonstration level can reject.
        difference = a.mean - mean_b
        return {"mean_a": a.mean, "mean_b": mean_b, "difference": difference, "ci95": [-np.inf, np.inf],
                "t": float("nan"), "df": 0.0, "p": 1.0, "clusters": clusters, "paired": _paired(a, b)}
    estimate, se, df = _t_parts(a, b, ratio, shift)
    difference, diff_se, diff_df = _t_parts(a, b, 1.0, shift if b is None else 0.0)
    sign = 1.0 if alternative == "greater" else -1.0
    if se == 0 or not np.isfinite(se):
        t = sign * np.inf if estimate * sign > 0 else -sign * np.inf
        p = 0.0 if estimate * sign > 0 else 1.0
    else:
        t = estimate / se
        p = float(stats.t.sf(sign * t, df))
    half = 0.0 if diff_se == 0 else float(stats.t.ppf(1 - ALPHA / 2, diff_df) * diff_se)
    return {"mean_a": a.mean, "mean_b": mean_b, "difference": difference,
            "ci95": [difference - half, difference + half], "t": float(t), "df": float(df), "p": p,
            "clusters": clusters, "paired": _paired(a, b)}


def trial_level(a: Sample, b: Sample | None = None, **contrast_args) -> dict:
    """The same contrast with every trial counted as independent: the pseudo-replicated figure, for comparison."""
    return contrast(a.trial_level(), None if b is None else b.trial_level(), **contrast_args)


def non_inferior(a: Sample, b: Sample, margin: float) -> dict:
    """One-sided test that mean(a) > (1 − margin) · mean(b): a is no worse than b by more than ``margin``."""
    return contrast(a, b, ratio=1.0 - margin)


def equivalent(a: Sample, b: Sample, margin: float) -> dict:
    """TOST: mean(a) > (1 − margin)·mean(b) and mean(a) < (1 + margin)·mean(b); p is the larger one-sided p."""
    lower, upper = contrast(a, b, ratio=1.0 - margin), contrast(a, b, ratio=1.0 + margin, alternative="less")
    return {**lower, "t": [lower["t"], upper["t"]], "df": [lower["df"], upper["df"]],
            "p": max(lower["p"], upper["p"]), "margin": margin}


def holm(p_values) -> np.ndarray:
    """Holm's (1979) step-down adjusted p-values: the i-th smallest is max over j ≤ i of (m − j + 1) p₍ⱼ₎, ≤ 1.

    Rejecting every hypothesis whose adjusted p is below α controls the family-wise error rate at α.

    >>> holm([0.01, 0.04, 0.03, 0.005]).tolist()
    [0.03, 0.06, 0.06, 0.02]
    """
    p = np.asarray(p_values, dtype=float).ravel()
    if np.isnan(p).any() or (p < 0).any() or (p > 1).any():
        raise ValueError(f"p_values must lie in [0, 1] (got {p.tolist()!r})")
    order = np.argsort(p, kind="stable")
    steps = (p.size - np.arange(p.size)) * p[order]
    adjusted = np.empty_like(p)
    adjusted[order] = np.minimum(1.0, np.maximum.accumulate(steps))
    return adjusted


def resample_clusters(n_clusters: int, n_boot: int, rng: np.random.Generator, size: int | None = None) -> np.ndarray:
    """``n_boot`` cluster-bootstrap draws: each row, ``size`` cluster indices drawn with replacement.

    ``size`` defaults to ``n_clusters``; a larger one simulates a replication with that many clusters drawn
    from the observed ones.
    """
    return rng.integers(0, n_clusters, size=(n_boot, n_clusters if size is None else size))


def t_power(effect: float, se_unit: float, df: float, *, alpha: float = ALPHA) -> float:
    """Power of a one-sided t-test whose contrast has true value ``effect`` and standard error ``se_unit``.

    The non-central t: P(T > t₁₋α) with T ~ t(df, effect / se_unit).
    """
    if se_unit <= 0:
        return 1.0 if effect > 0 else 0.0
    with warnings.catch_warnings():  # the non-central t warns when it is certain (power 0 or 1)
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(stats.nct.sf(stats.t.ppf(1 - alpha, df), df, effect / se_unit))
