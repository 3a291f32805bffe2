"""Same seed, same numbers: compiled vs interpreted (NUMBA_DISABLE_JIT=1), one job vs two."""

import json
import os
import subprocess
import sys
import textwrap

import numpy as np

from rlfd_teach.experiments import run_trials
from rlfd_teach.methods import rl

SCRIPT = textwrap.dedent("""
    import json, sys
    from rlfd_teach.demos import hand_coded_cartpole, record
    from rlfd_teach.domains.cartpole import CARTPOLE
    from rlfd_teach.experiments import make_trial, run_trial
    from rlfd_teach.methods import lfd, rl, rlfd_hat, rlfd_shaping
    demo = record(CARTPOLE, hand_coded_cartpole, 40, 0.05, seed=4)
    out = {}
    for method in [rl(), rlfd_shaping(0.2), rlfd_shaping(0.2, next_action="greedy"), rlfd_shaping(0.2, look_ahead=True),
                   rlfd_hat(), lfd()]:
        source = None if method.prior is None else demo
        outcome = run_trial(make_trial("cartpole", method, source, n_episodes=6, eval_episodes=2, seed=12345,
                                       max_steps=60))
        out[repr(method)] = [outcome["curve"].tolist(), outcome["final"], outcome["final_explore"]]
    print(json.dumps(out))
""")


def run_script(disable_jit: bool) -> dict:
    env = dict(os.environ, NUMBA_DISABLE_JIT="1" if disable_jit else "0")
    completed = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr
    return json.loads(completed.stdout.strip().splitlines()[-1])


def test_compiled_and_interpreted_kernels_give_bit_identical_curves():
    compiled, interpreted = run_script(False), run_script(True)
    assert compiled == interpreted
    # the runs did real work: the curves are not trivially equal
    assert len({json.dumps(v) for v in compiled.values()}) >= 3


def test_one_job_and_two_jobs_give_identical_results():
    one = run_trials("cartpole", rl(), n_trials=4, n_episodes=30, seed=9, n_jobs=1, cache=False, progress=False)
    two = run_trials("cartpole", rl(), n_trials=4, n_episodes=30, seed=9, n_jobs=2, cache=False, progress=False)
    np.testing.assert_array_equal(one.curves, two.curves)
    np.testing.assert_array_equal(one.final, two.final)
    other_seed = run_trials("cartpole", rl(), n_trials=4, n_episodes=30, seed=10, cache=False, progress=False)
    assert not np.array_equal(one.curves, other_seed.curves)
