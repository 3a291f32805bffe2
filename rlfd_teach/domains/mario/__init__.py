"""MiniMario: a small Mario-like platformer for the paper's second domain (section 5.2).

- :mod:`.levels` -- :class:`Level`, seeded procedural levels, levels drawn as text;
- :mod:`.engine` -- the compiled game step (numba), its physics and reward table;
- :mod:`.abstraction` -- the paper's state abstraction (tabular index, [0, 1] vector) and the receptive field;
- :mod:`.env` -- :class:`MiniMarioEnv`, the Gymnasium environment ``rlfd_teach/MiniMario-v0``;
- :mod:`.domain` -- the paper's episode (:data:`SPEC`, a :class:`MarioSpec`) and the domain object :data:`MARIO`;
- :mod:`.render` -- drawing frames and playing them back as an animation;
- :mod:`.bench` -- steps per second of the engine and of the Gymnasium API.
"""

from .abstraction import N_ABSTRACT_STATES, observation_index, observation_vector
from .domain import MARIO, SPEC, MarioSpec, abstract_features_of_index, normalise
from .env import ACTION_MEANINGS, MiniMarioEnv
from .levels import Level, level_from_text, level_to_text, make_level

__all__ = ["ACTION_MEANINGS", "Level", "MARIO", "MiniMarioEnv", "MarioSpec", "N_ABSTRACT_STATES", "SPEC",
           "abstract_features_of_index", "level_from_text", "level_to_text", "make_level", "normalise",
           "observation_index", "observation_vector"]
