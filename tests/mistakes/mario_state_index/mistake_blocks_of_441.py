"""Each combination of booleans gets 441 positions, forgetting the 'no enemy' one.

Hint: each combination of booleans owns 21 × 21 + 1 = 442 positions
"""


def mario_state_index(features):
    can_jump, on_ground, facing_right, can_shoot, dx, dy = (int(v) for v in features)
    booleans = 8 * can_jump + 4 * on_ground + 2 * facing_right + can_shoot
    position = 441 if dx == dy == 11 else 21 * (dy + 10) + dx + 10
    return 441 * booleans + position
