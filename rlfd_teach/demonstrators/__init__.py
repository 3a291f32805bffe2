"""Demonstrators that learn: the paper's RL agents that produce demonstrations, and Mario's four teachers.

They sit above :mod:`rlfd_teach.experiments`, whose agents they train; the demonstrations they
record are plain data (:mod:`rlfd_teach.demos`).

- :mod:`.cartpole` -- :func:`~.cartpole.train_cartpole_demonstrator`, "an RL agent that learned a
  near-optimal policy with the same setup as the RL baseline agent" (footnote 3);
- :mod:`.mario` -- the four demonstrator types of section 5.2 (suboptimal RL, hand-coded,
  simulated human, near-optimal RL), playing and replaying runs.
"""
