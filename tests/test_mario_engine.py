"""Each rule of MiniMario on a level drawn by hand (engine.py)."""

import numpy as np
import pytest

from rlfd_teach.domains.mario import engine as e
from rlfd_teach.domains.mario.levels import level_from_text

NONE, NONE_SPEED, NONE_JUMP = e.encode_action(0, 0, 0), e.encode_action(0, 0, 1), e.encode_action(0, 1, 0)
RIGHT, LEFT, RIGHT_RUN = e.encode_action(1, 0, 0), e.encode_action(-1, 0, 0), e.encode_action(1, 0, 1)


FLAT = """
...................................
.M.................................
###################################
"""


def play(level, actions, state=None):
    """Step through ``actions`` until the episode ends; returns the state and a (reward, terminated, truncated) list."""
    state = e.new_game(level) if state is None else state
    steps = []
    for action in actions:
        steps.append(e.step(level, state, action))
        if steps[-1][1] or steps[-1][2]:
            break
    return state, steps


def death_reward(level, state):
    """The last tick of a death: its own -1, the death, and -1 for each tick left on the clock."""
    return e.DEATH_POINTS + e.TIME_POINTS * (1 + level.time_limit - state.game[e.TICK])


def first_tick(steps, condition):
    return next(t for t, step in enumerate(steps) if condition(step))


# --------------------------------------------------------------------------------
# Actions
# --------------------------------------------------------------------------------
def test_action_table_is_left_none_right_times_jump_times_speed():
    table = [e.decode_action(a) for a in range(e.N_ACTIONS)]
    assert table == [(d, j, s) for d in (-1, 0, 1) for j in (0, 1) for s in (0, 1)]
    assert [e.encode_action(*t) for t in table] == list(range(e.N_ACTIONS))


# --------------------------------------------------------------------------------
# Enemies
# --------------------------------------------------------------------------------
# Mario drops onto an enemy boxed in by two hard blocks (it paces on the spot).
DROP_ON_ENEMY = """
...M...
.......
..X{}X..
#######
"""


def test_stomp_kills_the_walker_and_mario_bounces():
    level = level_from_text(DROP_ON_ENEMY.format("w"), start_mode="big")
    state = e.new_game(level)
    for _ in range(20):
        reward, terminated, truncated = e.step(level, state, NONE)
        if state.enemies[0, e.E_STATUS] == e.DEAD:
            break
    assert state.enemies[0, e.E_STATUS] == e.DEAD
    assert reward == e.STOMP_KILL_POINTS + e.TIME_POINTS  # Mario did not move sideways
    assert state.mario[e.VY] == -e.STOMP_BOUNCE
    assert state.game[e.KILLS] == 1 and state.game[e.HURTS] == 0 and state.mario[e.MODE] == e.BIG
    assert not (terminated or truncated)


def test_spiky_hurts_when_stomped_and_survives():
    level = level_from_text(DROP_ON_ENEMY.format("s"), start_mode="big")
    state, steps = play(level, [NONE] * 20)
    assert state.enemies[0, e.E_STATUS] == e.ACTIVE
    assert state.game[e.HURTS] == 1 and state.game[e.KILLS] == 0 and state.mario[e.MODE] == e.SMALL
    hurt = first_tick(steps, lambda step: step[0] <= -e.MODE_POINTS)
    assert steps[hurt][0] == -e.MODE_POINTS + e.TIME_POINTS


def test_spiky_kills_small_mario_when_stomped():
    level = level_from_text(DROP_ON_ENEMY.format("s"), start_mode="small")
    state, steps = play(level, [NONE] * 20)
    assert e.outcome_name(state) == "death"
    assert steps[-1] == (death_reward(level, state), True, False)


@pytest.mark.parametrize("enemy", ["w", "s"])
def test_fireball_kills_both_kinds_of_enemy(enemy):
    level = level_from_text(f"""
............
.M.......{enemy}..
############
""", start_mode="fire")
    state, steps = play(level, [NONE_SPEED, NONE] * 20)
    assert state.enemies[0, e.E_STATUS] == e.DEAD
    assert state.game[e.KILLS] == 1 and state.game[e.HURTS] == 0
    kill = first_tick(steps, lambda step: step[0] > 0)
    assert steps[kill][0] == e.FIRE_KILL_POINTS + e.TIME_POINTS


def test_fireballs_need_fire_mode_a_fresh_press_and_at_most_two_on_screen():
    fire = level_from_text(FLAT, start_mode="fire")
    state, _ = play(fire, [NONE_SPEED] * 5)  # holding the key throws one
    assert e.fireballs_on_screen(state.fireballs) == 1
    state, _ = play(fire, [NONE_SPEED, NONE] * 4)  # four fresh presses, two fireballs
    assert e.fireballs_on_screen(state.fireballs) == e.MAX_FIREBALLS == 2
    state, _ = play(level_from_text(FLAT, start_mode="big"), [NONE_SPEED, NONE] * 4)
    assert e.fireballs_on_screen(state.fireballs) == 0


