"""Priors b(s, a): Φᴰ (section 3) and the HAT value bonus; the kernel spec agrees with the Python definition."""

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from rlfd_teach.c45 import C45Classifier
from rlfd_teach.c45.flat import make_flat_tree
from rlfd_teach.priors import KIND_NONE, DemoPotential, HATPrior, no_prior_spec
from rlfd_teach.priors.kernel import prior_values


def brute_force_potential(demo_states, demo_actions, sigma, state, action):
    """The paper's Φᴰ(s, a) = max over (sᵈ, a) of exp(−½ (s − sᵈ)ᵀ Σ⁻¹ (s − sᵈ)), Σ = σI, term by term."""
    best = 0.0
    for demo_state, demo_action in zip(demo_states, demo_actions):
        if demo_action == action:
            mahalanobis = sum((x - y) ** 2 / sigma for x, y in zip(state, demo_state))
            best = max(best, math.exp(-0.5 * mahalanobis))
    return best


def random_potential(seed, n_samples=60, n_dims=4, n_actions=3, sigma=0.2):
    rng = np.random.default_rng(seed)
    states = rng.random((n_samples, n_dims))
    actions = rng.integers(0, n_actions, n_samples)
    return DemoPotential(states, actions, sigma, n_actions), rng


class StumpClassifier:
    """A hand-made one-test tree, x[2] <= 0.5 -> action 1, else action 3 (a 4-action domain)."""

    classes_ = np.array([1, 3])
    n_features_in_ = 4
    flat_tree_ = make_flat_tree(
        feature=[2, -1, -1], threshold=[0.5, np.nan, np.nan], nominal=[False] * 3, child_start=[0, 2, 2],
        n_children=[2, 0, 0], children=[1, 2], category=[np.nan, np.nan], leaf_class=[0, 0, 1],
    )

    def predict(self, X):
        return np.where(np.asarray(X)[:, 2] <= 0.5, 1, 3)


def fitted_tree(seed=0, n_samples=400):
    rng = np.random.default_rng(seed)
    states = rng.random((n_samples, 4))
    actions = (states[:, 2] + 0.5 * states[:, 3] > 0.7).astype(int)
    flip = rng.random(n_samples) < 0.05  # the demonstrator's 5% random moves
    actions[flip] = rng.integers(0, 2, flip.sum())
    return C45Classifier().fit(states, actions)


# --- Φᴰ: the theory of section 3 ----------------------------------------------------------------------------------


def test_potential_is_one_at_a_demonstrated_pair_and_zero_for_an_undemonstrated_action():
    phi = DemoPotential(states=[[0.2, 0.4], [0.9, 0.1]], actions=[0, 1], sigma=0.2, n_actions=3)
    assert phi([0.2, 0.4], 0) == 1.0 and phi([0.9, 0.1], 1) == 1.0
    assert phi([0.2, 0.4], 2) == 0.0 and phi([0.5, 0.5], 2) == 0.0  # action 2 never demonstrated: a flat plain
    np.testing.assert_allclose(phi.table([[0.2, 0.4]])[0], [1.0, phi([0.2, 0.4], 1), 0.0], rtol=0, atol=1e-15)


def test_sigma_is_a_variance():
    """At distance 1, g = exp(−1/(2σ)): 0.3679 for σ = 0.5, not exp(−1/(2σ²)) = 0.1353 (a standard deviation)."""
    phi = DemoPotential(states=[[0.0, 0.0]], actions=[0], sigma=0.5, n_actions=1)
    assert phi([1.0, 0.0], 0) == pytest.approx(0.36787944, abs=1e-8)
    assert phi.table([[1.0, 0.0]])[0, 0] == pytest.approx(math.exp(-1.0), abs=1e-15)
    for sigma in (0.05, 0.2, 1.0):
        assert DemoPotential([[0.0]], [0], sigma, 1)([1.0], 0) == pytest.approx(math.exp(-1 / (2 * sigma)), rel=1e-14)


