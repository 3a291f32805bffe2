"""Tabular Q(λ) on MiniMario: compiled = interpreted, λ = 0 is Q-learning, truncation bootstraps, it learns."""

import json
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from numba import njit

from rlfd_teach.demonstrators.mario import HandCodedMario, play_run
from rlfd_teach.domains.mario import abstraction, engine, levels
from rlfd_teach.domains.mario.abstraction import abstract_index
from rlfd_teach.domains.mario.domain import MARIO, SPEC, abstract_features_of_index, normalise
from rlfd_teach.experiments import make_agent, make_trial, run_trial, run_trials
from rlfd_teach.experiments.mario import prior_table
from rlfd_teach.learners.mario import mario_q_lambda
from rlfd_teach.learners.policy import epsilon_greedy
from rlfd_teach.learners.tabular import TabularParams, q_learning_update
from rlfd_teach.learners.traces import make_traces
from rlfd_teach.methods import PriorUse, lfd, rl, rlfd_hat, rlfd_shaping

SHORT = levels.make_level(0, 1, length=40)
PLAIN = PriorUse(initialise=False, shape=False, next_action_greedy=False, look_ahead=False)
SHAPED = PriorUse(initialise=False, shape=True, next_action_greedy=False, look_ahead=False)


def learn(level, q, prior, use, *, lam, n_episodes, seed, alpha=0.01, gamma=0.9, epsilon=0.05, learn=True):
    traces = make_traces(engine.N_ACTIONS, MARIO.n_states, 1, gamma * lam, level.time_limit)
    points, ticks = np.zeros(n_episodes), np.zeros(n_episodes, np.int64)
    mario_q_lambda(level, q, prior, traces, use, learn, alpha, gamma, epsilon, n_episodes, seed, points, ticks)
    return points, ticks


@pytest.fixture(scope="module")
def demonstration():
    return play_run(HandCodedMario(), SPEC.level(), seed=3).demonstration


# --------------------------------------------------------------------------- the state space and the priors


def test_state_vectors_are_the_abstractions_vectors_of_every_index():
    features = abstract_features_of_index(np.arange(MARIO.n_states))
    assert [abstraction.observation_index(f) for f in features] == list(range(MARIO.n_states))
    expected = np.array([abstraction.observation_vector(f) for f in features])
    np.testing.assert_array_equal(MARIO.state_vectors(), expected)
    np.testing.assert_array_equal(normalise(features.astype(float)), expected)


@pytest.mark.parametrize("method", [rlfd_shaping(0.5, shape=False), rlfd_hat(1.0, 0.0)], ids=["phi", "hat"])
def test_prior_tables_equal_the_prior_evaluated_state_by_state(method, demonstration):
    from rlfd_teach.priors import build_prior

    prior = build_prior(method, demonstration, normalise)
    table = prior_table(method, demonstration)
    vectors = MARIO.state_vectors()
    assert table.shape == (7072, 12) and not table.flags.writeable
    np.testing.assert_allclose(table, prior.values(vectors), rtol=0, atol=1e-12)
    rng = np.random.default_rng(0)
    for s, a in zip(rng.integers(0, 7072, 40), rng.integers(0, 12, 40)):
        assert table[s, a] == pytest.approx(prior(vectors[s], int(a)), abs=1e-12)
    if method.prior == "demo_potential":  # Φᴰ(sᵈ, aᵈ) = g(sᵈ, sᵈ) = 1 at a demonstrated pair
        for features, action in zip(demonstration.states[:20], demonstration.actions[:20]):
            assert table[abstraction.observation_index(features.astype(np.int64)), action] == 1.0


def test_initialising_starts_from_the_prior_and_lfd_acts_on_it(demonstration):
    shaping = make_agent(make_trial(MARIO, rlfd_shaping(0.5, shape=False), demonstration))
    np.testing.assert_array_equal(shaping.q, prior_table(rlfd_shaping(0.5, shape=False), demonstration))
    assert not make_agent(make_trial(MARIO, rl())).q.any()
    tree = make_agent(make_trial(MARIO, lfd(), demonstration))
    np.testing.assert_array_equal(tree.q, prior_table(lfd(), demonstration))
    before = tree.q.copy()
    tree.episodes(2, 0, epsilon=0.0)
    np.testing.assert_array_equal(tree.q, before)  # LfD executes the tree, it does not learn


# --------------------------------------------------------------------------- the learning step


