"""build_prior: a Method and a Demonstration give the method's prior."""

import gymnasium
import numpy as np
import pytest

from rlfd_teach.c45 import C45Classifier
from rlfd_teach.demos import Demonstration, hand_coded_cartpole, record
from rlfd_teach.methods import Method, lfd, rl, rlfd_hat, rlfd_shaping
from rlfd_teach.priors import DemoPotential, HATPrior, build_prior

LOW = np.array([-2.4, -3.0, -0.21, -3.5])
HIGH = -LOW


def normalise(states):
    """Cart Pole states clipped to x ±2.4, ẋ ±3, θ ±0.21, θ̇ ±3.5 and rescaled to [0, 1]."""
    return (np.clip(states, LOW, HIGH) - LOW) / (HIGH - LOW)


@pytest.fixture(scope="module")
def demonstration():
    env = gymnasium.make("CartPole-v1", sutton_barto_reward=True, max_episode_steps=500)
    return record(env, hand_coded_cartpole, n_steps=256, seed=0)


def test_shaping_method_builds_the_demo_potential_on_normalised_states(demonstration):
    phi = build_prior(rlfd_shaping(sigma=0.2), demonstration, normalise)
    assert isinstance(phi, DemoPotential) and phi.sigma == 0.2 and phi.n_actions == 2
    np.testing.assert_array_equal(phi.states, normalise(demonstration.states))
    np.testing.assert_array_equal(phi.actions, demonstration.actions)
    visited = normalise(demonstration.states[::7])
    np.testing.assert_array_equal(phi.values(visited)[np.arange(len(visited)), demonstration.actions[::7]], 1.0)


@pytest.mark.parametrize("method", [rlfd_hat(), rlfd_hat(bonus=2.0, rest=0.5), lfd()])
def test_hat_and_lfd_fit_a_default_c45_tree_on_the_normalised_demonstration(demonstration, method):
    hat = build_prior(method, demonstration, normalise)
    assert isinstance(hat, HATPrior) and (hat.B, hat.C) == (method.params["B"], method.params["C"])
    states = normalise(demonstration.states)
    reference = C45Classifier().fit(states, demonstration.actions)
    assert hat.classifier.get_params() == reference.get_params()
    queries = np.random.default_rng(0).random((300, 4))
    np.testing.assert_array_equal(hat.classifier.predict(queries), reference.predict(queries))
    np.testing.assert_array_equal(hat.table(queries), hat.values(queries))


def test_plain_rl_has_no_prior(demonstration):
    assert build_prior(rl(), None, normalise) is None
    assert build_prior(rl(), demonstration, normalise) is None


def test_a_hat_prior_knows_every_action_even_if_the_demonstration_shows_one():
    one_action = Demonstration(states=[[0.0, 0.0, 0.0, 0.0], [0.1, 0.0, 0.0, 0.0]], actions=[1, 1], n_actions=2)
    hat = build_prior(rlfd_hat(), one_action, normalise)
    np.testing.assert_array_equal(hat.values([[0.5, 0.5, 0.5, 0.5]]), [[0.0, 1.0]])


def test_bad_arguments_are_refused_clearly(demonstration):
    with pytest.raises(TypeError, match="Method"):
        build_prior("shaping", demonstration, normalise)
    with pytest.raises(TypeError, match="needs a Demonstration"):
        build_prior(rlfd_shaping(0.2), None, normalise)
    with pytest.raises(ValueError, match=r"takes the parameters \['sigma'\] \(missing: \['sigma'\]; unknown: \['sd'\]"):
        Method("typo", prior="demo_potential", prior_params=(("sd", 0.2),), initialise=True)  # refused when made
    with pytest.raises(ValueError, match="domain_normalise"):
        build_prior(rlfd_shaping(0.2), demonstration, lambda states: states[:, :2])
    with pytest.raises(ValueError, match="normalise"):
        build_prior(rlfd_shaping(0.2), demonstration, lambda states: states)  # raw states are not in [0, 1]
    with pytest.raises(ValueError, match="sigma"):
        build_prior(rlfd_shaping(-1.0), demonstration, normalise)