def test_potential_lies_in_zero_one_and_decreases_with_distance():
    phi = DemoPotential(states=[[0.5, 0.5, 0.5]], actions=[1], sigma=0.2, n_actions=2)
    direction = np.array([1.0, -0.5, 0.25]) / np.linalg.norm([1.0, -0.5, 0.25])
    distances = np.linspace(0.0, 0.5, 40)
    along_a_ray = phi.values(0.5 + distances[:, np.newaxis] * direction)[:, 1]
    assert along_a_ray[0] == 1.0
    assert np.all(np.diff(along_a_ray) < 0) and np.all((0 < along_a_ray) & (along_a_ray <= 1))
    np.testing.assert_allclose(along_a_ray, np.exp(-distances**2 / (2 * 0.2)), rtol=1e-12)


def test_potential_takes_the_most_similar_sample_of_the_same_action_only():
    phi = DemoPotential(states=[[0.1], [0.6], [0.35]], actions=[0, 0, 1], sigma=0.1, n_actions=2)
    state = 0.3  # 0.2 from the first sample, 0.3 from the second, 0.05 from the action-1 sample
    assert phi([state], 0) == pytest.approx(math.exp(-(0.2**2) / 0.2), rel=1e-14)
    assert phi([state], 1) == pytest.approx(math.exp(-(0.05**2) / 0.2), rel=1e-14)


@pytest.mark.parametrize("seed, n_samples, n_dims, n_actions, sigma", [
    (0, 1, 1, 1, 0.2), (1, 5, 2, 2, 0.5), (2, 128, 4, 2, 0.2), (3, 700, 4, 3, 0.05), (4, 300, 6, 12, 0.5),
])
def test_kernel_and_values_equal_the_brute_force_formula(seed, n_samples, n_dims, n_actions, sigma):
    phi, rng = random_potential(seed, n_samples, n_dims, n_actions, sigma)
    queries = np.vstack([rng.random((100, n_dims)), phi.states[:10]])
    expected = np.array([[brute_force_potential(phi.states, phi.actions, sigma, q, a) for a in range(n_actions)]
                         for q in queries])
    np.testing.assert_allclose(phi.values(queries), expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(phi.table(queries), expected, rtol=0, atol=1e-12)


def test_values_work_on_batches_larger_than_one_block(monkeypatch):
    import rlfd_teach.priors.demo_potential as module

    phi, rng = random_potential(5, n_samples=40)
    queries = rng.random((37, 4))
    whole = phi.values(queries)
    monkeypatch.setattr(module, "BLOCK_SIZE", 100)  # a few rows per block
    np.testing.assert_array_equal(phi.values(queries), whole)


@pytest.mark.parametrize("sigma", [2.8e-309, 1e-300, 1e-30, 1e-8, 1e-3, 0.2, 0.5, 3.0, 1e8, 1e300, 8.9e307])
def test_values_table_and_call_agree_on_many_valid_inputs_including_tiny_sigma(sigma):
    """The readable formula (values), the kernel (table) and phi(s, a) give the same number everywhere."""
    rng = np.random.default_rng(7)
    states = rng.random((50, 3))
    phi = DemoPotential(states, rng.integers(0, 3, 50), sigma, n_actions=4)  # action 3 never demonstrated
    queries = np.vstack([rng.random((200, 3)), states, states + 1e-9 * (states < 0.5), np.zeros((1, 3)), np.ones((1, 3))])
    values, table = phi.values(queries), phi.table(queries)
    assert np.all(np.isfinite(values)) and np.all((values >= 0) & (values <= 1))
    ulps = np.abs(values - table) / np.spacing(np.maximum(np.abs(values), np.finfo(float).tiny))
    assert ulps.max() <= 1, f"values and table differ by {ulps.max()} ulp at sigma={sigma}"
    np.testing.assert_array_equal(values[200:250][np.arange(50), phi.actions], 1.0)  # at sᵈ itself, exactly 1
    calls = np.array([[phi(q, a) for a in range(4)] for q in queries[::25]])
    np.testing.assert_array_equal(calls, table[::25])  # one state at a time: the very kernel of table()


@pytest.mark.parametrize("sigma", [5e-324, 1e-310, 2.7e-309, 9e307, 1.7e308])
def test_a_sigma_whose_reciprocal_is_not_a_finite_non_zero_float_is_refused(sigma):
    with pytest.raises(ValueError, match=r"sigma must lie between about 2\.78e-309 and 8\.99e\+307.*got"):
        DemoPotential([[0.1]], [0], sigma, 1)


def test_states_without_columns_are_refused():
    with pytest.raises(ValueError, match=r"states must have at least one column \(got shape \(3, 0\)\)"):
        DemoPotential(np.zeros((3, 0)), [0, 0, 0], 0.2, 1)


def test_calling_the_potential_uses_the_learners_kernel():
    """One implementation behind every door: phi(s, a) runs prior_values on phi.spec()."""
    phi, rng = random_potential(3, n_samples=300)
    state = rng.random(4)
    out = np.empty(phi.n_actions)
    prior_values(phi.spec(), state, out)
    assert [phi(state, a) for a in range(phi.n_actions)] == out.tolist()


def test_the_search_memory_along_a_trajectory_changes_no_value():
    """The learners pass ``nearest`` (last state's nearest rows): every value equals the memoryless call's, bit for bit."""
    phi, rng = random_potential(2, n_samples=400)
    trajectory = np.clip(0.5 + np.cumsum(rng.normal(scale=0.03, size=(300, 4)), axis=0), 0.0, 1.0)
    nearest = np.full(phi.n_actions, -1, dtype=np.int64)
    with_memory, without = np.empty(phi.n_actions), np.empty(phi.n_actions)
    for state in trajectory:
        prior_values(phi.spec(), state, with_memory, nearest)
        prior_values(phi.spec(), state, without)
        assert with_memory.tolist() == without.tolist()
        assert np.all(nearest >= 0)  # it remembered a sample of each demonstrated action


def test_prior_values_is_not_a_public_door():
    """It trusts its arguments (it is the learners' hot path), so it is not in the public API."""
    import rlfd_teach.priors as priors

    assert "prior_values" not in priors.__all__


# --- bad input ----------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("kwargs, error, words", [
    (dict(sigma=0.0), ValueError, ["sigma", "(0, inf)", "variance"]),
    (dict(sigma=-0.2), ValueError, ["sigma", "-0.2", "variance"]),
    (dict(states=np.zeros((0, 2)), actions=[]), ValueError, ["empty"]),
    (dict(states=[[0.0, 3.0]], actions=[0]), ValueError, ["[0, 1]", "normalise"]),
    (dict(states=[[0.0, np.nan]], actions=[0]), ValueError, ["NaN"]),
    (dict(actions=[0.0]), TypeError, ["actions", "integer"]),
    (dict(actions=[2]), ValueError, ["actions", "0 .. 1"]),
    (dict(n_actions=0), ValueError, ["n_actions"]),
])
def test_bad_demo_potentials_are_refused_clearly(kwargs, error, words):
    arguments = {"states": [[0.1, 0.2]], "actions": [1], "sigma": 0.2, "n_actions": 2, **kwargs}
    with pytest.raises(error) as raised:
        DemoPotential(**arguments)
    for word in words:
        assert word in str(raised.value)


