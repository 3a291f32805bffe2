"""Stage 02 tasks: tile coding with asymmetric offsets, and an episode of Watkins's Q(λ) (paper, section 5.1).

The references are the library's: :func:`~rlfd_teach.tiles.asymmetric_offsets`,
:func:`~rlfd_teach.tiles.active_tiles`, and the learning step
:func:`~rlfd_teach.learners.tabular.q_lambda_update` replayed over a recorded
episode (:func:`q_lambda_by_the_library`).  The Q(λ) mistakes are the same replay
with the library's trace primitives cut by a different rule.
"""

from __future__ import annotations

import numpy as np

from ...learners.policy import is_greedy
from ...learners.tabular import TabularParams, q_lambda_update
from ...learners.traces import clear_traces, make_traces
from ...methods import NO_PRIOR_USE
from ...tiles import active_tiles, make_tile_coder
from ...tiles import asymmetric_offsets as library_asymmetric_offsets
from ..compare import Tolerance
from ..task import Check, Mistake, Task

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "02_tile_coding_and_q_lambda"

# -- asymmetric_offsets ------------------------------------------------------------------------------------------------


def _uniform_offsets(n_tilings, n_dims):
    return np.repeat(library_asymmetric_offsets(n_tilings, 1), n_dims, axis=1)


def _without_modulo(n_tilings, n_dims):
    t, i = np.arange(n_tilings)[:, None], np.arange(n_dims)[None, :]
    return t * (2 * i + 1) / n_tilings


def _dimensions_from_one(n_tilings, n_dims):
    return library_asymmetric_offsets(n_tilings, n_dims + 1)[:, 1:]


def _tilings_from_one(n_tilings, n_dims):
    return np.roll(library_asymmetric_offsets(n_tilings, n_dims), -1, axis=0)


_UNIFORM = Mistake(_uniform_offsets, "these are uniform offsets (t/n in every dimension), which line all tilings up "
                                     "along the diagonal; shift dimension i by t·(2i + 1)/n instead")
_NO_MODULO = Mistake(_without_modulo, "take the shift modulo one tile: offset[t, i] = ((t·(2i + 1)) mod n) / n, "
                                      "a fraction of a tile in [0, 1)")
_DIMENSIONS_FROM_ONE = Mistake(_dimensions_from_one,
                               "count the dimensions from 0: dimension i = 0 has the displacement 2·0 + 1 = 1, so "
                               "the first column is t/n (these are the displacements 3, 5, 7, ... of i = 1, 2, 3)")
_TILINGS_FROM_ONE = Mistake(_tilings_from_one,
                            "count the tilings from 0: tiling t = 0 is not shifted (its row is all 0), tiling 1 by "
                            "(2i + 1)/n")

asymmetric_offsets = Task(
    name="asymmetric_offsets",
    reference=library_asymmetric_offsets,
    parameters=("n_tilings", "n_dims"),
    quantity="offsets",
    where=lambda n_tilings, n_dims: f"for {n_tilings} tilings in {n_dims} dimension{'s' * (n_dims > 1)}",
    checks=(
        Check("one dimension: tiling t is shifted by t/n", lambda rng: [(4, 1), (16, 1)],
              mistakes=(_TILINGS_FROM_ONE, _DIMENSIONS_FROM_ONE)),
        Check("dimension i is shifted by t·(2i + 1)/n, modulo one tile", lambda rng: [(4, 2), (8, 3), (16, 4)],
              mistakes=(_UNIFORM, _NO_MODULO, _TILINGS_FROM_ONE, _DIMENSIONS_FROM_ONE)),
    ),
)


# -- tile_indices ------------------------------------------------------------------------------------------------------


def tile_indices_by_the_library(x, n_tilings, tiles_per_dim):
    """The active features of the library's tile coder over [0, 1]^d (:func:`~rlfd_teach.tiles.active_tiles`)."""
    x = np.asarray(x, dtype=np.float64)
    return active_tiles(make_tile_coder(len(x), n_tilings, tiles_per_dim), x)


def _with_coder(change):
    """A variant: the library's coder with some of its fields changed by ``change(coder)``."""
    def variant(x, n_tilings, tiles_per_dim):
        x = np.asarray(x, dtype=np.float64)
        coder = make_tile_coder(len(x), n_tilings, tiles_per_dim)
        return active_tiles(coder._replace(**change(coder)), x)
    return variant


_UNIFORM_TILES = Mistake(_with_coder(lambda coder: {"offsets": _uniform_offsets(coder.n_tilings, coder.n_dims)}),
                         "these are the tiles of uniform offsets (t/n in every dimension): shift dimension i of "
                         "tiling t by ((t·(2i + 1)) mod n)/n of a tile")
