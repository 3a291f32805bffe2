"""A trial is a value: its parts are checked when it is made, and its key hashes exactly what decides its numbers."""

import dataclasses
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import rlfd_teach
from rlfd_teach.demos import hand_coded_cartpole, record
from rlfd_teach.domains.cartpole import CARTPOLE, CartPoleSpec
from rlfd_teach.domains.mario import MARIO, MarioSpec
from rlfd_teach.experiments import Trial, TrialScale, make_agent, make_trial, run_trial, run_trials
from rlfd_teach.learners.config import PAPER_LEARNER, TabularQLambda
from rlfd_teach.methods import LOOK_AHEAD, SHAPING, Method, paper_methods, rl, rlfd_hat, rlfd_shaping
from rlfd_teach.priors import build_prior
from rlfd_teach.provenance import code_path

DEMO = record(CARTPOLE, hand_coded_cartpole, 30, 0.05, seed=2)


def test_the_key_ignores_the_display_name_and_sees_every_part():
    base = make_trial("cartpole", rlfd_shaping(0.2), DEMO, n_episodes=5)
    renamed = dataclasses.replace(base, method=dataclasses.replace(base.method, name="my shaping"))
    assert renamed.key() == base.key()
    other_demo = record(CARTPOLE, hand_coded_cartpole, 30, 0.05, seed=3)
    changes = [
        dataclasses.replace(base, env=CartPoleSpec(max_steps=200)),
        dataclasses.replace(base, learner=dataclasses.replace(base.learner, alpha=0.1)),
        dataclasses.replace(base, method=rlfd_shaping(0.3)),
        dataclasses.replace(base, prior_source=other_demo),
        dataclasses.replace(base, scale=TrialScale(n_episodes=6)),
        dataclasses.replace(base, scale=TrialScale(n_episodes=5, eval_episodes=3)),
        dataclasses.replace(base, scale=TrialScale(n_episodes=5, seed=1)),
    ]
    keys = {trial.key() for trial in changes}
    assert len(keys) == len(changes) and base.key() not in keys


def test_the_code_path_of_a_trial_is_its_domains_agent_and_what_that_imports():
    cartpole = code_path("rlfd_teach.experiments.cartpole")
    for needed in ("rlfd_teach.learners.linear", "rlfd_teach.priors.kdtree", "rlfd_teach.tiles",
                   "rlfd_teach.c45.classifier", "rlfd_teach.methods", "rlfd_teach.domains.cartpole"):
        assert needed in cartpole, needed
    for unrelated in ("widgets", "checks", "grading", "reproduce", "plots", "domains.mario", "experiments.runner",
                      "experiments.backends", "demonstrators"):
        assert not any(name.startswith(f"rlfd_teach.{unrelated}") for name in cartpole), unrelated
    assert "rlfd_teach.learners.mario" in code_path("rlfd_teach.experiments.mario")


KEY_AFTER_EDITS = textwrap.dedent("""
    import sys
    from pathlib import Path
    sys.path.insert(0, sys.argv[1])
    import rlfd_teach
    assert rlfd_teach.__file__.startswith(sys.argv[1]), rlfd_teach.__file__
    from rlfd_teach import provenance
    from rlfd_teach.experiments import make_trial
    from rlfd_teach.methods import rlfd_hat

    def key():
        provenance.code_path.cache_clear()
        provenance.code_digest.cache_clear()
        return make_trial("cartpole", rlfd_hat(), None if False else DEMO, n_episodes=5).key()

    from rlfd_teach.demos import Demonstration
    DEMO = Demonstration(states=[[0.0, 0.0, 0.0, 0.0], [0.1, 0.0, 0.0, 0.0]], actions=[0, 1], n_actions=2)
    package = Path(rlfd_teach.__file__).parent
    keys = [key()]
    widget = package / "widgets" / "explorer.py"
    widget.write_text(widget.read_text().replace('\"\"\"', '\"\"\"An edited docstring. ', 1))
    keys.append(key())
    learner = package / "learners" / "linear.py"
    learner.write_text(learner.read_text() + "\\n# an edit of the learner\\n")
    keys.append(key())
    tree = package / "c45" / "splits.py"
    tree.write_text(tree.read_text() + "\\n# an edit of C4.5, on HAT's path\\n")
    keys.append(key())
    print(" ".join(keys))
""")