def test_a_state_of_the_wrong_dimension_or_range_is_refused():
    phi = DemoPotential([[0.1, 0.2]], [1], 0.2, 2)
    with pytest.raises(ValueError, match=r"state must have shape \(2,\)"):
        phi([0.1, 0.2, 0.3], 1)
    with pytest.raises(ValueError, match=r"states must have shape \(n, 2\)"):
        phi.values([[0.1, 0.2, 0.3]])
    with pytest.raises(ValueError, match=r"states must have shape \(n, 2\)"):
        phi.table([0.1, 0.2])
    with pytest.raises(ValueError, match=r"state must lie in \[0, 1\].*normalise"):
        phi([0.1, 1.2], 1)
    with pytest.raises(ValueError, match="action"):
        phi([0.1, 0.2], 2)


# --- HAT --------------------------------------------------------------------------------------------------------


def test_hat_gives_b_to_the_suggested_action_and_c_to_the_others():
    hat = HATPrior(StumpClassifier(), B=1.0, C=0.0, n_actions=4)
    states = np.array([[0.0, 0.0, 0.2, 0.0], [0.0, 0.0, 0.8, 0.0]])
    np.testing.assert_array_equal(hat.values(states), [[0, 1, 0, 0], [0, 0, 0, 1]])
    assert hat(states[1], 3) == 1.0 and hat(states[1], 1) == 0.0
    other = HATPrior(StumpClassifier(), B=2.5, C=-0.5, n_actions=4)
    np.testing.assert_array_equal(other.table(states), [[-0.5, 2.5, -0.5, -0.5], [-0.5, -0.5, -0.5, 2.5]])


