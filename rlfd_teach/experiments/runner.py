"""Run N seeded trials of a method: in parallel, cached, with a progress bar.

Determinism: trial i draws all its randomness from
``SeedSequence(seed).spawn(n_trials)[i]``, so its numbers do not depend on how
many jobs run or in which order they finish.  Trial i uses demonstration
``i mod len(demonstrations)`` -- with the paper's 100 trials and 10
demonstrations, each demonstration is used in 10 trials (section 5).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..methods import Method
from ..validation import check_int, check_n_jobs
from . import cache as result_cache
from .agent import OUTCOME_SHAPES
from .agents import run_trial
from .backends import JoblibBackend, current_backend
from .progress import TrialBar, count_reused
from .results import Results
from .trial import Trial, describe_source, make_trial


def trial_seeds(seed: int, n_trials: int) -> list[int]:
    """One 32-bit kernel seed per trial, spawned from ``seed``."""
    return [int(child.generate_state(1)[0]) for child in np.random.SeedSequence(seed).spawn(n_trials)]


def _expected_shapes(trial: Trial) -> dict[str, tuple]:
    return {name: shape(trial.scale.n_episodes) for name, shape in OUTCOME_SHAPES.items()}


def _cached(trial: Trial, key: str, use_cache: bool) -> dict | None:
    """The stored outcome of a trial, or None (also when the cache is not used)."""
    return result_cache.load(key, _expected_shapes(trial)) if use_cache else None


def _run_one(trial: Trial, use_cache: bool, key: str) -> dict:
    """One trial, served from the cache when it is there, stored in it when computed (runs on any worker).

    ``key`` is ``trial.key()`` as the client computed it, so a worker neither hashes the trial again nor
    scans the code path in its own process, and stores the outcome under the very key the client reads.
    """
    stored = _cached(trial, key, use_cache)
    if stored is not None:
        return stored
    outcome = {name: np.asarray(value, dtype=np.float64) for name, value in run_trial(trial).items()}
    if use_cache:
        result_cache.store(key, outcome)
    return outcome


def _source_digest(source) -> str | None:
    return None if source is None else describe_source(source)["digest"]


@dataclasses.dataclass(frozen=True)
class TrialPlan:
    """The validated trials of one :func:`run_trials` call, before they run (see :func:`plan_trials`).

    Trial i uses ``sources[i % len(sources)]``: with the paper's 100 trials and 10 demonstrations,
    each demonstration is used in 10 trials (section 5).
    """

    trials: tuple[Trial, ...]
    sources: tuple
    seed: int
    cache: bool

    @property
    def n_trials(self) -> int:
        """How many trials the plan runs."""
        return len(self.trials)

    @property
    def method(self) -> Method:
        """The method every trial of the plan runs."""
        return self.trials[0].method

    def results(self, outcomes: list[dict]) -> Results:
        """The :class:`Results` of these trials from their outcomes (in trial order)."""
        first = self.trials[0]
        return Results(
            curves=np.stack([outcome["curve"] for outcome in outcomes]),
            final=np.array([outcome["final"] for outcome in outcomes]),
            final_explore=np.array([outcome["final_explore"] for outcome in outcomes]),
            config={
                "domain": first.domain, "method": first.method, "env": first.env, "learner": first.learner,
                "n_trials": self.n_trials, "n_episodes": first.scale.n_episodes,
                "eval_episodes": first.scale.eval_episodes, "seed": self.seed,
                "prior_sources": [_source_digest(source) for source in self.sources],
            },
        )


def plan_trials(domain, method: Method, n_trials: int = 10, n_episodes: int | None = None, *, seed: int = 0,
                demonstrations=None, prior=None, eval_episodes: int = 10, cache: bool = True, env=None,
                learner=None, **overrides) -> TrialPlan:
    """Validate the arguments of :func:`run_trials` (same meaning) into a :class:`TrialPlan`."""
    n_trials = check_int("n_trials", n_trials, 1)
    seed = check_int("seed", seed, 0, hint="the root of every trial's SeedSequence: a non-negative integer")
    sources = _prior_sources(method, demonstrations, prior)
    for source in sources:  # every source, also those beyond n_trials, is one a trial could use
        describe_source(source if not isinstance(source, list | tuple) else np.asarray(source))
    scale = {} if n_episodes is None else {"n_episodes": n_episodes}
    trials = tuple(make_trial(domain, method, sources[i % len(sources)], eval_episodes=eval_episodes, seed=trial_seed,
                              env=env, learner=learner, **scale, **overrides)
                   for i, trial_seed in enumerate(trial_seeds(seed, n_trials)))
    return TrialPlan(trials, tuple(sources), seed, cache)


def run_plans(plans: list[TrialPlan], backend, bar=None) -> list[Results]:
    """Run the trials of several plans as one batch on ``backend``; one :class:`Results` per plan.

    Trials already in the cache are read here and never sent to a worker, so a rerun of a
    finished sweep needs no workers at all; identical trials in several plans run once.
    ``bar`` (a :class:`~.progress.TrialBar`, anything else with ``update()``, or None) counts
    the trials as they finish; those that need not run leave a TrialBar's total (:func:`.progress.count_reused`).
    """
    trials = [(trial, plan.cache) for plan in plans for trial in plan.trials]
    keys = [trial.key() for trial, _ in trials]
    outcomes = {}  # by key: identical trials (e.g. RL in several readings of a sweep) run once
    for (trial, use_cache), key in zip(trials, keys):
        if key not in outcomes:
            outcomes[key] = _cached(trial, key, use_cache)
    missing = {key: (*job, key) for job, key in zip(trials, keys) if outcomes[key] is None}
    count_reused(bar, len(trials) - len(missing))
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
    prior=None,
    eval_episodes: int = 10,
    n_jobs: int = 1,
    cache: bool = True,
    progress=True,
    env=None,
    learner=None,
    **overrides,
) -> Results:
    """Run ``n_trials`` independent, seeded trials of ``method`` on ``domain``.

    Parameters
    ----------
    domain:
        A domain name (``"cartpole"``, ``"mario"``) or domain object.
    method:
        A :class:`rlfd_teach.methods.Method` (RL, RLfD shaping, RLfD HAT, LfD or your own).
    n_trials, n_episodes:
        Trials, and learning episodes per trial (default: the paper's 1000).
    seed:
        Root seed; trial i uses ``SeedSequence(seed).spawn(n_trials)[i]``.
    demonstrations:
        A :class:`rlfd_teach.demos.Demonstration` or a list of them, from which the method builds
        its prior.  Trial i uses ``demonstrations[i % len(demonstrations)]``; a method without a
        prior (RL) ignores them, so one list can serve every arm of a figure.
    prior:
        Instead of demonstrations: a prior object (:class:`~rlfd_teach.priors.DemoPotential`,
        :class:`~rlfd_teach.priors.HATPrior`, your own :class:`~rlfd_teach.priors.Prior`), or for
        MiniMario a (7072, 12) table of b(s, a), or a list of them (trial i uses ``prior[i % len]``).
        The method still says how the prior enters learning.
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
    env, learner:
        A whole environment spec (``CartPoleSpec``, ``MarioSpec``) or learner configuration
        (:mod:`rlfd_teach.learners.config`) instead of the paper's.
    **overrides:
        Fields of the spec or the learner, e.g. ``max_steps=200`` or ``alpha=0.1``.  The prior's
        parameters belong to the method (``rlfd_shaping(sigma=0.5)``, ``rlfd_hat(bonus=1.0,
        rest=0.0)``) and the demonstrations' random moves to :func:`rlfd_teach.demos.record`.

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
    plan = plan_trials(domain, method, n_trials, n_episodes, seed=seed, demonstrations=demonstrations, prior=prior,
                       eval_episodes=eval_episodes, cache=cache, env=env, learner=learner, **overrides)
    n_jobs = check_n_jobs(n_jobs)
    bar = progress if hasattr(progress, "update") else TrialBar(plan.n_trials, method.name, bool(progress),
                                                                 leave=False)
    backend = current_backend() or JoblibBackend(n_jobs)
    (results,) = run_plans([plan], backend, bar)
    if bar is not progress:
        bar.close()
    return results


def _as_list(name: str, value) -> list:
    values = list(value) if isinstance(value, (list, tuple)) else [value]
    if not values:
        raise ValueError(f"{name} is empty; pass at least one")
    return values


def _prior_sources(method: Method, demonstrations, prior) -> list:
    """Where each trial's prior comes from: the demonstrations, the priors given, or [None] for RL."""
    if not isinstance(method, Method):
        raise TypeError(f"method must be a rlfd_teach.methods.Method (got {type(method).__name__}); "
                        "use e.g. rlfd_teach.methods.rl() or rlfd_shaping(sigma=0.2)")
    if demonstrations is not None and prior is not None:
        raise ValueError("pass demonstrations (the method builds its prior from each) or prior (the priors "
                         "themselves), not both")
    if not method.uses_demonstration:
        return [None]  # RL ignores them, so one list of demonstrations can serve every arm of a figure
    if demonstrations is None and prior is None:
        raise ValueError(f"method {method.name!r} builds its prior from demonstrations: pass demonstrations=[...] "
                         "(see rlfd_teach.demos.record), or the priors themselves with prior=[...]")
    if demonstrations is not None:
        return _as_list("demonstrations", demonstrations)
    return _as_list("prior", prior)
