"""The paper's methods as data: a prior b(s, a) and the ways it enters learning.

Brys et al. (2015) compare four methods (section 5).  Each is one choice of
prior and of how that prior is used:

=================  ==========================================  ==========  =====================================
method             prior b(s, a)                                initialise  shape with F = γ b(s',a') − b(s,a)
=================  ==========================================  ==========  =====================================
RL                 none                                         –           –
RLfD (shaping)     Φᴰ, the Gaussian demonstration potential     yes         yes (Cart Pole); no (Mario)
RLfD (HAT)         B·[a = π_tree(s)] + C·[a ≠ π_tree(s)]        yes         no
LfD                – (π_tree is executed, no learning)          –           –
=================  ==========================================  ==========  =====================================

*Initialise* means Q₀(s, a) = b(s, a) (section 3, "Q₀(s,a) = Φᴰ(s,a)").  Under
function approximation we realise it as Q(s, a) = θᵀφ(s, a) + b(s, a) with θ₀ = 0
(the Q-value reuse of Taylor et al. 2007 that the paper points to), which is
exactly initialisation in the tabular case.  *Shape* adds Wiewiora's
look-ahead advice F(s, a, s', a') = γ b(s', a') − b(s, a) to the reward.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

from .validation import Interval, Options, check_choice, check_constraints, check_flag, check_real

PRIOR_KINDS = (None, "demo_potential", "hat")
NEXT_ACTION_RULES = ("taken", "greedy")
INITIALISE_AS = ("offset", "fitted")

#: What each prior's parameters must be, checked when a :class:`Method` is made (scikit-learn's
#: ``_parameter_constraints`` is the model): a prior takes exactly these names, each within its bounds.
PRIOR_PARAMETERS = {
    None: {},
    "demo_potential": {
        "sigma": Interval(0.0, None, low_open=True,
                          hint="sigma is the variance of Σ = σI; the paper uses 0.2 (Cart Pole) and 0.5 (Mario)"),
    },
    "hat": {
        "B": Interval(None, None, hint="B is HAT's value of the tree's action; the paper uses 1"),
        "C": Interval(None, None, hint="C is HAT's value of the other actions; the paper uses 0"),
    },
}

#: What each field of a :class:`Method` must be, checked when it is made.
METHOD_CONSTRAINTS = {
    "name": Options(str),
    "prior": Options(*PRIOR_KINDS),
    "initialise": Options(bool),
    "shape": Options(bool),
    "learn": Options(bool),
    "next_action": Options(*NEXT_ACTION_RULES, hint="which a' enters F = γ b(s', a') − b(s, a)"),
    "look_ahead": Options(bool),
    "initialise_as": Options(*INITIALISE_AS, hint="how a linear learner realises Q₀ = b: a fixed offset or "
                                                   "fitted initial weights"),
}

#: σ of Φᴰ (Σ = σI, a variance on states normalised to [0, 1]) in the paper's experiments:
#: "For the shaping component, σ = 0.2" (Cart Pole, section 5.1) and "σ = 0.5" (Mario, section 5.2).
#: HAT's B = 1 and C = 0 of both are the defaults of :func:`rlfd_hat`.
PAPER_SIGMA = {"cartpole": 0.2, "mario": 0.5}


class PriorUse(NamedTuple):
    """How a learner's kernel uses the prior b(s, a) (the flags of a :class:`Method`).

    :mod:`rlfd_teach.priors.prior_step` reads it; build one with :func:`prior_use`, which
    checks the flags.
    """

    initialise: bool  # Q₀(s, a) = b(s, a): a table starts at b, a linear Q is θᵀφ(s, a) + b(s, a)
    shape: bool  # add F = γ b(s', a') − b(s, a) to the reward
    next_action_greedy: bool  # a' in F is the greedy action a* (Method.next_action == "greedy"), else the one taken
    look_ahead: bool  # act (and pick the target's greedy action) on Q + b: Wiewiora's look-ahead advice


def prior_use(*, initialise: bool, shape: bool, next_action: str = "taken", look_ahead: bool = False) -> PriorUse:
    """Check the ways a prior enters learning and bundle them as a :class:`PriorUse`.

    Parameters
    ----------
    initialise : bool
        Q₀(s, a) = b(s, a) (paper, section 3).
    shape : bool
        Add F(s, a, s', a') = γ b(s', a') − b(s, a) to the reward (paper, section 3).
    next_action : {"taken", "greedy"}
        Which a' enters F: the action taken next, or the greedy a*.
    look_ahead : bool
        Act on Q + b (Wiewiora et al. 2003); only meaningful when shaping.

    Returns
    -------
    PriorUse

    Examples
    --------
    >>> prior_use(initialise=True, shape=True)
    PriorUse(initialise=True, shape=True, next_action_greedy=False, look_ahead=False)
    """
    for name, value in (("initialise", initialise), ("shape", shape), ("look_ahead", look_ahead)):
        check_flag(name, value)
    check_choice("next_action", next_action, NEXT_ACTION_RULES, hint="which a' enters F = γ b(s', a') − b(s, a)")
    if look_ahead and not shape:
        raise ValueError("look_ahead=True without shape=True; look-ahead advice corrects the action choice of a "
                         "shaped learner (set shape=True or look_ahead=False)")
    return PriorUse(initialise=bool(initialise), shape=bool(shape), next_action_greedy=next_action == "greedy",
                    look_ahead=bool(look_ahead))


#: The prior does not enter learning (plain RL).
NO_PRIOR_USE = PriorUse(initialise=False, shape=False, next_action_greedy=False, look_ahead=False)


@dataclass(frozen=True)
class Method:
    """One row of the table above.

    Parameters
    ----------
    name:
        Label used in figures and result files, e.g. ``"RLfD (shaping)"``.
    prior:
        ``None``, ``"demo_potential"`` (Φᴰ) or ``"hat"`` (the HAT value bonus).
    prior_params:
        Parameters of the prior as sorted ``(name, value)`` pairs, e.g.
        ``(("sigma", 0.2),)``; kept as a tuple so a Method is hashable and can key
        a cache.
    initialise:
        Q₀(s, a) = b(s, a).
    shape:
        Add F(s, a, s', a') = γ b(s', a') − b(s, a) to the reward.
    learn:
        ``False`` for LfD: the classifier's policy is executed, nothing is learned.
    next_action:
        Which a' enters F for the off-policy Q(λ): ``"taken"`` (the action the
        agent actually takes next) or ``"greedy"``.
    look_ahead:
        Wiewiora et al. (2003)'s look-ahead advice: with state-action potentials,
        shaping preserves the optimal policy only if the agent acts greedily on
        Q(s, a) + b(s, a) rather than on Q(s, a).  The paper does not mention it,
        so it is off by default; see ``docs/reproduction.md``.
    initialise_as:
        How a linear learner realises Q₀ = b: ``"offset"`` (Q = θᵀφ + b with θ₀ = 0, the
        Q-value reuse the paper cites; the default) or ``"fitted"`` (Q = θᵀφ with θ₀ fitted so
        that θ₀ᵀφ ≈ b, which learning can unlearn; :func:`rlfd_teach.priors.prior_step.fitted_weights_into`).
        Tabular learners start from b either way.
    """

    name: str
    prior: str | None = None
    prior_params: tuple = field(default=())
    initialise: bool = False
    shape: bool = False
    learn: bool = True
    next_action: str = "taken"
    look_ahead: bool = False
    initialise_as: str = "offset"

    def __post_init__(self):
        try:
            check_constraints({name: getattr(self, name) for name in METHOD_CONSTRAINTS}, METHOD_CONSTRAINTS)
            prior_use(initialise=self.initialise, shape=self.shape, next_action=self.next_action,
                      look_ahead=self.look_ahead)
            if not isinstance(self.prior_params, (tuple, list, dict)):
                raise TypeError(f"prior_params must be (name, value) pairs or a dict (got "
                                f"{type(self.prior_params).__name__})")
            params = dict(self.prior_params)
            allowed = PRIOR_PARAMETERS[self.prior]
            missing, unknown = sorted(set(allowed) - set(params)), sorted(set(params) - set(allowed))
            if missing or unknown:
                raise ValueError(f"prior {self.prior!r} takes the parameters {sorted(allowed) or 'none'} "
                                 f"(missing: {missing or 'none'}; unknown: {unknown or 'none'})")
            params = check_constraints(params, allowed)
        except (TypeError, ValueError) as error:
            raise type(error)(f"method {self.name!r}: {error}") from None
        if (self.initialise or self.shape) and self.prior is None:
            raise ValueError(
                f"method {self.name!r} initialises or shapes but has prior=None; "
                "give a prior ('demo_potential' or 'hat') or set initialise=shape=False"
            )
        if not self.learn and self.prior != "hat":
            raise ValueError(f"method {self.name!r} has learn=False, which only makes sense for the LfD policy "
                             "(prior='hat')")
        object.__setattr__(self, "prior_params", tuple(sorted(params.items())))

    def key(self) -> dict:
        """What decides the method's numbers: every field but the display name (a trial's cache key uses it)."""
        return {name: getattr(self, name) for name in METHOD_CONSTRAINTS if name != "name"} | {
            "prior_params": [list(pair) for pair in self.prior_params]}

    @property
    def prior_use(self) -> PriorUse:
        """The flags a kernel needs; LfD acts on the prior alone (argmax_a b(s, a) = π_tree(s))."""
        return prior_use(initialise=self.initialise or not self.learn, shape=self.shape,
                         next_action=self.next_action, look_ahead=self.look_ahead)

    @property
    def fits_initial_weights(self) -> bool:
        """A linear learner realises Q₀ = b by fitted weights, not by the offset (``initialise_as="fitted"``)."""
        return self.initialise and self.initialise_as == "fitted" and self.learn

    @property
    def params(self) -> dict:
        """``prior_params`` as a dict."""
        return dict(self.prior_params)

    @property
    def uses_demonstration(self) -> bool:
        """Whether the method builds a prior from a demonstration."""
        return self.prior is not None


def rl() -> Method:
    """Plain Q(λ)-learning on the environment's reward."""
    return Method("RL")