_NO_EXTRA_TILE = Mistake(_with_coder(lambda coder: {"strides": coder.tiles_per_dim ** np.arange(coder.n_dims),
                                                    "tiles_per_tiling": coder.tiles_per_dim ** coder.n_dims}),
                         "a shifted tiling needs tiles_per_dim + 1 tiles per dimension to cover [0, 1]: use the "
                         "strides (tiles_per_dim + 1)^i and (tiles_per_dim + 1)^d tiles per tiling, or tiles of "
                         "neighbouring rows collide")
_NO_TILING_BASE = Mistake(_with_coder(lambda coder: {"tiles_per_tiling": 0}),
                          "each tiling has its own block of features: add t·(tiles_per_dim + 1)^d to the index of "
                          "tiling t, or the tilings share (and overwrite) each other's weights")
_OFFSET_IN_STATE_UNITS = Mistake(_with_coder(lambda coder: {"offsets": coder.offsets * coder.tiles_per_dim}),
                                 "the offsets are fractions of a *tile*: add offset[t, i] to x_i · tiles_per_dim, "
                                 "not to x_i before scaling (a tile is 1/tiles_per_dim wide)")
_TILE_MISTAKES = (_UNIFORM_TILES, _NO_EXTRA_TILE, _NO_TILING_BASE, _OFFSET_IN_STATE_UNITS)


def _unclipped(rounding):
    """A variant that skips the clipping to [0, 1] and rounds the tile columns with ``rounding``."""
    def variant(x, n_tilings, tiles_per_dim):
        x = np.asarray(x, dtype=np.float64)
        coder = make_tile_coder(len(x), n_tilings, tiles_per_dim)
        columns = rounding(x * tiles_per_dim + coder.offsets).astype(np.int64)
        return np.arange(n_tilings) * coder.tiles_per_tiling + columns @ coder.strides
    return variant


_CLIP_HINT = "clip each x_i to [0, 1] first: the edge tiles absorb everything beyond the bounds"
_NOT_CLIPPED = (Mistake(_unclipped(np.floor), _CLIP_HINT), Mistake(_unclipped(np.trunc), _CLIP_HINT))


def random_states(rng):
    """Normalised states in [0, 1]^d with the paper's 16 tilings of 10 tiles and smaller coders."""
    cases = []
    for n_dims, n_tilings, tiles_per_dim in ((1, 4, 4), (2, 4, 4), (2, 8, 5), (4, 16, 10), (4, 16, 10), (3, 5, 3)):
        cases.append((np.round(rng.random(n_dims), 3), n_tilings, tiles_per_dim))
    return cases


def edges(rng):
    """The corners 0 and 1 of the unit cube: x = 1 lands in the extra tile of the unshifted tiling."""
    return [(np.zeros(2), 4, 4), (np.ones(2), 4, 4), (np.array([1.0, 0.0, 0.5, 1.0]), 16, 10)]


def beyond_the_bounds(rng):
    """States outside [0, 1] (a cart beyond the tiling bounds): clipped onto the edge tiles."""
    return [(np.array([-0.3, 0.5]), 4, 4), (np.array([1.7, 0.2]), 4, 4), (np.array([0.5, -2.0, 3.0, 0.5]), 16, 10)]


def _where_tiles(x, n_tilings, tiles_per_dim):
    values = ", ".join(f"{v:g}" for v in np.asarray(x))
    return f"for x = ({values}) with {n_tilings} tilings of {tiles_per_dim} tiles per dimension"


tile_indices = Task(
    name="tile_indices",
    reference=tile_indices_by_the_library,
    parameters=("x", "n_tilings", "tiles_per_dim"),
    quantity="active tiles",
    where=_where_tiles,
    checks=(
        Check("random normalised states", random_states, mistakes=_TILE_MISTAKES),
        Check("the edges 0 and 1 of the unit cube", edges, mistakes=(_NO_EXTRA_TILE, _NO_TILING_BASE,
                                                                     _OFFSET_IN_STATE_UNITS)),
        Check("states beyond [0, 1] are clipped to it", beyond_the_bounds,
              mistakes=(*_NOT_CLIPPED, _NO_EXTRA_TILE, _NO_TILING_BASE)),
    ),
)


# -- q_lambda_episode --------------------------------------------------------------------------------------------------


