"""run_trials: results, confidence intervals, the on-disk cache, demonstrations per trial, bad input."""

import dataclasses

import numpy as np
import pytest
from scipy import stats

from rlfd_teach.demos import hand_coded_cartpole, record
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.domains.mario.domain import MARIO
from rlfd_teach.experiments import run_trials, runner, t_interval
from rlfd_teach.learners.config import PAPER_LEARNER
from rlfd_teach.methods import PAPER_SIGMA, Method, rl, rlfd_hat, rlfd_shaping

DEMO_A = record(CARTPOLE, hand_coded_cartpole, 10, 0.05, seed=0)


@pytest.fixture
def isolated_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    return tmp_path / "results"


def test_t_interval_is_students_t():
    samples = np.array([3.0, 5.0, 4.0, 8.0, 6.0])
    mean, low, high = t_interval(samples)
    half = stats.t.ppf(0.975, 4) * samples.std(ddof=1) / np.sqrt(5)
    assert mean == pytest.approx(5.2) and high - mean == pytest.approx(half) and mean - low == pytest.approx(half)
    curves = np.array([[1.0, 2.0], [3.0, 6.0]])
    mean, low, high = t_interval(curves)
    np.testing.assert_allclose(mean, [2.0, 4.0])
    single_mean, single_low, _ = t_interval(np.array([[4.0, 5.0]]))
    np.testing.assert_array_equal(single_mean, [4.0, 5.0])
    assert np.all(np.isnan(single_low))


def test_results_hold_every_trial_and_episode(isolated_cache):
    results = run_trials("cartpole", rl(), n_trials=3, n_episodes=25, seed=1, progress=False)
    assert results.curves.shape == (3, 25) and results.final.shape == (3,) and results.final_explore.shape == (3,)
    assert np.all((results.curves >= 1) & (results.curves <= 500))
    mean, low, high = results.mean_curve()
    assert mean.shape == (25,) and np.all(low <= mean) and np.all(mean <= high)
    assert results.average_performance()[0] == pytest.approx(results.curves.mean())
    assert results.config["n_trials"] == 3 and results.config["seed"] == 1


def test_cached_trials_are_reused_and_corrupt_files_recomputed(isolated_cache, monkeypatch):
    first = run_trials("cartpole", rl(), n_trials=2, n_episodes=15, seed=3, progress=False)
    files = sorted(isolated_cache.glob("*.npz"))
    assert len(files) == 2

    def must_not_run(*args):
        raise AssertionError("a cached trial was recomputed")

    with monkeypatch.context() as patched:
        patched.setattr(runner, "run_trial", must_not_run)
        again = run_trials("cartpole", rl(), n_trials=2, n_episodes=15, seed=3, progress=False)
    np.testing.assert_array_equal(first.curves, again.curves)

    files[0].write_bytes(b"not a zip file")
    recomputed = run_trials("cartpole", rl(), n_trials=2, n_episodes=15, seed=3, progress=False)
    np.testing.assert_array_equal(first.curves, recomputed.curves)
    assert np.load(files[0])["curve"].shape == (15,)  # rewritten, whole
    assert not list(isolated_cache.glob("*.tmp"))  # no temporary files left behind


def test_a_different_configuration_is_not_served_from_the_cache(isolated_cache):
    short = run_trials("cartpole", rl(), n_trials=1, n_episodes=10, seed=5, progress=False)
    other_alpha = run_trials("cartpole", rl(), n_trials=1, n_episodes=10, seed=5, progress=False, alpha=0.5)
    assert len(list(isolated_cache.glob("*.npz"))) == 2
    assert short.config["learner"].alpha != other_alpha.config["learner"].alpha


def test_a_result_is_not_served_in_another_numeric_environment(isolated_cache, monkeypatch):
    from rlfd_teach.experiments import cache

    first = run_trials("cartpole", rl(), n_trials=1, n_episodes=10, seed=5, progress=False)
    assert len(list(isolated_cache.glob("*.npz"))) == 1
    here = cache.numeric_environment()
    assert {"machine", "libc", "numpy", "numpy simd", "numba", "llvmlite"} <= set(here)
    monkeypatch.setattr(cache, "numeric_environment", lambda: {**here, "numpy simd": "X86_V2"})  # a smaller CPU
    again = run_trials("cartpole", rl(), n_trials=1, n_episodes=10, seed=5, progress=False)
    assert len(list(isolated_cache.glob("*.npz"))) == 2  # computed again and kept apart, not read
    np.testing.assert_array_equal(first.curves, again.curves)  # (here the same numbers: one real machine)


def test_trial_i_uses_demonstration_i_mod_n(isolated_cache):
    demos = [record(CARTPOLE, hand_coded_cartpole, 20, 0.05, seed=s) for s in range(2)]
    results = run_trials("cartpole", rlfd_shaping(0.2), n_trials=4, n_episodes=3, demonstrations=demos, progress=False)
    digests = results.config["prior_sources"]
    assert digests == [demos[0].digest, demos[1].digest]
    assert digests[0] != digests[1]


