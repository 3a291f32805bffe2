"""MiniMario levels: seeded procedural generation, and levels drawn as text.

A :class:`Level` is plain data (arrays and integers) so the compiled engine can
read it.  :func:`make_level` builds one from a seed and a difficulty, in the
spirit of the Mario AI benchmark's level generator (``-ls`` seed, ``-ld``
difficulty): flat ground with gaps, pipes and staircases, rows of bricks and
question blocks, floating coins, walkers and spikies, and a flag near the end.
:func:`level_from_text` turns a small drawing into a level, which is how the
tests pin down each rule of the game.

Difficulty settings
-------------------
==========  ============  =======  ========  ===================  ============
difficulty  gap (weight)  max gap  max pipe  enemy chance per     spiky share
                          (tiles)  (tiles)   flat tile
==========  ============  =======  ========  ===================  ============
0           none          --       2         0.15                 0
1           0.15          3        3         0.20                 0.25
2           0.25          4        3         0.25                 0.35
3           0.35          5        4         0.30                 0.5
==========  ============  =======  ========  ===================  ============

Obstacles are drawn with weights flat 1, gap (above), pipe 0.5, staircase 0.3.
Each obstacle (a gap, a pipe, a staircase, or nothing) is followed by 3-7 tiles of
flat ground that may carry a row of blocks (bricks, coin and power-up question
blocks) or floating coins, and enemies.  The first 10 and the last 10 tiles are
flat and empty; the flag stands 5 tiles before the end.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ...validation import check_choice, check_int
from . import engine as e

HEIGHT = 15
GROUND_ROW = 13  # the top row of the ground: Mario stands on it
START_COLUMN = 2
SAFE_START = 10
SAFE_END = 10
FLAG_FROM_END = 5
BLOCK_ROW = GROUND_ROW - 4  # rows of blocks: a hop from the ground bumps them
COIN_ROW = GROUND_ROW - 3
TICKS_PER_TILE = 5  # default time limit: 5 ticks per tile (walking takes 4)
DIFFICULTIES = (0, 1, 2, 3)


class Difficulty(NamedTuple):
    """How hard a generated level is: the weights and sizes of its gaps, pipes and enemies."""

    gap_weight: float
    max_gap: int
    max_pipe: int
    enemy_chance: float
    spiky_share: float


DIFFICULTY_SETTINGS = {
    0: Difficulty(gap_weight=0.0, max_gap=0, max_pipe=2, enemy_chance=0.15, spiky_share=0.0),
    1: Difficulty(gap_weight=0.15, max_gap=3, max_pipe=3, enemy_chance=0.2, spiky_share=0.25),
    2: Difficulty(gap_weight=0.25, max_gap=4, max_pipe=3, enemy_chance=0.25, spiky_share=0.35),
    3: Difficulty(gap_weight=0.35, max_gap=5, max_pipe=4, enemy_chance=0.3, spiky_share=0.5),
}


class Level(NamedTuple):
    """A level: what the engine needs to start and referee a game (never mutated).

    Attributes
    ----------
    tiles : int8 array (height, width)
        Tile codes ``engine.EMPTY .. engine.FLAG`` (see ``engine.TILE_NAMES``).
    enemies : int32 array (n, 3)
        One row per enemy: kind (``engine.WALKER`` or ``engine.SPIKY``), x, y in pixels.
    start_x, start_bottom : int
        Mario's left edge and feet at the start, in pixels.
    start_mode : int
        ``engine.SMALL``, ``engine.BIG`` or ``engine.FIRE``.
    exit_column : int
        Touching this column wins (the flag's column; the width when there is no flag).
    time_limit : int
        Ticks before the time-out.
    """

    tiles: np.ndarray
    enemies: np.ndarray
    start_x: int
    start_bottom: int
    start_mode: int
    exit_column: int
    time_limit: int


def _check_start_mode(start_mode: str) -> int:
    check_choice("start_mode", start_mode, e.MODE_NAMES, hint="Mario starts small, big or fire")
    return e.MODE_NAMES.index(start_mode)


def _check_time_limit(time_limit, default: int) -> int:
    if time_limit is None:
        return default
    return check_int("time_limit", time_limit, 1, hint="the number of ticks before the time-out")


# ================================================================================
# Procedural levels
# ================================================================================
def make_level(seed: int, difficulty: int = 1, length: int = 80, time_limit: int | None = None,
               start_mode: str = "big") -> Level:
    """Generate a level from a seed: the same seed and settings give the same level.

    Parameters
    ----------
    seed : int
        Non-negative level seed (Mario AI's ``-ls``).
    difficulty : int
        0, 1, 2 or 3 (see the module's table).
    length : int
        Width in tiles, at least 32 (80 tiles are five screens of 16).
    time_limit : int, optional
        Ticks before the time-out; default 5 per tile (walking needs 4 per tile).
    start_mode : str
        ``"small"``, ``"big"`` (default: one hurt is forgiven) or ``"fire"``.  A
        fire Mario who taps the speed key at random clears most enemies with
        fireballs, which makes the hand-coded agent of section 5.2 hard to beat.

    Returns
    -------
    Level

    Examples
    --------
    >>> level = make_level(seed=3, difficulty=2)
    >>> level.tiles.shape, level.time_limit
    ((15, 80), 400)
    """
    seed = check_int("seed", seed, 0, hint="the level seed is a non-negative integer, e.g. seed=0")
    difficulty = check_int("difficulty", difficulty, DIFFICULTIES[0], DIFFICULTIES[-1],
                           hint="0 is the easiest (no gaps), 3 the hardest")
    length = check_int("length", length, SAFE_START + SAFE_END + 12, hint="the level's width in tiles")
    time_limit = _check_time_limit(time_limit, TICKS_PER_TILE * length)
    mode = _check_start_mode(start_mode)

    settings = DIFFICULTY_SETTINGS[difficulty]
    rng = np.random.default_rng(seed)
    tiles = np.zeros((HEIGHT, length), np.int8)
    tiles[GROUND_ROW:, :] = e.GROUND
    enemies: list[tuple[int, int, int]] = []

    obstacles = ("flat", "gap", "pipe", "steps")
    weights = np.array([1.0, settings.gap_weight, 0.5, 0.3])
    col, end = SAFE_START, length - SAFE_END
    while col < end:
        obstacle = obstacles[rng.choice(len(obstacles), p=weights / weights.sum())]
        width = _obstacle_width(obstacle, rng, settings)
        if col + width > end:
            break
        _build_obstacle(tiles, obstacle, col, width, rng, settings)
        col += width
        run = min(int(rng.integers(3, 8)), end - col)
        _decorate_flat(tiles, enemies, col, run, rng, settings)
        col += run

    exit_column = length - FLAG_FROM_END
    tiles[GROUND_ROW - 9:GROUND_ROW, exit_column] = e.FLAG
    return Level(tiles, _enemy_array(enemies), START_COLUMN * e.TILE + 2, GROUND_ROW * e.TILE, mode,
                 exit_column, time_limit)


def _obstacle_width(obstacle: str, rng: np.random.Generator, settings: Difficulty) -> int:
    if obstacle == "gap":
        return int(rng.integers(2, settings.max_gap + 1))
    if obstacle == "pipe":
        return 2
    if obstacle == "steps":
        return 2 * int(rng.integers(2, 5))
    return 0


def _build_obstacle(tiles, obstacle: str, col: int, width: int, rng, settings: Difficulty) -> None:
    if obstacle == "gap":
        tiles[GROUND_ROW:, col:col + width] = e.EMPTY
    elif obstacle == "pipe":
        height = int(rng.integers(2, settings.max_pipe + 1))
        tiles[GROUND_ROW - height:GROUND_ROW, col:col + 2] = e.PIPE
    elif obstacle == "steps":  # a pyramid of hard blocks, up then down
        top = width // 2
        for i in range(width):
            height = min(i + 1, width - i, top)
            tiles[GROUND_ROW - height:GROUND_ROW, col + i] = e.HARD_BLOCK


def _decorate_flat(tiles, enemies: list, col: int, run: int, rng, settings: Difficulty) -> None:
    """Blocks or coins above a flat stretch, and enemies on it (at most one per two tiles)."""
    if run >= 3:
        roll = rng.random()
        if roll < 0.35:
            start = col + 1
            for c in range(start, start + min(int(rng.integers(1, 5)), run - 1)):
                tiles[BLOCK_ROW, c] = rng.choice([e.BRICK, e.QUESTION_COIN, e.QUESTION_POWERUP], p=[0.5, 0.35, 0.15])
        elif roll < 0.55:
            tiles[COIN_ROW, col + 1:col + run - 1] = e.COIN
    last = -2
    for c in range(col, col + run):
        if c - last >= 2 and rng.random() < settings.enemy_chance:
            kind = e.SPIKY if rng.random() < settings.spiky_share else e.WALKER
            enemies.append((kind, c * e.TILE + 1, GROUND_ROW * e.TILE - e.ENEMY_HEIGHT))
            last = c


def _enemy_array(enemies: list) -> np.ndarray:
    return np.array(enemies, np.int32).reshape(-1, 3)


# ================================================================================
# Levels drawn as text
# ================================================================================
TEXT_TILES = {".": e.EMPTY, "#": e.GROUND, "X": e.HARD_BLOCK, "P": e.PIPE, "B": e.BRICK, "?": e.QUESTION_COIN,
              "!": e.QUESTION_POWERUP, "U": e.USED_BLOCK, "o": e.COIN, "m": e.MUSHROOM, "f": e.FIRE_FLOWER,
              "|": e.FLAG}
TEXT_ENEMIES = {"w": e.WALKER, "s": e.SPIKY}
TEXT_MARIO = "M"


def level_from_text(text: str, time_limit: int = 200, start_mode: str = "small") -> Level:
    """Build a level from a drawing, one character per tile.

    ``.`` empty, ``#`` ground, ``X`` hard block, ``P`` pipe, ``B`` brick,
    ``?`` question block with a coin, ``!`` question block with a power-up,
    ``U`` used block, ``o`` coin, ``m`` mushroom, ``f`` fire flower, ``|`` flag
    (its leftmost column is the exit), ``w`` walker, ``s`` spiky, ``M`` Mario
    (standing on the bottom of that cell).  Enemies and Mario stand on empty tiles.

    Examples
    --------
    >>> level = level_from_text('''
    ... ..........
    ... .M...w...|
    ... ##########
    ... ''')
    >>> level.tiles.shape, level.exit_column, level.enemies.tolist()
    ((3, 10), 9, [[0, 81, 16]])
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str drawing of the level (got {type(text).__name__})")
    rows = [line for line in text.strip("\n").splitlines() if line.strip()]
    if not rows or len({len(row) for row in rows}) != 1:
        raise ValueError("text must be a rectangle: every non-empty line the same length "
                         f"(got lengths {[len(row) for row in rows]})")
    time_limit = _check_time_limit(time_limit, 0)
    mode = _check_start_mode(start_mode)
    tiles = np.zeros((len(rows), len(rows[0])), np.int8)
    enemies, marios = [], []
    for r, row in enumerate(rows):
        for c, char in enumerate(row):
            if char in TEXT_TILES:
                tiles[r, c] = TEXT_TILES[char]
            elif char in TEXT_ENEMIES:
                enemies.append((TEXT_ENEMIES[char], c * e.TILE + 1, (r + 1) * e.TILE - e.ENEMY_HEIGHT))
            elif char == TEXT_MARIO:
                marios.append((r, c))
            else:
                allowed = "".join(TEXT_TILES) + "".join(TEXT_ENEMIES) + TEXT_MARIO
                raise ValueError(f"unknown character {char!r} at line {r + 1}, column {c + 1}; allowed: {allowed}")
    if len(marios) != 1:
        raise ValueError(f"the drawing must contain exactly one Mario 'M' (got {len(marios)})")
    (mario_row, mario_col), = marios
    flag_columns = np.flatnonzero((tiles == e.FLAG).any(axis=0))
    exit_column = int(flag_columns[0]) if flag_columns.size else tiles.shape[1]
    return Level(tiles, _enemy_array(enemies), mario_col * e.TILE + 2, (mario_row + 1) * e.TILE, mode,
                 exit_column, time_limit)


def level_to_text(level: Level) -> str:
    """Draw a level as text (the inverse of :func:`level_from_text`, enemies and Mario at their cells)."""
    chars = {code: char for char, code in TEXT_TILES.items()}
    grid = [[chars[int(code)] for code in row] for row in level.tiles]
    for kind, x, y in level.enemies:
        grid[(y + e.ENEMY_HEIGHT - 1) // e.TILE][x // e.TILE] = "ws"[kind]
    grid[(level.start_bottom - 1) // e.TILE][level.start_x // e.TILE] = TEXT_MARIO
    return "\n".join("".join(row) for row in grid)
