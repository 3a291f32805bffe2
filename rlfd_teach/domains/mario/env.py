"""``MiniMarioEnv``: the Gymnasium face of MiniMario (``rlfd_teach/MiniMario-v0``).

A thin wrapper: every tick is :func:`rlfd_teach.domains.mario.engine.step`, the
same compiled kernel the paper-scale experiments run, so what a student plays
and what the experiments measure cannot diverge.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from ...validation import check_choice, check_int
from . import abstraction, engine, levels, render

ACTION_MEANINGS = tuple(
    "+".join([direction] + (["jump"] if jump else []) + (["speed"] if speed else []))
    for direction in ("left", "none", "right") for jump in (0, 1) for speed in (0, 1)
)
OBSERVATIONS = ("abstract", "grid")


class MiniMarioEnv(gym.Env):
    """A small Mario-like platformer with the paper's state abstraction (Brys et al. 2015, section 5.2).

    Mario runs and jumps through a seeded level of ground, gaps, pipes,
    staircases, bricks, question blocks, coins, walkers and spikies towards a
    flag.  The rules, physics constants and reward table are documented in
    :mod:`rlfd_teach.domains.mario.engine`; the generator and its difficulty
    settings in :mod:`rlfd_teach.domains.mario.levels`.

    Actions
    -------
    ``Discrete(12)``: ``action = 4 * (direction + 1) + 2 * jump + speed`` with
    direction -1 (left), 0 (none), +1 (right); ``ACTION_MEANINGS`` names them::

        0 left            4 none            8 right
        1 left+speed      5 none+speed      9 right+speed
        2 left+jump       6 none+jump      10 right+jump
        3 left+jump+speed 7 none+jump+speed 11 right+jump+speed

    Jumping starts only from the ground and only after the jump key was released;
    holding it longer jumps higher.  Speed runs; in fire mode a fresh press also
    throws a fireball.

    Observations
    ------------
    ``observation="abstract"`` (the paper's): ``MultiDiscrete`` vector
    ``(can_jump, on_ground, facing_right, can_shoot, dx, dy)``, the closest
    enemy's cell offset ``dx, dy`` in ``-10 .. 10`` (``dy > 0`` is below Mario), or
    ``(11, 11)`` when no enemy is within the 21×21 window.
    :func:`~rlfd_teach.domains.mario.abstraction.observation_index` maps it to
    ``0 .. 7071`` for a Q-table, and
    :func:`~rlfd_teach.domains.mario.abstraction.observation_vector` to [0, 1]⁶ for Φᴰ.

    ``observation="grid"``: a ``Dict`` with ``"receptive_field"``, the 21×21
    cell codes around Mario (``abstraction.CELL_NAMES``), and ``"mario"``,
    ``(mode, can_jump, on_ground, facing_right, can_shoot)``.

    Episode end
    -----------
    ``terminated`` on a win (touching the flag) or a death (hurt while small,
    falling into a gap); ``truncated`` when the time limit runs out.  ``info``
    holds the running ``score`` (the return so far), the ``outcome``
    (``"running"``, ``"win"``, ``"death"`` or ``"timeout"``), and ``tick``,
    ``x``, ``mode``, ``coins``, ``kills``, ``hurts``, ``power_ups``.

    Parameters
    ----------
    render_mode : {None, "rgb_array"}
    difficulty : int
        0 .. 3, see :mod:`~rlfd_teach.domains.mario.levels`.
    level_seed : int or None
        The level's seed: the same level every episode (as in the paper, where the
        agent learns one level).  ``None`` draws a new level at every reset from
        the seed given to ``reset``.
    length : int
        Level width in tiles.
    time_limit : int, optional
        Ticks per episode; default 5 per tile of the level.
    start_mode : {"small", "big", "fire"}
    observation : {"abstract", "grid"}
    level : Level, optional
        A ready level (e.g. from :func:`~rlfd_teach.domains.mario.levels.level_from_text`);
        when given, the generator's arguments above are not used.

    Examples
    --------
    >>> import gymnasium as gym
    >>> from rlfd_teach.domains.mario.abstraction import observation_index
    >>> env = gym.make("rlfd_teach/MiniMario-v0", difficulty=1, level_seed=0)
    >>> observation, info = env.reset(seed=0)
    >>> observation.tolist(), observation_index(observation)
    ([1, 1, 1, 0, 11, 11], 6629)
    >>> observation, reward, terminated, truncated, info = env.step(8)   # right
    >>> reward, info["outcome"]
    (0.0, 'running')
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 15}

    def __init__(self, render_mode: str | None = None, difficulty: int = 1, level_seed: int | None = 0,
                 length: int = 80, time_limit: int | None = None, start_mode: str = "big",
                 observation: str = "abstract", level: levels.Level | None = None):
        self.render_mode = check_choice("render_mode", render_mode, (None, *self.metadata["render_modes"]))
        self.observation = check_choice("observation", observation, OBSERVATIONS,
                                        hint="'abstract' is the paper's state, 'grid' adds the receptive field")
        if level is not None and not isinstance(level, levels.Level):
            raise TypeError(f"level must be a Level from make_level or level_from_text (got {type(level).__name__})")
        if level_seed is not None:
            check_int("level_seed", level_seed, 0, hint="an integer seed, or None for a new level every reset")
        self.level_seed = level_seed
        self._settings = dict(difficulty=difficulty, length=length, time_limit=time_limit, start_mode=start_mode)
        self._fixed_level = level is not None
        self.level = level if level is not None else levels.make_level(level_seed or 0, **self._settings)
        self.state: engine.GameState | None = None

        self.action_space = spaces.Discrete(engine.N_ACTIONS)
        if self.observation == "abstract":
            self.observation_space = spaces.MultiDiscrete(
                abstraction.FEATURE_HIGH - abstraction.FEATURE_LOW + 1, start=abstraction.FEATURE_LOW)
        else:
            window = (abstraction.WINDOW, abstraction.WINDOW)
            self.observation_space = spaces.Dict({
                "receptive_field": spaces.Box(0, abstraction.N_CELL_KINDS - 1, window, np.int8),
                "mario": spaces.MultiDiscrete([len(engine.MODE_NAMES), 2, 2, 2, 2]),
            })

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start a new game (a new level when the env draws levels); returns the observation and info."""
        super().reset(seed=seed)
        if self.level_seed is None and not self._fixed_level:
            self.level = levels.make_level(int(self.np_random.integers(2**31 - 1)), **self._settings)
        self.state = engine.new_game(self.level)
        return self._observe(), self._info()

    def step(self, action):
        """Play ``action`` for one tick; returns observation, reward, terminated, truncated and info."""
        if self.state is None:
            raise RuntimeError("call reset() before step()")
        if self.state.game[engine.OUTCOME] != engine.RUNNING:
            raise RuntimeError(f"the episode is over ({engine.outcome_name(self.state)}); call reset() to play again")
        if isinstance(action, np.ndarray) and action.ndim == 0:
            action = action.item()
        action = check_int("action", action, 0, engine.N_ACTIONS - 1,
                           hint="actions are 0..11, see MiniMarioEnv's docstring or ACTION_MEANINGS")
        reward, terminated, truncated = engine.step(self.level, self.state, action)
        return self._observe(), reward, bool(terminated), bool(truncated), self._info()

    def render(self):
        """The current frame as an RGB array (``render_mode='rgb_array'``), else None with a warning."""
        if self.render_mode is None:
            gym.logger.warn("render() needs render_mode='rgb_array', e.g. gym.make(..., render_mode='rgb_array')")
            return None
        if self.state is None:
            raise RuntimeError("call reset() before render()")
        return render.draw_frame(self.level, self.state)

    def _observe(self):
        features = abstraction.abstract_features(self.state, np.empty(abstraction.N_FEATURES, np.int64))
        if self.observation == "abstract":
            return features
        field = abstraction.receptive_field(self.state, np.empty((abstraction.WINDOW,) * 2, np.int8))
        mario = np.array([self.state.mario[engine.MODE], *features[:abstraction.N_BOOLEANS]], np.int64)
        return {"receptive_field": field, "mario": mario}

    def _info(self) -> dict:
        game, mario = self.state.game, self.state.mario
        return {
            "score": int(game[engine.SCORE]), "outcome": engine.outcome_name(self.state),
            "tick": int(game[engine.TICK]), "x": int(mario[engine.X]), "mode": engine.MODE_NAMES[mario[engine.MODE]],
            "coins": int(game[engine.COINS]), "kills": int(game[engine.KILLS]), "hurts": int(game[engine.HURTS]),
            "power_ups": int(game[engine.POWER_UPS]),
        }
