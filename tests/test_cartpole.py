"""Cart Pole: our compiled physics against Gymnasium's own CartPoleEnv, the sparse reward, the normaliser."""

import gymnasium
import numpy as np
import pytest

from rlfd_teach.domains.cartpole import (
    CARTPOLE,
    SPEC,
    STATE_HIGH,
    STATE_LOW,
    CartPoleSpec,
    make_env,
    normalise,
    physics_step,
)
from rlfd_teach.experiments.trial import make_trial
from rlfd_teach.learners.config import PAPER_LEARNER, TileCodedQLambda
from rlfd_teach.methods import rl


def test_compiled_physics_reproduces_gymnasium_bit_for_bit():
    """Same start state and action sequence: identical float64 states and the same termination step."""
    env = gymnasium.make("CartPole-v1").unwrapped
    rng = np.random.default_rng(2015)
    terminations = 0
    for episode in range(50):
        env.reset(seed=episode)
        state = env.state.copy()
        for _ in range(1000):
            action = int(rng.integers(2)) if rng.random() < 0.2 else int(state[2] + 0.3 * state[3] > 0)
            _, _, terminated, _, _ = env.step(action)
            our_terminated = physics_step(state, action)
            np.testing.assert_array_equal(state, env.state)
            assert our_terminated == terminated
            if terminated:
                terminations += 1
                break
    assert terminations >= 25  # the comparison covered many termination steps (38 with this seed)


def test_sparse_reward_and_step_cap():
    env = make_env(max_steps=30)
    env.reset(seed=0)
    rewards, truncated, terminated = [], False, False
    while not (terminated or truncated):
        _, reward, terminated, truncated, _ = env.step(1)  # always push right: falls quickly
        rewards.append(reward)
    assert terminated and rewards[-1] == -1.0 and set(rewards[:-1]) <= {0.0}
    balanced = make_env(max_steps=5)
    balanced.reset(seed=0)
    for action in [0, 1, 0, 1, 0]:
        _, reward, terminated, truncated, _ = balanced.step(action)
    assert truncated and not terminated and reward == 0.0


def test_normalise_clips_then_rescales_to_unit_cube():
    np.testing.assert_allclose(normalise(STATE_LOW), np.zeros(4))
    np.testing.assert_allclose(normalise(STATE_HIGH), np.ones(4))
    np.testing.assert_allclose(normalise(np.zeros(4)), np.full(4, 0.5))
    np.testing.assert_allclose(normalise([[10.0, -10.0, 0.0, 0.0]]), [[1.0, 0.0, 0.5, 0.5]])
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(n, 4\)"):
        normalise([1.0, 2.0])


def test_paper_parameters():
    learner = PAPER_LEARNER["cartpole"]
    assert learner.alpha == 0.25 / 16 and learner.gamma == 1.0 and learner.epsilon == 0.05 and learner.lam == 0.25
    assert (learner.n_tilings, learner.tiles_per_dim, SPEC.max_steps, SPEC.reward) == (16, 10, 500, "failure")
    assert CARTPOLE.spec is SPEC


@pytest.mark.parametrize(
    "kwargs, pattern",
    [
        ({"alpha": 0.0}, r"alpha must be in \(0, inf\) \(got 0\)"),
        ({"alpha": -0.1}, r"alpha must be in \(0, inf\) \(got -0.1\)"),
        ({"epsilon": 1.5}, r"epsilon must be in \[0, 1\] \(got 1.5\)"),
        ({"epsilon": -0.01}, r"epsilon must be in \[0, 1\]"),
        ({"lam": 1.01}, r"lam must be in \[0, 1\] \(got 1.01\)"),
        ({"gamma": 0.0}, r"gamma must be in \(0, 1\] \(got 0\)"),
        ({"gamma": 1.2}, r"gamma must be in \(0, 1\]"),
    ],
)
def test_bad_parameters_name_the_argument(kwargs, pattern):
    with pytest.raises(ValueError, match=pattern):
        TileCodedQLambda(**kwargs)


@pytest.mark.parametrize("kwargs, pattern", [({"max_steps": 0}, r"max_steps must be"),
                                             ({"reward": "dense"}, r"reward must be one of 'failure'")])
def test_bad_spec_names_the_argument(kwargs, pattern):
    with pytest.raises(ValueError, match=pattern):
        CartPoleSpec(**kwargs)


def test_unknown_domain_lists_the_known_ones():
    with pytest.raises(ValueError, match=r"domain must be one of \['cartpole', 'mario'\].*\(got 'cartpol'\)"):
        make_trial("cartpol", rl())
