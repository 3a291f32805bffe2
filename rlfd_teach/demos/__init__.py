"""Demonstrations as data: recorded state-action pairs, simple policies that produce them, and their files.

>>> from rlfd_teach.demos import Demonstration, record, hand_coded_cartpole, RandomPolicy

- :class:`Demonstration` -- states (n, d), actions (n,), episode starts and metadata;
  ``demo.save(path)`` / ``Demonstration.load(path)`` keep it in a versioned ``.npz``.
- :func:`record` -- run a policy, with a probability of random moves, for exactly n steps.
- :func:`episode_lengths` -- how long a policy keeps an episode going (Cart Pole: steps balanced).
- :func:`hand_coded_cartpole`, :class:`RandomPolicy` -- two Cart Pole demonstrators that learn nothing;
  the demonstrators that train agents (the paper's near-optimal RL agent, Mario's four) are in
  :mod:`rlfd_teach.demonstrators`, above the experiments that train them.
"""

from .demonstration import Demonstration
from .policies import RandomPolicy, hand_coded_cartpole
from .recording import PAPER_RANDOM_MOVE_PROB, episode_lengths, record
from .storage import ArchiveError

__all__ = [
    "ArchiveError",
    "Demonstration",
    "PAPER_RANDOM_MOVE_PROB",
    "RandomPolicy",
    "episode_lengths",
    "hand_coded_cartpole",
    "record",
]