def _replay(q, states, actions, rewards, alpha, gamma, lam, keeps_traces=None, bootstraps_at_the_end=False):
    """Replay a recorded episode through the library's :func:`~rlfd_teach.learners.tabular.q_lambda_update`.

    ``keeps_traces(q_before, q_after, next_state, next_action)``, when given, replaces
    Watkins's rule for keeping the traces (a' greedy on Q before the step), and
    ``bootstraps_at_the_end`` treats the terminal s_T as any other state: how the
    mistakes of this task are made.
    """
    q = np.array(q, dtype=np.float64)
    n_steps = len(actions)
    params = TabularParams(alpha=float(alpha), alpha_decay=0.0, gamma=float(gamma), epsilon=0.0)
    traces = make_traces(q.shape[1], q.shape[0], 1, float(gamma) * float(lam), n_steps + 1)
    prior = np.zeros_like(q)
    for t in range(n_steps):
        state, action, next_state = int(states[t]), int(actions[t]), int(states[t + 1])
        terminal = t == n_steps - 1
        next_action = -1 if terminal else int(actions[t + 1])
        if terminal and bootstraps_at_the_end:  # δ = r + γ max_b Q(s_T, b) − Q(s, a)
            q_lambda_update(q, traces, prior, params, NO_PRIOR_USE, state, action, float(rewards[t]), next_state,
                            int(np.argmax(q[next_state])), False)
            continue
        if keeps_traces is None or terminal:
            q_lambda_update(q, traces, prior, params, NO_PRIOR_USE, state, action, float(rewards[t]), next_state,
                            next_action, terminal)
            continue
        before = q.copy()
        greedy_next = int(np.argmax(q[next_state]))  # a greedy a': the library step keeps the traces ...
        q_lambda_update(q, traces, prior, params, NO_PRIOR_USE, state, action, float(rewards[t]), next_state,
                        greedy_next, False)
        if not keeps_traces(before, q, next_state, next_action):
            clear_traces(traces)  # ... and the variant's rule decides instead
    return q


def q_lambda_by_the_library(q, states, actions, rewards, alpha, gamma, lam):
    """Q after Watkins's Q(λ) with replacing traces learns from one recorded episode (the library's step)."""
    return _replay(q, states, actions, rewards, alpha, gamma, lam)


def _accumulating(q, states, actions, rewards, alpha, gamma, lam):
    """Watkins's Q(λ) with *accumulating* traces, e(s, a) ← e(s, a) + 1 (the library has replacing ones only)."""
    q = np.array(q, dtype=np.float64)
    traces = np.zeros_like(q)
    for t in range(len(actions)):
        s, a, s_next = int(states[t]), int(actions[t]), int(states[t + 1])
        last = t == len(actions) - 1
        keep = not last and q[s_next, int(actions[t + 1])] == q[s_next].max()
        delta = rewards[t] + (0.0 if last else gamma * q[s_next].max()) - q[s, a]
        traces[s, a] += 1.0
        q += alpha * delta * traces
        traces = gamma * lam * traces if keep else np.zeros_like(traces)
    return q


_ONE_STEP = Mistake(lambda q, states, actions, rewards, alpha, gamma, lam:
                    q_lambda_by_the_library(q, states, actions, rewards, alpha, gamma, 0.0),
                    "this is one-step Q-learning: the traces must carry each δ back to the earlier pairs, "
                    "Q ← Q + α δ e for every (s, a), with e decaying by γλ a step")
_DECAY_LAMBDA_ONLY = Mistake(lambda q, states, actions, rewards, alpha, gamma, lam:
                             q_lambda_by_the_library(q, states, actions, rewards, alpha, gamma, lam / gamma),
                             "the traces decay by γλ a step, not by λ alone")
_NEVER_CUT = Mistake(lambda *args: _replay(*args, keeps_traces=lambda before, after, s, a: True),
                     "Watkins's Q(λ) learns about the greedy policy: after an exploratory (non-greedy) a′ the "
                     "traces are cut, e ← 0")
_CUT_ON_FIRST_ARGMAX = Mistake(
    lambda *args: _replay(*args, keeps_traces=lambda before, after, s, a: a == int(np.argmax(before[s]))),
    "a′ that *ties* for the max is greedy (a* = a′ then): `a_next != np.argmax(q[s_next])` cuts the traces "
    "whenever a′ is not the first of the tied actions; compare Q(s′, a′) with max_b Q(s′, b) instead")
_CUT_AFTER_UPDATE = Mistake(
    lambda *args: _replay(*args, keeps_traces=lambda before, after, s, a: bool(is_greedy(after[s], a))),
    "decide whether a′ is greedy on Q *before* this step's update, as a′ and a* were chosen then "
    "(Sutton & Barto, Figure 7.14)")
_THROUGH_THE_TERMINAL = Mistake(
    lambda *args: _replay(*args, bootstraps_at_the_end=True),
    "s_T is terminal: the last step's target is r alone, δ = r − Q(s, a), whatever the table holds in the row of "
    "s_T (nothing follows a terminal state)")
_ACCUMULATING = Mistake(_accumulating, "replacing traces set e(s, a) ← 1 on a visit, not e(s, a) + 1 (accumulating "
                                       "traces): a pair visited twice must not count double")