@pytest.mark.parametrize("start, after", [("fire", e.BIG), ("big", e.SMALL)])
def test_hurt_drops_one_mode_with_a_short_invulnerability(start, after):
    level = level_from_text("""
..........
.Mw.......
##########
""", start_mode=start)
    state = e.new_game(level)
    modes = []
    for _ in range(3 * e.INVULNERABLE_TICKS):
        e.step(level, state, NONE)
        modes.append(int(state.mario[e.MODE]))
        if state.game[e.OUTCOME] != e.RUNNING:
            break
    first = modes.index(after)
    assert modes[:first] == [e.MODE_NAMES.index(start)] * first
    # the walker keeps walking through Mario, yet he stays in the lower mode for the whole grace period
    assert modes[first:first + e.INVULNERABLE_TICKS] == [after] * e.INVULNERABLE_TICKS
    assert state.game[e.HURTS] >= 1


def test_hurt_while_small_is_death():
    level = level_from_text("""
..........
.Mw.......
##########
""", start_mode="small")
    state, steps = play(level, [NONE] * 10)
    assert e.outcome_name(state) == "death"
    assert steps[-1] == (death_reward(level, state), True, False)


def test_enemies_turn_at_walls():
    level = level_from_text("""
............
.M...X..w.X.
############
""")
    state = e.new_game(level)
    directions = set()
    for _ in range(60):
        e.step(level, state, NONE)
        directions.add(int(state.enemies[0, e.E_DIRECTION]))
        assert 6 * e.TILE <= state.enemies[0, e.E_X] <= 10 * e.TILE - e.ENEMY_WIDTH  # paces between the blocks
    assert directions == {-1, 1}


def test_enemies_fall_into_gaps():
    level = level_from_text("""
............
.M.......w..
######...###
""")
    state, _ = play(level, [NONE] * 60)
    assert state.enemies[0, e.E_STATUS] == e.DEAD and state.game[e.KILLS] == 0  # fell: no points for Mario


def test_enemies_sleep_until_mario_comes_near():
    far = e.ACTIVATION_RANGE // e.TILE + 2
    level = level_from_text("." * (far + 4) + "\n" + ".M" + "." * far + "w.\n" + "#" * (far + 4))
    state, _ = play(level, [NONE] * 5)
    assert state.enemies[0, e.E_STATUS] == e.DORMANT and state.enemies[0, e.E_X] == level.enemies[0, 1]
    state, _ = play(level, [RIGHT_RUN] * 30)
    assert state.enemies[0, e.E_STATUS] == e.ACTIVE


# --------------------------------------------------------------------------------
# Mario's movement
# --------------------------------------------------------------------------------


def takeoffs(level, actions):
    state = e.new_game(level)
    count, top = 0, state.mario[e.Y]
    for action in actions:
        on_ground = state.mario[e.ON_GROUND]
        e.step(level, state, action)
        count += bool(on_ground and not state.mario[e.ON_GROUND])
        top = min(top, state.mario[e.Y])
    return count, int(e.new_game(level).mario[e.Y] - top)


def test_jump_needs_the_key_released_and_the_ground():
    level = level_from_text(FLAT)
    held, _ = takeoffs(level, [NONE_JUMP] * 80)
    assert held == 1
    pumped, _ = takeoffs(level, ([NONE_JUMP] * 30 + [NONE]) * 4)  # a held jump lands within 30 ticks
    assert pumped == 4
    # pressing again in mid-air (after a release) does not jump again
    in_air, _ = takeoffs(level, [NONE_JUMP, NONE, NONE_JUMP, NONE, NONE_JUMP] + [NONE] * 20)
    assert in_air == 1


def test_a_tap_hops_45_px_and_holding_the_key_72_px():
    level = level_from_text(FLAT)
    assert takeoffs(level, [NONE_JUMP] + [NONE] * 30) == (1, 45)
    assert takeoffs(level, [NONE_JUMP] * 30) == (1, 72)


def test_walking_and_running_speeds_and_facing():
    level = level_from_text(FLAT)
    state, _ = play(level, [RIGHT] * 10)
    assert state.mario[e.VX] == e.WALK_SPEED and state.mario[e.FACING_RIGHT] == 1
    state, _ = play(level, [RIGHT_RUN] * 10)
    assert state.mario[e.VX] == e.RUN_SPEED
    state, _ = play(level, [LEFT] * 3, state)
    assert state.mario[e.FACING_RIGHT] == 0 and state.mario[e.VX] == e.RUN_SPEED - 3 * e.ACCELERATION


