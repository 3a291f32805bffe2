"""Procedural levels (seeded, difficulty settings, structure) and levels drawn as text."""

import numpy as np
import pytest

from rlfd_teach.domains.mario import engine as e
from rlfd_teach.domains.mario import levels as lv

SEEDS = range(30)


def gap_columns(level):
    return np.flatnonzero(level.tiles[lv.GROUND_ROW] == e.EMPTY)


def assert_levels_equal(a, b):
    for field, x, y in zip(lv.Level._fields, a, b):
        assert np.array_equal(x, y), field


def test_the_same_seed_gives_the_same_level_and_other_seeds_other_levels():
    assert_levels_equal(lv.make_level(7, 2), lv.make_level(7, 2))
    tiles = {lv.make_level(seed, 2).tiles.tobytes() for seed in SEEDS}
    assert len(tiles) == len(SEEDS)


def test_levels_have_safe_ends_a_flag_and_the_default_time_limit():
    for seed in SEEDS:
        level = lv.make_level(seed, 3, length=64)
        assert level.tiles.shape == (lv.HEIGHT, 64) and level.time_limit == 5 * 64
        start, end = level.tiles[:, :lv.SAFE_START], level.tiles[:, -lv.SAFE_END:]
        assert (start[:lv.GROUND_ROW] == e.EMPTY).all() and (start[lv.GROUND_ROW:] == e.GROUND).all()
        assert set(np.unique(end[:lv.GROUND_ROW])) <= {e.EMPTY, e.FLAG} and (end[lv.GROUND_ROW:] == e.GROUND).all()
        assert level.exit_column == 64 - lv.FLAG_FROM_END
        assert (level.tiles[:lv.GROUND_ROW, level.exit_column] == e.FLAG).any()
        enemy_columns = level.enemies[:, 1] // e.TILE
        assert (enemy_columns >= lv.SAFE_START).all() and (enemy_columns < 64 - lv.SAFE_END).all()


def test_difficulty_zero_has_no_gaps_and_no_spikies():
    for seed in SEEDS:
        level = lv.make_level(seed, 0)
        assert gap_columns(level).size == 0 and not (level.enemies[:, 0] == e.SPIKY).any()


@pytest.mark.parametrize("difficulty", lv.DIFFICULTIES)
def test_gaps_and_pipes_stay_within_the_difficulty_and_a_held_jump(difficulty):
    settings = lv.DIFFICULTY_SETTINGS[difficulty]
    for seed in SEEDS:
        level = lv.make_level(seed, difficulty)
        gaps = np.split(gap_columns(level), np.flatnonzero(np.diff(gap_columns(level)) > 1) + 1)
        assert max((len(gap) for gap in gaps), default=0) <= settings.max_gap
        pipe_heights = (level.tiles == e.PIPE).sum(axis=0)
        assert pipe_heights.max() <= settings.max_pipe
        assert settings.max_pipe * e.TILE < 72  # a held jump rises 72 px (test_mario_engine)


def test_harder_levels_have_more_gaps_enemies_and_spikies():
    def totals(difficulty):
        made = [lv.make_level(seed, difficulty) for seed in SEEDS]
        return (sum(gap_columns(level).size for level in made), sum(len(level.enemies) for level in made),
                sum((level.enemies[:, 0] == e.SPIKY).sum() for level in made))

    gaps, enemies, spikies = zip(*(totals(difficulty) for difficulty in lv.DIFFICULTIES))
    for counts in (gaps, enemies, spikies):
        assert list(counts) == sorted(set(counts)), counts  # strictly increasing


def test_enemies_stand_on_the_ground():
    for seed in SEEDS:
        level = lv.make_level(seed, 2)
        for kind, x, y in level.enemies:
            assert y + e.ENEMY_HEIGHT == lv.GROUND_ROW * e.TILE
            assert level.tiles[lv.GROUND_ROW, x // e.TILE] == e.GROUND
            assert level.tiles[lv.GROUND_ROW - 1, x // e.TILE] == e.EMPTY


def test_text_round_trip():
    level = lv.make_level(3, 3)
    again = lv.level_from_text(lv.level_to_text(level), time_limit=level.time_limit, start_mode="big")
    assert_levels_equal(level, again)


def test_level_from_text_reads_every_character():
    level = lv.level_from_text("""
.oBm
?!Uf
XPws
M#.|
""", time_limit=9, start_mode="fire")
    assert level.tiles.tolist() == [
        [e.EMPTY, e.COIN, e.BRICK, e.MUSHROOM],
        [e.QUESTION_COIN, e.QUESTION_POWERUP, e.USED_BLOCK, e.FIRE_FLOWER],
        [e.HARD_BLOCK, e.PIPE, e.EMPTY, e.EMPTY],
        [e.EMPTY, e.GROUND, e.EMPTY, e.FLAG],
    ]
    assert level.enemies.tolist() == [[e.WALKER, 2 * 16 + 1, 2 * 16], [e.SPIKY, 3 * 16 + 1, 2 * 16]]
    assert (level.start_x, level.start_bottom, level.start_mode, level.exit_column, level.time_limit) == (
        2, 64, e.FIRE, 3, 9)


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(seed=1.5), TypeError, "seed must be an integer"),
    (dict(seed="0"), TypeError, "seed must be an integer"),
    (dict(seed=-1), ValueError, "seed"),
    (dict(seed=0, difficulty=4), ValueError, "difficulty must be an integer in \\[0, 3\\]"),
    (dict(seed=0, difficulty="hard"), TypeError, "difficulty"),
    (dict(seed=0, length=10), ValueError, "length"),
    (dict(seed=0, time_limit=0), ValueError, "time_limit"),
    (dict(seed=0, start_mode="tiny"), ValueError, "start_mode must be one of 'small', 'big', 'fire'"),
])
def test_make_level_rejects_bad_arguments(kwargs, error, match):
    with pytest.raises(error, match=match):
        lv.make_level(**kwargs)


@pytest.mark.parametrize("text, match", [
    (".M.\n###\n", None),
    ("..\n###\n", "rectangle"),
    ("...\n###\n", "exactly one Mario"),
    (".MM\n###\n", "exactly one Mario"),
    (".Mz\n###\n", "unknown character 'z' at line 1, column 3"),
])
def test_level_from_text_says_what_is_wrong_with_a_drawing(text, match):
    if match is None:
        assert lv.level_from_text(text).tiles.shape == (2, 3)
    else:
        with pytest.raises(ValueError, match=match):
            lv.level_from_text(text)