def test_lambda_zero_is_one_step_q_learning():
    """Q(λ = 0) and tabular Q-learning composed from the primitives: the same Q-table, bit for bit."""

    @njit
    def q_learning_episodes(level, q, prior, params, use, n_episodes, seed, points):
        np.random.seed(seed)
        visits = np.zeros(q.shape, np.int64)
        for episode in range(n_episodes):
            game = engine.new_game(level)
            state = abstract_index(game)
            action = epsilon_greedy(q[state], params.epsilon)
            for _ in range(level.time_limit):
                reward, terminated, truncated = engine.step(level, game, action)
                next_state = abstract_index(game)
                next_action = -1 if terminated else epsilon_greedy(q[next_state], params.epsilon)
                q_learning_update(q, visits, prior, params, use, state, action, reward, next_state, next_action,
                                  terminated)
                if terminated or truncated:
                    break
                state, action = next_state, next_action
            points[episode] = game.game[engine.SCORE]

    prior = np.random.default_rng(1).random((MARIO.n_states, engine.N_ACTIONS))
    for use in (PLAIN, SHAPED):
        params = TabularParams(0.01, 0.0, 0.9, 0.05)
        q_expected, q_lambda = np.zeros_like(prior), np.zeros_like(prior)
        points_expected = np.zeros(15)
        q_learning_episodes(SHORT, q_expected, prior, params, use, 15, 7, points_expected)
        points, _ = learn(SHORT, q_lambda, prior, use, lam=0.0, n_episodes=15, seed=7)
        np.testing.assert_array_equal(points, points_expected)
        np.testing.assert_array_equal(q_lambda, q_expected)
        assert np.count_nonzero(q_lambda) > 20


# A corridor where Mario waits: nothing moves, every tick costs 1 point, the time-out comes at tick 3.
WAITING = levels.level_from_text("""
......
.M....
######
""", time_limit=3, start_mode="big")
# Mario starts in the air over a gap: he falls out of the level (a death) a few ticks later.
FALLING = levels.level_from_text("""
.M....
......
......
......
""", time_limit=50, start_mode="small")


def test_the_time_out_truncates_and_its_last_update_bootstraps():
    """Standing still (action 4, greedy everywhere): three updates Q ← Q + α(−1 + γQ − Q), the last included."""
    q = np.zeros((MARIO.n_states, engine.N_ACTIONS))
    q[:, 4] = 1.0
    points, ticks = learn(WAITING, q, np.zeros_like(q), PLAIN, lam=0.0, n_episodes=1, seed=0, epsilon=0.0)
    expected = 1.0
    for _ in range(3):
        expected += 0.01 * (engine.TIME_POINTS + 0.9 * expected - expected)
    assert ticks[0] == 3 and points[0] == 3 * engine.TIME_POINTS
    waiting_state = abstract_index(engine.new_game(WAITING))
    assert q[waiting_state, 4] == pytest.approx(expected, abs=1e-15)


def test_a_death_terminates_and_its_last_update_does_not_bootstrap():
    q = np.zeros((MARIO.n_states, engine.N_ACTIONS))
    q[:, 4] = 1.0
    game = engine.new_game(FALLING)
    rewards, states = [], [abstract_index(game)]
    while engine.outcome_name(game) == "running":
        rewards.append(engine.step(FALLING, game, 4)[0])
        states.append(abstract_index(game))
    points, ticks = learn(FALLING, q, np.zeros_like(q), PLAIN, lam=0.0, n_episodes=1, seed=0, epsilon=0.0)
    assert ticks[0] == len(rewards) and points[0] == sum(rewards) and rewards[-1] < engine.DEATH_POINTS
    assert len(set(states[:-1])) == 1  # falling, Mario's abstract state does not change until he is gone
    expected = 1.0
    for reward in rewards[:-1]:
        expected += 0.01 * (reward + 0.9 * expected - expected)
    expected += 0.01 * (rewards[-1] - expected)  # terminal: no γ max Q(s', ·)
    assert q[states[0], 4] == pytest.approx(expected, abs=1e-12)


def test_look_ahead_acts_on_q_plus_prior():
    """With look-ahead advice and ε = 0 the agent follows argmax (Q + b): a prior alone steers it."""
    prior = np.zeros((MARIO.n_states, engine.N_ACTIONS))
    prior[:, 4] = 1.0  # advise standing still everywhere
    use = PriorUse(initialise=False, shape=True, next_action_greedy=True, look_ahead=True)
    points, ticks = learn(WAITING, np.zeros_like(prior), prior, use, lam=0.5, n_episodes=1, seed=0, epsilon=0.0,
                          learn=False)
    assert ticks[0] == 3 and points[0] == 3 * engine.TIME_POINTS
    without, _ = learn(WAITING, np.zeros_like(prior), prior, SHAPED, lam=0.5, n_episodes=20, seed=0, epsilon=0.0,
                       learn=False)
    assert np.any(without != points[0])  # acting on Q = 0 alone, random tie-breaks move Mario


