"""The booleans read as a binary number the other way round (can_shoot the most significant bit).

Hint: the booleans weigh 8 can_jump + 4 on_ground + 2 facing_right + can_shoot
"""


def mario_state_index(features):
    booleans = sum(int(bit) << i for i, bit in enumerate(features[:4]))
    dx, dy = features[4], features[5]
    position = 441 if (dx, dy) == (11, 11) else 21 * (dy + 10) + (dx + 10)
    return 442 * booleans + position
