"""The claims' statistics: the demonstration as the unit, Holm's adjustment, TOST, the cluster bootstrap, power."""

import numpy as np
import pytest
from scipy import stats

from rlfd_teach.reproduce.claims import Claim, decide
from rlfd_teach.reproduce.statistics import (
    Sample,
    contrast,
    demonstration_of,
    equivalent,
    holm,
    non_inferior,
    resample_clusters,
    t_power,
    trial_level,
)


def test_holm_matches_a_hand_worked_example():
    # Sorted: 0.005, 0.01, 0.03, 0.04; times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04; running maximum: 0.02, 0.03, 0.06,
    # 0.06; back in the original order:
    np.testing.assert_allclose(holm([0.01, 0.04, 0.03, 0.005]), [0.03, 0.06, 0.06, 0.02])
    np.testing.assert_allclose(holm([0.5, 0.9]), [1.0, 1.0])  # 0.5 × 2 capped at 1; 0.9 × 1 raised to the max
    assert holm([]).size == 0


def test_holm_reproduces_a_published_example():
    """HDLSSkST's documented example of Holm (1979) at α = 0.05 rejects exactly the 3rd and 7th hypotheses."""
    p = [0.50, 0.01, 0.001, 0.69, 0.02, 0.05, 0.0025]
    assert (holm(p) < 0.05).astype(int).tolist() == [0, 0, 1, 0, 0, 0, 1]
    assert holm(p)[1] == pytest.approx(0.05)  # 0.01 × 5, the boundary: not rejected at α = 0.05


def test_holm_rejects_bad_p_values():
    with pytest.raises(ValueError, match="p_values must lie in"):
        holm([0.2, 1.5])


def test_trials_are_clustered_by_demonstration_index():
    assert demonstration_of(12, 4).tolist() == [0, 1, 2, 3] * 3
    assert demonstration_of(3, 10).tolist() == [0, 1, 2]  # fewer trials than demonstrations: one trial each
    sample = Sample.by_demonstration(np.arange(20.0), n_demos=10)
    np.testing.assert_array_equal(sample.means(), np.arange(10.0) + 5.0)  # trials d and d + 10
    with pytest.raises(ValueError, match="n_trials and n_demos"):
        demonstration_of(0, 10)


def clustered(rng, offset=0.0, between=10.0, within=1.0, n_demos=10, per=10):
    """Trials whose demonstration effects dominate: trial i uses demonstration i mod n_demos."""
    effects = rng.normal(offset, between, n_demos)
    return effects[demonstration_of(n_demos * per, n_demos)] + rng.normal(0, within, n_demos * per)


def test_welch_on_cluster_means_is_scipys_welch_test_on_the_per_demonstration_means():
    rng = np.random.default_rng(1)
    a = Sample.by_demonstration(clustered(rng, 3.0), source="A")
    b = Sample.by_demonstration(clustered(rng), source="B")
    result = contrast(a, b)
    expected = stats.ttest_ind(a.means(), b.means(), equal_var=False, alternative="greater")
    assert result["p"] == pytest.approx(expected.pvalue) and not result["paired"]
    assert result["clusters"] == [10, 10]
    low, high = expected.confidence_interval(0.95) if hasattr(expected, "confidence_interval") else (None, None)
    two_sided = stats.ttest_ind(a.means(), b.means(), equal_var=False).confidence_interval(0.95)
    assert result["ci95"] == pytest.approx([two_sided.low, two_sided.high])
    assert low is not None and high == np.inf


def test_arms_with_the_same_demonstrations_are_paired_by_demonstration():
    rng = np.random.default_rng(2)
    shared = rng.normal(0, 10, 10)[demonstration_of(100, 10)]  # the same demonstrations help both arms alike
    a = Sample.by_demonstration(shared + 1.0 + rng.normal(0, 1, 100), source="128 steps")
    b = Sample.by_demonstration(shared + rng.normal(0, 1, 100), source="128 steps")
    result = contrast(a, b)
    expected = stats.ttest_rel(a.means(), b.means(), alternative="greater")
    assert result["paired"] and result["df"] == 9 and result["p"] == pytest.approx(expected.pvalue)
    assert result["p"] < 1e-4 < contrast(Sample(a.values, a.clusters, "other"), b)["p"]  # pairing removes `shared`


def test_the_trial_level_test_counts_each_trial_and_is_overconfident_with_clustered_data():
    rng = np.random.default_rng(3)
    a, b = Sample.by_demonstration(clustered(rng, 6.0)), Sample.by_demonstration(clustered(rng))
    per_demonstration, per_trial = contrast(a, b), trial_level(a, b)
    assert per_trial["clusters"] == [100, 100]
    assert per_trial["p"] < per_demonstration["p"]
    assert np.diff(per_trial["ci95"])[0] < np.diff(per_demonstration["ci95"])[0] / 2


def test_cluster_tests_keep_their_level_where_trial_tests_do_not():
    """Under the null, with demonstration effects, the trial-level test rejects far more often than α."""
    rng = np.random.default_rng(4)
    pairs = [(Sample.by_demonstration(clustered(rng)), Sample.by_demonstration(clustered(rng))) for _ in range(400)]
    rejections = np.array([[contrast(a, b)["p"] < 0.05, trial_level(a, b)["p"] < 0.05] for a, b in pairs])
    per_demonstration, per_trial = rejections.mean(axis=0)
    assert per_demonstration < 0.09 and per_trial > 0.25