def rlfd_shaping(sigma: float, initialise: bool = True, shape: bool = True, next_action: str | None = None,
                 look_ahead: bool = False, initialise_as: str = "offset") -> Method:
    """RLfD (shaping): Φᴰ with Σ = σI, used to initialise and/or shape.

    Parameters
    ----------
    sigma : float
        σ > 0, the variance of Σ = σI in g(s, sᵈ) = exp(−‖s − sᵈ‖² / 2σ) (paper, section 3);
        the paper's values are :data:`PAPER_SIGMA`.
    initialise, shape, look_ahead, initialise_as
        See :class:`Method`.
    next_action : {"taken", "greedy"} or None
        Which a' enters F; None means the action taken next, or a* with look-ahead advice
        (Wiewiora et al. 2003 bootstrap on the greedy action of Q + Φ).

    Returns
    -------
    Method
        Named by :func:`shaping_name`: ``"RLfD (shaping)"``, ``"RLfD (shaping, look-ahead)"``, ...

    Examples
    --------
    >>> rlfd_shaping(PAPER_SIGMA["cartpole"]).params
    {'sigma': 0.2}
    >>> rlfd_shaping(0.2, look_ahead=True).name, rlfd_shaping(0.2, look_ahead=True).next_action
    ('RLfD (shaping, look-ahead)', 'greedy')
    """
    if next_action is None:
        next_action = "greedy" if look_ahead is True else "taken"
    return Method(
        shaping_name(next_action, look_ahead), prior="demo_potential", prior_params=(("sigma", sigma),),
        initialise=initialise, shape=shape, next_action=next_action, look_ahead=look_ahead,
        initialise_as=initialise_as,
    )


