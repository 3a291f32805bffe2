"""Experiments: a trial as a value, the one door to each domain's agent, seeded runs with their results.

- :mod:`.trial` -- :class:`~.trial.Trial` (env spec, learner, method, prior source, scale) and its cache key;
- :mod:`.agents` -- ``make_agent(trial)`` and ``run_trial(trial)`` for every domain (:mod:`.cartpole`, :mod:`.mario`);
- :mod:`.runner` -- :func:`run_trials`: N seeded trials, cached, in parallel (:mod:`.backends`), with a progress bar;
- :mod:`.results` -- per-trial curves, means and 95% confidence intervals.
"""

from .agents import make_agent, run_trial
from .results import Results, t_interval
from .runner import run_trials
from .trial import Trial, TrialScale, make_trial

__all__ = ["Results", "Trial", "TrialScale", "make_agent", "make_trial", "run_trial", "run_trials", "t_interval"]
