"""MiniMario's game step: the rules of the game as small numba kernels.

One implementation serves the student's Gymnasium API and the paper-scale
experiments: :func:`step` below is what :class:`~rlfd_teach.domains.mario.env.MiniMarioEnv`
calls, and what a compiled learning loop calls a billion times.  With
``NUMBA_DISABLE_JIT=1`` the same code runs as plain Python.

The game is deterministic: a level (:class:`~rlfd_teach.domains.mario.levels.Level`)
and a sequence of actions fix the episode.  All randomness lives in the level
generator and in the agent.

Units and physics
-----------------
Positions are integer pixels, 16 per tile, of a box's top-left corner; ``y``
grows downwards (row 0 is the top of the level), velocities are pixels per tick.

=====================  =========  ===============================================
constant               value      meaning
=====================  =========  ===============================================
``TILE``               16 px      side of a tile
``WALK_SPEED``         4 px/tick  top speed without the speed key (a tile in 4 ticks)
``RUN_SPEED``          8 px/tick  top speed with the speed key held
``ACCELERATION``       1 px/tick² change of horizontal speed per tick (ground and air)
``GRAVITY``            1 px/tick² added to the downward speed every tick
``MAX_FALL_SPEED``     12 px/tick terminal speed (< ``TILE``: nothing tunnels)
``JUMP_SPEED``         9 px/tick  upward speed at take-off
``JUMP_HOLD_TICKS``    4 ticks    holding jump suspends gravity this long: a tap
                                  rises 45 px (2.8 tiles), a held jump 72 px (4.5 tiles)
``STOMP_BOUNCE``       7 px/tick  upward speed after stomping a walker
``INVULNERABLE_TICKS`` 24 ticks   grace period after being hurt
``WALKER_SPEED``       2 px/tick  walking speed of a walker
``SPIKY_SPEED``        1 px/tick  walking speed of a spiky
``ACTIVATION_RANGE``   224 px     enemies wake up when Mario is this close (14 tiles)
``FIREBALL_SPEED``     10 px/tick horizontal speed of a fireball
``FIREBALL_BOUNCE``    5 px/tick  upward speed when a fireball hits the floor
``FIREBALL_RANGE``     192 px     a fireball vanishes this far from Mario (12 tiles)
``MAX_FIREBALLS``      2          fireballs on screen at once
=====================  =========  ===============================================

Mario is 12 px wide, 16 px tall when small and 28 px when big or fire; enemies
are 14 x 16 px, fireballs 8 x 8 px.

Rewards (points)
----------------
In the spirit of the Mario AI benchmark's ``MarioSystemOfValues``
(Karakovskiy and Togelius, 2012), whose evaluation the paper reports (section 5.2).
The episode's return is the game's score.

=====================  ======  ==================================================
event                  points  Mario AI value it follows
=====================  ======  ==================================================
distance               +1/px   ``distance = 1`` per pixel moved right (-1 left)
coin                   +16     ``coins = 16``
stomp kill (walker)    +54     ``kills = 42`` + ``killedByStomp = 12``
fireball kill          +46     ``kills = 42`` + ``killedByFire = 4``
mushroom               +58     Mario AI also counts mushrooms eaten; 58 is our
                               weight, just under a fire flower's
fire flower            +64     ``flowerFire = 64``
mode gained / lost     ±32     ``mode = 32`` per mode (paid when the mode changes,
                               so a hurt costs 32)
death                  -256    none in Mario AI (dying there only forfeits the win);
                               here dying costs about a fifth of a level's
                               distance, and also pays -1 for every tick left on
                               the clock (see "time")
win (touch the flag)   +1024   ``win = 1024``
time                   -1/tick Mario AI adds ``timeLeft = 8`` points per second
                               left on the clock at the end, i.e. a constant minus
                               the time used; paying that as -1 per tick tells a
                               learner, tick by tick, that dawdling (or pushing
                               against a pipe) costs.  A death pays the ticks left
                               at once, so dying never saves time: otherwise a
                               learner stuck behind a pipe would rather jump into
                               a gap than wait for the time-out
=====================  ======  ==================================================

Example
-------
A learning loop composes these kernels (all of them compile under ``numba.njit``):

>>> from rlfd_teach.domains.mario import abstraction, engine, levels
>>> from rlfd_teach.learners.policy import random_action
>>> level = levels.make_level(seed=0, difficulty=1)
>>> state = engine.new_game(level)
>>> score, terminated, truncated = 0.0, False, False
>>> while not (terminated or truncated):
...     s = abstraction.abstract_index(state)     # tabular state of section 5.2
...     reward, terminated, truncated = engine.step(level, state, random_action(engine.N_ACTIONS))
...     score += reward
>>> engine.outcome_name(state) in ("win", "death", "timeout")
True
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

# The rules below are inlined into ``step``: a call that hands over the state's
# arrays costs more than most rules (numba counts references to each array).
inlined = njit(cache=True, inline="always")

# --- geometry and physics (see the table above) ---------------------------------
TILE = 16
WALK_SPEED = 4
RUN_SPEED = 8
ACCELERATION = 1
GRAVITY = 1
MAX_FALL_SPEED = 12
JUMP_SPEED = 9
JUMP_HOLD_TICKS = 4
STOMP_BOUNCE = 7
INVULNERABLE_TICKS = 24
WALKER_SPEED = 2
SPIKY_SPEED = 1
ACTIVATION_RANGE = 14 * TILE
FIREBALL_SPEED = 10
FIREBALL_BOUNCE = 5
FIREBALL_RANGE = 12 * TILE
MAX_FIREBALLS = 2

MARIO_WIDTH = 12
SMALL_HEIGHT = 16
BIG_HEIGHT = 28
ENEMY_WIDTH = 14
ENEMY_HEIGHT = 16
FIREBALL_SIZE = 8

# --- rewards (see the table above) -----------------------------------------------
DISTANCE_POINTS = 1
COIN_POINTS = 16
STOMP_KILL_POINTS = 42 + 12
FIRE_KILL_POINTS = 42 + 4
MUSHROOM_POINTS = 58
FIRE_FLOWER_POINTS = 64
MODE_POINTS = 32
DEATH_POINTS = -256
WIN_POINTS = 1024
TIME_POINTS = -1

# --- tiles: codes 1..7 are solid --------------------------------------------------
EMPTY, GROUND, HARD_BLOCK, PIPE, BRICK, QUESTION_COIN, QUESTION_POWERUP, USED_BLOCK = range(8)
COIN, MUSHROOM, FIRE_FLOWER, FLAG = range(8, 12)
FIRST_SOLID, LAST_SOLID = GROUND, USED_BLOCK
TILE_NAMES = ("empty", "ground", "hard block", "pipe", "brick", "question block (coin)",
              "question block (power-up)", "used block", "coin", "mushroom", "fire flower", "flag")

# --- Mario: modes and the fields of ``GameState.mario`` ---------------------------
SMALL, BIG, FIRE = 0, 1, 2
MODE_NAMES = ("small", "big", "fire")
X, Y, VX, VY, MODE, FACING_RIGHT, ON_GROUND, JUMP_HELD, SPEED_HELD, JUMP_TIME, INVULNERABLE = range(11)
MARIO_FIELDS = 11

# --- enemies: kinds, life cycle and the columns of ``GameState.enemies`` ---------
WALKER, SPIKY = 0, 1
ENEMY_NAMES = ("walker", "spiky")
DORMANT, ACTIVE, DEAD = 0, 1, 2
E_KIND, E_X, E_Y, E_DIRECTION, E_VY, E_STATUS = range(6)
ENEMY_FIELDS = 6

# --- fireballs: the columns of ``GameState.fireballs`` ----------------------------
F_ACTIVE, F_X, F_Y, F_VX, F_VY = range(5)
FIREBALL_FIELDS = 5

# --- the game clock and counters: the fields of ``GameState.game`` ---------------
TICK, OUTCOME, SCORE, COINS, KILLS, POWER_UPS, HURTS = range(7)
GAME_FIELDS = 7
RUNNING, WIN, DEATH, TIMEOUT = range(4)
OUTCOME_NAMES = ("running", "win", "death", "timeout")

# --- actions: {left, none, right} x {jump, no jump} x {speed/fire, no} ------------
N_ACTIONS = 12


class GameState(NamedTuple):
    """Everything that changes during an episode, as plain arrays (mutated in place).

    Attributes
    ----------
    tiles : int8 array (height, width)
        The level's tiles as they are now (coins taken, blocks used, bricks broken).
    mario : int32 array (MARIO_FIELDS,)
        Indexed by ``X, Y, VX, VY, MODE, FACING_RIGHT, ON_GROUND, JUMP_HELD,
        SPEED_HELD, JUMP_TIME, INVULNERABLE``.
    enemies : int32 array (n_enemies, ENEMY_FIELDS)
        Columns ``E_KIND, E_X, E_Y, E_DIRECTION, E_VY, E_STATUS``.
    fireballs : int32 array (MAX_FIREBALLS, FIREBALL_FIELDS)
        Columns ``F_ACTIVE, F_X, F_Y, F_VX, F_VY``.
    game : int32 array (GAME_FIELDS,)
        Indexed by ``TICK, OUTCOME, SCORE, COINS, KILLS, POWER_UPS, HURTS``.
    """

    tiles: np.ndarray
    mario: np.ndarray
    enemies: np.ndarray
    fireballs: np.ndarray
    game: np.ndarray


# ================================================================================
# Setting up
# ================================================================================
@inlined
def mario_height(mode):
    """16 px when small, 28 px when big or fire."""
    return SMALL_HEIGHT if mode == SMALL else BIG_HEIGHT


@njit(cache=True)
def new_game(level):
    """A fresh :class:`GameState` for ``level``: Mario at the start, enemies asleep.

    Parameters
    ----------
    level : Level
        From :func:`~rlfd_teach.domains.mario.levels.make_level` or
        :func:`~rlfd_teach.domains.mario.levels.level_from_text`.

    Returns
    -------
    GameState
    """
    mario = np.zeros(MARIO_FIELDS, np.int32)
    mario[X] = level.start_x
    mario[Y] = level.start_bottom - mario_height(level.start_mode)
    mario[MODE] = level.start_mode
    mario[FACING_RIGHT] = 1
    mario[ON_GROUND] = 1 if is_solid(level.tiles, level.start_x // TILE, level.start_bottom // TILE) else 0
    enemies = np.zeros((level.enemies.shape[0], ENEMY_FIELDS), np.int32)
    for i in range(level.enemies.shape[0]):
        enemies[i, E_KIND] = level.enemies[i, 0]
        enemies[i, E_X] = level.enemies[i, 1]
        enemies[i, E_Y] = level.enemies[i, 2]
        enemies[i, E_DIRECTION] = -1
        enemies[i, E_STATUS] = DORMANT
    fireballs = np.zeros((MAX_FIREBALLS, FIREBALL_FIELDS), np.int32)
    return GameState(level.tiles.copy(), mario, enemies, fireballs, np.zeros(GAME_FIELDS, np.int32))


# ================================================================================
# Input
# ================================================================================
@inlined
def decode_action(action):
    """Split an action index into ``(direction, jump, speed)``.

    ``action = 4 * (direction + 1) + 2 * jump + speed`` with direction in
    {-1: left, 0: none, +1: right}, jump and speed in {0, 1}:

    =====  =========  ====  =====       =====  =========  ====  =====
    index  direction  jump  speed       index  direction  jump  speed
    =====  =========  ====  =====       =====  =========  ====  =====
    0      left       no    no          6      none       yes   no
    1      left       no    yes         7      none       yes   yes
    2      left       yes   no          8      right      no    no
    3      left       yes   yes         9      right      no    yes
    4      none       no    no          10     right      yes   no
    5      none       no    yes         11     right      yes   yes
    =====  =========  ====  =====       =====  =========  ====  =====
    """
    return action // 4 - 1, (action // 2) % 2, action % 2


@inlined
def encode_action(direction, jump, speed):
    """Inverse of :func:`decode_action`."""
    return 4 * (direction + 1) + 2 * jump + speed


# ================================================================================
# Bodies against the tile map (shared by Mario, enemies and fireballs)
# ================================================================================
@inlined
def is_solid(tiles, col, row):
    """The level's sides are walls; above and below it is open (gaps fall out)."""
    if col < 0 or col >= tiles.shape[1]:
        return True
    if row < 0 or row >= tiles.shape[0]:
        return False
    kind = tiles[row, col]
    return FIRST_SOLID <= kind <= LAST_SOLID


