"""A trial is a value: what runs, on what, from which prior, at what scale — and its cache key.

=================  ==============================================================  ==========================
part               what it holds                                                    type
=================  ==============================================================  ==========================
``env``            the domain's facts only (dynamics version, reward, step cap;     ``CartPoleSpec``,
                   the Mario level)                                                 ``MarioSpec``
``learner``        α, γ, ε, λ, the features, Q₀                                     ``TileCodedQLambda``,
                                                                                    ``TabularQLambda``
``method``         the prior's kind and parameters and how it enters learning       :class:`~rlfd_teach.methods.Method`
``prior_source``   where b(s, a) comes from: a demonstration (which carries its     ``Demonstration``, ``Prior``,
                   digest), a prior object, or a table of values; None for RL       ndarray or None
``scale``          learning episodes, evaluation episodes, the trial's seed         :class:`TrialScale`
=================  ==============================================================  ==========================

:meth:`Trial.key` hashes exactly these, the source of the modules on the trial's computational
path (its domain's agent module and everything it imports: :mod:`rlfd_teach.provenance`) and the
numeric environment (:func:`~rlfd_teach.experiments.cache.numeric_environment`) — not the method's
display name, and not the widgets, checks, grading or docs.
"""

from __future__ import annotations

import dataclasses
import hashlib

import numpy as np

from ..demos.demonstration import Demonstration
from ..domains.cartpole import CARTPOLE, CartPoleSpec
from ..domains.mario.domain import MARIO, MarioSpec
from ..learners.config import PAPER_LEARNER, TabularQLambda, TileCodedQLambda
from ..methods import Method
from ..priors.base import Prior
from ..provenance import code_digest
from ..validation import check_int
from . import agents
from .cache import config_key

#: Learning episodes per trial in the paper (sections 5.1 and 5.2: 1000 episodes).
PAPER_EPISODES = 1000

#: Each domain: its object, its spec type and the learner configuration type its agent reads.
DOMAIN_PARTS = {
    "cartpole": (CARTPOLE, CartPoleSpec, TileCodedQLambda),
    "mario": (MARIO, MarioSpec, TabularQLambda),
}


@dataclasses.dataclass(frozen=True)
class TrialScale:
    """How long a trial learns and is measured, and its seed.

    Parameters
    ----------
    n_episodes : int
        Learning episodes (the paper: :data:`PAPER_EPISODES`).
    eval_episodes : int
        Greedy (ε = 0, no learning) episodes after learning that measure the final policy; 0 for none.
    seed : int
        The trial's own seed (the runner spawns one per trial from a root seed).
    """

    n_episodes: int = PAPER_EPISODES
    eval_episodes: int = 10
    seed: int = 0

    def __post_init__(self):
        check_int("n_episodes", self.n_episodes, 1)
        check_int("eval_episodes", self.eval_episodes, 0)
        check_int("seed", self.seed, 0, hint="a trial's seed is a non-negative integer")


def describe_source(source) -> dict | None:
    """What a prior source is, for a key: its kind and the digest of its content (None for no source)."""
    if source is None:
        return None
    if isinstance(source, Demonstration):
        return {"kind": "demonstration", "digest": source.digest}
    if isinstance(source, Prior):
        return {"kind": type(source).__name__, "digest": source.digest()}
    if not isinstance(source, np.ndarray):
        raise TypeError(f"a prior source is a Demonstration, a Prior object or a table of b(s, a) "
                        f"(got {type(source).__name__})")
    digest = hashlib.sha256(f"{source.dtype.str}{source.shape}".encode() + source.tobytes()).hexdigest()
    return {"kind": "table", "digest": digest}


