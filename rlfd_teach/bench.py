"""``rlfd-teach bench``: measured speeds, never asserted in unit tests.

The default benchmark times, in one run and on the same workload (plain Q(λ)
with the paper's Cart Pole parameters), the straightforward pure-Python learner
of :mod:`rlfd_teach.learners.reference` stepping ``gymnasium.make("CartPole-v1")``
and the compiled kernel, and reports agent-steps/s for each and their ratio.
``--suite`` selects further benchmarks.
"""

from __future__ import annotations

import dataclasses
import json
import time

import numpy as np

from .c45 import C45Classifier
from .demonstrators.cartpole import train_cartpole_demonstrator
from .demos import PAPER_RANDOM_MOVE_PROB, record
from .domains.cartpole import CARTPOLE
from .experiments.agents import run_trial
from .experiments.backends import trial_backend
from .experiments.runner import run_trials
from .experiments.trial import make_trial
from .grading.bench import bench_grading
from .learners.reference import run_reference_q_lambda
from .mario_bench import bench_mario
from .methods import PAPER_SIGMA, paper_methods, rl, rlfd_shaping
from .priors.bench import time_kdtree_query
from .reproduce.cartpole import FIGURE1_LENGTH, FIGURE2_LENGTHS, Scale, cartpole_demonstrations, figure_methods
from .reproduce.mario import bench_mario_learning
from .reproduce.sensitivity import DEFAULT, Sweep
from .validation import check_int


def _kernel_steps_per_s(n_episodes: int, seed: int = 0) -> float:
    run_trial(make_trial("cartpole", rl(), n_episodes=2, eval_episodes=0, seed=seed))  # compile (or load) first
    start = time.perf_counter()
    curve = run_trial(make_trial("cartpole", rl(), n_episodes=n_episodes, eval_episodes=0, seed=seed))["curve"]
    return float(curve.sum() / (time.perf_counter() - start))


def bench_kernel(reference_episodes: int = 40, kernel_episodes: int = 2000) -> dict:
    """Pure-Python reference vs compiled kernel, plain Cart Pole Q(λ), one core."""
    start = time.perf_counter()
    steps = run_reference_q_lambda(reference_episodes)
    reference = float(steps.sum() / (time.perf_counter() - start))
    kernel = _kernel_steps_per_s(kernel_episodes)
    return {"reference_steps_per_s": reference, "kernel_steps_per_s": kernel, "speedup": kernel / reference}


def bench_shaping(n_episodes: int = 1000, length: int = 128) -> dict:
    """Plain Q(λ) vs RLfD (shaping) (Φᴰ of a 128-step demonstration, init + shape), same run, one core."""
    demo = record(CARTPOLE, train_cartpole_demonstrator(), length, PAPER_RANDOM_MOVE_PROB, seed=1)
    method = rlfd_shaping(PAPER_SIGMA["cartpole"])
    run_trial(make_trial("cartpole", method, demo, n_episodes=2, eval_episodes=0))
    start = time.perf_counter()
    curve = run_trial(make_trial("cartpole", method, demo, n_episodes=n_episodes, eval_episodes=0))["curve"]
    shaping = float(curve.sum() / (time.perf_counter() - start))
    plain = _kernel_steps_per_s(n_episodes)
    return {"plain_steps_per_s": plain, "shaping_steps_per_s": shaping, "shaping_over_plain": shaping / plain}


def bench_kdtree() -> dict:
    """Φᴰ's exact nearest-neighbour query (k-d tree, 4-D): 128 vs 4096 demonstrated samples."""
    small, large = time_kdtree_query(128), time_kdtree_query(4096)
    return {"kdtree_query_ns_128": small * 1e9, "kdtree_query_ns_4096": large * 1e9, "kdtree_ratio": large / small}


