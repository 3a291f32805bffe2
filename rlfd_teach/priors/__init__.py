"""Priors b(s, a) built from demonstrations, and potential-based shaping.

Every method of the paper is one choice of prior and of how it enters learning
(see :mod:`rlfd_teach.methods`):

- :class:`DemoPotential` -- Φᴰ(s, a) = max_{(sᵈ, a)} exp(−‖s − sᵈ‖² / 2σ) (section 3),
  evaluated in the kernels with a k-d tree per action (section 6);
- :class:`HATPrior` -- B for the action a C4.5 tree suggests, C for the others (section 5.1);
- :func:`shaping_reward` -- F = γΦ(s′, a′) − Φ(s, a), with Φ(terminal) = 0 (section 2.2);
- :func:`build_prior` -- a Method plus a Demonstration gives the prior.

Learners' kernels see a prior only through ``prior.spec()`` (a :class:`PriorSpec`) and
:func:`rlfd_teach.priors.kernel.prior_values`; :func:`no_prior_spec` stands for "no prior".
``prior_values`` is not a public door: it trusts its arguments (checking them at every
step would cost more than the prior), and from Python ``prior(s, a)``, ``prior.values(states)``
and ``prior.table(states)`` check them and call it.
"""

from .base import Prior
from .builder import build_prior
from .demo_potential import DemoPotential
from .hat import HATPrior
from .kernel import prior_values  # for the learners' kernels only; not in __all__
from .shaping import shaping_reward
from .spec import KIND_DEMO_POTENTIAL, KIND_NONE, KIND_TREE, PriorSpec, no_prior_spec

__all__ = [
    "KIND_DEMO_POTENTIAL",
    "KIND_NONE",
    "KIND_TREE",
    "DemoPotential",
    "HATPrior",
    "Prior",
    "PriorSpec",
    "build_prior",
    "no_prior_spec",
    "shaping_reward",
]
