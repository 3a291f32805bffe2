"""What the agent sees: the paper's state abstraction, and the full receptive field.

Brys et al. (2015), section 5.2: "The state-space used by the agent consists of
four boolean variables (telling whether Mario is able to jump, on the ground,
which direction he is facing, and whether he is able to shoot fireballs), and two
variables indicating the relative position (x and y) of the closest enemy within
a 21×21 grid surrounding Mario."

Features
--------
``features = (can_jump, on_ground, facing_right, can_shoot, dx, dy)``

- ``can_jump``: on the ground and the jump key released (Mario AI's ``mayJump``);
- ``on_ground``; ``facing_right``;
- ``can_shoot``: fire mode and fewer than two fireballs on screen;
- ``(dx, dy)``: cell offset of the closest living enemy from Mario, columns to
  the right and rows *down* (``dy > 0`` is below Mario), each in ``-10 .. 10``;
  ``(11, 11)`` when no enemy is in the 21×21 window.  A sprite's cell is the
  cell of its bottom-centre pixel; "closest" is the smallest dx² + dy² (the
  first enemy of the level on ties).

Tabular index and size
----------------------
``booleans = 8 can_jump + 4 on_ground + 2 facing_right + can_shoot``  (0 .. 15)

``position = 21 (dy + 10) + (dx + 10)`` for an enemy in the window, else 441

``index = 442 booleans + position``, so there are 2⁴ × (21·21 + 1) = 7072 states.
(Some are unreachable: Mario who can jump is on the ground.)

Vector for Φᴰ
-------------
``vector = (can_jump, on_ground, facing_right, can_shoot, (dx + 10)/21, (dy + 10)/21)``
in [0, 1]⁶: the window's offsets spread over [0, 20/21] and "no enemy" sits at
1, just beyond its far corner, so the Gaussian g(s, sᵈ) = exp(−‖s − sᵈ‖²/(2σ))
of section 3 treats "no enemy" as one more, distant, position.

Receptive field
---------------
The 21×21 grid of cell codes around Mario (Mario at ``[10, 10]``, row = down),
for students who want more than the paper's abstraction: the tile codes of
``engine.TILE_NAMES`` (both question blocks show as ``engine.QUESTION_COIN``, so
the grid does not reveal what is inside), the level's side walls as
``engine.HARD_BLOCK``, open sky and gaps as ``EMPTY``, and on top the sprites
``WALKER_CELL``, ``SPIKY_CELL`` and ``FIREBALL_CELL``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ...validation import check_array
from . import engine as e

WINDOW = 21
RADIUS = WINDOW // 2
NO_ENEMY = RADIUS + 1  # (dx, dy) = (11, 11)
N_POSITIONS = WINDOW * WINDOW + 1
N_BOOLEANS = 4
N_ABSTRACT_STATES = 2**N_BOOLEANS * N_POSITIONS
N_FEATURES = N_BOOLEANS + 2
FEATURE_NAMES = ("can_jump", "on_ground", "facing_right", "can_shoot", "enemy_dx", "enemy_dy")
FEATURE_LOW = np.array([0, 0, 0, 0, -RADIUS, -RADIUS], np.int64)
FEATURE_HIGH = np.array([1, 1, 1, 1, NO_ENEMY, NO_ENEMY], np.int64)

WALKER_CELL, SPIKY_CELL, FIREBALL_CELL = len(e.TILE_NAMES), len(e.TILE_NAMES) + 1, len(e.TILE_NAMES) + 2
CELL_NAMES = e.TILE_NAMES[:e.QUESTION_POWERUP] + ("(unused)",) + e.TILE_NAMES[e.QUESTION_POWERUP + 1:] + (
    "walker", "spiky", "fireball")
N_CELL_KINDS = len(CELL_NAMES)


@e.inlined
def sprite_cell(x, y, width, height):
    """``(col, row)`` of a sprite's bottom-centre pixel."""
    return (x + width // 2) // e.TILE, (y + height - 1) // e.TILE


@e.inlined
def mario_cell(state):
    """The tile (column, row) Mario's sprite occupies."""
    mario = state.mario
    return sprite_cell(mario[e.X], mario[e.Y], e.MARIO_WIDTH, e.mario_height(mario[e.MODE]))


@e.inlined
def closest_enemy(state):
    """``(dx, dy)`` of the closest living enemy in the 21×21 window, or ``(11, 11)``."""
    col, row = mario_cell(state)
    enemies = state.enemies
    best_dx, best_dy, best = NO_ENEMY, NO_ENEMY, 3 * WINDOW * WINDOW
    for i in range(enemies.shape[0]):
        if enemies[i, e.E_STATUS] == e.DEAD:
            continue
        enemy_col, enemy_row = sprite_cell(enemies[i, e.E_X], enemies[i, e.E_Y], e.ENEMY_WIDTH, e.ENEMY_HEIGHT)
        dx, dy = enemy_col - col, enemy_row - row
        if abs(dx) <= RADIUS and abs(dy) <= RADIUS and dx * dx + dy * dy < best:
            best_dx, best_dy, best = dx, dy, dx * dx + dy * dy
    return best_dx, best_dy


@e.inlined
def feature_tuple(state):
    """``(can_jump, on_ground, facing_right, can_shoot, dx, dy)`` as a tuple of ints (no allocation)."""
    mario = state.mario
    dx, dy = closest_enemy(state)
    return (1 if e.may_jump(mario) else 0, 1 if mario[e.ON_GROUND] else 0, 1 if mario[e.FACING_RIGHT] else 0,
            1 if e.may_shoot(state) else 0, dx, dy)


@njit(cache=True)
def abstract_features(state, out):
    """Write the six features of :func:`feature_tuple` into ``out`` (int64, 6)."""
    features = feature_tuple(state)
    for i in range(N_FEATURES):
        out[i] = features[i]
    return out


@e.inlined
def index_of_features(features):
    """``442 (8 can_jump + 4 on_ground + 2 facing_right + can_shoot) + position`` (see the module docstring)."""
    booleans = 8 * features[0] + 4 * features[1] + 2 * features[2] + features[3]
    if features[4] == NO_ENEMY:
        position = N_POSITIONS - 1
    else:
        position = WINDOW * (features[5] + RADIUS) + features[4] + RADIUS
    return N_POSITIONS * booleans + position


@e.inlined
def vector_of_features(features, out):
    """The features as a point of [0, 1]⁶ for Φᴰ, written into ``out`` (float64, 6)."""
    for i in range(N_BOOLEANS):
        out[i] = features[i]
    for i in range(N_BOOLEANS, N_FEATURES):
        out[i] = (features[i] + RADIUS) / WINDOW
    return out


@njit(cache=True)
def abstract_index(state):
    """The tabular state of section 5.2, an integer in ``0 .. 7071``."""
    return index_of_features(feature_tuple(state))


@njit(cache=True)
def abstract_vector(state, out):
    """The abstract state as a [0, 1]⁶ vector for Φᴰ, written into ``out`` (float64, 6)."""
    return vector_of_features(feature_tuple(state), out)


@njit(cache=True)
def receptive_field(state, out):
    """Write the 21×21 grid of cell codes around Mario into ``out`` (int8, 21×21)."""
    tiles = state.tiles
    height, width = tiles.shape
    col, row = mario_cell(state)
    for r in range(WINDOW):
        for c in range(WINDOW):
            level_row, level_col = row - RADIUS + r, col - RADIUS + c
            if level_col < 0 or level_col >= width:
                out[r, c] = e.HARD_BLOCK
            elif level_row < 0 or level_row >= height:
                out[r, c] = e.EMPTY
            else:
                kind = tiles[level_row, level_col]
                out[r, c] = e.QUESTION_COIN if kind == e.QUESTION_POWERUP else kind
    enemies = state.enemies
    for i in range(enemies.shape[0]):
        if enemies[i, e.E_STATUS] != e.DEAD:
            enemy_col, enemy_row = sprite_cell(enemies[i, e.E_X], enemies[i, e.E_Y], e.ENEMY_WIDTH, e.ENEMY_HEIGHT)
            _mark(out, enemy_col - col, enemy_row - row,
                  WALKER_CELL if enemies[i, e.E_KIND] == e.WALKER else SPIKY_CELL)
    fireballs = state.fireballs
    for i in range(fireballs.shape[0]):
        if fireballs[i, e.F_ACTIVE]:
            ball_col, ball_row = sprite_cell(fireballs[i, e.F_X], fireballs[i, e.F_Y], e.FIREBALL_SIZE, e.FIREBALL_SIZE)
            _mark(out, ball_col - col, ball_row - row, FIREBALL_CELL)
    return out


@e.inlined
def _mark(grid, dx, dy, code):
    if abs(dx) <= RADIUS and abs(dy) <= RADIUS:
        grid[dy + RADIUS, dx + RADIUS] = code


# ================================================================================
# For observations handed out by the Gymnasium environment
# ================================================================================
def _check_observation(observation) -> np.ndarray:
    features = check_array("observation", observation, shape=(N_FEATURES,), dtype=np.int64,
                           hint="pass the abstract observation of MiniMarioEnv (observation='abstract')")
    if np.any(features < FEATURE_LOW) or np.any(features > FEATURE_HIGH) or (
            (features[4] == NO_ENEMY) != (features[5] == NO_ENEMY)):
        raise ValueError(f"observation {features.tolist()} is not an abstract MiniMario state: booleans in {{0, 1}}, "
                         f"(dx, dy) in -10..10, or (11, 11) for no enemy")
    return features


def observation_index(observation) -> int:
    """The tabular index (``0 .. 7071``) of an abstract observation of ``MiniMarioEnv``.

    Examples
    --------
    >>> observation_index([1, 1, 1, 0, 11, 11])   # can jump, on ground, facing right, no enemy
    6629
    """
    return int(index_of_features(_check_observation(observation)))


def observation_vector(observation) -> np.ndarray:
    """The [0, 1]⁶ vector (for Φᴰ) of an abstract observation of ``MiniMarioEnv``.

    Examples
    --------
    >>> observation_vector([1, 1, 1, 0, 11, 11]).tolist()
    [1.0, 1.0, 1.0, 0.0, 1.0, 1.0]
    """
    return vector_of_features(_check_observation(observation), np.empty(N_FEATURES, np.float64))
