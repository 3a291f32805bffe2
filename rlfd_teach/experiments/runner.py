"""Run N seeded trials of a method: in parallel, cached, with a progress bar.

Determinism: trial i draws all its randomness from
``SeedSequence(seed).spawn(n_trials)[i]``, so its numbers do not depend on how
many jobs run or in which order they finish.  Trial i uses demonstration
``i mod len(demonstrations)`` -- with the paper's 100 trials and 10
demonstrations, each demonstration is used in 10 trials (section 5).
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib
import json

import numpy as np

from ..domains import get_domain
from ..methods import Method
from ..validation import check_int, check_n_jobs
from . import cache as result_cache
from .backends import JoblibBackend, current_backend
from .progress import TrialBar, count_reused
from .results import Results

#: The function that runs one trial of each domain, imported on first use.
TRIAL_RUNNERS = {
    "cartpole": "rlfd_teach.experiments.cartpole:run_trial",
    "mario": "rlfd_teach.experiments.mario:run_trial",
}


def trial_runner(domain_name: str):
    """The function that runs one trial of ``domain_name``, imported on first use."""
    module, _, function = TRIAL_RUNNERS[domain_name].partition(":")
    return getattr(importlib.import_module(module), function)


def trial_seeds(seed: int, n_trials: int) -> list[int]:
    """One 32-bit kernel seed per trial, spawned from ``seed``."""
    return [int(child.generate_state(1)[0]) for child in np.random.SeedSequence(seed).spawn(n_trials)]


def demonstration_digest(demonstration) -> str | None:
    """SHA-256 of a demonstration's arrays and metadata (what a cached trial depends on)."""
    if demonstration is None:
        return None
    digest = hashlib.sha256(json.dumps(demonstration.metadata, sort_keys=True).encode())
    for array in (demonstration.states, demonstration.actions, demonstration.episode_starts):
        digest.update(np.ascontiguousarray(array).tobytes())
    return digest.hexdigest()


def _trial_config(domain_name, method, demonstration, params, n_episodes, eval_episodes, seed) -> dict:
    return {
        "domain": domain_name,
        "method": dataclasses.asdict(method),
        "params": dataclasses.asdict(params),
        "n_episodes": n_episodes,
        "eval_episodes": eval_episodes,
        "seed": seed,
        "demonstration": demonstration_digest(demonstration),
    }


def _expected_shapes(n_episodes: int) -> dict[str, tuple]:
    return {"curve": (n_episodes,), "final": (), "final_explore": ()}


def _job_key(job) -> str:
    """The cache key of a trial job (the arguments of :func:`_run_one`)."""
    return result_cache.config_key(_trial_config(*job[:-1]))


def _cached(job, key: str) -> dict | None:
    """The stored outcome of a trial job, or None (also when the job does not use the cache)."""
    return result_cache.load(key, _expected_shapes(job[4])) if job[-1] else None


def _run_one(domain_name, method, demonstration, params, n_episodes, eval_episodes, seed, use_cache):
    """One trial, served from the cache when it is there, stored in it when computed (runs on any worker)."""
    job = (domain_name, method, demonstration, params, n_episodes, eval_episodes, seed, use_cache)
    key = _job_key(job)
    stored = _cached(job, key)
    if stored is not None:
        return stored
    outcome = trial_runner(domain_name)(method, demonstration, params, n_episodes, eval_episodes, seed)
    outcome = {name: np.asarray(outcome[name], dtype=np.float64) for name in _expected_shapes(n_episodes)}
    if use_cache:
        result_cache.store(key, outcome)
    return outcome