# --------------------------------------------------------------------------- compiled and interpreted

SCRIPT = textwrap.dedent("""
    import hashlib, json
    import numpy as np
    from rlfd_teach.domains.mario import engine, levels
    from rlfd_teach.domains.mario.domain import MARIO
    from rlfd_teach.learners.mario import mario_q_lambda
    from rlfd_teach.learners.traces import make_traces
    from rlfd_teach.methods import PriorUse
    level = levels.make_level(2, 2, length=36, start_mode="fire")
    prior = np.random.default_rng(0).random((MARIO.n_states, engine.N_ACTIONS))
    out = {}
    for name, use in [("rl", PriorUse(False, False, False, False)), ("look-ahead", PriorUse(True, True, True, True)),
                      ("shaped", PriorUse(True, True, False, False))]:
        q = prior.copy() if use.initialise else np.zeros_like(prior)
        traces = make_traces(12, MARIO.n_states, 1, 0.45, level.time_limit)
        points, ticks = np.zeros(4), np.zeros(4, np.int64)
        mario_q_lambda(level, q, prior, traces, use, True, 0.01, 0.9, 0.05, 4, 11, points, ticks)
        out[name] = [points.tolist(), ticks.tolist(), hashlib.sha256(q.tobytes()).hexdigest()]
    print(json.dumps(out))
""")


def run_script(disable_jit: bool) -> dict:
    env = dict(os.environ, NUMBA_DISABLE_JIT="1" if disable_jit else "0")
    completed = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr
    return json.loads(completed.stdout.strip().splitlines()[-1])


def test_compiled_and_interpreted_learners_agree_exactly():
    compiled, interpreted = run_script(False), run_script(True)
    assert compiled == interpreted
    assert len({digest for _, _, digest in compiled.values()}) == 3  # the three uses of the prior differ


# --------------------------------------------------------------------------- learning


def test_q_lambda_improves_on_the_paper_level():
    """With the paper's parameters, 300 episodes on level 0: for each of seeds 0..4 the last 100 episodes score
    more than the first 100, and by at least 100 points on average over the seeds (5% of a won level)."""
    gains = []
    for seed in range(5):
        points = make_agent(make_trial(MARIO, rl())).episodes(300, seed)
        gains.append(points[200:].mean() - points[:100].mean())
    assert min(gains) > 0 and np.mean(gains) >= 100, gains


def test_trials_through_run_trials_are_seeded_and_match_run_trial(demonstration):
    results = run_trials("mario", rlfd_shaping(0.5, shape=False), n_trials=2, n_episodes=4, eval_episodes=2,
                         demonstrations=[demonstration], cache=False, progress=False, seed=5)
    from rlfd_teach.experiments.runner import trial_seeds

    first = run_trial(make_trial(MARIO, rlfd_shaping(0.5, shape=False), demonstration, n_episodes=4, eval_episodes=2,
                                 seed=trial_seeds(5, 2)[0]))
    np.testing.assert_array_equal(results.curves[0], first["curve"])
    assert results.final[0] == first["final"] and results.curves.shape == (2, 4)
    assert not np.array_equal(results.curves[0], results.curves[1])


# --------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("change, match", [
    ({"alpha": 0.0}, "alpha must be"), ({"gamma": 1.5}, "gamma must be"), ({"lam": -0.1}, "lam must be"),
    ({"level_seed": -1}, "seed must be"), ({"difficulty": 7}, "difficulty"),
    ({"start_mode": "tiny"}, "start_mode must be"), ({"n_episodes": 0}, "n_episodes must be"),
])
def test_bad_parameters_are_named(change, match):
    with pytest.raises(ValueError, match=match):
        make_trial(MARIO, rl(), **change)


def test_bad_states_and_missing_demonstrations_are_clear_errors():
    with pytest.raises(ValueError, match=r"shape \(6,\) or \(n, 6\)"):
        normalise(np.zeros((3, 4)))
    with pytest.raises(ValueError, match="not an abstract MiniMario state"):
        normalise([1, 1, 1, 0, 11, 3])
    with pytest.raises(ValueError, match="not an abstract MiniMario state"):
        normalise([0.5, 1, 1, 0, 0, 0])
    with pytest.raises(ValueError, match="needs a prior source"):
        make_trial(MARIO, rlfd_hat())
    with pytest.raises(ValueError, match="unknown parameter"):
        run_trials("mario", rl(), n_trials=1, n_episodes=1, progress=False, cache=False, max_steps=10)
