"""Cart Pole as in section 5.1 of the paper: Gymnasium's CartPole-v1 with a sparse reward.

The paper: "The goal is to keep the pole balanced for as long as possible. ... The state
space consists of the position of the cart, its velocity, the angle of the pole and its
angular velocity (x, ẋ, θ, θ̇)."  Conventions the paper leaves open, fixed here
(docs/architecture.md, "Conventions the paper leaves implicit"):

- dynamics: Gymnasium ``CartPole-v1`` (Euler integration, τ = 0.02 s), reproduced
  bit-for-bit by :func:`physics_step` so the compiled learner and the Gymnasium env
  cannot drift apart (a test steps both side by side);
- sparse reward ``sutton_barto_reward=True``: 0 per step, −1 on failure;
- a step cap (default 500): reaching it *truncates* the episode (the learner
  bootstraps), failing *terminates* it;
- tiling bounds x ±2.4, ẋ ±3, θ ±0.21, θ̇ ±3.5: a state is clipped to them and
  rescaled to [0, 1]; the same normalised vector feeds the tile coder and Φᴰ.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import gymnasium
import numpy as np
from numba import njit

from ..validation import check_array, check_choice, check_int

NAME = "cartpole"
N_ACTIONS = 2  # 0: push left, 1: push right
STATE_DIM = 4
STATE_NAMES = ("x", "x_dot", "theta", "theta_dot")

#: Lower and upper tiling bounds; states are clipped to them before normalising.
STATE_LOW = np.array([-2.4, -3.0, -0.21, -3.5])
STATE_HIGH = np.array([2.4, 3.0, 0.21, 3.5])

# Gymnasium CartPoleEnv's physical constants (gymnasium/envs/classic_control/cartpole.py).
GRAVITY = 9.8
MASS_CART = 1.0
MASS_POLE = 0.1
TOTAL_MASS = MASS_POLE + MASS_CART
HALF_POLE_LENGTH = 0.5
POLE_MASS_LENGTH = MASS_POLE * HALF_POLE_LENGTH
FORCE_MAG = 10.0
TAU = 0.02
THETA_THRESHOLD = 12 * 2 * math.pi / 360
X_THRESHOLD = 2.4
START_HALF_WIDTH = 0.05  # reset draws each state variable uniformly from [-0.05, 0.05]

#: Reward forms: (reward of a step the pole survives, reward of the step it falls).  The paper's
#: "very sparse signal" is ours by default (Gymnasium's ``sutton_barto_reward=True``); "alive" is
#: Gymnasium's default +1 per step (also on the last), "cost" is −1 per step.
REWARDS = {"failure": (0.0, -1.0), "alive": (1.0, 1.0), "cost": (-1.0, -1.0)}

@dataclass(frozen=True)
class CartPoleSpec:
    """What a Cart Pole episode is: the facts of the domain, nothing of the learner or the experiment.

    The paper fixes the dynamics (Gymnasium's ``CartPole-v1``) and a "very sparse signal that only
    gives non-zero feedback when the goal is reached or when the task can no longer be completed"
    (section 5.1); the step cap is ours (500, as ``CartPole-v1``).  The learner's α, γ, ε, λ and
    tiling are a :class:`~rlfd_teach.learners.config.TileCodedQLambda`; the episodes and seed of
    a trial its :class:`~rlfd_teach.experiments.trial.TrialScale`.

    Parameters
    ----------
    max_steps : int
        The step cap: reaching it *truncates* the episode (the learner bootstraps).
    reward : str
        One of :data:`REWARDS`; ``"failure"`` is the paper's sparse reward.

    Attributes
    ----------
    semantics : int
        The version of what these fields mean (the dynamics, the reward forms).  It enters every
        trial's cache key; raise it whenever the same fields come to describe another task.
    """

    max_steps: int = 500
    reward: str = "failure"
    semantics = 1  # a class attribute, not a field: the same for every spec of this version
    domain = NAME

    def __post_init__(self):
        check_int("max_steps", self.max_steps, 1)
        check_choice("reward", self.reward, REWARDS, hint="the paper's sparse reward is 'failure'")


#: The paper's Cart Pole: CartPole-v1 dynamics, the sparse reward, a 500-step cap.
SPEC = CartPoleSpec()


@njit(cache=True, inline="always")
def physics_step(state: np.ndarray, action: int) -> bool:
    """Advance ``state`` = (x, ẋ, θ, θ̇) by one Euler step of τ in place; return *terminated*.

    The same equations and the same order of floating-point operations as
    Gymnasium's ``CartPoleEnv.step`` (Florian 2007, with the frictionless model):

        temp = (F + m_p l θ̇² sin θ) / (m_c + m_p)
        θ̈   = (g sin θ − cos θ · temp) / (l (4/3 − m_p cos² θ / (m_c + m_p)))
        ẍ   = temp − m_p l θ̈ cos θ / (m_c + m_p)
    """
    x, x_dot, theta, theta_dot = state[0], state[1], state[2], state[3]
    force = FORCE_MAG if action == 1 else -FORCE_MAG
    costheta = np.cos(theta)
    sintheta = np.sin(theta)
    temp = (force + POLE_MASS_LENGTH * (theta_dot * theta_dot) * sintheta) / TOTAL_MASS
    thetaacc = (GRAVITY * sintheta - costheta * temp) / (
        HALF_POLE_LENGTH * (4.0 / 3.0 - MASS_POLE * (costheta * costheta) / TOTAL_MASS)
    )
    xacc = temp - POLE_MASS_LENGTH * thetaacc * costheta / TOTAL_MASS
    state[0] = x + TAU * x_dot
    state[1] = x_dot + TAU * xacc
    state[2] = theta + TAU * theta_dot
    state[3] = theta_dot + TAU * thetaacc
    return (
        state[0] < -X_THRESHOLD or state[0] > X_THRESHOLD
        or state[2] < -THETA_THRESHOLD or state[2] > THETA_THRESHOLD
    )


@njit(cache=True, inline="always")
def random_start(state: np.ndarray) -> None:
    """Draw the start state uniformly from [−0.05, 0.05]⁴, as Gymnasium's reset does."""
    for i in range(STATE_DIM):
        state[i] = -START_HALF_WIDTH + 2.0 * START_HALF_WIDTH * np.random.random()


@njit(cache=True, inline="always")
def normalise_into(state: np.ndarray, out: np.ndarray) -> None:
    """Clip ``state`` to the tiling bounds and rescale it to [0, 1]⁴, into ``out``."""
    for i in range(STATE_DIM):
        low = STATE_LOW[i]
        high = STATE_HIGH[i]
        out[i] = (min(max(state[i], low), high) - low) / (high - low)


def normalise(states) -> np.ndarray:
    """Map raw states (one (4,) or a batch (n, 4)) to [0, 1] by clipping to the tiling bounds."""
    states = check_array("states", states, hint="pass Cart Pole observations (x, x_dot, theta, theta_dot)")
    if states.shape[-1:] != (STATE_DIM,) or states.ndim > 2:
        raise ValueError(f"states must have shape (4,) or (n, 4) (got {states.shape}); a Cart Pole state is "
                         "(x, x_dot, theta, theta_dot)")
    return (np.clip(states, STATE_LOW, STATE_HIGH) - STATE_LOW) / (STATE_HIGH - STATE_LOW)


def make_env(max_steps: int = 500, render_mode: str | None = None) -> gymnasium.Env:
    """Gymnasium's ``CartPole-v1`` with the sparse reward and a ``max_steps`` cap."""
    max_steps = check_int("max_steps", max_steps, 1)
    return gymnasium.make(
        "CartPole-v1", sutton_barto_reward=True, max_episode_steps=max_steps, render_mode=render_mode
    )


@dataclass(frozen=True)
class CartPoleDomain:
    """The Cart Pole domain as one object: env factory, normaliser and the paper's episode (:data:`SPEC`)."""

    name: str = NAME
    n_actions: int = N_ACTIONS
    state_dim: int = STATE_DIM
    state_names: tuple = STATE_NAMES
    spec: CartPoleSpec = SPEC

    def make_env(self, max_steps: int | None = None, render_mode: str | None = None) -> gymnasium.Env:
        """Gymnasium's ``CartPole-v1`` with the sparse reward (see :func:`make_env`)."""
        return make_env(self.spec.max_steps if max_steps is None else max_steps, render_mode)

    @staticmethod
    def normalise(states) -> np.ndarray:
        """Raw states to [0, 1] (see :func:`normalise`)."""
        return normalise(states)


CARTPOLE = CartPoleDomain()