def test_a_widget_edit_keeps_the_cache_and_a_learner_edit_invalidates_it(tmp_path):
    shutil.copytree(Path(rlfd_teach.__file__).parent, tmp_path / "rlfd_teach",
                    ignore=shutil.ignore_patterns("__pycache__", "data"))
    completed = subprocess.run([sys.executable, "-c", KEY_AFTER_EDITS, str(tmp_path)], capture_output=True,
                               text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr
    original, after_widget, after_learner, after_tree = completed.stdout.split()
    assert after_widget == original
    assert after_learner != original and after_tree != after_learner


@pytest.mark.parametrize("make, error, pattern", [
    (lambda: Trial(MarioSpec(), PAPER_LEARNER["cartpole"], rl(), None, TrialScale()), TypeError,
     "a mario trial's learner is a TabularQLambda"),
    (lambda: Trial("cartpole", PAPER_LEARNER["cartpole"], rl(), None, TrialScale()), TypeError,
     "env must be a domain's spec"),
    (lambda: make_trial("cartpole", rlfd_shaping(0.2)), ValueError, "needs a prior source"),
    (lambda: make_trial("cartpole", rl(), DEMO), ValueError, "has no prior, so it takes no prior source"),
    (lambda: make_trial("mario", rlfd_shaping(0.5, shape=False), np.zeros((3, 12))), ValueError,
     r"shape \(7072, 12\)"),
    (lambda: make_trial("mario", rlfd_shaping(0.5, shape=False), np.full((7072, 12), np.nan)), ValueError,
     "must be finite"),
    (lambda: TrialScale(n_episodes=0), ValueError, r"n_episodes must be an integer in \[1, inf\]"),
    (lambda: make_trial("cartpole", rl(), lam=2.0), ValueError, r"lam must be in \[0, 1\]"),
])
def test_a_bad_trial_is_refused_when_it_is_made(make, error, pattern):
    with pytest.raises(error, match=pattern):
        make()


@pytest.mark.parametrize("make, error, pattern", [
    (lambda: Method("x", prior="demo_potential", initialise=True), ValueError,
     r"prior 'demo_potential' takes the parameters \['sigma'\] \(missing: \['sigma'\]"),
    (lambda: Method("x", prior="demo_potential", prior_params={"sigma": 0.2, "mu": 1}), ValueError,
     r"unknown: \['mu'\]"),
    (lambda: Method("x", prior="demo_potential", prior_params={"sigma": 0.0}), ValueError,
     r"sigma must be in \(0, inf\) \(got 0\); sigma is the variance"),
    (lambda: Method("x", prior="hat", prior_params={"B": "1", "C": 0.0}), TypeError, "B must be a real number"),
    (lambda: Method("x", initialise="yes"), TypeError, "initialise must be True or False"),
    (lambda: Method(3), TypeError, "name must be a str"),
    (lambda: Method("x", prior="gaussian"), ValueError, "prior must be one of None, 'demo_potential', 'hat'"),
])
def test_a_methods_parameters_are_checked_when_it_is_made(make, error, pattern):
    with pytest.raises(error, match=pattern):
        make()


def test_one_catalogue_and_one_look_ahead_name():
    cartpole = paper_methods("cartpole", with_look_ahead=True)
    assert list(cartpole) == ["RL", SHAPING, "RLfD (HAT)", "LfD", LOOK_AHEAD]
    assert cartpole[LOOK_AHEAD].name == LOOK_AHEAD and cartpole[LOOK_AHEAD].next_action == "greedy"
    assert rlfd_shaping(0.2, look_ahead=True) == cartpole[LOOK_AHEAD]
    assert rlfd_shaping(0.2, next_action="greedy").name == "RLfD (shaping, a′ greedy)"
    assert rlfd_shaping(0.2, next_action="taken", look_ahead=True).name == "RLfD (shaping, look-ahead, a′ taken)"
    assert paper_methods("mario")[SHAPING] == rlfd_shaping(0.5, shape=False)


def test_a_prior_object_or_a_table_is_a_prior_source_like_its_demonstration(tmp_path, monkeypatch):
    monkeypatch.setenv("RLFD_TEACH_CACHE", str(tmp_path))
    method = rlfd_shaping(0.2)
    from_demo = run_trials("cartpole", method, n_trials=2, n_episodes=8, demonstrations=DEMO, progress=False)
    prior = build_prior(method, DEMO, CARTPOLE.normalise)
    from_prior = run_trials("cartpole", method, n_trials=2, n_episodes=8, prior=prior, progress=False)
    np.testing.assert_array_equal(from_demo.curves, from_prior.curves)

    mario = rlfd_shaping(0.5, shape=False)
    demo = record(MARIO.make_env(), lambda observation: 1, 40, 0.0, seed=0)
    table = build_prior(mario, demo, MARIO.normalise).table(MARIO.state_vectors())
    by_demo = run_trials("mario", mario, n_trials=2, n_episodes=3, demonstrations=demo, progress=False)
    by_table = run_trials("mario", mario, n_trials=2, n_episodes=3, prior=table, progress=False)
    np.testing.assert_array_equal(by_demo.curves, by_table.curves)
    doubled = run_trials("mario", mario, n_trials=2, n_episodes=3, prior=[2 * table], progress=False)
    assert by_table.config["prior_sources"] != doubled.config["prior_sources"]


def test_make_agent_and_run_trial_are_the_one_door_for_every_domain():
    for trial in (make_trial("cartpole", rlfd_hat(), DEMO, n_episodes=3, eval_episodes=1),
                  make_trial(MARIO, rl(), n_episodes=2, eval_episodes=1, learner=TabularQLambda(alpha=0.1))):
        agent = make_agent(trial)
        assert agent.episodes(2, seed=0).shape == (2,)
        outcome = run_trial(trial)
        assert outcome["curve"].shape == (trial.scale.n_episodes,) and np.isfinite(outcome["final"])
