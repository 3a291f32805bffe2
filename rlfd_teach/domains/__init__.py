"""Domains: each bundles its environment, state bounds for normalising, features and parameters.

Each domain holds its environment, its state bounds for normalising to [0, 1], its features and the
facts of its episodes (a spec: :class:`~.cartpole.CartPoleSpec`, :class:`~.mario.MarioSpec`).  The
learner's α, γ, ε, λ belong to :mod:`rlfd_teach.learners.config`, a prior's σ, B and C to the method
(:mod:`rlfd_teach.methods`).

- :mod:`rlfd_teach.domains.gridworld` -- small tabular MDPs with exact value iteration (ground truth).
- :mod:`rlfd_teach.domains.cartpole` -- Gymnasium's CartPole-v1 with the sparse reward of section 5.1.
- :mod:`rlfd_teach.domains.mario` -- MiniMario, a small Mario-like platformer for section 5.2.

This package imports none of them, so a Cart Pole trial does not load (or depend on) the Mario
engine; :data:`rlfd_teach.experiments.trial.DOMAIN_PARTS` lists the domains a trial can run on.
"""
