"""The learners' configurations: Watkins's Q(λ) with tile coding (Cart Pole) and tabular (Mario).

A configuration holds what the *learner* is — its step size, discount, exploration, trace decay,
features and initial values — and nothing of the domain (:mod:`rlfd_teach.domains`) or of the
experiment (:class:`~rlfd_teach.experiments.trial.TrialScale`).  The defaults are the paper's:

- Cart Pole (section 5.1): "Q(λ)-learning with tile-coding function approximation. Parameters are
  α = 0.25/16, γ = 1, ε = 0.05, λ = 0.25, with 16 10×10×10×10 tilings."
- Mario (section 5.2): "tabular Q(λ)-learning [...] α = 0.01, γ = 0.9, ε = 0.05, and λ = 0.5."

>>> PAPER_LEARNER["cartpole"].alpha == 0.25 / 16, PAPER_LEARNER["mario"].lam
(True, 0.5)
"""

from __future__ import annotations

from dataclasses import dataclass

from ..domains.cartpole import REWARDS, CartPoleSpec
from ..validation import check_choice, check_int, check_learning_parameters

#: Initial action values Q₀ = θ₀ᵀφ of the tile-coded learner: 0 (optimistic under the sparse reward) or
#: "pessimistic", the return of the worst capped episode (:meth:`TileCodedQLambda.initial_value`).
INITIAL_VALUES = ("zero", "pessimistic")


@dataclass(frozen=True)
class QLambda:
    """What every learner of the paper is: Watkins's Q(λ) with step size α, discount γ, ε-greedy and trace decay λ.

    Parameters
    ----------
    alpha, gamma, epsilon, lam : float
        α in (0, ∞), γ in (0, 1], ε in [0, 1], λ in [0, 1].
    """

    alpha: float
    gamma: float
    epsilon: float
    lam: float

    def __post_init__(self):
        check_learning_parameters(self.alpha, self.gamma, self.epsilon, self.lam)


@dataclass(frozen=True)
class TileCodedQLambda(QLambda):
    """Watkins's Q(λ) on tile-coded features, with replacing traces (Cart Pole, section 5.1).

    Parameters
    ----------
    alpha, gamma, epsilon, lam : float
        See :class:`QLambda`; the defaults are the paper's Cart Pole values.
    n_tilings, tiles_per_dim : int
        ``n_tilings`` tilings of ``tiles_per_dim`` tiles per state variable (Sutton's asymmetric offsets).
    initial_q : {"zero", "pessimistic"}
        Q₀ of every state and action (:data:`INITIAL_VALUES`).
    """

    alpha: float = 0.25 / 16
    gamma: float = 1.0
    epsilon: float = 0.05
    lam: float = 0.25
    n_tilings: int = 16
    tiles_per_dim: int = 10
    initial_q: str = "zero"

    def __post_init__(self):
        super().__post_init__()
        check_int("n_tilings", self.n_tilings, 1)
        check_int("tiles_per_dim", self.tiles_per_dim, 1)
        check_choice("initial_q", self.initial_q, INITIAL_VALUES)

    def initial_value(self, spec: CartPoleSpec) -> float:
        """Q₀ of every state and action before learning in the episodes of ``spec``.

        0, or (pessimistic) the return of the worst capped episode: −1 under "failure" (fall at
        once), +1 under "alive" (one step), and −max_steps under "cost" (every step costs 1).
        """
        if self.initial_q == "zero":
            return 0.0
        step, failure = REWARDS[spec.reward]
        return min(failure, step * (spec.max_steps - 1) + failure, step * spec.max_steps)


@dataclass(frozen=True)
class TabularQLambda(QLambda):
    """Watkins's Q(λ) on a table of states (MiniMario's 7072 abstract states, section 5.2).

    The defaults are the paper's Mario values (see :class:`QLambda`).
    """

    alpha: float = 0.01
    gamma: float = 0.9
    epsilon: float = 0.05
    lam: float = 0.5


#: The paper's learner of each domain.
PAPER_LEARNER = {"cartpole": TileCodedQLambda(), "mario": TabularQLambda()}