@inlined
def move_horizontally(tiles, x, y, width, height, vx):
    """Move a box by ``vx`` px, stopping flush against a solid tile.

    Returns ``(x, blocked)``.  ``|vx| < TILE``, so only the column the leading
    edge enters needs checking.
    """
    if vx == 0:
        return x, False
    new_x = x + vx
    edge = (new_x + width - 1) // TILE if vx > 0 else new_x // TILE
    for row in range(y // TILE, (y + height - 1) // TILE + 1):
        if is_solid(tiles, edge, row):
            return (edge * TILE - width if vx > 0 else (edge + 1) * TILE), True
    return new_x, False


@inlined
def move_vertically(tiles, x, y, width, height, vy):
    """Move a box by ``vy`` px, stopping flush against a solid tile.

    Returns ``(y, hit_col, hit_row)``; ``hit_col = -1`` when nothing was hit.
    Of two tiles hit at once, the one under the box's centre wins (it is the
    block Mario's head bumps).
    """
    if vy == 0:
        return y, -1, -1
    new_y = y + vy
    edge = (new_y + height - 1) // TILE if vy > 0 else new_y // TILE
    centre = (x + width // 2) // TILE
    hit_col = -1
    for col in range(x // TILE, (x + width - 1) // TILE + 1):
        if is_solid(tiles, col, edge) and (hit_col == -1 or col == centre):
            hit_col = col
    if hit_col == -1:
        return new_y, -1, -1
    return (edge * TILE - height if vy > 0 else (edge + 1) * TILE), hit_col, edge


@inlined
def overlaps(ax, ay, aw, ah, bx, by, bw, bh):
    """Two boxes share at least one pixel."""
    return ax < bx + bw and bx < ax + aw and ay < by + bh and by < ay + ah


# ================================================================================
# Mario's movement
# ================================================================================
@inlined
def steer(mario, direction, speed):
    """Face the pressed direction; accelerate towards walking or running speed."""
    if direction != 0:
        mario[FACING_RIGHT] = 1 if direction > 0 else 0
    target = direction * (RUN_SPEED if speed else WALK_SPEED)
    if mario[VX] < target:
        mario[VX] = min(mario[VX] + ACCELERATION, target)
    elif mario[VX] > target:
        mario[VX] = max(mario[VX] - ACCELERATION, target)


@inlined
def may_jump(mario):
    """Mario AI's rule: a jump starts only from the ground, and only once the key was released."""
    return mario[ON_GROUND] == 1 and mario[JUMP_HELD] == 0


@inlined
def jump_and_fall(mario, jump):
    """Take off if allowed; holding jump suspends gravity for ``JUMP_HOLD_TICKS``; else fall."""
    if jump and may_jump(mario):
        mario[VY] = -JUMP_SPEED
        mario[JUMP_TIME] = JUMP_HOLD_TICKS
        mario[ON_GROUND] = 0
    if jump and mario[JUMP_TIME] > 0:
        mario[JUMP_TIME] -= 1
        return
    mario[JUMP_TIME] = 0
    mario[VY] = min(mario[VY] + GRAVITY, MAX_FALL_SPEED)


@inlined
def move_mario(state):
    """Move Mario through the tiles; a head bump hits the block above. Returns points."""
    mario, tiles = state.mario, state.tiles
    height = mario_height(mario[MODE])
    mario[X], blocked = move_horizontally(tiles, mario[X], mario[Y], MARIO_WIDTH, height, mario[VX])
    if blocked:
        mario[VX] = 0
    mario[Y], hit_col, hit_row = move_vertically(tiles, mario[X], mario[Y], MARIO_WIDTH, height, mario[VY])
    falling = mario[VY] > 0
    mario[ON_GROUND] = 1 if (hit_col >= 0 and falling) else 0
    if hit_col < 0:
        return 0
    mario[VY] = 0
    if falling:
        return 0
    mario[JUMP_TIME] = 0
    return hit_block(state, hit_col, hit_row)


# ================================================================================
# Blocks and items
# ================================================================================
@inlined
def hit_block(state, col, row):
    """Big Mario breaks bricks; a question block gives a coin or a power-up. Returns points."""
    tiles, mario, game = state.tiles, state.mario, state.game
    kind = tiles[row, col]
    if kind == BRICK and mario[MODE] != SMALL:
        tiles[row, col] = EMPTY
    elif kind == QUESTION_COIN:
        tiles[row, col] = USED_BLOCK
        game[COINS] += 1
        return COIN_POINTS
    elif kind == QUESTION_POWERUP:
        tiles[row, col] = USED_BLOCK
        if row > 0 and tiles[row - 1, col] == EMPTY:
            tiles[row - 1, col] = MUSHROOM if mario[MODE] == SMALL else FIRE_FLOWER
    return 0


@inlined
def change_mode(mario, mode):
    """Grow or shrink to ``mode`` keeping the feet in place; returns the ±32 mode points."""
    bottom = mario[Y] + mario_height(mario[MODE])
    points = MODE_POINTS * (mode - mario[MODE])
    mario[MODE] = mode
    mario[Y] = bottom - mario_height(mode)
    return points


@inlined
def collect_items(state):
    """Take the coins, mushrooms and fire flowers Mario touches. Returns points."""
    tiles, mario, game = state.tiles, state.mario, state.game
    points = 0
    height = mario_height(mario[MODE])
    for row in range(max(mario[Y] // TILE, 0), min((mario[Y] + height - 1) // TILE + 1, tiles.shape[0])):
        for col in range(mario[X] // TILE, (mario[X] + MARIO_WIDTH - 1) // TILE + 1):
            kind = tiles[row, col]
            if kind == COIN:
                game[COINS] += 1
                points += COIN_POINTS
            elif kind == MUSHROOM:
                game[POWER_UPS] += 1
                points += MUSHROOM_POINTS + change_mode(mario, max(mario[MODE], BIG))
            elif kind == FIRE_FLOWER:
                game[POWER_UPS] += 1
                points += FIRE_FLOWER_POINTS + change_mode(mario, FIRE)
            else:
                continue
            tiles[row, col] = EMPTY
    return points


# ================================================================================
# Fireballs (thrown by Mario)
# ================================================================================
@inlined
def fireballs_on_screen(fireballs):
    """The number of Mario's fireballs in flight."""
    count = 0
    for i in range(fireballs.shape[0]):
        count += fireballs[i, F_ACTIVE]
    return count


@inlined
def may_shoot(state):
    """Fire mode and fewer than ``MAX_FIREBALLS`` on screen (the paper's "able to shoot")."""
    return state.mario[MODE] == FIRE and fireballs_on_screen(state.fireballs) < MAX_FIREBALLS


@inlined
def throw_fireball(state, speed):
    """A fresh press of the speed key in fire mode throws a fireball ahead of Mario."""
    mario, fireballs = state.mario, state.fireballs
    if not speed or mario[SPEED_HELD] or not may_shoot(state):
        return
    for i in range(fireballs.shape[0]):
        if fireballs[i, F_ACTIVE] == 0:
            facing = 1 if mario[FACING_RIGHT] else -1
            fireballs[i, F_ACTIVE] = 1
            fireballs[i, F_X] = mario[X] + (MARIO_WIDTH if facing > 0 else -FIREBALL_SIZE)
            fireballs[i, F_Y] = mario[Y] + 4
            fireballs[i, F_VX] = facing * FIREBALL_SPEED
            fireballs[i, F_VY] = 0
            return


@inlined
def move_fireballs(state):
    """Fireballs fly, bounce on floors, vanish at walls or far away, and kill any enemy. Returns points."""
    tiles, mario, enemies, fireballs, game = state.tiles, state.mario, state.enemies, state.fireballs, state.game
    points = 0
    for i in range(fireballs.shape[0]):
        if fireballs[i, F_ACTIVE] == 0:
            continue
        fireballs[i, F_X], blocked = move_horizontally(
            tiles, fireballs[i, F_X], fireballs[i, F_Y], FIREBALL_SIZE, FIREBALL_SIZE, fireballs[i, F_VX])
        fireballs[i, F_VY] = min(fireballs[i, F_VY] + GRAVITY, MAX_FALL_SPEED)
        fireballs[i, F_Y], hit_col, _ = move_vertically(
            tiles, fireballs[i, F_X], fireballs[i, F_Y], FIREBALL_SIZE, FIREBALL_SIZE, fireballs[i, F_VY])
        if hit_col >= 0:
            fireballs[i, F_VY] = -FIREBALL_BOUNCE if fireballs[i, F_VY] > 0 else 0
        gone = (blocked or abs(fireballs[i, F_X] - mario[X]) > FIREBALL_RANGE
                or fireballs[i, F_Y] >= tiles.shape[0] * TILE)
        if gone:
            fireballs[i, F_ACTIVE] = 0
            continue
        for e in range(enemies.shape[0]):
            if enemies[e, E_STATUS] == ACTIVE and overlaps(
                    fireballs[i, F_X], fireballs[i, F_Y], FIREBALL_SIZE, FIREBALL_SIZE,
                    enemies[e, E_X], enemies[e, E_Y], ENEMY_WIDTH, ENEMY_HEIGHT):
                enemies[e, E_STATUS] = DEAD
                fireballs[i, F_ACTIVE] = 0
                game[KILLS] += 1
                points += FIRE_KILL_POINTS
                break
    return points


# ================================================================================
# Enemies
# ================================================================================
@inlined
def move_enemies(state):
    """Enemies wake up when Mario comes near, walk, turn at walls and fall into gaps."""
    tiles, mario, enemies = state.tiles, state.mario, state.enemies
    for e in range(enemies.shape[0]):
        if enemies[e, E_STATUS] == DORMANT and abs(enemies[e, E_X] - mario[X]) < ACTIVATION_RANGE:
            enemies[e, E_STATUS] = ACTIVE
        if enemies[e, E_STATUS] != ACTIVE:
            continue
        speed = WALKER_SPEED if enemies[e, E_KIND] == WALKER else SPIKY_SPEED
        enemies[e, E_X], blocked = move_horizontally(
            tiles, enemies[e, E_X], enemies[e, E_Y], ENEMY_WIDTH, ENEMY_HEIGHT, enemies[e, E_DIRECTION] * speed)
        if blocked:
            enemies[e, E_DIRECTION] = -enemies[e, E_DIRECTION]
        enemies[e, E_VY] = min(enemies[e, E_VY] + GRAVITY, MAX_FALL_SPEED)
        enemies[e, E_Y], hit_col, _ = move_vertically(
            tiles, enemies[e, E_X], enemies[e, E_Y], ENEMY_WIDTH, ENEMY_HEIGHT, enemies[e, E_VY])
        if hit_col >= 0:
            enemies[e, E_VY] = 0
        if enemies[e, E_Y] >= tiles.shape[0] * TILE:
            enemies[e, E_STATUS] = DEAD


@inlined
def hurt(state):
    """Fire -> big -> small with a short invulnerability; hurt while small is death. Returns points."""
    mario, game = state.mario, state.game
    if mario[MODE] == SMALL:
        return die(game)
    game[HURTS] += 1
    mario[INVULNERABLE] = INVULNERABLE_TICKS
    return change_mode(mario, mario[MODE] - 1)


@inlined
def touch_enemies(state):
    """Landing on a walker from above kills it (Mario bounces); any other contact hurts. Returns points."""
    mario, enemies, game = state.mario, state.enemies, state.game
    points = 0
    height = mario_height(mario[MODE])
    for e in range(enemies.shape[0]):
        if enemies[e, E_STATUS] != ACTIVE or not overlaps(
                mario[X], mario[Y], MARIO_WIDTH, height, enemies[e, E_X], enemies[e, E_Y], ENEMY_WIDTH, ENEMY_HEIGHT):
            continue
        from_above = mario[VY] > 0 and mario[Y] + height - mario[VY] <= enemies[e, E_Y]
        if from_above and enemies[e, E_KIND] == WALKER:
            enemies[e, E_STATUS] = DEAD
            mario[VY] = -STOMP_BOUNCE
            mario[JUMP_TIME] = 0
            game[KILLS] += 1
            points += STOMP_KILL_POINTS
        elif mario[INVULNERABLE] == 0:
            points += hurt(state)
            if game[OUTCOME] != RUNNING:
                break
            height = mario_height(mario[MODE])
    return points


# ================================================================================
# End of the episode
# ================================================================================
@inlined
def die(game):
    """End the game by death; returns the points it costs."""
    game[OUTCOME] = DEATH
    return DEATH_POINTS


@inlined
def check_end(level, state):
    """Falling out of the level is death, touching the flag wins, then the clock may run out. Returns points.

    A death, of any cause, also pays ``TIME_POINTS`` for each tick left on the clock.
    """
    mario, game = state.mario, state.game
    points = 0
    if game[OUTCOME] == RUNNING and mario[Y] >= state.tiles.shape[0] * TILE:
        points = die(game)
    if game[OUTCOME] == DEATH:
        return points + TIME_POINTS * (level.time_limit - game[TICK])
    if game[OUTCOME] != RUNNING:
        return 0
    if mario[X] + MARIO_WIDTH > level.exit_column * TILE:
        game[OUTCOME] = WIN
        return WIN_POINTS
    if game[TICK] >= level.time_limit:
        game[OUTCOME] = TIMEOUT
    return 0


@inlined
def is_over(state):
    """``(terminated, truncated)``: a win or a death terminates, the time-out truncates."""
    outcome = state.game[OUTCOME]
    return outcome == WIN or outcome == DEATH, outcome == TIMEOUT


# ================================================================================
# One tick
# ================================================================================
@njit(cache=True)
def step(level, state, action):
    """Advance the game by one tick under ``action`` (mutates ``state``).

    Parameters
    ----------
    level : Level
        The level being played (read only).
    state : GameState
        From :func:`new_game`; updated in place.
    action : int
        In ``0 .. 11``, see :func:`decode_action`.  Not checked here (this is the
        hot loop); :class:`~rlfd_teach.domains.mario.env.MiniMarioEnv` checks it.

    Returns
    -------
    reward : float
        Points scored this tick (see the module's reward table).
    terminated, truncated : bool
        Win or death; time-out.  Stepping a finished game changes nothing and
        returns ``(0.0, terminated, truncated)`` again.
    """
    mario, game = state.mario, state.game
    if game[OUTCOME] != RUNNING:
        terminated, truncated = is_over(state)
        return 0.0, terminated, truncated
    game[TICK] += 1
    direction, jump, speed = decode_action(action)  # input
    x_before = mario[X]

    steer(mario, direction, speed)  # Mario's movement and collisions
    jump_and_fall(mario, jump)
    points = move_mario(state)  # ... and the blocks his head bumps
    points += collect_items(state)
    throw_fireball(state, speed)
    mario[JUMP_HELD], mario[SPEED_HELD] = jump, speed

    move_enemies(state)  # enemies and fireballs
    points += move_fireballs(state)
    points += touch_enemies(state)
    if mario[INVULNERABLE] > 0:
        mario[INVULNERABLE] -= 1

    points += DISTANCE_POINTS * (mario[X] - x_before)  # scoring
    points += TIME_POINTS
    points += check_end(level, state)  # termination
    game[SCORE] += points
    terminated, truncated = is_over(state)
    return float(points), terminated, truncated


def outcome_name(state) -> str:
    """``"running"``, ``"win"``, ``"death"`` or ``"timeout"``."""
    return OUTCOME_NAMES[int(state.game[OUTCOME])]