_EPISODE_MISTAKES = (_THROUGH_THE_TERMINAL, _ACCUMULATING, _CUT_ON_FIRST_ARGMAX, _NEVER_CUT, _CUT_AFTER_UPDATE,
                     _ONE_STEP, _DECAY_LAMBDA_ONLY)


def _episode(rng, n_states, n_actions, n_steps):
    """A random walk s₀ … s_T that revisits states and ends in the terminal state n_states − 1 with reward 1."""
    states = np.append(rng.integers(0, n_states - 1, n_steps), n_states - 1)
    actions = rng.integers(0, n_actions, n_steps)
    rewards = np.zeros(n_steps)
    rewards[-1] = 1.0
    return states, actions, rewards


def zero_start(rng):
    """Q₀ = 0, so every action ties and every a′ is greedy: the reward flows back along the whole episode."""
    cases = []
    for n_steps, lam in ((6, 0.9), (10, 0.8), (8, 0.5)):
        states, actions, rewards = _episode(rng, 5, 2, n_steps)
        cases.append((np.zeros((5, 2)), states, actions, rewards, 0.5, 0.9, lam))
    return cases


def exploratory_actions(rng):
    """Q₀ with distinct values: some of the recorded actions are not greedy and cut the traces."""
    cases = []
    for n_steps in (6, 10, 12):
        states, actions, rewards = _episode(rng, 5, 3, n_steps)
        rewards[:-1] = np.round(rng.uniform(-0.5, 0.5, n_steps - 1), 2)
        q = np.round(rng.uniform(-1.0, 1.0, (5, 3)), 2)
        q[-1] = 0.0
        cases.append((q, states, actions, rewards, 0.25, 0.95, 0.8))
    return cases


def terminal_row_not_zero(rng):
    """The table's row of the terminal s_T holds non-zero numbers (as a learner's table may): the last target is r."""
    cases = []
    for n_steps in (4, 7, 9):
        states, actions, rewards = _episode(rng, 5, 2, n_steps)
        q = np.zeros((5, 2))
        q[-1] = np.round(rng.uniform(0.5, 2.0, 2), 2)
        cases.append((q, states, actions, rewards, 0.5, 0.9, 0.8))
    return cases


def self_loop_episodes(rng):
    """s₀ = s₁ with Q(s₀, ·) tied: a′ is greedy before the update of Q(s₀, a₀), which a positive δ breaks."""
    cases = []
    for _ in range(3):
        tie = round(float(rng.uniform(0.1, 0.5)), 2)
        q = np.zeros((2, 2))
        q[0] = tie
        reward = round(float(rng.uniform(0.5, 1.0)), 2)
        cases.append((q, np.array([0, 0, 1]), np.array([0, 1]), np.array([reward, 1.0]), 0.5, 0.9, 0.8))
    return cases


def mixed_episodes(rng):
    """Ties and distinct values: Q₀ takes a few levels only, so some a′ tie for the max; revisits are frequent."""
    cases = []
    for _ in range(6):
        n_steps = int(rng.integers(5, 15))
        states, actions, rewards = _episode(rng, 6, 3, n_steps)
        q = rng.choice([0.0, 0.5], size=(6, 3))
        q[-1] = 0.0
        cases.append((q, states, actions, rewards, 0.5, float(rng.choice([0.9, 0.95])), float(rng.choice([0.5, 0.9]))))
    return cases


def _where_episode(q, states, actions, rewards, alpha, gamma, lam):
    return f"for the {len(actions)}-step episode s = {list(map(int, states))}, a = {list(map(int, actions))} " \
           f"with α = {alpha:g}, γ = {gamma:g}, λ = {lam:g}"


_EPISODE_TOLERANCE = Tolerance(rtol=1e-6, atol=1e-7)

q_lambda_episode = Task(
    name="q_lambda_episode",
    reference=q_lambda_by_the_library,
    parameters=("q", "states", "actions", "rewards", "alpha", "gamma", "lam"),
    quantity="Q after the episode",
    where=_where_episode,
    may_change=("q",),  # learning in place, as the library's learners do, is what the exercise describes
    checks=(
        Check("Q₀ = 0: a tie is greedy, so the traces survive", zero_start, mistakes=_EPISODE_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
        Check("exploratory actions cut the traces", exploratory_actions, mistakes=_EPISODE_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
        Check("nothing is bootstrapped from the terminal s_T, whatever its row holds", terminal_row_not_zero,
              mistakes=_EPISODE_MISTAKES, tolerance=_EPISODE_TOLERANCE),
        Check("the cut is decided on Q before the step's update", self_loop_episodes, mistakes=_EPISODE_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
        Check("random episodes with ties and revisits", mixed_episodes, mistakes=_EPISODE_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
    ),
)