@dataclasses.dataclass(frozen=True, eq=False)
class Trial:
    """One seeded run of a method on a domain (see the table above); checked when it is made.

    Examples
    --------
    >>> from rlfd_teach.methods import rl
    >>> trial = Trial(CartPoleSpec(), PAPER_LEARNER["cartpole"], rl(), None, TrialScale(n_episodes=5))
    >>> trial.domain, len(trial.key())
    ('cartpole', 64)
    """

    env: CartPoleSpec | MarioSpec
    learner: TileCodedQLambda | TabularQLambda
    method: Method
    prior_source: Demonstration | Prior | np.ndarray | None
    scale: TrialScale

    def __post_init__(self):
        parts = [parts for parts in DOMAIN_PARTS.values() if isinstance(self.env, parts[1])]
        if not parts:
            raise TypeError(f"env must be a domain's spec, one of {[p[1].__name__ for p in DOMAIN_PARTS.values()]} "
                            f"(got {type(self.env).__name__})")
        domain, _, learner_type = parts[0]
        if not isinstance(self.learner, learner_type):
            raise TypeError(f"a {domain.name} trial's learner is a {learner_type.__name__} "
                            f"(got {type(self.learner).__name__}); see rlfd_teach.learners.config.PAPER_LEARNER")
        if not isinstance(self.method, Method):
            raise TypeError(f"method must be a rlfd_teach.methods.Method (got {type(self.method).__name__}); "
                            "use e.g. rlfd_teach.methods.rl() or rlfd_shaping(sigma=0.2)")
        if not isinstance(self.scale, TrialScale):
            raise TypeError(f"scale must be a TrialScale (got {type(self.scale).__name__})")
        object.__setattr__(self, "prior_source", self._checked_source(domain))

    def _checked_source(self, domain):
        source, method = self.prior_source, self.method
        if method.prior is None:
            if source is not None:
                raise ValueError(f"method {method.name!r} has no prior, so it takes no prior source "
                                 f"(got a {type(source).__name__}); pass demonstrations/prior only to methods with one")
            return None
        if source is None:
            raise ValueError(f"method {method.name!r} needs a prior source: a Demonstration (see "
                             "rlfd_teach.demos.record), a prior object or a table")
        if isinstance(source, Demonstration | Prior):
            return source
        if domain is MARIO and isinstance(source, np.ndarray | list | tuple):
            table = np.array(source, dtype=np.float64)  # our own copy, read only
            if table.shape != (MARIO.n_states, MARIO.n_actions) or not np.isfinite(table).all():
                raise ValueError(f"a MiniMario prior table must be finite with shape ({MARIO.n_states}, "
                                 f"{MARIO.n_actions}) (got shape {table.shape})")
            table.flags.writeable = False
            return table
        kinds = "a Demonstration, a Prior object" + (" or a (7072, 12) table" if domain is MARIO else "")
        raise TypeError(f"a {domain.name} prior source is {kinds} (got {type(source).__name__})")

    @property
    def domain(self) -> str:
        """The domain's name, e.g. ``"cartpole"``."""
        return self.env.domain

    def describe(self) -> dict:
        """The trial as JSON-ready data: exactly what its numbers depend on, apart from the code."""
        return {
            "env": {"domain": self.env.domain, "semantics": self.env.semantics, **dataclasses.asdict(self.env)},
            "learner": {"type": type(self.learner).__name__, **dataclasses.asdict(self.learner)},
            "method": self.method.key(),
            "prior_source": describe_source(self.prior_source),
            "scale": dataclasses.asdict(self.scale),
        }

    def key(self) -> str:
        """SHA-256 (hex) of :meth:`describe`, the trial's code path and the numeric environment."""
        return config_key(self.describe(), code_digest(*agents.code_roots(self.domain)))


def make_trial(domain, method: Method, prior_source=None, *, n_episodes: int = PAPER_EPISODES,
               eval_episodes: int = 10, seed: int = 0, env=None, learner=None, **overrides) -> Trial:
    """A :class:`Trial` from the paper's set-up of ``domain`` with ``overrides`` of its spec or learner.

    Parameters
    ----------
    domain : str or domain object
        ``"cartpole"``, ``"mario"``, or ``CARTPOLE``/``MARIO``.
    method : Method
    prior_source : Demonstration, Prior, ndarray or None
    n_episodes, eval_episodes, seed : int
        The :class:`TrialScale`.
    env, learner : optional
        A whole spec or learner configuration instead of the paper's.
    **overrides
        Fields of the spec (e.g. ``max_steps=200``, ``reward="alive"``) or of the learner
        (``alpha=0.1``, ``initial_q="pessimistic"``); a name of neither is a ``ValueError``.

    Examples
    --------
    >>> from rlfd_teach.methods import rl
    >>> make_trial("cartpole", rl(), max_steps=200, alpha=0.1).env.max_steps
    200
    """
    name = domain if isinstance(domain, str) else getattr(domain, "name", None)
    if name not in DOMAIN_PARTS:
        raise ValueError(f"domain must be one of {sorted(DOMAIN_PARTS)} or its domain object (got {domain!r})")
    domain_object = DOMAIN_PARTS[name][0]
    env = domain_object.spec if env is None else env
    learner = PAPER_LEARNER[name] if learner is None else learner
    env_fields = {f.name for f in dataclasses.fields(env)}
    learner_fields = {f.name for f in dataclasses.fields(learner)}
    unknown = sorted(set(overrides) - env_fields - learner_fields)
    if unknown:
        raise ValueError(f"unknown parameter(s) {', '.join(unknown)} of a {name} trial: "
                         f"{misplaced_hint(unknown[0])}the spec has {', '.join(sorted(env_fields))}; "
                         f"the learner has {', '.join(sorted(learner_fields))}")
    env = dataclasses.replace(env, **{k: v for k, v in overrides.items() if k in env_fields})
    learner = dataclasses.replace(learner, **{k: v for k, v in overrides.items() if k in learner_fields})
    return Trial(env, learner, method, prior_source, TrialScale(n_episodes, eval_episodes, seed))


#: Where names that are not a trial's belong (for the error message only).
MISPLACED = {
    "sigma": "sigma is Σ = σI of the method's prior: pass the method rlfd_shaping(sigma=...)",
    "B": "B is HAT's bonus, a parameter of the method: pass rlfd_hat(bonus=...)",
    "C": "C is HAT's value of the other actions, a parameter of the method: pass rlfd_hat(rest=...)",
    "random_move_prob": "random_move_prob is the demonstrations' share of random moves: pass it to "
                        "rlfd_teach.demos.record(..., random_move_prob=...) when recording them",
}


def misplaced_hint(name: str) -> str:
    """Where ``name`` belongs if it is a known name of a method or a demonstration, else nothing."""
    return f"{MISPLACED[name]}; " if name in MISPLACED else ""