def bench_c45(n_samples: int = 4096) -> dict:
    """Fitting C4.5 on a Cart-Pole-like demonstration of ``n_samples`` steps with 5% random actions."""
    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, (n_samples, 4)) * [2.4, 3.0, 0.21, 3.5]
    y = (X[:, 2] + 0.3 * X[:, 3] + 0.05 * X[:, 1] > 0).astype(int)
    flip = rng.random(n_samples) < 0.05
    y[flip] = 1 - y[flip]
    start = time.perf_counter()
    C45Classifier().fit(X, y)
    return {"c45_fit_s_4096": time.perf_counter() - start}


def bench_fig1(n_trials: int = 100, n_episodes: int = 1000, n_jobs: int = 2) -> dict:
    """Figure 1 at paper scale, no cache: wall time of each arm and in all, on ``n_jobs`` cores."""
    demonstrations = cartpole_demonstrations(FIGURE1_LENGTH, Scale(n_trials=n_trials))
    measured = {}
    for label, method in paper_methods("cartpole").items():
        run_trials("cartpole", method, n_trials=n_jobs, n_episodes=2, demonstrations=demonstrations,
                   cache=False, progress=False, n_jobs=n_jobs)  # warm the workers (compile, fit trees)
        start = time.perf_counter()
        run_trials("cartpole", method, n_trials=n_trials, n_episodes=n_episodes, demonstrations=demonstrations,
                   n_jobs=n_jobs, cache=False, progress=False)
        measured[f"fig1_wall_s[{label}]"] = time.perf_counter() - start
    measured["fig1_wall_s[all]"] = sum(measured.values())
    return measured


def bench_fig2(n_trials: int = 4, n_episodes: int = 1000, lengths=None) -> dict:
    """Figure 2's cost in CPU-seconds at paper scale, estimated from ``n_trials`` trials of each point.

    Figure 2 at paper scale is 100 trials of RL and 100 of each of its four learners (shaping,
    shaping with look-ahead, HAT, LfD) at each of 13 lengths: 5,300 trials of 1000 episodes.  Here
    every point's first ``n_trials`` trials (the paper's seeds, so its first demonstrations) run
    on one core in this process, without the cache, and their process CPU time, scaled by
    100 / ``n_trials``, estimates the paper-scale run.  Compiling, recording the demonstrations
    and fitting the trees happen before the timing.  The estimate is per point, so a learner's
    cost at each length is reported too (``fig2_cpu_s[label]``, summed over lengths).
    """
    n_trials = check_int("n_trials", n_trials, 1, 100)
    methods = figure_methods()
    scale = Scale()  # the paper's: its seeds and its demonstrations
    points = [("RL", None)] + [(label, length) for length in (FIGURE2_LENGTHS if lengths is None else lengths)
                               for label in methods if label != "RL"]
    demonstrations = {length: cartpole_demonstrations(length, scale) for _, length in points if length}
    cpu = {label: 0.0 for label in methods}
    for label, length in points:
        options = dict(seed=scale.seed, demonstrations=demonstrations.get(length), cache=False, progress=False)
        run_trials("cartpole", methods[label], n_trials=1, n_episodes=2, **options)  # compile, fit the tree
        start = time.process_time()
        run_trials("cartpole", methods[label], n_trials=n_trials, n_episodes=n_episodes, **options)
        cpu[label] += (time.process_time() - start) * scale.n_trials / n_trials
    measured = {f"fig2_cpu_s[{label}]": seconds for label, seconds in cpu.items()}
    measured["fig2_cpu_s[paper scale, estimated]"] = sum(cpu.values())
    measured["fig2_trials_timed"] = n_trials * len(points)
    return measured


