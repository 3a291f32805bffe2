"""The Cart Pole demonstrations the dashboards offer, recorded once per process and kept.

Section 5 of the paper: "We will use a range of different demonstrations, varying in
length and demonstrator (human, RL expert, etc.)".  The dashboards name three
demonstrators; each demonstration is recorded with 5% random moves (section 5.1,
footnote 3) from its own seed, so the same (demonstrator, length, seed) always gives
the same demonstration.
"""

from __future__ import annotations

from functools import lru_cache

from ..demonstrators.cartpole import train_cartpole_demonstrator
from ..demos import PAPER_RANDOM_MOVE_PROB, Demonstration, RandomPolicy, hand_coded_cartpole, record
from ..domains.cartpole import CARTPOLE, N_ACTIONS
from ..validation import check_choice, check_int

#: Demonstrator names shown in the dashboards, and how to make each policy from a seed.
DEMONSTRATORS = {
    "near-optimal RL agent (paper)": lambda seed: train_cartpole_demonstrator(),
    "hand-coded controller": lambda seed: hand_coded_cartpole,
    "random moves": lambda seed: RandomPolicy(N_ACTIONS, seed),
}
DEFAULT_DEMONSTRATOR = "near-optimal RL agent (paper)"


@lru_cache(maxsize=256)
def demonstration(demonstrator: str = DEFAULT_DEMONSTRATOR, length: int = 128, seed: int = 0) -> Demonstration:
    """A Cart Pole demonstration of exactly ``length`` steps by one of the :data:`DEMONSTRATORS`.

    Parameters
    ----------
    demonstrator : str
        A key of :data:`DEMONSTRATORS`.  The near-optimal RL agent is trained on first
        use (a few seconds, then cached on disk).
    length : int >= 1
        Number of recorded state-action pairs.
    seed : int >= 0
        Seeds the episodes' start states and the 5% random moves.

    Returns
    -------
    Demonstration
        Cached: the same arguments return the same (read-only) object.

    Examples
    --------
    >>> demo = demonstration("hand-coded controller", length=16, seed=0)
    >>> len(demo), demo.random_move_prob
    (16, 0.05)
    """
    check_choice("demonstrator", demonstrator, DEMONSTRATORS)
    length = check_int("length", length, 1)
    seed = check_int("seed", seed, 0)
    policy = DEMONSTRATORS[demonstrator](seed)
    return record(CARTPOLE, policy, length, PAPER_RANDOM_MOVE_PROB, seed=seed)