@dataclasses.dataclass(frozen=True)
class TrialPlan:
    """The validated trials of one :func:`run_trials` call, before they run (see :func:`plan_trials`)."""

    domain_name: str
    method: Method
    params: object
    n_trials: int
    n_episodes: int
    eval_episodes: int
    seed: int
    demonstrations: list
    cache: bool

    @property
    def jobs(self) -> list[tuple]:
        """The arguments of :func:`_run_one` for trial 0, 1, ..., n_trials - 1."""
        demos = self.demonstrations
        return [(self.domain_name, self.method, demos[i % len(demos)], self.params, self.n_episodes,
                 self.eval_episodes, trial_seed, self.cache)
                for i, trial_seed in enumerate(trial_seeds(self.seed, self.n_trials))]

    def results(self, outcomes: list[dict]) -> Results:
        """The :class:`Results` of these trials from their outcomes (in trial order)."""
        return Results(
            curves=np.stack([outcome["curve"] for outcome in outcomes]),
            final=np.array([outcome["final"] for outcome in outcomes]),
            final_explore=np.array([outcome["final_explore"] for outcome in outcomes]),
            config={
                "domain": self.domain_name, "method": self.method, "params": self.params, "n_trials": self.n_trials,
                "n_episodes": self.n_episodes, "eval_episodes": self.eval_episodes, "seed": self.seed,
                "demonstrations": [demonstration_digest(d) for d in self.demonstrations],
            },
        )


def plan_trials(domain, method: Method, n_trials: int = 10, n_episodes: int | None = None, *, seed: int = 0,
                demonstrations=None, eval_episodes: int = 10, cache: bool = True, **params) -> TrialPlan:
    """Validate the arguments of :func:`run_trials` (same meaning) into a :class:`TrialPlan`."""
    domain = get_domain(domain)
    if not isinstance(method, Method):
        raise TypeError(f"method must be a rlfd_teach.methods.Method (got {type(method).__name__}); "
                        "use e.g. rlfd_teach.methods.rl() or rlfd_shaping(sigma=0.2)")
    n_trials = check_int("n_trials", n_trials, 1)
    seed = check_int("seed", seed, 0, hint="the root of every trial's SeedSequence: a non-negative integer")
    eval_episodes = check_int("eval_episodes", eval_episodes, 0)
    params = _override(domain, params)
    n_episodes = check_int("n_episodes", params.n_episodes if n_episodes is None else n_episodes, 1)
    return TrialPlan(domain.name, method, params, n_trials, n_episodes, eval_episodes, seed,
                     _demonstration_list(method, demonstrations), cache)


def run_plans(plans: list[TrialPlan], backend, bar=None) -> list[Results]:
    """Run the trials of several plans as one batch on ``backend``; one :class:`Results` per plan.

    Trials already in the cache are read here and never sent to a worker, so a rerun of a
    finished sweep needs no workers at all; identical trials in several plans run once.
    ``bar`` (a :class:`~.progress.TrialBar`, anything else with ``update()``, or None) counts
    the trials as they finish; those that need not run leave a TrialBar's total (:func:`.progress.count_reused`).
    """
    jobs = [job for plan in plans for job in plan.jobs]
    keys = [_job_key(job) for job in jobs]
    outcomes = {}  # by key: identical trials (e.g. RL in several readings of a sweep) run once
    for job, key in zip(jobs, keys):
        if key not in outcomes:
            outcomes[key] = _cached(job, key)
    missing = {key: job for job, key in zip(jobs, keys) if outcomes[key] is None}
    count_reused(bar, len(jobs) - len(missing))
    for key, outcome in zip(missing, backend.map(_run_one, list(missing.values()), bar)):
        outcomes[key] = outcome
    flat = [outcomes[key] for key in keys]
    results, first = [], 0
    for plan in plans:
        results.append(plan.results(flat[first:first + plan.n_trials]))
        first += plan.n_trials
    return results