def test_hat_defaults_are_the_papers_b_1_c_0_and_n_actions_is_inferred_from_the_classes():
    hat = HATPrior(StumpClassifier())
    assert (hat.B, hat.C, hat.n_actions, hat.n_dims) == (1.0, 0.0, 4, 4)


def test_hat_refuses_an_unfitted_classifier_and_classes_beyond_the_actions():
    with pytest.raises(TypeError, match="fitted C45Classifier"):
        HATPrior(C45Classifier())
    with pytest.raises(ValueError, match=r"classifier\.classes_ must lie in 0 \.\. 1"):
        HATPrior(StumpClassifier(), n_actions=2)
    with pytest.raises(TypeError, match="B must be a real number"):
        HATPrior(StumpClassifier(), B="1")


def test_hat_kernel_follows_the_fitted_c45_tree():
    tree = fitted_tree()
    hat = HATPrior(tree, n_actions=2)
    queries = np.random.default_rng(9).random((500, 4))
    np.testing.assert_array_equal(hat.table(queries), hat.values(queries))
    np.testing.assert_array_equal(hat.values(queries).argmax(axis=1), tree.predict(queries))


# --- the kernel interface -------------------------------------------------------------------------------------------


def test_no_prior_is_zero_everywhere():
    spec = no_prior_spec(n_actions=3, n_dims=4)
    assert spec.kind == KIND_NONE
    out = np.full(3, 7.0)
    prior_values(spec, np.array([0.1, 0.2, 0.3, 0.4]), out)
    np.testing.assert_array_equal(out, 0.0)
    with pytest.raises(ValueError, match="n_actions"):
        no_prior_spec(0, 4)


def test_every_kind_of_spec_has_the_same_numba_type():
    """One compiled signature serves all kinds of prior."""
    import numba

    specs = [no_prior_spec(2, 4), random_potential(0, n_actions=2)[0].spec(), HATPrior(fitted_tree(), n_actions=2).spec()]
    assert len({numba.typeof(spec) for spec in specs}) == 1


SUBPROCESS_SCRIPT = textwrap.dedent("""
    import json, sys
    import numpy as np
    sys.path.insert(0, {tests!r})
    from test_priors import fitted_tree, random_potential
    from rlfd_teach.priors import HATPrior, no_prior_spec
    from rlfd_teach.priors.kernel import prior_table_into

    phi, rng = random_potential(11, n_samples=200, n_actions=2)
    hat = HATPrior(fitted_tree(), n_actions=2)
    queries = rng.random((300, 4))
    tables = {{"phi": phi.table(queries), "hat": hat.table(queries), "python_phi": phi.values(queries),
              "python_hat": hat.values(queries)}}
    allocations = []
    if {count_allocations!r}:  # numba counts allocations: passing the arrays in costs some, each state must cost none
        from numba.core.runtime import rtsys
        for spec in (phi.spec(), hat.spec(), no_prior_spec(2, 4)):
            for n_states in (1, 300):
                before = rtsys.get_allocation_stats().alloc
                prior_table_into(spec, queries[:n_states], np.empty((n_states, 2)))
                allocations.append(rtsys.get_allocation_stats().alloc - before)
    print(json.dumps({{"tables": {{k: v.tolist() for k, v in tables.items()}}, "allocations": allocations}}))
""")


def run_in_subprocess(**env):
    script = SUBPROCESS_SCRIPT.format(tests=os.path.dirname(__file__), count_allocations="NUMBA_NRT_STATS" in env)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                          env={**os.environ, **env})
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_spec_kernel_equals_python_values_compiled_and_interpreted():
    compiled = run_in_subprocess(NUMBA_NRT_STATS="1")
    interpreted = run_in_subprocess(NUMBA_DISABLE_JIT="1")
    for run in (compiled, interpreted):
        tables = {name: np.array(table) for name, table in run["tables"].items()}
        np.testing.assert_allclose(tables["phi"], tables["python_phi"], rtol=0, atol=1e-12)
        np.testing.assert_array_equal(tables["hat"], tables["python_hat"])
    np.testing.assert_allclose(np.array(compiled["tables"]["phi"]), np.array(interpreted["tables"]["phi"]),
                               rtol=0, atol=1e-15)
    per_call = compiled["allocations"]
    assert len(per_call) == 6 and per_call[0::2] == per_call[1::2], f"allocations for 1 vs 300 states: {per_call}"