SHAPING = "RLfD (shaping)"
LOOK_AHEAD = "RLfD (shaping, look-ahead)"


def shaping_name(next_action: str, look_ahead: bool) -> str:
    """The label of RLfD (shaping) in figures: the paper's name, qualified where we depart from it.

    Look-ahead advice with a* (our standard variant) is :data:`LOOK_AHEAD`; a′ is named only where
    it is not that variant's default.
    """
    qualifiers = (["look-ahead"] if look_ahead is True else []) + (
        [f"a′ {next_action}"] if next_action != ("greedy" if look_ahead is True else "taken") else [])
    return f"RLfD (shaping, {', '.join(qualifiers)})" if qualifiers else SHAPING


def rlfd_hat(bonus: float = 1.0, rest: float = 0.0, initialise_as: str = "offset") -> Method:
    """RLfD (HAT): Q₀ = B for the action the C4.5 policy suggests, C for the others.

    Parameters
    ----------
    bonus : float
        B, the initial value of the action the tree suggests (the paper: 1).
    rest : float
        C, the initial value of the other actions (the paper: 0).
    initialise_as : str
        How "initialise" is realised; see :class:`Method`.

    Returns
    -------
    Method
    """
    bonus = check_real("bonus", bonus, hint="bonus is HAT's B, the paper uses 1")
    rest = check_real("rest", rest, hint="rest is HAT's C, the paper uses 0")
    return Method("RLfD (HAT)", prior="hat", prior_params=(("B", bonus), ("C", rest)), initialise=True,
                  initialise_as=initialise_as)


