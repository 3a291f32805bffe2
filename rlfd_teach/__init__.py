"""rlfd-teach: a course on Reinforcement Learning from Demonstration through Shaping.

Brys, Harutyunyan, Suay, Chernova, Taylor and Nowé, "Reinforcement Learning from
Demonstration through Shaping", IJCAI 2015.  The library is organised so that each
module holds one idea of the paper; ``docs/architecture.md`` maps them (its "Layers"
and "The trial's path"), ``CONTRIBUTING.md`` says how the code is kept in that shape,
and the course notebooks teach the paper with them.

What a notebook needs is importable from here, e.g.::

    from rlfd_teach import CARTPOLE, record, hand_coded_cartpole, rlfd_shaping, run_trials

Each name is loaded from its home module on first use (:data:`PUBLIC_API`), so
``import rlfd_teach`` stays quick; ``rlfd_teach.<name>.__module__`` says where it lives.

Examples
--------
>>> from rlfd_teach import CARTPOLE, PAPER_SIGMA, rlfd_shaping
>>> rlfd_shaping(PAPER_SIGMA[CARTPOLE.name]).params
{'sigma': 0.2}
"""

__version__ = "0.1.0"

from . import _numba_cache
from .lazy import lazy_getattr

_numba_cache.configure()

import gymnasium as _gymnasium  # noqa: E402  (numba's cache is configured before any kernel module loads)

_gymnasium.register(id="rlfd_teach/MiniMario-v0", entry_point="rlfd_teach.domains.mario.env:MiniMarioEnv")

#: The curated public API: name -> the module it lives in.
PUBLIC_API = {
    # the paper's methods as data (a prior and the ways it enters learning)
    **dict.fromkeys(("Method", "PriorUse", "PAPER_SIGMA", "prior_use", "rl", "rlfd_shaping", "rlfd_hat", "lfd",
                     "paper_methods", "SHAPING", "LOOK_AHEAD"), "rlfd_teach.methods"),
    # domains
    **dict.fromkeys(("CARTPOLE", "CartPoleSpec"), "rlfd_teach.domains.cartpole"),
    **dict.fromkeys(("MARIO", "MarioSpec"), "rlfd_teach.domains.mario.domain"),
    **dict.fromkeys(("make_gridworld", "value_iteration", "greedy_actions"), "rlfd_teach.domains.gridworld"),
    **dict.fromkeys(("make_tile_coder", "active_tiles"), "rlfd_teach.tiles"),
    # demonstrations
    **dict.fromkeys(("Demonstration", "record", "episode_lengths", "hand_coded_cartpole", "RandomPolicy",
                     "PAPER_RANDOM_MOVE_PROB"), "rlfd_teach.demos"),
    **dict.fromkeys(("train_cartpole_demonstrator",), "rlfd_teach.demonstrators.cartpole"),
    # priors and how they enter learning
    **dict.fromkeys(("DemoPotential", "HATPrior", "build_prior"), "rlfd_teach.priors"),
    "time_kdtree_query": "rlfd_teach.priors.bench",
    "shaping_reward": "rlfd_teach.priors.prior_step",
    "C45Classifier": "rlfd_teach.c45",
    # learners and experiments
    **dict.fromkeys(("run_q_learning", "run_q_lambda"), "rlfd_teach.learners.tabular"),
    "epsilon_greedy": "rlfd_teach.learners.policy",
    **dict.fromkeys(("PAPER_LEARNER", "TileCodedQLambda", "TabularQLambda"), "rlfd_teach.learners.config"),
    **dict.fromkeys(("run_trials", "trial_seeds"), "rlfd_teach.experiments.runner"),
    **dict.fromkeys(("Results", "t_interval"), "rlfd_teach.experiments.results"),
    **dict.fromkeys(("Trial", "TrialScale", "make_trial", "PAPER_EPISODES"), "rlfd_teach.experiments.trial"),
    **dict.fromkeys(("make_agent", "run_trial"), "rlfd_teach.experiments.agents"),
    "choose_split": "rlfd_teach.checks.tasks.c45",  # lecture 06's exercise is given the split search
    # figures and the paper's results
    **dict.fromkeys(("plot_learning_curves", "plot_against_length", "colour", "smooth"), "rlfd_teach.plots"),
    "REPRODUCTIONS": "rlfd_teach.reproduce",  # run one with rlfd_teach.reproduce.reproduce(NAME, out)
    "Scale": "rlfd_teach.reproduce.summaries",
    **dict.fromkeys(("claims_markdown", "smallest_length", "welch_greater"), "rlfd_teach.reproduce.claims"),
}

#: Modules of the public API: the student checks (``from rlfd_teach import checks as check``), the widgets and
#: the shipped paper-scale results.
PUBLIC_MODULES = {"checks": "rlfd_teach.checks", "widgets": "rlfd_teach.widgets",
                  "shipped": "rlfd_teach.reproduce.shipped"}

__all__ = sorted([*PUBLIC_API, *PUBLIC_MODULES])


#: Loads a name of :data:`PUBLIC_API` (or a module of :data:`PUBLIC_MODULES`) the first time it is asked for.
__getattr__ = lazy_getattr(globals(), PUBLIC_API, PUBLIC_MODULES, hint="; the public API is rlfd_teach.__all__")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
