"""The compiled game step and the same code interpreted (NUMBA_DISABLE_JIT=1) play identical games."""

import json
import os
import subprocess
import sys
import textwrap

import numpy as np

from rlfd_teach.domains.mario import engine as e

N_STEPS = 3000

# A cramped level where random play meets every rule: blocks overhead, items, walkers and
# spikies on both sides, a gap, pipes, a staircase, a flag in reach.
SCRIPT = textwrap.dedent(f"""
    import json, sys
    import numpy as np
    from rlfd_teach import mario_bench as bench
    from rlfd_teach.domains.mario import levels
    cramped = levels.level_from_text('''
    ........................
    ....B?!B....o.o.........
    ........................
    ........................
    .w..M....s......w..X...|
    #########...P.....XX...|
    #########...P....XXX####
    ''', time_limit=150, start_mode="fire")
    out = {{}}
    for name, level in [("cramped", cramped), ("hard", levels.make_level(1, 3, length=40, start_mode="fire")),
                        ("paper", levels.make_level(0, 1))]:
        trace = np.zeros(({N_STEPS}, len(bench.TRACE_FIELDS)))
        episodes = bench.random_play(level, {N_STEPS}, 2024, trace)
        out[name] = [episodes, trace.tolist()]
    print(json.dumps(out))
""")


def run_script(disable_jit: bool) -> dict:
    env = dict(os.environ, NUMBA_DISABLE_JIT="1" if disable_jit else "0")
    completed = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr
    return json.loads(completed.stdout.strip().splitlines()[-1])


def test_compiled_and_interpreted_steps_agree_exactly():
    compiled, interpreted = run_script(False), run_script(True)
    assert compiled == interpreted
    # the games did happen: episodes ended, and random play scored kills, hurts and deaths
    rewards = np.concatenate([np.array(trace)[:, 0] for _, trace in compiled.values()])
    assert all(episodes > 3 for episodes, _ in compiled.values())
    for points in (e.STOMP_KILL_POINTS, e.FIRE_KILL_POINTS, -e.MODE_POINTS, e.DEATH_POINTS):
        assert np.any(np.abs(rewards - points) <= e.RUN_SPEED + 1), points
