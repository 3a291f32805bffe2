"""Stage 09 tasks: the paper's MiniMario state abstraction (section 5.2) and the initial Q-table Q₀ = Φᴰ.

- ``mario_state_index``: the six features ``(can_jump, on_ground, facing_right, can_shoot, dx, dy)`` to the
  tabular index ``442 (8 can_jump + 4 on_ground + 2 facing_right + can_shoot) + position``, ``position =
  21 (dy + 10) + (dx + 10)``, or 441 when no enemy is in the window (dx = dy = 11);
- ``mario_state_vector``: the same features as the [0, 1]⁶ vector Φᴰ works on;
- ``mario_initial_q``: Q₀(s, ·) = Φᴰ(s̄, ·) for MiniMario's 12 actions, from a demonstration of abstract states.

The references are the library's: :func:`~rlfd_teach.domains.mario.observation_index`,
:func:`~rlfd_teach.domains.mario.observation_vector`, and the prior RLfD (shaping) builds
(:func:`~rlfd_teach.priors.build_prior` with MiniMario's :func:`~rlfd_teach.domains.mario.domain.normalise`).
"""

from __future__ import annotations

import numpy as np

from ...demos import Demonstration
from ...domains.mario import observation_index, observation_vector
from ...domains.mario.abstraction import N_POSITIONS, NO_ENEMY
from ...domains.mario.domain import normalise
from ...domains.mario.engine import N_ACTIONS
from ...methods import rlfd_shaping
from ...priors import build_prior
from ..task import Check, Mistake, Symptom, Task, different_shape

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "09_mario"

# -- inputs: abstract states ------------------------------------------------------------------------------------


def _booleans(rng) -> list[int]:
    """(can_jump, on_ground, facing_right, can_shoot); Mario who can jump is on the ground."""
    on_ground = int(rng.integers(2))
    return [int(on_ground and rng.integers(2)), on_ground, int(rng.integers(2)), int(rng.integers(2))]


def _with_enemy(rng) -> list[int]:
    return _booleans(rng) + [int(v) for v in rng.integers(-10, 11, 2)]


def _without_enemy(rng) -> list[int]:
    return _booleans(rng) + [NO_ENEMY, NO_ENEMY]


def no_enemy_states(rng):
    """Random booleans with no enemy in the window (dx = dy = 11)."""
    return [(_without_enemy(rng),) for _ in range(4)]


def enemy_states(rng):
    """Enemies at asymmetric offsets, so that swapping dx and dy shows."""
    states = []
    while len(states) < 8:
        features = _with_enemy(rng)
        if features[4] != features[5]:
            states.append((features,))
    return states


def corner_states(rng):
    """The window's corners and Mario's own cell, with every boolean set and none set."""
    return [([b, b, b, b, dx, dy],) for b in (0, 1) for dx, dy in ((-10, -10), (10, -10), (-10, 10), (10, 10), (0, 0))]


def random_states(rng):
    """Random abstract states, 70% of them with an enemy in the window."""
    return [((_with_enemy if rng.random() < 0.7 else _without_enemy)(rng),) for _ in range(20)]


def _where_state(features):
    return f"for features {list(features)} (can_jump, on_ground, facing_right, can_shoot, dx, dy)"


# -- mario_state_index -----------------------------------------------------------------------------------------


def index_by_the_library(features):
    """The tabular index of section 5.2, ``observation_index`` of the library."""
    return observation_index(np.asarray(features, dtype=np.int64))


def _swapped_offsets(features):
    f = list(features)
    return index_by_the_library(f[:4] + ([f[5], f[4]] if f[4] != NO_ENEMY else f[4:]))


def _booleans_reversed(features):
    f = list(features)
    return index_by_the_library(f[3::-1] + f[4:])


def _blocks_of_441(features):
    index = index_by_the_library(features)
    return index - index // N_POSITIONS