@pytest.mark.parametrize(
    "kwargs, error, pattern",
    [
        ({"method": "RL"}, TypeError, "method must be a rlfd_teach.methods.Method"),
        ({"method": rlfd_shaping(0.2)}, ValueError, "pass demonstrations="),
        ({"n_trials": 0}, ValueError, r"n_trials must be an integer in \[1, inf\] \(got 0\)"),
        ({"n_jobs": 0}, ValueError, "n_jobs must be a positive number"),
        ({"bogus": 1}, ValueError, "unknown parameter.*bogus.*the spec has max_steps, reward; the learner has alpha"),
        ({"sigma": 0.5}, ValueError, r"unknown parameter\(s\) sigma of a cartpole trial: .*rlfd_shaping\(sigma="),
        ({"B": 2.0}, ValueError, r"rlfd_hat\(bonus="),
        ({"random_move_prob": 0.1}, ValueError,
         r"random_move_prob of a cartpole trial: .*record\(\.\.\., random_move_prob="),
        ({"demonstrations": [], "method": rlfd_shaping(0.2)}, ValueError, "demonstrations is empty"),
        ({"prior": np.zeros((7072, 12)), "method": rlfd_shaping(0.2)}, TypeError,
         "a cartpole prior source is a Demonstration, a Prior object"),
        ({"prior": [DEMO_A, 1.0], "method": rlfd_shaping(0.2)}, TypeError, "prior source is a Demonstration"),
        ({"n_jobs": -2}, ValueError, r"n_jobs must be an integer in \[-1, inf\] \(got -2\)"),
        ({"n_jobs": 1.5}, TypeError, "n_jobs must be an integer"),
        ({"epsilon": 2.0}, ValueError, r"epsilon must be in \[0, 1\] \(got 2\)"),
        ({"domain": "mountaincar"}, ValueError, "domain must be one of"),
    ],
)
def test_bad_input_is_a_clear_error(kwargs, error, pattern, isolated_cache):
    arguments = {"domain": "cartpole", "method": rl(), "n_trials": 1, "n_episodes": 2, "progress": False}
    arguments.update(kwargs)
    with pytest.raises(error, match=pattern):
        run_trials(arguments.pop("domain"), arguments.pop("method"), **arguments)


def test_method_validation():
    with pytest.raises(ValueError, match="prior=None"):
        Method("broken", initialise=True)
    with pytest.raises(ValueError, match="next_action must be one of"):
        Method("x", prior="demo_potential", shape=True, next_action="random")


def test_the_methods_own_the_priors_parameters():
    """σ, B and C live in the method, checked where they are given; the domains' parameters have none of them."""
    assert rlfd_shaping(PAPER_SIGMA["cartpole"]).params == {"sigma": 0.2} and PAPER_SIGMA["mario"] == 0.5
    assert rlfd_hat().params == {"B": 1.0, "C": 0.0}
    with pytest.raises(ValueError, match=r"sigma must be in \(0, inf\) \(got -0.2\); sigma is the variance"):
        rlfd_shaping(-0.2)
    with pytest.raises(TypeError, match="bonus must be a real number"):
        rlfd_hat(bonus="1")
    for part in (CARTPOLE.spec, MARIO.spec, *PAPER_LEARNER.values()):
        assert not {"sigma", "hat_bonus", "hat_rest", "B", "C"} & {f.name for f in dataclasses.fields(part)}
    with pytest.raises(ValueError, match="look_ahead=True without shape=True"):
        rlfd_shaping(0.2, shape=False, look_ahead=True)


def test_reproduce_and_run_trials_share_one_n_jobs_rule(tmp_path):
    from rlfd_teach.reproduce import reproduce

    with pytest.raises(ValueError, match="n_jobs must be a positive number of processes or -1"):
        reproduce("cartpole-fig1", tmp_path, n_jobs=0)


def test_the_progress_bar_counts_and_times_only_the_trials_that_run(isolated_cache):
    """Shared and cached trials leave the bar's total, so its rate and time left are those of the real work."""
    import io

    from rlfd_teach.experiments.backends import JoblibBackend
    from rlfd_teach.experiments.progress import TrialBar

    plan = runner.plan_trials("cartpole", rl(), n_trials=3, n_episodes=5)
    with TrialBar(6, "first run", file=io.StringIO()) as bar:
        runner.run_plans([plan, plan], JoblibBackend(1), bar)  # the same three trials twice: they run once
    assert (bar.n, bar.total, bar.reused) == (3, 3, 3)
    output = io.StringIO()
    with TrialBar(3, "rerun", file=output) as bar:
        runner.run_plans([plan], JoblibBackend(1), bar)  # every trial from the cache
    assert (bar.n, bar.total, bar.reused) == (0, 0, 3)
    assert "3 reused from the cache or shared" in output.getvalue()