def lfd() -> Method:
    """LfD: execute the C4.5 decision tree's policy, no learning."""
    return Method("LfD", prior="hat", prior_params=(("B", 1.0), ("C", 0.0)), learn=False)


def paper_methods(domain: str, *, sigma: float | None = None, next_action: str | None = None,
                  look_ahead: bool = False, initialise_as: str = "offset",
                  with_look_ahead: bool = False) -> dict[str, Method]:
    """The methods of section 5, by label, with the paper's parameters for ``domain``: the one catalogue.

    Cart Pole: "For the shaping component, σ = 0.2", Φᴰ initialises *and* shapes (section 5.1).
    Mario: σ = 0.5, and shaping *initialises only* ("we only use it to initialize the Q-function", 5.2).
    HAT uses B = 1 and C = 0 in both.

    Parameters
    ----------
    domain : {"cartpole", "mario"}
    sigma, next_action, look_ahead, initialise_as
        Departures from the paper for RLfD (shaping) (and ``initialise_as`` for HAT): the
        readings of the sensitivity study.
    with_look_ahead : bool
        Add RLfD (shaping) with look-ahead advice (:data:`LOOK_AHEAD`) beside the paper's four.

    Returns
    -------
    dict
        ``{"RL", "RLfD (shaping)", "RLfD (HAT)", "LfD"}`` (and :data:`LOOK_AHEAD`) → :class:`Method`.

    Examples
    --------
    >>> sorted(paper_methods("mario"))
    ['LfD', 'RL', 'RLfD (HAT)', 'RLfD (shaping)']
    >>> paper_methods("mario")["RLfD (shaping)"].shape
    False
    """
    check_choice("domain", domain, PAPER_SIGMA, hint="the paper's domains are 'cartpole' and 'mario'")
    sigma = PAPER_SIGMA[domain] if sigma is None else sigma
    shape = domain == "cartpole"
    methods = {"RL": rl(),
               SHAPING: rlfd_shaping(sigma, shape=shape, next_action=next_action, look_ahead=look_ahead,
                                     initialise_as=initialise_as),
               "RLfD (HAT)": rlfd_hat(initialise_as=initialise_as), "LfD": lfd()}
    if with_look_ahead:
        methods[LOOK_AHEAD] = rlfd_shaping(sigma, shape=shape, look_ahead=True, initialise_as=initialise_as)
    return methods