def _no_enemy_by_the_formula(features):
    index = index_by_the_library(features)
    if features[4] != NO_ENEMY:
        return index
    return N_POSITIONS * (index // N_POSITIONS) + 21 * (NO_ENEMY + 10) + NO_ENEMY + 10


_SWAPPED = Mistake(_swapped_offsets, "dy picks the row and dx the column: position = 21 (dy + 10) + (dx + 10)")
_REVERSED = Mistake(_booleans_reversed, "the booleans weigh 8 can_jump + 4 on_ground + 2 facing_right + can_shoot, "
                                        "in the order of the features")
_BLOCKS = Mistake(_blocks_of_441, "each combination of booleans owns 21 × 21 + 1 = 442 positions: the 441 cells of "
                                  "the window and one for 'no enemy'")
_NO_ENEMY = Mistake(_no_enemy_by_the_formula, "'no enemy' (dx = dy = 11) is its own position, 441, the last of each "
                                              "block; the formula 21 (dy + 10) + (dx + 10) is only for an enemy in "
                                              "the window")

mario_state_index = Task(
    name="mario_state_index",
    reference=index_by_the_library,
    parameters=("features",),
    quantity="index",
    where=_where_state,
    checks=(
        Check("no enemy in the window: position 441", no_enemy_states, mistakes=(_NO_ENEMY, _BLOCKS, _REVERSED)),
        Check("an enemy at (dx, dy): position 21 (dy + 10) + (dx + 10)", enemy_states,
              mistakes=(_SWAPPED, _BLOCKS, _REVERSED)),
        Check("the window's corners", corner_states, mistakes=(_SWAPPED, _BLOCKS)),
        Check("random abstract states", random_states, mistakes=(_NO_ENEMY, _SWAPPED, _BLOCKS, _REVERSED)),
    ),
)


# -- mario_state_vector ------------------------------------------------------------------------------------------


def vector_by_the_library(features):
    """The [0, 1]⁶ vector of section 3's normalisation, ``observation_vector`` of the library."""
    return observation_vector(np.asarray(features, dtype=np.int64))


def _over_20(features):
    vector = vector_by_the_library(features)
    vector[4:] *= 21 / 20
    return vector


def _not_shifted(features):
    vector = vector_by_the_library(features)
    vector[4:] -= 10 / 21
    return vector


def _no_enemy_at_zero(features):
    vector = vector_by_the_library(features)
    if features[4] == NO_ENEMY:
        vector[4:] = 0.0
    return vector


def _integer_vector(features):
    return np.trunc(vector_by_the_library(features))


_TRUNCATED = Mistake(_integer_vector, "the offsets became 0 (or 1): written into an *integer* array, (dx + 10)/21 is "
                                      "truncated; make a float array first, np.array(features, dtype=float)")
_OVER_20 = Mistake(_over_20, "divide dx + 10 (and dy + 10) by 21, the width of the window, not by 20: 'no enemy' "
                             "(11 + 10)/21 = 1 then sits just beyond the window's far corner at 20/21")
_NOT_SHIFTED = Mistake(_not_shifted, "shift the offsets by 10 before scaling, (dx + 10)/21, so that they lie in [0, 1]")
_ENEMY_AT_ZERO = Mistake(_no_enemy_at_zero, "'no enemy' (dx = dy = 11) goes through the same formula and lands at "
                                            "(11 + 10)/21 = 1, not at 0 (which is an enemy 10 cells left and up)")

mario_state_vector = Task(
    name="mario_state_vector",
    reference=vector_by_the_library,
    parameters=("features",),
    quantity="vector",
    where=_where_state,
    checks=(
        Check("an enemy in the window", enemy_states, mistakes=(_OVER_20, _NOT_SHIFTED, _TRUNCATED)),
        Check("no enemy: the offsets map to 1", no_enemy_states, mistakes=(_ENEMY_AT_ZERO, _OVER_20, _NOT_SHIFTED)),
        Check("random abstract states", random_states, mistakes=(_OVER_20, _NOT_SHIFTED, _ENEMY_AT_ZERO, _TRUNCATED)),
    ),
)


# -- mario_initial_q -----------------------------------------------------------------------------------------------


def initial_q_by_the_library(demo_features, demo_actions, query_features, sigma):
    """Q₀(s, ·) = Φᴰ(s̄, ·) for each query: the prior RLfD (shaping) builds in MiniMario, read at the queries."""
    demonstration = Demonstration(states=np.asarray(demo_features, dtype=np.float64), actions=demo_actions,
                                  n_actions=N_ACTIONS)
    prior = build_prior(rlfd_shaping(sigma, initialise=True, shape=False), demonstration, normalise)
    return prior.table(normalise(np.asarray(query_features, dtype=np.float64)))


def _demonstration(rng, n_samples):
    """Abstract states with mostly rightward actions (8 .. 11), as a MiniMario run has."""
    states = np.array([(_with_enemy if rng.random() < 0.6 else _without_enemy)(rng) for _ in range(n_samples)])
    actions = np.where(rng.random(n_samples) < 0.8, rng.integers(8, 12, n_samples), rng.integers(0, 12, n_samples))
    return states, actions.astype(np.int64)


def demonstrated_queries(rng):
    """Queries that are demonstrated states: Φᴰ = 1 for the demonstrated action."""
    states, actions = _demonstration(rng, 12)
    return [(states, actions, states[rng.choice(12, 4, replace=False)], 0.5)]


def papers_sigma(rng):
    """σ = 0.5, the paper's Mario setting, at random states."""
    cases = []
    for _ in range(3):
        states, actions = _demonstration(rng, int(rng.integers(10, 40)))
        queries = np.array([_with_enemy(rng) if rng.random() < 0.6 else _without_enemy(rng) for _ in range(6)])
        cases.append((states, actions, queries, 0.5))
    return cases


def other_sigmas(rng):
    """Narrow and wide Gaussians."""
    cases = []
    for sigma in (0.05, 2.0):
        states, actions = _demonstration(rng, 20)
        queries = np.array([_with_enemy(rng) for _ in range(6)])
        cases.append((states, actions, queries, sigma))
    return cases


def _ignoring_the_action(demo_features, demo_actions, query_features, sigma):
    best = initial_q_by_the_library(demo_features, np.zeros(len(demo_actions), np.int64), query_features, sigma)
    return np.repeat(best[:, :1], N_ACTIONS, axis=1)


def _q0_by_formula(demo_vectors, demo_actions, query_vectors, sigma, distance):
    """Q₀ = max over same-action samples of exp(−distance / (2σ)), for the mistakes the library's Φᴰ refuses."""
    gaps = np.asarray(query_vectors, dtype=np.float64)[:, None, :] - np.asarray(demo_vectors, dtype=np.float64)[None]
    similarity = np.exp(-distance((gaps**2).sum(axis=2)) / (2 * sigma))
    table = np.zeros((len(query_vectors), N_ACTIONS))
    for action in np.unique(np.asarray(demo_actions)):
        table[:, action] = similarity[:, np.asarray(demo_actions) == action].max(axis=1)
    return table


def _raw_features(demo_features, demo_actions, query_features, sigma):
    """Q₀ with Φᴰ's Gaussians on the raw features (the library's Φᴰ refuses states outside [0, 1])."""
    return _q0_by_formula(demo_features, demo_actions, query_features, sigma, lambda squared: squared)


def _unsquared_distance(demo_features, demo_actions, query_features, sigma):
    demo, queries = (normalise(np.asarray(f, dtype=np.float64)) for f in (demo_features, query_features))
    return _q0_by_formula(demo, demo_actions, queries, sigma, np.sqrt)


_RAW = Mistake(_raw_features, "these are similarities of the *raw* features: Φᴰ compares normalised states s̄ "
                              "(mario_state_vector of each demonstrated and queried state), in which dx and dy lie "
                              "in [0, 1] like the booleans")
_UNSQUARED = Mistake(_unsquared_distance, "the exponent holds the *squared* distance: exp(−‖s̄ − s̄ᵈ‖² / (2σ)), "
                                          "not exp(−‖s̄ − s̄ᵈ‖ / (2σ))")
_NO_HALF = Mistake(lambda d, a, q, sigma: initial_q_by_the_library(d, a, q, sigma / 2),
                   "the exponent is −½ (s̄ − s̄ᵈ)ᵀ Σ⁻¹ (s̄ − s̄ᵈ): divide ‖s̄ − s̄ᵈ‖² by 2σ, not by σ")
_SIGMA_SQUARED = Mistake(lambda d, a, q, sigma: initial_q_by_the_library(d, a, q, sigma**2),
                         "Σ = σI makes σ the variance: g = exp(−‖s̄ − s̄ᵈ‖² / (2σ)), not / (2σ²)")
_IGNORES_ACTION = Mistake(_ignoring_the_action, "Φᴰ(s, a) takes the max over the samples demonstrated with action a "
                                                "only; an action never demonstrated has Q₀ = 0")

mario_initial_q = Task(
    name="mario_initial_q",
    reference=initial_q_by_the_library,
    parameters=("demo_features", "demo_actions", "query_features", "sigma"),
    quantity="Q₀ rows",
    where=lambda d, a, q, sigma: f"for {len(q)} queried states, σ = {sigma:g}, from {len(d)} demonstrated samples",
    checks=(
        Check("a demonstrated state has Q₀ = 1 for its action", demonstrated_queries,
              mistakes=(_IGNORES_ACTION,),
              symptoms=(Symptom(different_shape, "return one row per queried state and one column per action: "
                                                 "shape (len(query_features), 12)"),)),
        Check("the paper's σ = 0.5", papers_sigma,
              mistakes=(_RAW, _SIGMA_SQUARED, _NO_HALF, _UNSQUARED, _IGNORES_ACTION)),
        Check("other σ", other_sigmas, mistakes=(_RAW, _SIGMA_SQUARED, _NO_HALF, _UNSQUARED, _IGNORES_ACTION)),
    ),
)
