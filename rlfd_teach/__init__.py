"""rlfd-teach: a course on Reinforcement Learning from Demonstration through Shaping.

Brys, Harutyunyan, Suay, Chernova, Taylor and Nowé, "Reinforcement Learning from
Demonstration through Shaping", IJCAI 2015.  The library is organised so that each
module holds one idea of the paper; see ``DESIGN.md`` and the course notebooks.
"""

__version__ = "0.1.0"

from . import _numba_cache

_numba_cache.configure()

import gymnasium as _gymnasium  # noqa: E402  (numba's cache is configured before any kernel module loads)

_gymnasium.register(id="rlfd_teach/MiniMario-v0", entry_point="rlfd_teach.domains.mario.env:MiniMarioEnv")