def test_gap_kills_and_dying_pays_the_whole_clock():
    level = level_from_text("""
........
.M......
###...##
""", time_limit=100)
    state, steps = play(level, [RIGHT] * 60)
    assert e.outcome_name(state) == "death" and state.mario[e.Y] >= level.tiles.shape[0] * e.TILE
    assert steps[-1][1:] == (True, False) and len(steps) < 30
    distance = state.mario[e.X] - level.start_x
    assert sum(step[0] for step in steps) == distance + e.DEATH_POINTS + e.TIME_POINTS * level.time_limit


def test_walls_stop_mario():
    level = level_from_text("""
.......
.M..X..
#######
""")
    state, _ = play(level, [RIGHT] * 30)
    assert state.mario[e.X] == 4 * e.TILE - e.MARIO_WIDTH and state.mario[e.VX] == 0


# --------------------------------------------------------------------------------
# Blocks and items
# --------------------------------------------------------------------------------
def bump(block, start_mode):
    """Small or big Mario hops into a block right above his head (two tiles up)."""
    level = level_from_text(f"""
......
..{block}...
......
......
..M...
######
""", start_mode=start_mode)
    return play(level, [NONE_JUMP] + [NONE] * 25)


def test_question_block_gives_a_coin():
    state, steps = bump("?", "small")
    assert state.tiles[1, 2] == e.USED_BLOCK and state.game[e.COINS] == 1
    assert sum(step[0] for step in steps) == e.COIN_POINTS + e.TIME_POINTS * len(steps)


@pytest.mark.parametrize("start, item, grown, points", [
    ("small", e.MUSHROOM, e.BIG, e.MUSHROOM_POINTS + e.MODE_POINTS),
    ("big", e.FIRE_FLOWER, e.FIRE, e.FIRE_FLOWER_POINTS + e.MODE_POINTS),
])
def test_power_up_block_gives_mushroom_to_small_and_flower_to_big_mario(start, item, grown, points):
    state, _ = bump("!", start)
    assert state.tiles[1, 2] == e.USED_BLOCK and state.tiles[0, 2] == item
    level = level_from_text(f"""
........
.M.{'m' if item == e.MUSHROOM else 'f'}....
########
""", start_mode=start)
    state, steps = play(level, [RIGHT] * 12)
    assert state.mario[e.MODE] == grown and state.game[e.POWER_UPS] == 1
    assert sum(step[0] for step in steps) == points + state.mario[e.X] - level.start_x + e.TIME_POINTS * len(steps)
    assert state.mario[e.Y] + e.BIG_HEIGHT == level.start_bottom  # grew upwards, feet on the ground


@pytest.mark.parametrize("start, broken", [("small", False), ("big", True)])
def test_big_mario_breaks_bricks_small_mario_bumps_them(start, broken):
    state, _ = bump("B", start)
    assert state.tiles[1, 2] == (e.EMPTY if broken else e.BRICK)


def test_coins_are_collected_once():
    level = level_from_text("""
........
.Moo....
########
""")
    state, steps = play(level, [RIGHT] * 15 + [LEFT] * 15)
    assert state.game[e.COINS] == 2 and not (state.tiles == e.COIN).any()


# --------------------------------------------------------------------------------
# End of the episode
# --------------------------------------------------------------------------------
def test_time_out_truncates_and_a_finished_game_stands_still():
    level = level_from_text(FLAT, time_limit=30)
    state, steps = play(level, [RIGHT] * 100)
    assert len(steps) == 30 and steps[-1][1:] == (False, True) and e.outcome_name(state) == "timeout"
    before = [array.copy() for array in state]
    assert e.step(level, state, RIGHT) == (0.0, False, True)
    assert all(np.array_equal(a, b) for a, b in zip(before, state))


def test_win_ends_with_the_bonus():
    level = level_from_text("""
.......|..
.M.....|..
##########
""")
    state, steps = play(level, [RIGHT] * 60)
    assert e.outcome_name(state) == "win" and steps[-1][1:] == (True, False)
    assert steps[-1][0] == e.WIN_POINTS + e.WALK_SPEED + e.TIME_POINTS
    assert state.mario[e.X] + e.MARIO_WIDTH > level.exit_column * e.TILE


def test_the_score_is_the_sum_of_rewards():
    level = level_from_text("""
.............|..
.M..o..w..B..|..
################
""", start_mode="big")
    state, steps = play(level, [RIGHT, RIGHT, e.encode_action(1, 1, 0)] * 40)
    assert state.game[e.SCORE] == sum(step[0] for step in steps)
    assert state.game[e.SCORE] != 0
