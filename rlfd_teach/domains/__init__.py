"""Domains: each bundles its environment, state bounds for normalising, features and parameters.

Each domain holds its environment, its state bounds for normalising to [0, 1], its features and the
paper's parameters of the domain (a prior's σ, B and C belong to the method: :mod:`rlfd_teach.methods`).

- :mod:`rlfd_teach.domains.gridworld` -- small tabular MDPs with exact value iteration (ground truth).
- :mod:`rlfd_teach.domains.cartpole` -- Gymnasium's CartPole-v1 with the sparse reward of section 5.1.
- :mod:`rlfd_teach.domains.mario` -- MiniMario, a small Mario-like platformer for section 5.2.
"""

from __future__ import annotations

import importlib

from ..validation import check_choice

#: Where each domain object lives, imported on first use.
DOMAINS = {
    "cartpole": "rlfd_teach.domains.cartpole:CARTPOLE",
    "mario": "rlfd_teach.domains.mario.params:MARIO",
}


def get_domain(domain):
    """The domain object for a name such as ``"cartpole"`` (a domain object is returned as is)."""
    if not isinstance(domain, str):
        return domain
    check_choice("domain", domain, DOMAINS, hint="domains are looked up by name, e.g. get_domain('cartpole')")
    module, _, attribute = DOMAINS[domain].partition(":")
    return getattr(importlib.import_module(module), attribute)
