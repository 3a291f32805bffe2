"""How fast MiniMario runs: compiled engine steps per second, and Gymnasium API steps per second.

Benchmarks, not tests: the numbers depend on the machine.  Time is this
process's CPU time (``time.process_time``), so that other work on a shared
machine does not deflate the count of steps per second *of one core*.  The targets are
>= 1 million compiled steps per second on one core (a tabular learner adds
its own work on top) and >= 20,000 steps per second through ``gym.make``.

Examples
--------
>>> engine_steps_per_second(n_steps=100_000) > 0
True
"""

from __future__ import annotations

import time

import gymnasium as gym
import numpy as np
from numba import njit

from .domains.mario import abstraction, engine, levels
from .learners.policy import random_action
from .validation import check_int

TRACE_FIELDS = ("reward", "terminated", "truncated", "abstract_index", "x", "y")


@njit(cache=True)
def random_play(level, n_steps, seed, trace):
    """Play uniformly random actions for ``n_steps`` ticks, starting a new game after each episode.

    Each tick also computes the abstract state, as a tabular learner would.

    Parameters
    ----------
    level : Level
    n_steps : int
    seed : int
        Seeds NumPy's (and numba's) legacy generator once.
    trace : float64 array (n_steps, 6) or (0, 6)
        If it has ``n_steps`` rows, row t receives ``TRACE_FIELDS`` after tick t.

    Returns
    -------
    int
        The number of episodes that ended.
    """
    np.random.seed(seed)
    record = trace.shape[0] == n_steps
    state = engine.new_game(level)
    episodes = 0
    for t in range(n_steps):
        reward, terminated, truncated = engine.step(level, state, random_action(engine.N_ACTIONS))
        index = abstraction.abstract_index(state)
        if record:
            trace[t, 0], trace[t, 1], trace[t, 2] = reward, terminated, truncated
            trace[t, 3], trace[t, 4], trace[t, 5] = index, state.mario[engine.X], state.mario[engine.Y]
        if terminated or truncated:
            episodes += 1
            state = engine.new_game(level)
    return episodes


def engine_steps_per_second(n_steps: int = 5_000_000, seed: int = 0, level: levels.Level | None = None) -> float:
    """Compiled steps per second of :func:`random_play` (after a warm-up that compiles it).

    Parameters
    ----------
    n_steps : int
        Ticks to time.
    seed : int
    level : Level, optional
        Default ``make_level(seed=0, difficulty=1)``.
    """
    n_steps = check_int("n_steps", n_steps, 1)
    level = levels.make_level(0, 1) if level is None else level
    no_trace = np.empty((0, len(TRACE_FIELDS)))
    random_play(level, 1000, seed, no_trace)
    start = time.process_time()
    random_play(level, n_steps, seed, no_trace)
    return n_steps / (time.process_time() - start)


def gym_steps_per_second(n_steps: int = 100_000, seed: int = 0, **env_kwargs) -> float:
    """Steps per second through ``gym.make("rlfd_teach/MiniMario-v0", **env_kwargs)`` with random actions."""
    n_steps = check_int("n_steps", n_steps, 1)
    env = gym.make("rlfd_teach/MiniMario-v0", **env_kwargs)
    actions = np.random.default_rng(seed).integers(0, engine.N_ACTIONS, n_steps).tolist()
    env.reset(seed=seed)
    env.step(actions[0])
    start = time.process_time()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return n_steps / (time.process_time() - start)


def bench_mario(engine_steps: int = 5_000_000, gym_steps: int = 100_000) -> dict:
    """Both measurements as a dict (the shape ``rlfd-teach bench --suite`` reports)."""
    return {"engine_steps_per_s": engine_steps_per_second(engine_steps),
            "gym_steps_per_s": gym_steps_per_second(gym_steps)}


if __name__ == "__main__":
    for name, value in bench_mario().items():
        print(f"{name}: {value:,.0f}")
