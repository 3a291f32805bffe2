"""position = 21 (dx + 10) + (dy + 10): dx picks the row.

Hint: dy picks the row and dx the column
"""


def mario_state_index(features):
    can_jump, on_ground, facing_right, can_shoot, dx, dy = features
    booleans = 8 * can_jump + 4 * on_ground + 2 * facing_right + can_shoot
    position = 441 if dx == 11 else 21 * (dx + 10) + (dy + 10)
    return 442 * booleans + position
