"""Python's max over the action indices with a key (the reference uses np.argmax)."""


def look_ahead_action(q_s, phi_s):
    return max(range(len(q_s)), key=lambda a: q_s[a] + phi_s[a])
