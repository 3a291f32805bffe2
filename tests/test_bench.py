"""``rlfd-teach bench`` reports what it measured (small workloads here; the speed targets live in the benchmark)."""

import json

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

    measured = bench_sweep(n_trials=1, n_episodes=3, n_jobs=1, dask=False)
    assert set(measured) == {"sweep_trials_per_s_per_core[default]", "sweep_trials_per_s_per_core[cap 10000]",
                             "sweep_wall_s[joblib, 1 jobs]"}
    assert all(value > 0 for value in measured.values())
