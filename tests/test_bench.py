"""``rlfd-teach bench`` reports what it measured (small workloads here; the speed targets live in the benchmark)."""

import json

import pytest

from rlfd_teach.cli import main


def test_bench_json_reports_both_learners_and_their_ratio(capsys):
    assert main(["bench", "--json", "--reference-episodes", "2", "--kernel-episodes", "20"]) == 0
    measured = json.loads(capsys.readouterr().out)
    assert set(measured) >= {"reference_steps_per_s", "kernel_steps_per_s", "speedup"}
    assert measured["reference_steps_per_s"] > 0 and measured["kernel_steps_per_s"] > 0
    assert measured["speedup"] == measured["kernel_steps_per_s"] / measured["reference_steps_per_s"]


def test_bench_text_output(capsys):
    assert main(["bench", "--reference-episodes", "1", "--kernel-episodes", "5"]) == 0
    assert "kernel_steps_per_s" in capsys.readouterr().out


def test_the_sweep_suite_reports_trials_per_core():
    """Without its Dask half (a LocalCluster costs more CPU than the suite should; test_distributed covers Dask)."""
    from rlfd_teach.bench import bench_sweep

    measured = bench_sweep(n_trials=1, n_episodes=3, n_jobs=1, dask=False, repeats=1)
    assert set(measured) == {"sweep_trials_per_s_per_core[default]", "sweep_trials_per_s_per_core[cap 10000]",
                             "sweep_wall_s[joblib, 1 jobs]"}
    assert all(value > 0 for value in measured.values())


def test_fig2_bench_estimates_every_learner_from_timed_trials():
    from rlfd_teach.bench import bench_fig2

    measured = bench_fig2(n_trials=1, n_episodes=3, lengths=(2, 8))
    learners = ["RL", "RLfD (shaping)", "RLfD (HAT)", "LfD", "RLfD (shaping, look-ahead)"]
    assert sorted(k for k in measured if k.startswith("fig2_cpu_s[") and "paper" not in k) == sorted(
        f"fig2_cpu_s[{label}]" for label in learners)
    assert all(measured[f"fig2_cpu_s[{label}]"] > 0 for label in learners)
    total = measured["fig2_cpu_s[paper scale, estimated]"]
    assert total == pytest.approx(sum(measured[f"fig2_cpu_s[{label}]"] for label in learners))
    assert measured["fig2_trials_timed"] == 1 + 4 * 2


def test_fig2_bench_rejects_a_trial_count_beyond_the_papers():
    from rlfd_teach.bench import bench_fig2

    with pytest.raises(ValueError, match="n_trials"):
        bench_fig2(n_trials=101)