def run_trials(
    domain,
    method: Method,
    n_trials: int = 10,
    n_episodes: int | None = None,
    *,
    seed: int = 0,
    demonstrations=None,
    eval_episodes: int = 10,
    n_jobs: int = 1,
    cache: bool = True,
    progress=True,
    **params,
) -> Results:
    """Run ``n_trials`` independent, seeded trials of ``method`` on ``domain``.

    Parameters
    ----------
    domain:
        A domain name (``"cartpole"``) or domain object.
    method:
        A :class:`rlfd_teach.methods.Method` (RL, RLfD shaping, RLfD HAT, LfD or your own).
    n_trials, n_episodes:
        Trials, and learning episodes per trial (default: the domain's paper value).
    seed:
        Root seed; trial i uses ``SeedSequence(seed).spawn(n_trials)[i]``.
    demonstrations:
        A :class:`rlfd_teach.demos.Demonstration` or a list of them; required by
        methods with a prior.  Trial i uses ``demonstrations[i % len(demonstrations)]``.
    eval_episodes:
        Greedy (ε = 0, no learning) episodes after learning that measure the final policy.
    n_jobs:
        Parallel worker processes (joblib); ``-1`` uses all cores.  The numbers do not depend on it.
        Inside :func:`rlfd_teach.experiments.backends.using` the trials go to that backend instead
        (e.g. a Dask cluster).
    cache:
        Reuse results of identical trials stored on disk (``~/.cache/rlfd-teach/results``).
    progress:
        Show a progress bar of the trials that run (those from the cache leave its total); or
        pass an open bar (a :class:`~rlfd_teach.experiments.progress.TrialBar`, or anything with
        ``update()``) to count these trials in a larger run.
    **params:
        Overrides of the domain's learning parameters, e.g. ``alpha=0.1`` or ``max_steps=200``.
        The prior's parameters belong to the method (``rlfd_shaping(sigma=0.5)``,
        ``rlfd_hat(bonus=1.0, rest=0.0)``) and the demonstrations' random moves to
        :func:`rlfd_teach.demos.record`: overriding them here is an error, since no trial reads them.

    Returns
    -------
    Results
        Per-trial curves and final performance, with means and 95% confidence intervals.

    Examples
    --------
    >>> from rlfd_teach.methods import rl
    >>> results = run_trials("cartpole", rl(), n_trials=2, n_episodes=20, progress=False)
    >>> results.curves.shape
    (2, 20)
    """
    plan = plan_trials(domain, method, n_trials, n_episodes, seed=seed, demonstrations=demonstrations,
                       eval_episodes=eval_episodes, cache=cache, **params)
    n_jobs = check_n_jobs(n_jobs)
    bar = progress if hasattr(progress, "update") else TrialBar(plan.n_trials, method.name, bool(progress),
                                                                 leave=False)
    backend = current_backend() or JoblibBackend(n_jobs)
    (results,) = run_plans([plan], backend, bar)
    if bar is not progress:
        bar.close()
    return results


#: Names a trial does not read, and where each belongs instead.
NOT_TRIAL_PARAMETERS = {
    "sigma": "sigma is Σ = σI of the method's prior: pass the method rlfd_shaping(sigma=...)",
    "B": "B is HAT's bonus, a parameter of the method: pass rlfd_hat(bonus=...)",
    "C": "C is HAT's value of the other actions, a parameter of the method: pass rlfd_hat(rest=...)",
    "random_move_prob": "random_move_prob is the demonstrations' share of random moves: pass it to "
                        "rlfd_teach.demos.record(..., random_move_prob=...) when recording them",
}


def _override(domain, overrides: dict):
    """The domain's parameters with ``overrides``; a name no trial reads is a ``ValueError`` saying where it belongs."""
    for name in sorted(overrides):
        if name in NOT_TRIAL_PARAMETERS:
            raise ValueError(f"run_trials(..., {name}={overrides[name]!r}) would be ignored: no {domain.name} trial "
                             f"reads it; {NOT_TRIAL_PARAMETERS[name]}")
    fields = {f.name for f in dataclasses.fields(domain.params)} - set(NOT_TRIAL_PARAMETERS)
    unknown = sorted(set(overrides) - fields)
    if unknown:
        raise ValueError(f"unknown parameter(s) {', '.join(unknown)} of the {domain.name} domain; "
                         f"allowed: {', '.join(sorted(fields))}")
    return dataclasses.replace(domain.params, **overrides) if overrides else domain.params


def _demonstration_list(method: Method, demonstrations) -> list:
    if not method.uses_demonstration:
        return [None]
    if demonstrations is None:
        raise ValueError(f"method {method.name!r} builds its prior from demonstrations: pass demonstrations=[...] "
                         "(see rlfd_teach.demos.record)")
    demos = list(demonstrations) if isinstance(demonstrations, (list, tuple)) else [demonstrations]
    if not demos:
        raise ValueError("demonstrations is empty; pass at least one rlfd_teach.demos.Demonstration")
    return demos
