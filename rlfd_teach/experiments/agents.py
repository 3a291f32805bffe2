"""The one door from a trial to its domain's agent: ``make_agent(trial)`` and ``run_trial(trial)``.

Each domain's agent module has the same protocol (:mod:`.agent`): ``make_agent(trial)`` gives an
:class:`~.agent.Agent`, ``run_trial(trial)`` runs the seeded trial.  This module picks the module by
the trial's domain; the imports are static, so a reader (and import-linter) sees every one.
"""

from __future__ import annotations

from types import ModuleType

from . import cartpole, mario
from .agent import Agent

#: The agent module of each domain.
AGENT_MODULES: dict[str, ModuleType] = {"cartpole": cartpole, "mario": mario}


def agent_module(domain: str) -> ModuleType:
    """The agent module of ``domain`` (``"cartpole"`` or ``"mario"``)."""
    try:
        return AGENT_MODULES[domain]
    except KeyError:
        raise ValueError(f"no agent for domain {domain!r}; domains with agents: {sorted(AGENT_MODULES)}") from None


def code_roots(domain: str) -> tuple[str, ...]:
    """The modules whose source (with everything they import) decides a ``domain`` trial's numbers."""
    return (agent_module(domain).__name__,)


def make_agent(trial) -> Agent:
    """A fresh agent for ``trial`` (a :class:`~.trial.Trial`), from its domain's agent module."""
    return agent_module(trial.domain).make_agent(trial)


def run_trial(trial) -> dict:
    """Run ``trial``: learn, then evaluate (``curve``, ``final``, ``final_explore``)."""
    return agent_module(trial.domain).run_trial(trial)