def bench_sweep(n_trials: int = 10, n_episodes: int = 200, n_jobs: int = 2, dask: bool = True,
                repeats: int = 3) -> dict:
    """The sensitivity sweep's cost: trials per second per core, and Dask's overhead against joblib.

    One reading's trials (RL, and shaping, HAT and LfD at each of the study's lengths), no cache:
    first on one core in this process (the default reading, and the 10,000-step cap with its step
    budget), then the default on ``n_jobs`` joblib processes and on a Dask LocalCluster of
    ``n_jobs`` workers.  Each is warmed by one untimed batch of the same trials (every worker has
    then compiled its kernels and fitted its trees), then timed ``repeats`` times; the best time
    counts, as on a shared machine only the best is free of other jobs.  ``dask=False`` skips the
    cluster.  The overhead is Dask's wall time over joblib's, minus 1.
    """
    scale = Scale(n_trials=n_trials, n_episodes=n_episodes, n_jobs=n_jobs)

    def best_time(backend, reading=DEFAULT) -> tuple[float, int]:
        sweep = Sweep(scale, backend, None, cache=False)
        for length in (2, 8, 128, 2048):  # record the demonstrations outside the timing
            sweep.demonstrations(reading.demonstrator, length)
        walls = []
        for _ in range(1 + repeats):  # the first batch warms every worker up
            start = time.perf_counter()
            results = sweep.run([reading])[reading]
            walls.append(time.perf_counter() - start)
        n = results["RL"].n_trials + sum(r.n_trials for label, rs in results.items() if label != "RL" for r in rs)
        return min(walls[1:]), n

    measured = {}
    with trial_backend(None, 1) as backend:
        wall, n = best_time(backend)
        measured["sweep_trials_per_s_per_core[default]"] = n / wall
        wall, n = best_time(backend, dataclasses.replace(DEFAULT, cap=10_000))
        measured["sweep_trials_per_s_per_core[cap 10000]"] = n / wall
    with trial_backend(None, n_jobs) as backend:
        joblib_wall, _ = best_time(backend)
    measured[f"sweep_wall_s[joblib, {n_jobs} jobs]"] = joblib_wall
    if dask:
        with trial_backend("local", n_jobs) as backend:
            dask_wall, _ = best_time(backend)
        measured[f"sweep_wall_s[dask, {n_jobs} workers]"] = dask_wall
        measured["sweep_dask_overhead"] = dask_wall / joblib_wall - 1
    return measured


#: The benchmarks: name -> a function returning a dict of measurements.
SUITES = {
    "kernel": bench_kernel,
    "shaping": bench_shaping,
    "kdtree": bench_kdtree,
    "c45": bench_c45,
    "fig1": bench_fig1,
    "fig2": bench_fig2,
    "sweep": bench_sweep,
    "mario": bench_mario,
    "mario-learning": bench_mario_learning,
    "grading": bench_grading,
}


def run_suite(name: str, **options) -> dict:
    """Run the benchmark suite ``name`` with ``options``; returns its measurements."""
    return SUITES[name](**options)


def register(subparsers) -> None:
    """Add the ``bench`` command to the ``rlfd-teach`` command line."""
    parser = subparsers.add_parser("bench", help="measure the speed of the kernels (numbers, not pass/fail)")
    parser.add_argument("--suite", action="append", choices=sorted(SUITES),
                        help="benchmark(s) to run (default: kernel); repeat for several")
    parser.add_argument("--json", action="store_true", help="print the measurements as JSON")
    parser.add_argument("--reference-episodes", type=int, default=40, metavar="N",
                        help="episodes of the pure-Python reference learner (kernel suite; default 40)")
    parser.add_argument("--kernel-episodes", type=int, default=2000, metavar="N",
                        help="episodes of the compiled kernel (kernel suite; default 2000)")
    parser.add_argument("--fig2-trials", type=int, default=4, metavar="N",
                        help="trials timed per point of Figure 2 (fig2 suite; 1 to 100, default 4)")
    parser.set_defaults(func=main)


def main(args) -> int:
    """``rlfd-teach bench``: run the chosen suites and print their numbers (or JSON)."""
    measurements = {}
    options = {"kernel": {"reference_episodes": args.reference_episodes, "kernel_episodes": args.kernel_episodes},
               "fig2": {"n_trials": args.fig2_trials}}
    for name in args.suite or ["kernel"]:
        measurements.update(run_suite(name, **options.get(name, {})))
    if args.json:
        print(json.dumps(measurements, indent=2))
    else:
        for key, value in measurements.items():
            print(f"{key:>28}: {value:,.1f}" if isinstance(value, float) else f"{key:>28}: {value}")
    return 0
