"""Small tabular MDPs with exact value iteration: the ground truth for the theory notebooks.

The paper (section 2.1) defines an RL problem as an MDP ⟨S, A, T, γ, R⟩ with
dynamics T(s' | s, a) and a reward R(s, a, s') for every transition.  A
:class:`TabularMDP` holds exactly those arrays, plus which states are terminal and
where episodes start.  On such an MDP we can compute the optimal action values Q*
*exactly* (to a stated tolerance) by value iteration, so statements such as "shaping
does not change the optimal policy" (section 2.2) can be checked against truth
rather than against another learner.

A :class:`Gridworld` is a :class:`TabularMDP` drawn as a text map::

    S....#....        S  start        G  goal (terminal)
    .....#....        .  floor        H  hole (terminal)
    ..........        #  wall         C  cliff (back to a start cell)
    .....#....
    .....#...G

The agent moves up, right, down or left (in that order, as in Gymnasium's
CliffWalking); walking into a wall or off the map leaves it where it is.  With
``slip`` > 0 the move goes sideways (each perpendicular direction with probability
slip/2), as on Gymnasium's FrozenLake.  The reward of a transition is the reward
of the cell it enters (``rewards``, by map symbol).

Named layouts (:data:`LAYOUTS`, built by :func:`make_gridworld`):

- ``"corridor"`` -- ten cells in a row, reward 1 only at the goal: the sparse signal
  that eligibility traces and shaping are meant to speed up (section 3).
- ``"room"`` -- two rooms joined by a door, reward 1 only at the goal (sparse).
- ``"frozen_lake"`` -- Gymnasium's 4×4 FrozenLake: slippery (the move succeeds
  with probability 1/3), holes end the episode with reward 0.
- ``"cliff"`` -- Sutton & Barto's cliff walk (Example 6.6): −1 a step, −100 and
  back to the start for stepping off the cliff.

:func:`sample_start` and :func:`sample_step` sample episodes inside numba kernels
from the cumulative transition table, drawing one ``np.random.random()`` each.

References
----------
Sutton, R. S. & Barto, A. G. (2018). *Reinforcement Learning: An Introduction*, 2nd ed.,
sections 3.5-3.6 (Bellman optimality), 4.4 (value iteration), Example 6.6 (cliff walking).
Brys, T. et al. (2015). Reinforcement Learning from Demonstration through Shaping. IJCAI, sections 2.1-2.2.
Ng, A. Y., Harada, D. & Russell, S. (1999). Policy invariance under reward transformations. ICML.
Wiewiora, E., Cottrell, G. & Elkan, C. (2003). Principled methods for advising reinforcement learning agents. ICML.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import NamedTuple

import numpy as np
from numba import njit

from ..validation import check_array, check_choice, check_int, check_interval, check_positive, check_real

ACTIONS = ("up", "right", "down", "left")
ARROWS = ("↑", "→", "↓", "←")
MOVES = ((-1, 0), (0, 1), (1, 0), (0, -1))  # (Δrow, Δcol) of each action
SYMBOLS = MappingProxyType({
    "S": "start", ".": "floor", "#": "wall", "G": "goal", "H": "hole", "C": "cliff",
})
TERMINAL_SYMBOLS = "GH"
DEFAULT_REWARDS = MappingProxyType({"S": 0.0, ".": 0.0, "G": 1.0, "H": 0.0, "C": -100.0})


# --------------------------------------------------------------------------- the MDP


class TabularMDP(NamedTuple):
    """An MDP ⟨S, A, T, γ, R⟩ as arrays (build it with :func:`build_mdp`, which checks them).

    Attributes
    ----------
    transition : ndarray, shape (n_states, n_actions, n_states)
        T[s, a, s'] = T(s' | s, a).  A terminal state loops onto itself.
    reward : ndarray, shape (n_states, n_actions, n_states)
        R[s, a, s'], the reward of the transition s →a→ s'.
    gamma : float
        The discount factor γ ∈ (0, 1].
    terminal : ndarray of bool, shape (n_states,)
        Terminal states: an episode ends on entering one, and V(terminal) = 0.
    start : ndarray, shape (n_states,)
        The start distribution p₀(s).
    cumulative_transition : ndarray, shape (n_states, n_actions, n_states)
        Σ_{k ≤ s'} T[s, a, k], normalised so that the last entry is exactly 1 (for sampling).
    cumulative_start : ndarray, shape (n_states,)
        Σ_{k ≤ s} p₀(k), last entry exactly 1.
    """

    transition: np.ndarray
    reward: np.ndarray
    gamma: float
    terminal: np.ndarray
    start: np.ndarray
    cumulative_transition: np.ndarray
    cumulative_start: np.ndarray


def _cumulative(probabilities: np.ndarray) -> np.ndarray:
    """Cumulative sums along the last axis, divided by the total so the last entry is exactly 1."""
    cumulative = np.cumsum(probabilities, axis=-1)
    return cumulative / cumulative[..., -1:]


def build_mdp(transition, reward, gamma: float, terminal, start) -> TabularMDP:
    """Check the arrays of an MDP and bundle them as a :class:`TabularMDP`.

    Parameters
    ----------
    transition : array_like, shape (n_states, n_actions, n_states)
        T[s, a, s'] ≥ 0 with Σ_{s'} T[s, a, s'] = 1.
    reward : array_like, shape (n_states, n_actions, n_states) or (n_states, n_actions)
        R[s, a, s'], or R[s, a] for a reward that does not depend on s'.
    gamma : float
        Discount factor in (0, 1].
    terminal : array_like of bool, shape (n_states,)
    start : array_like, shape (n_states,)
        Start distribution p₀(s) (≥ 0, sums to 1, no mass on terminal states).

    Returns
    -------
    TabularMDP
        Terminal states are made absorbing (T[s, ·, s] = 1, R[s, ·, ·] = 0).

    Examples
    --------
    >>> T = np.array([[[0.0, 1.0], [1.0, 0.0]], [[0.0, 1.0], [0.0, 1.0]]])
    >>> mdp = build_mdp(T, reward=[[1.0, 0.0], [0.0, 0.0]], gamma=0.9, terminal=[False, True], start=[1.0, 0.0])
    >>> mdp.transition.shape
    (2, 2, 2)
    """
    transition = check_array("transition", transition, ndim=3, hint="transition is T[s, a, s'] = T(s' | s, a)")
    n_states, n_actions, n_next = transition.shape
    if n_next != n_states or n_states == 0 or n_actions == 0:
        raise ValueError(f"transition must have shape (n_states, n_actions, n_states) with n_states, n_actions ≥ 1 "
                         f"(got {transition.shape})")
    if np.any(transition < 0) or not np.allclose(transition.sum(axis=2), 1.0, atol=1e-12):
        raise ValueError("transition[s, a, :] must be a probability distribution over next states "
                         "(entries ≥ 0 that sum to 1) for every s and a")
    reward = check_array("reward", reward, hint="reward is R[s, a, s'] or R[s, a]")
    if reward.shape == (n_states, n_actions):
        reward = np.repeat(reward[:, :, None], n_states, axis=2)
    if reward.shape != transition.shape:
        raise ValueError(f"reward must have shape {transition.shape} (R[s, a, s']) or {(n_states, n_actions)} "
                         f"(R[s, a]) (got {reward.shape})")
    gamma = check_interval("gamma", gamma, 0.0, 1.0, low_open=True, hint="gamma is the discount factor γ")
    terminal = check_array("terminal", terminal, shape=(n_states,), dtype=bool)
    start = check_array("start", start, shape=(n_states,), hint="start is the start distribution p₀(s)")
    if np.any(start < 0) or not np.isclose(start.sum(), 1.0, atol=1e-12) or np.any(start[terminal] > 0):
        raise ValueError("start must be a probability distribution over the non-terminal states "
                         "(entries ≥ 0 that sum to 1, zero on terminal states)")
    transition, reward = transition.copy(), reward.copy()
    transition[terminal] = 0.0
    transition[terminal, :, np.flatnonzero(terminal)] = 1.0
    reward[terminal] = 0.0
    return TabularMDP(
        transition=transition, reward=reward, gamma=gamma, terminal=terminal.copy(), start=start.copy(),
        cumulative_transition=_cumulative(transition), cumulative_start=_cumulative(start),
    )


def as_mdp(mdp) -> TabularMDP:
    """The :class:`TabularMDP` of a :class:`Gridworld` (or the MDP itself)."""
    if isinstance(mdp, Gridworld):
        return mdp.mdp
    if isinstance(mdp, TabularMDP):
        return mdp
    raise TypeError(f"mdp must be a TabularMDP or a Gridworld (got {type(mdp).__name__}); "
                    "build one with make_gridworld(name) or build_mdp(...)")


# --------------------------------------------------------------------------- sampling (numba)


@njit(cache=True)
def sample_index(cumulative: np.ndarray) -> int:
    """An index i drawn with probability cumulative[i] − cumulative[i − 1] (one ``np.random.random()``)."""
    return np.searchsorted(cumulative, np.random.random(), side="right")


@njit(cache=True)
def sample_start(mdp: TabularMDP) -> int:
    """s₀ ~ p₀."""
    return sample_index(mdp.cumulative_start)


@njit(cache=True)
def sample_step(mdp: TabularMDP, state: int, action: int):
    """One environment step: s' ~ T(· | s, a).

    Returns
    -------
    next_state : int
    reward : float
        R(s, a, s').
    terminal : bool
        Whether s' is terminal (the episode ends).
    """
    next_state = sample_index(mdp.cumulative_transition[state, action])
    return next_state, mdp.reward[state, action, next_state], mdp.terminal[next_state]


# --------------------------------------------------------------------------- exact solutions


class ValueIterationResult(NamedTuple):
    """Q*, V* and the optimal actions found by :func:`value_iteration`.

    Attributes
    ----------
    q : ndarray, shape (n_states, n_actions)
        Q with ‖Q − Q*‖∞ < tol.
    v : ndarray, shape (n_states,)
        V(s) = max_a Q(s, a) (0 on terminal states).
    greedy : ndarray of bool, shape (n_states, n_actions)
        The optimal actions with ties, ``greedy_actions(q, atol=2 tol)``: every optimal
        action is in it, and so is a sub-optimal one only if it is within 4·tol of optimal.
    n_iterations : int
    """

    q: np.ndarray
    v: np.ndarray
    greedy: np.ndarray
    n_iterations: int


def _potential_table(mdp: TabularMDP, potential) -> np.ndarray:
    """Φ as an (n_states, n_actions) table with Φ(terminal, ·) = 0; a state potential Φ(s) is broadcast."""
    n_states, n_actions = mdp.transition.shape[:2]
    if potential is None:
        return np.zeros((n_states, n_actions))
    potential = check_array("potential", potential, hint="potential is Φ(s), shape (n_states,), or Φ(s, a), "
                            "shape (n_states, n_actions)")
    if potential.shape == (n_states,):
        potential = np.repeat(potential[:, None], n_actions, axis=1)
    if potential.shape != (n_states, n_actions):
        raise ValueError(f"potential must have shape ({n_states},) for Φ(s) or ({n_states}, {n_actions}) for "
                         f"Φ(s, a) (got {potential.shape})")
    return np.where(mdp.terminal[:, None], 0.0, potential)


def _check_discount_below_one(mdp: TabularMDP, solver: str) -> None:
    if mdp.gamma >= 1.0:
        raise ValueError(f"{solver} needs γ < 1 (got gamma={mdp.gamma:g}): with γ = 1 the Bellman operator is "
                         "not a contraction; rebuild the MDP with e.g. gamma=0.99")


def value_iteration(mdp, tol: float = 1e-10, potential=None, max_iterations: int = 1_000_000) -> ValueIterationResult:
    """Q* by value iteration, to ‖Q − Q*‖∞ < ``tol``.

    Iterates the Bellman optimality operator (Sutton & Barto 2018, eq. 3.20, section 4.4)

        Q_{k+1}(s, a) = Σ_{s'} T(s' | s, a) [R(s, a, s') + γ max_{a'} Q_k(s', a')],  Q(terminal, ·) = 0,

    from Q₀ = 0 and stops at the first k with ‖Q_{k+1} − Q_k‖∞ < tol (1 − γ) / γ.  The
    operator is a γ-contraction, so ‖Q_{k+1} − Q*‖∞ ≤ γ ‖Q_k − Q*‖∞
    ≤ γ (‖Q_k − Q_{k+1}‖∞ + ‖Q_{k+1} − Q*‖∞), hence ‖Q_{k+1} − Q*‖∞ ≤ γ/(1 − γ) ‖Q_{k+1} − Q_k‖∞ < tol.

    With a ``potential`` Φ the problem is the shaped one: every reward gets Wiewiora's
    look-ahead advice F(s, a, s', a') = γ Φ(s', a') − Φ(s, a) (paper, section 2.2; a state
    potential Φ(s) gives Ng's F = γ Φ(s') − Φ(s)), with Φ(terminal, ·) = 0.  F depends on
    the next action a', so the best continuation picks a' to maximise γ [Φ(s', a') + Q(s', a')]:

        Q_{k+1}(s, a) = Σ_{s'} T(s' | s, a) [R(s, a, s') − Φ(s, a) + γ max_{a'} (Φ(s', a') + Q_k(s', a'))].

    Its fixed point is Q*_Φ = Q* − Φ (Ng et al. 1999; Wiewiora et al. 2003), so the optimal
    action in s is argmax_a Q*_Φ(s, a) + Φ(s, a) -- the same as without shaping.

    Parameters
    ----------
    mdp : TabularMDP or Gridworld
        Needs γ < 1 (the stopping rule relies on the contraction).
    tol : float
        Bound on ‖Q − Q*‖∞, > 0.
    potential : array_like, shape (n_states,) or (n_states, n_actions), optional
        Φ(s) or Φ(s, a); values at terminal states are ignored (taken as 0).
    max_iterations : int
        Guard against a ``tol`` below what floating point can resolve.

    Returns
    -------
    ValueIterationResult

    Examples
    --------
    >>> world = make_gridworld("corridor")
    >>> solution = value_iteration(world)
    >>> print(round(solution.v[world.state_at(0, 0)], 6))  # γ⁸: the reward 1 comes nine steps later
    0.430467
    """
    mdp = as_mdp(mdp)
    _check_discount_below_one(mdp, "value_iteration")
    tol = check_positive("tol", tol, hint="tol bounds ‖Q − Q*‖∞")
    max_iterations = check_int("max_iterations", max_iterations, low=1)
    phi = _potential_table(mdp, potential)
    expected_reward = np.einsum("sat,sat->sa", mdp.transition, mdp.reward) - phi
    threshold = tol * (1.0 - mdp.gamma) / mdp.gamma
    q = np.zeros_like(phi)
    for iteration in range(1, max_iterations + 1):
        continuation = np.where(mdp.terminal, 0.0, np.max(phi + q, axis=1))
        q_next = expected_reward + mdp.gamma * (mdp.transition @ continuation)
        q_next[mdp.terminal] = 0.0
        change = np.max(np.abs(q_next - q))
        q = q_next
        if change < threshold:
            return ValueIterationResult(q=q, v=np.max(q, axis=1), greedy=greedy_actions(q, atol=2 * tol),
                                        n_iterations=iteration)
    raise RuntimeError(f"value_iteration did not reach tol={tol:g} in {max_iterations} iterations "
                       f"(last change {change:.3g}); use a larger tol or more max_iterations")


def evaluate_policy(mdp, policy, potential=None) -> np.ndarray:
    """Q^π exactly, by solving the linear Bellman equations of a fixed policy π.

        Q^π(s, a) = Σ_{s'} T(s' | s, a) [R(s, a, s') − Φ(s, a)
                                         + γ Σ_{a'} π(a' | s') (Φ(s', a') + Q^π(s', a'))]

    for non-terminal s, and Q^π(terminal, ·) = 0 (Sutton & Barto 2018, eq. 3.13).  Without
    ``potential`` (Φ = 0) this is the ordinary Q^π; with it, the value of π when every
    reward carries the look-ahead advice F(s, a, s', a') = γ Φ(s', a') − Φ(s, a).

    Parameters
    ----------
    mdp : TabularMDP or Gridworld
        Needs γ < 1 (so that the linear system is non-singular).
    policy : array_like, shape (n_states, n_actions)
        π(a | s); each row of a non-terminal state is a probability distribution.
    potential : array_like, shape (n_states,) or (n_states, n_actions), optional

    Returns
    -------
    ndarray, shape (n_states, n_actions)
    """
    mdp = as_mdp(mdp)
    _check_discount_below_one(mdp, "evaluate_policy")
    n_states, n_actions = mdp.transition.shape[:2]
    policy = check_array("policy", policy, shape=(n_states, n_actions), hint="policy is π(a | s)")
    live = ~mdp.terminal
    if np.any(policy < 0) or not np.allclose(policy[live].sum(axis=1), 1.0, atol=1e-12):
        raise ValueError("policy[s, :] must be a probability distribution over actions for every non-terminal s")
    phi = _potential_table(mdp, potential)
    # Row (s, a) of the system: Q(s, a) − γ Σ_{s', a'} T(s'|s,a) π(a'|s') Q(s', a') = r_Φ(s, a).
    successor = np.einsum("sat,tb->satb", mdp.transition * live, policy).reshape(n_states * n_actions, -1)
    rhs = (np.einsum("sat,sat->sa", mdp.transition, mdp.reward) - phi
           + mdp.gamma * np.einsum("sat,tb,tb->sa", mdp.transition * live, policy, phi))
    rhs[mdp.terminal] = 0.0
    successor[np.repeat(mdp.terminal, n_actions)] = 0.0
    system = np.eye(n_states * n_actions) - mdp.gamma * successor
    return np.linalg.solve(system, rhs.reshape(-1)).reshape(n_states, n_actions)


def greedy_actions(q, atol: float = 0.0) -> np.ndarray:
    """The greedy set {a : Q(s, a) ≥ max_b Q(s, b) − atol} of every state, as a bool table.

    Parameters
    ----------
    q : array_like, shape (n_states, n_actions)
    atol : float
        Tolerance for ties (≥ 0).

    Returns
    -------
    ndarray of bool, shape (n_states, n_actions)
    """
    q = check_array("q", q, ndim=2, hint="q is the table Q(s, a)")
    atol = check_interval("atol", atol, 0.0, None)
    return q >= np.max(q, axis=1, keepdims=True) - atol


def greedy_path(mdp, q, start: int | None = None, max_steps: int = 100) -> np.ndarray:
    """The states a greedy agent visits in a deterministic MDP, from ``start`` until a terminal state.

    In each state the agent takes the first greedy action, argmax_a Q(s, a).  The path
    stops at a terminal state or after ``max_steps`` moves -- a path that never ends shows
    an agent going round in circles.

    Parameters
    ----------
    mdp : TabularMDP or Gridworld
        Every T(· | s, a) must put probability 1 on one state.
    q : array_like, shape (n_states, n_actions)
    start : int, optional
        The first state; by default the most likely start state.
    max_steps : int

    Returns
    -------
    ndarray of int, the visited states (``start`` first).
    """
    mdp = as_mdp(mdp)
    n_states, n_actions = mdp.transition.shape[:2]
    q = check_array("q", q, shape=(n_states, n_actions), hint="q is the table Q(s, a)")
    if not np.all(np.isclose(mdp.transition, 0.0) | np.isclose(mdp.transition, 1.0)):
        raise ValueError("greedy_path needs a deterministic MDP (every T(· | s, a) puts probability 1 on one state); "
                         "build the gridworld with slip=0")
    state = int(np.argmax(mdp.start)) if start is None else check_int("start", start, 0, n_states - 1)
    max_steps = check_int("max_steps", max_steps, low=0)
    path = [state]
    while len(path) <= max_steps and not mdp.terminal[state]:
        state = int(np.argmax(mdp.transition[state, np.argmax(q[state])]))
        path.append(state)
    return np.array(path, dtype=np.int64)


# --------------------------------------------------------------------------- gridworlds


@dataclass(frozen=True, eq=False)
class Gridworld:
    """A :class:`TabularMDP` drawn as a text map (see the module docstring for the symbols).

    Attributes
    ----------
    name : str
    rows : tuple of str
        The map, one string per row.
    cells : ndarray of int, shape (n_states, 2)
        The (row, column) of every state; states are the non-wall, non-cliff cells in reading order.
    mdp : TabularMDP
    """

    name: str
    rows: tuple
    cells: np.ndarray
    mdp: TabularMDP

    @property
    def n_states(self) -> int:
        """The number of states (cells, the terminal ones included)."""
        return self.cells.shape[0]

    @property
    def n_actions(self) -> int:
        """The number of actions (up, right, down, left)."""
        return len(ACTIONS)

    def state_at(self, row: int, col: int) -> int:
        """The state index of cell (row, col)."""
        hits = np.flatnonzero((self.cells[:, 0] == row) & (self.cells[:, 1] == col))
        if hits.size == 0:
            raise ValueError(f"cell ({row}, {col}) of gridworld {self.name!r} is not a state "
                             f"(a wall, a cliff or off the {len(self.rows)}×{len(self.rows[0])} map)")
        return int(hits[0])

    def __str__(self) -> str:
        return render_layout(self)


@dataclass(frozen=True)
class Layout:
    """A named map with its default parameters."""

    rows: tuple
    gamma: float
    slip: float = 0.0
    rewards: tuple = ()  # (symbol, reward) pairs that differ from DEFAULT_REWARDS
    description: str = ""


LAYOUTS = MappingProxyType({
    "corridor": Layout(
        rows=("S........G",), gamma=0.9,
        description="ten cells in a row; reward 1 only on reaching G (sparse)"),
    "room": Layout(
        rows=("S....#....",
              ".....#....",
              "..........",
              ".....#....",
              ".....#...G"), gamma=0.9,
        description="two rooms joined by a door; reward 1 only on reaching G (sparse)"),
    "frozen_lake": Layout(
        rows=("S...",
              ".H.H",
              "...H",
              "H..G"), gamma=0.95, slip=2.0 / 3.0,
        description="Gymnasium's FrozenLake 4×4: moves succeed with probability 1/3; reward 1 at G, holes end the "
                    "episode"),
    "cliff": Layout(
        rows=("............",
              "............",
              "............",
              "SCCCCCCCCCCG"), gamma=0.99,
        rewards=(("S", -1.0), (".", -1.0), ("G", -1.0)),
        description="Sutton & Barto's cliff walk (Example 6.6): −1 a step, −100 and back to S for the cliff"),
})


def make_gridworld(name: str, *, gamma: float | None = None, slip: float | None = None,
                   rewards: dict | None = None, exploring_starts: bool = False) -> Gridworld:
    """One of the named :data:`LAYOUTS`, optionally with other parameters.

    Parameters
    ----------
    name : str
        ``"corridor"``, ``"room"``, ``"frozen_lake"`` or ``"cliff"``.
    gamma, slip : float, optional
        Override the layout's discount factor and slip probability.
    rewards : dict, optional
        Override rewards by map symbol, e.g. ``{"G": 10.0}``.
    exploring_starts : bool
        Start episodes uniformly in any non-terminal state (Sutton & Barto 2018, section
        5.3) instead of at the S cells, so that every state-action pair keeps being visited.

    Returns
    -------
    Gridworld

    Examples
    --------
    >>> print(make_gridworld("frozen_lake"))
    S...
    .H.H
    ...H
    H..G
    """
    check_choice("name", name, LAYOUTS, hint="see rlfd_teach.domains.gridworld.LAYOUTS")
    layout = LAYOUTS[name]
    return build_gridworld(
        layout.rows,
        gamma=layout.gamma if gamma is None else gamma,
        slip=layout.slip if slip is None else slip,
        rewards={**dict(layout.rewards), **(rewards or {})},
        exploring_starts=exploring_starts,
        name=name,
    )


def build_gridworld(rows, *, gamma: float, slip: float = 0.0, rewards: dict | None = None,
                    exploring_starts: bool = False, name: str = "custom") -> Gridworld:
    """A :class:`Gridworld` from a text map (symbols in the module docstring).

    Parameters
    ----------
    rows : sequence of str
        The map, all rows of equal length, with at least one ``S``.
    gamma : float
        Discount factor in (0, 1].
    slip : float
        Probability in [0, 1) that a move goes sideways (split equally between the two
        perpendicular directions).
    rewards : dict, optional
        Reward for entering a cell, by symbol; missing symbols take :data:`DEFAULT_REWARDS`.
    exploring_starts : bool
        Start uniformly in any non-terminal state instead of at the S cells.
    name : str

    Returns
    -------
    Gridworld
    """
    rows = tuple(rows)
    if not rows or any(not isinstance(row, str) for row in rows) or len({len(row) for row in rows}) != 1 \
            or not rows[0]:
        raise ValueError(f"rows must be a non-empty sequence of equally long strings (got {rows!r})")
    unknown = set("".join(rows)) - set(SYMBOLS)
    if unknown:
        raise ValueError(f"rows contain unknown symbols {sorted(unknown)}; allowed: "
                         + ", ".join(f"{s!r} ({meaning})" for s, meaning in SYMBOLS.items()))
    if "S" not in "".join(rows):
        raise ValueError("rows must contain at least one start cell 'S'")
    slip = check_interval("slip", slip, 0.0, 1.0, high_open=True, hint="slip is the probability a move goes sideways")
    rewards = {**DEFAULT_REWARDS, **(rewards or {})}
    for symbol, value in rewards.items():
        check_choice("rewards key", symbol, tuple(DEFAULT_REWARDS), hint="rewards maps a map symbol to the reward "
                     "for entering that cell (walls cannot be entered)")
        rewards[symbol] = check_real(f"rewards[{symbol!r}]", value)

    n_rows, n_cols = len(rows), len(rows[0])
    cells = [(r, c) for r in range(n_rows) for c in range(n_cols) if rows[r][c] not in "#C"]
    index = {cell: i for i, cell in enumerate(cells)}
    n_states = len(cells)
    starts = [index[cell] for cell in cells if rows[cell[0]][cell[1]] == "S"]
    terminal = np.array([rows[r][c] in TERMINAL_SYMBOLS for r, c in cells])

    def outcomes(row: int, col: int, move: int):
        """(next state, reward, probability) of moving in direction ``move`` from (row, col)."""
        r, c = row + MOVES[move][0], col + MOVES[move][1]
        if not (0 <= r < n_rows and 0 <= c < n_cols) or rows[r][c] == "#":
            r, c = row, col
        symbol = rows[r][c]
        if symbol == "C":
            return [(s, rewards["C"], 1.0 / len(starts)) for s in starts]
        return [(index[(r, c)], rewards[symbol], 1.0)]

    transition = np.zeros((n_states, len(ACTIONS), n_states))
    reward_mass = np.zeros_like(transition)  # Σ p · r over the outcomes that reach s'
    for s, (row, col) in enumerate(cells):
        for a in range(len(ACTIONS)):
            for move, p_move in ((a, 1.0 - slip), ((a - 1) % 4, slip / 2), ((a + 1) % 4, slip / 2)):
                if p_move == 0.0:
                    continue
                for s_next, r, p in outcomes(row, col, move):
                    transition[s, a, s_next] += p_move * p
                    reward_mass[s, a, s_next] += p_move * p * r
    # R(s, a, s') = E[r | s, a, s']: two outcomes can reach the same cell with different rewards
    # (slipping off the cliff lands on S, and so does stepping onto S); the expectation keeps
    # every value function exact.
    reward = np.divide(reward_mass, transition, out=np.zeros_like(transition), where=transition > 0)
    start = np.zeros(n_states)
    if exploring_starts:
        start[~terminal] = 1.0 / np.count_nonzero(~terminal)
    else:
        start[starts] = 1.0 / len(starts)
    mdp = build_mdp(transition, reward, gamma, terminal, start)
    return Gridworld(name=name, rows=rows, cells=np.array(cells, dtype=np.int64).reshape(-1, 2), mdp=mdp)


# --------------------------------------------------------------------------- text rendering


def _grid_of_strings(world: Gridworld, cell_text, separator: str = " ") -> str:
    """The map with every state's cell replaced by ``cell_text(state)``; walls and cliffs keep their symbol.

    All cells are padded to the width of the widest text, so the columns line up.
    """
    texts = {(r, c): cell_text(s) for s, (r, c) in enumerate(world.cells)}
    width = max(len(t) for t in texts.values())
    lines = []
    for r, row in enumerate(world.rows):
        cells = [texts.get((r, c), symbol * width if symbol == "#" else symbol).center(width)
                 for c, symbol in enumerate(row)]
        lines.append(separator.join(cells).rstrip())
    return "\n".join(lines)


def render_layout(world: Gridworld, path=None) -> str:
    """The map as text; floor cells on ``path`` (e.g. from :func:`greedy_path`) are marked ``*``.

    Examples
    --------
    >>> world = make_gridworld("corridor")
    >>> print(render_layout(world, path=[0, 1, 2]))
    S**......G
    """
    visited = set() if path is None else {int(s) for s in path}
    symbols = [world.rows[r][c] for r, c in world.cells]
    return _grid_of_strings(world, lambda s: "*" if s in visited and symbols[s] == "." else symbols[s], separator="")


def render_values(world: Gridworld, values, decimals: int = 2) -> str:
    """One number per cell, e.g. V*(s) = ``value_iteration(world).v``.

    Examples
    --------
    >>> print(render_values(make_gridworld("corridor"), np.arange(10.0), decimals=0))
    0 1 2 3 4 5 6 7 8 9
    """
    values = check_array("values", values, shape=(world.n_states,), hint="values holds one number per state, "
                         "e.g. V(s) = Q.max(axis=1)")
    decimals = check_int("decimals", decimals, low=0)
    return _grid_of_strings(world, lambda s: f"{values[s]:.{decimals}f}")


def render_policy(world: Gridworld, greedy) -> str:
    """The greedy actions of every state as arrows (ties show several); terminal cells keep their symbol.

    Parameters
    ----------
    greedy : array_like of bool, shape (n_states, n_actions)
        E.g. ``value_iteration(world).greedy`` or ``greedy_actions(q)``.

    Examples
    --------
    >>> print(render_policy(make_gridworld("corridor"), value_iteration(make_gridworld("corridor")).greedy))
    → → → → → → → → → G
    """
    greedy = check_array("greedy", greedy, shape=(world.n_states, world.n_actions), dtype=bool,
                         hint="greedy is the table of greedy actions, e.g. greedy_actions(q)")
    texts = ["" if world.mdp.terminal[s] else "".join(ARROWS[a] for a in np.flatnonzero(greedy[s]))
             for s in range(world.n_states)]
    symbols = [world.rows[r][c] for r, c in world.cells]
    return _grid_of_strings(world, lambda s: texts[s] or symbols[s])