def test_a_contrast_with_a_smallest_effect_of_interest_or_a_ratio():
    rng = np.random.default_rng(5)
    a = Sample.by_demonstration(100 + rng.normal(0, 1, 100))
    b = Sample.by_demonstration(90 + rng.normal(0, 1, 100))
    assert contrast(a, b, shift=5)["p"] < 1e-6 and contrast(a, b, shift=15)["p"] > 0.99
    assert contrast(a, b, ratio=1.05)["p"] < 1e-6 and contrast(a, b, ratio=1.2)["p"] > 0.99
    one_sample = contrast(a, None, shift=110, alternative="less")
    assert one_sample["mean_b"] == 110 and one_sample["difference"] == pytest.approx(a.mean - 110)
    assert one_sample["p"] < 1e-6


def test_no_variance_at_all_decides_by_the_sign():
    cap = Sample.by_demonstration(np.full(20, 500.0))
    lower = Sample.by_demonstration(np.full(20, 499.0))
    assert contrast(cap, lower)["p"] == 0.0 and contrast(lower, cap)["p"] == 1.0
    assert contrast(cap, lower)["ci95"] == [1.0, 1.0]


def test_equivalence_needs_both_one_sided_tests_and_a_tight_interval():
    rng = np.random.default_rng(6)
    a = Sample.by_demonstration(1000 + rng.normal(0, 5, 100))
    near = Sample.by_demonstration(1010 + rng.normal(0, 5, 100))
    far = Sample.by_demonstration(1100 + rng.normal(0, 5, 100))
    noisy = Sample.by_demonstration(1000 + rng.normal(0, 400, 100))
    assert equivalent(a, near, 0.05)["p"] < 0.01  # within ±5% and precise: equivalent
    assert equivalent(a, far, 0.05)["p"] > 0.5  # 9% apart: not equivalent
    assert equivalent(a, noisy, 0.05)["p"] > 0.05  # a non-significant difference is not equivalence
    assert non_inferior(a, far, 0.05)["p"] > 0.5 and non_inferior(far, a, 0.05)["p"] < 0.01


def test_decide_adjusts_within_the_family_and_every_test_must_reject():
    def claim(number, *ps, conditions=None):
        tests = {f"t{k}": {"p": p} for k, p in enumerate(ps)}
        return Claim(number, "", "", None, tests=tests, conditions=conditions or {})

    claims = decide([claim(1, 0.01), claim(2, 0.02, 0.001), claim(3, 0.001, conditions={"threshold": False}),
                     claim(4)])
    assert [c.held for c in claims] == [True, True, False, None]
    # 0.001, 0.001, 0.01, 0.02 × 4, 3, 2, 1 = 0.004, 0.003, 0.02, 0.02; running maximum 0.004, 0.004, 0.02, 0.02
    assert claims[0].tests["t0"]["p_holm"] == pytest.approx(0.02)
    assert decide([claim(1, 0.03), claim(2, 0.04)])[1].held is False  # 0.04 alone would pass; Holm: 0.06


def test_the_cluster_bootstrap_is_seeded():
    first = resample_clusters(10, 5, np.random.default_rng(2015))
    again = resample_clusters(10, 5, np.random.default_rng(2015))
    assert first.shape == (5, 10) and first.min() >= 0 and first.max() < 10
    np.testing.assert_array_equal(first, again)


def test_t_power_agrees_with_a_simulation():
    rng = np.random.default_rng(7)
    n, effect = 10, 0.8
    rejections = np.mean([stats.ttest_1samp(rng.normal(effect, 1, n), 0, alternative="greater").pvalue < 0.05
                          for _ in range(4000)])
    assert t_power(effect, 1 / np.sqrt(n), n - 1) == pytest.approx(rejections, abs=0.03)
    assert t_power(0.0, 1.0, 9) == pytest.approx(0.05)


def test_one_demonstration_cannot_show_anything():
    """A single human's demonstration, reused in every trial: one cluster, so no test can reject."""
    one = Sample.by_demonstration(np.array([400.0, 420.0, 410.0]), n_demos=1)
    other = Sample.by_demonstration(np.array([100.0, 120.0, 110.0]), n_demos=1)
    result = contrast(one, other)
    assert result["p"] == 1.0 and result["clusters"] == [1, 1] and result["ci95"] == [-np.inf, np.inf]
    assert result["difference"] == pytest.approx(300.0)


def test_the_same_test_under_two_readings_is_one_hypothesis():
    def claim(p):
        return Claim(2, "", "", None, tests={"LfD poor": {"p": p, "difference": -97.5, "mean_a": 152.5, "mean_b": 250}})

    once = decide([claim(0.02)])[0].tests["LfD poor"]["p_holm"]
    repeated = decide([claim(0.02) for _ in range(5)])
    assert once == 0.02 and all(c.tests["LfD poor"]["p_holm"] == 0.02 for c in repeated)
