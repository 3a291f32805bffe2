"""'No enemy' (11, 11) goes through the window formula instead of getting position 441.

Hint: 'no enemy' (dx = dy = 11) is its own position, 441
"""


def mario_state_index(features):
    b = features[0] * 8 + features[1] * 4 + features[2] * 2 + features[3]
    return int(442 * b + 21 * (features[5] + 10) + features[4] + 10)
