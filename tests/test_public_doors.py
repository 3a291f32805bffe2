"""Every public door a notebook or the README shows, with hostile input.

For each function or class the course shows (``from rlfd_teach... import ...`` in notebooks/,
solutions/ and README.md), each case below passes one bad argument -- NaN, ±inf, the wrong shape,
the wrong dtype, an empty array, a value out of range, a bool where an integer is meant -- and
expects a ``ValueError`` or ``TypeError`` whose message names the argument and shows the value
(or its shape) it got.  ``CASES`` is plain data: (door, case, call, error, words).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rlfd_teach.c45 import C45Classifier
from rlfd_teach.demos import Demonstration, episode_lengths, hand_coded_cartpole, record
from rlfd_teach.domains.cartpole import CARTPOLE
from rlfd_teach.experiments import run_trials, t_interval
from rlfd_teach.methods import rl, rlfd_hat, rlfd_shaping
from rlfd_teach.priors import DemoPotential, HATPrior, build_prior
from rlfd_teach.tiles import active_tiles, make_tile_coder

NAN, INF = math.nan, math.inf
RNG = np.random.default_rng(0)
STATES = RNG.random((40, 4))
ACTIONS = (STATES[:, 2] > 0.5).astype(np.int64)


def potential(**overrides):
    arguments = {"states": STATES, "actions": ACTIONS, "sigma": 0.2, "n_actions": 2, **overrides}
    return lambda: DemoPotential(**arguments)


PHI = DemoPotential(STATES, ACTIONS, 0.2, 2)
TREE = C45Classifier().fit(STATES, ACTIONS)
HAT = HATPrior(TREE, n_actions=2)
DEMO = Demonstration(states=STATES, actions=ACTIONS, n_actions=2)


def fit(X=STATES, y=ACTIONS, **parameters):
    return lambda: C45Classifier(**parameters).fit(X, y)


def recording(**overrides):
    arguments = {"n_steps": 5, "random_move_prob": 0.05, "seed": 0, **overrides}
    return lambda: record(CARTPOLE, hand_coded_cartpole, **arguments)


def lengths(**overrides):
    arguments = {"n_episodes": 2, "random_move_prob": 0.0, "seed": 0, **overrides}
    return lambda: episode_lengths(CARTPOLE, hand_coded_cartpole, **arguments)


def trials(**overrides):
    arguments = {"n_trials": 1, "n_episodes": 1, "seed": 0, "cache": False, "progress": False, **overrides}
    return lambda: run_trials("cartpole", rl(), **arguments)


STATE = np.full(4, 0.5)
CASES = [
    # DemoPotential(states, actions, sigma, n_actions)
    ("DemoPotential", "states NaN", potential(states=np.where(STATES > 0.9, NAN, STATES)), ValueError, ["states", "NaN"]),
    ("DemoPotential", "states inf", potential(states=np.where(STATES > 0.9, INF, STATES)), ValueError, ["states", "infinite"]),
    ("DemoPotential", "states 1-D", potential(states=STATES[:, 0]), ValueError, ["states", "2-dimensional", "(40,)"]),
    ("DemoPotential", "states (n, 0)", potential(states=np.zeros((40, 0))), ValueError, ["states", "(40, 0)"]),
    ("DemoPotential", "states str", potential(states=[["a"]], actions=[0]), TypeError, ["states", "float64"]),
    ("DemoPotential", "states empty", potential(states=np.zeros((0, 4)), actions=[]), ValueError, ["states", "empty"]),
    ("DemoPotential", "states out of [0, 1]", potential(states=STATES * 3), ValueError, ["states", "[0, 1]", "normalise"]),
    ("DemoPotential", "actions float", potential(actions=ACTIONS * 1.0), TypeError, ["actions", "integer", "float64"]),
    ("DemoPotential", "actions bool", potential(actions=ACTIONS > 0), TypeError, ["actions", "integer", "bool"]),
    ("DemoPotential", "actions out of range", potential(actions=ACTIONS + 1), ValueError, ["actions", "0 .. 1"]),
    ("DemoPotential", "actions wrong length", potential(actions=ACTIONS[:3]), ValueError, ["actions", "(40,)", "(3,)"]),
    ("DemoPotential", "sigma NaN", potential(sigma=NAN), ValueError, ["sigma", "nan"]),
    ("DemoPotential", "sigma inf", potential(sigma=INF), ValueError, ["sigma", "inf"]),
    ("DemoPotential", "sigma 0", potential(sigma=0.0), ValueError, ["sigma", "got 0", "variance"]),
    ("DemoPotential", "sigma < 0", potential(sigma=-0.2), ValueError, ["sigma", "-0.2", "variance"]),
    ("DemoPotential", "sigma 5e-324", potential(sigma=5e-324), ValueError, ["sigma", "4.94066e-324", "1/(2σ)"]),
    ("DemoPotential", "sigma bool", potential(sigma=True), TypeError, ["sigma", "True", "bool"]),
    ("DemoPotential", "sigma str", potential(sigma="0.2"), TypeError, ["sigma", "'0.2'"]),
    ("DemoPotential", "n_actions bool", potential(n_actions=True), TypeError, ["n_actions", "True", "bool"]),
    ("DemoPotential", "n_actions float", potential(n_actions=2.0), TypeError, ["n_actions", "2.0", "float"]),
    ("DemoPotential", "n_actions 0", potential(n_actions=0), ValueError, ["n_actions", "got 0"]),
    # phi(state, action), phi.values(states), phi.table(states); the same base class serves HATPrior
    *[(f"{name}(state, action)", case, call, error, words) for name, prior in (("DemoPotential", PHI), ("HATPrior", HAT))
      for case, call, error, words in [
          ("state NaN", lambda p=prior: p([0.5, NAN, 0.5, 0.5], 0), ValueError, ["state", "NaN"]),
          ("state inf", lambda p=prior: p([0.5, INF, 0.5, 0.5], 0), ValueError, ["state", "infinite"]),
          ("state too short", lambda p=prior: p([0.5, 0.5, 0.5], 0), ValueError, ["state", "(4,)", "(3,)"]),
          ("state 2-D", lambda p=prior: p([STATE], 0), ValueError, ["state", "(4,)", "(1, 4)"]),
          ("state empty", lambda p=prior: p([], 0), ValueError, ["state", "(4,)", "(0,)"]),
          ("state str", lambda p=prior: p(["a"] * 4, 0), TypeError, ["state", "float64"]),
          ("state out of [0, 1]", lambda p=prior: p([0.5, 1.5, 0.5, 0.5], 0), ValueError, ["state", "[0, 1]", "1.5"]),
          ("action bool", lambda p=prior: p(STATE, True), TypeError, ["action", "True", "bool"]),
          ("action float", lambda p=prior: p(STATE, 1.0), TypeError, ["action", "1.0", "float"]),
          ("action out of range", lambda p=prior: p(STATE, 2), ValueError, ["action", "[0, 1]", "got 2"]),
          ("action negative", lambda p=prior: p(STATE, -1), ValueError, ["action", "[0, 1]", "got -1"]),
      ]],
    *[(f"{name}.{method}(states)", case, call, error, words) for name, prior in (("DemoPotential", PHI), ("HATPrior", HAT))
      for method in ("values", "table")
      for case, call, error, words in [
          ("states NaN", lambda p=prior, m=method: getattr(p, m)([[0.5, NAN, 0.5, 0.5]]), ValueError, ["states", "NaN"]),
          ("states inf", lambda p=prior, m=method: getattr(p, m)([[0.5, -INF, 0.5, 0.5]]), ValueError, ["states", "infinite"]),
          ("states 1-D", lambda p=prior, m=method: getattr(p, m)(STATE), ValueError, ["states", "(n, 4)", "(4,)"]),
          ("states wrong width", lambda p=prior, m=method: getattr(p, m)(STATES[:, :3]), ValueError, ["states", "(n, 4)", "(40, 3)"]),
          ("states str", lambda p=prior, m=method: getattr(p, m)([["a"] * 4]), TypeError, ["states", "float64"]),
          ("states out of [0, 1]", lambda p=prior, m=method: getattr(p, m)(STATES - 1), ValueError, ["states", "[0, 1]"]),
      ]],
    # HATPrior(classifier, B, C, n_actions)
    ("HATPrior", "classifier unfitted", lambda: HATPrior(C45Classifier()), TypeError, ["classifier", "fit"]),
    ("HATPrior", "B NaN", lambda: HATPrior(TREE, B=NAN), ValueError, ["B", "nan"]),
    ("HATPrior", "C inf", lambda: HATPrior(TREE, C=INF), ValueError, ["C", "inf"]),
    ("HATPrior", "B bool", lambda: HATPrior(TREE, B=True), TypeError, ["B", "True", "bool"]),
    ("HATPrior", "n_actions bool", lambda: HATPrior(TREE, n_actions=True), TypeError, ["n_actions", "True", "bool"]),
    ("HATPrior", "n_actions too small", lambda: HATPrior(TREE, n_actions=1), ValueError, ["classes_", "0 .. 0"]),
    # build_prior(method, demonstration, domain_normalise)
    ("build_prior", "method not a Method", lambda: build_prior("shaping", DEMO, lambda s: s), TypeError, ["method", "'shaping'"]),
    ("build_prior", "demonstration None", lambda: build_prior(rlfd_shaping(0.2), None, lambda s: s), TypeError,
     ["Demonstration", "None"]),
    ("build_prior", "normalise changes the shape", lambda: build_prior(rlfd_shaping(0.2), DEMO, lambda s: s[:, :2]),
     ValueError, ["domain_normalise", "(40, 4)", "(40, 2)"]),
    ("build_prior", "normalise gives NaN", lambda: build_prior(rlfd_shaping(0.2), DEMO, lambda s: s * NAN), ValueError,
     ["states", "NaN"]),
    # the methods
    ("rlfd_shaping", "sigma NaN", lambda: rlfd_shaping(NAN), ValueError, ["sigma", "nan"]),
    ("rlfd_shaping", "sigma inf", lambda: rlfd_shaping(INF), ValueError, ["sigma", "inf"]),
    ("rlfd_shaping", "sigma 0", lambda: rlfd_shaping(0.0), ValueError, ["sigma", "0"]),
    ("rlfd_shaping", "sigma bool", lambda: rlfd_shaping(True), TypeError, ["sigma", "True"]),
    ("rlfd_shaping", "sigma 5e-324", lambda: build_prior(rlfd_shaping(5e-324), DEMO, lambda s: s), ValueError,
     ["sigma", "1/(2σ)"]),
    ("rlfd_hat", "bonus NaN", lambda: rlfd_hat(NAN), ValueError, ["nan"]),
    ("rlfd_hat", "bonus bool", lambda: rlfd_hat(True), TypeError, ["True"]),
    # C45Classifier
    ("C45Classifier.fit", "X inf", fit(X=np.where(STATES > 0.9, INF, STATES)), ValueError, ["X", "infinity"]),
    ("C45Classifier.fit", "X 1-D", fit(X=STATES[:, 0]), ValueError, ["2D array", "reshape"]),
    ("C45Classifier.fit", "X empty", fit(X=np.zeros((0, 4)), y=np.zeros(0)), ValueError, ["0 sample"]),
    ("C45Classifier.fit", "X str", fit(X=[["a"]], y=[0]), ValueError, ["float", "'a'"]),
    ("C45Classifier.fit", "y NaN", fit(y=np.where(ACTIONS > 0, NAN, 0.0)), ValueError, ["NaN"]),
    ("C45Classifier.fit", "y wrong length", fit(y=ACTIONS[:3]), ValueError, ["inconsistent", "[40, 3]"]),
    ("C45Classifier.fit", "confidence_factor NaN", fit(confidence_factor=NAN), ValueError, ["confidence_factor", "nan"]),
    ("C45Classifier.fit", "confidence_factor 0.6", fit(confidence_factor=0.6), ValueError, ["confidence_factor", "0.6"]),
    ("C45Classifier.fit", "confidence_factor bool", fit(confidence_factor=True), TypeError, ["confidence_factor", "True"]),
    ("C45Classifier.fit", "min_instances bool", fit(min_instances=True), TypeError, ["min_instances", "True", "bool"]),
    ("C45Classifier.fit", "min_instances 0", fit(min_instances=0), ValueError, ["min_instances", "got 0"]),
    ("C45Classifier.fit", "min_instances 2.5", fit(min_instances=2.5), TypeError, ["min_instances", "2.5"]),
    ("C45Classifier.fit", "prune str", fit(prune="yes"), ValueError, ["prune", "'yes'"]),
    ("C45Classifier.fit", "sample_weight NaN", lambda: C45Classifier().fit(STATES, ACTIONS, np.full(40, NAN)), ValueError,
     ["sample_weight", "NaN"]),
    ("C45Classifier.fit", "sample_weight < 0", lambda: C45Classifier().fit(STATES, ACTIONS, np.full(40, -1.0)), ValueError,
     ["sample_weight", "-1"]),
    ("C45Classifier.predict", "X wrong width", lambda: TREE.predict(STATES[:, :3]), ValueError, ["3 features", "4"]),
    ("C45Classifier.predict", "X inf", lambda: TREE.predict(np.full((1, 4), INF)), ValueError, ["X", "infinity"]),
    ("C45Classifier.export_text", "feature_names too few", lambda: TREE.export_text(["a"]), ValueError,
     ["feature_names", "4", "got 1"]),
    # Demonstration files
    ("Demonstration.load", "missing file", lambda: Demonstration.load("/nonexistent/demo.npz"), FileNotFoundError,
     ["/nonexistent/demo.npz"]),
    ("Demonstration.save", "missing folder", lambda: DEMO.save("/nonexistent/folder/demo.npz"), FileNotFoundError,
     ["/nonexistent/folder/demo.npz"]),
    # record(env, policy, n_steps, random_move_prob, seed) and episode_lengths
    ("record", "n_steps bool", recording(n_steps=True), TypeError, ["n_steps", "True", "bool"]),
    ("record", "n_steps 0", recording(n_steps=0), ValueError, ["n_steps", "got 0"]),
    ("record", "n_steps float", recording(n_steps=5.0), TypeError, ["n_steps", "5.0"]),
    ("record", "random_move_prob NaN", recording(random_move_prob=NAN), ValueError, ["random_move_prob", "nan"]),
    ("record", "random_move_prob 1.5", recording(random_move_prob=1.5), ValueError, ["random_move_prob", "1.5"]),
    ("record", "seed bool", recording(seed=True), TypeError, ["seed", "True", "bool"]),
    ("record", "seed negative", recording(seed=-1), ValueError, ["seed", "got -1"]),
    ("episode_lengths", "n_episodes bool", lengths(n_episodes=True), TypeError, ["n_episodes", "True", "bool"]),
    ("episode_lengths", "n_episodes 0", lengths(n_episodes=0), ValueError, ["n_episodes", "got 0"]),
    ("episode_lengths", "random_move_prob inf", lengths(random_move_prob=INF), ValueError, ["random_move_prob", "inf"]),
    # experiments
    ("run_trials", "n_trials bool", trials(n_trials=True), TypeError, ["n_trials", "True", "bool"]),
    ("run_trials", "n_trials 0", trials(n_trials=0), ValueError, ["n_trials", "got 0"]),
    ("run_trials", "n_episodes float", trials(n_episodes=1.5), TypeError, ["n_episodes", "1.5"]),
    ("run_trials", "seed bool", trials(seed=True), TypeError, ["seed", "True", "bool"]),
    ("run_trials", "n_jobs 0", trials(n_jobs=0), ValueError, ["n_jobs", "0"]),
    ("run_trials", "domain unknown", lambda: run_trials("pong", rl(), n_trials=1), ValueError, ["domain", "'pong'"]),
    ("t_interval", "samples NaN", lambda: t_interval([1.0, NAN, 2.0]), ValueError, ["samples", "NaN"]),
    ("t_interval", "samples inf", lambda: t_interval([1.0, INF, 2.0]), ValueError, ["samples", "infinite"]),
    ("t_interval", "samples empty", lambda: t_interval([]), ValueError, ["samples", "empty"]),
    ("t_interval", "confidence 1.5", lambda: t_interval([1.0, 2.0], confidence=1.5), ValueError, ["confidence", "1.5"]),
    ("t_interval", "confidence bool", lambda: t_interval([1.0, 2.0], confidence=True), TypeError, ["confidence", "True"]),
    # tiles
    ("make_tile_coder", "n_dims bool", lambda: make_tile_coder(True), TypeError, ["n_dims", "True", "bool"]),
    ("make_tile_coder", "n_tilings 0", lambda: make_tile_coder(4, n_tilings=0), ValueError, ["n_tilings", "got 0"]),
    ("make_tile_coder", "tiles_per_dim float", lambda: make_tile_coder(4, tiles_per_dim=2.5), TypeError,
     ["tiles_per_dim", "2.5"]),
    ("active_tiles", "x NaN", lambda: active_tiles(make_tile_coder(4), [0.5, NAN, 0.5, 0.5]), ValueError, ["x", "NaN"]),
    ("active_tiles", "x wrong shape", lambda: active_tiles(make_tile_coder(4), [0.5] * 3), ValueError, ["x", "(4,)", "(3,)"]),
]

IDS = [f"{case[0]}: {case[1]}" for case in CASES]


@pytest.mark.parametrize("door, case, call, error, words", CASES, ids=IDS)
def test_bad_input_gets_a_clear_error(door, case, call, error, words):
    with pytest.raises(error) as raised:
        call()
    message = str(raised.value)
    missing = [word for word in words if word not in message]
    assert not missing, f"{door} with {case}: the message {message!r} does not mention {missing}"


def test_tile_coding_clips_inputs_outside_the_unit_cube_as_documented():
    """Not an error: active_tiles clips to [0, 1], so the edge tiles absorb everything beyond the bounds."""
    coder = make_tile_coder(4)
    np.testing.assert_array_equal(active_tiles(coder, [0.5, 7.0, -2.0, 0.5]), active_tiles(coder, [0.5, 1.0, 0.0, 0.5]))


def test_empty_batches_are_valid_and_give_empty_results():
    """An empty batch is not an error for values() and table(): zero states in, zero rows out."""
    for prior in (PHI, HAT):
        for method in (prior.values, prior.table):
            assert method(np.zeros((0, 4))).shape == (0, 2)
