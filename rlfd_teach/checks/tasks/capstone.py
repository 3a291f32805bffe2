"""Capstone tasks: the student's own Q(λ) with a prior b(s, a), and their Φᴰ over a gridworld (paper, sections 2–3).

- ``prior_q_lambda_episode``: one recorded episode of Watkins's Q(λ) with replacing traces, shaped by
  F = γ b(s′, a′) − b(s, a) (b(terminal) = 0) when ``shape``, acting (the cut and a*) on Q + b when
  ``look_ahead``; the reference is the learners' step :func:`~rlfd_teach.learners.tabular.q_lambda_update`
  replayed over the episode with a :func:`~rlfd_teach.methods.prior_use`.
- ``demo_potential_table``: Φᴰ(s, a) = max over demonstrated (sᵈ, a) of exp(−‖s − sᵈ‖² / (2σ)) for every
  state of a grid, with Φᴰ(terminal, ·) = 0; the reference is :class:`~rlfd_teach.priors.DemoPotential`.
"""

from __future__ import annotations

import numpy as np

from ...learners.tabular import TabularParams, q_lambda_update
from ...learners.traces import make_traces
from ...methods import prior_use
from ...priors import DemoPotential
from ..compare import Tolerance
from ..task import Check, Mistake, Task
from .demo_potential import SIGMA_IS_A_VARIANCE

#: The exercise (solutions/<name>.ipynb) whose check cells call this module's tasks.
EXERCISE = "10_capstone_rlfd"

# -- prior_q_lambda_episode --------------------------------------------------------------------------------------------


def _replay(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead, last_bonus=None):
    """Replay a recorded episode through the library's Q(λ) step with the prior b.

    ``last_bonus(q₀, prior, s_T)``, when given, is added to the reward of the last step: how the
    mistakes that treat the terminal s_T as an ordinary state are made.
    """
    q0 = np.array(q, dtype=np.float64)
    q, prior = q0.copy(), np.ascontiguousarray(prior, dtype=np.float64)
    n_steps = len(actions)
    use = prior_use(initialise=False, shape=bool(shape), look_ahead=bool(look_ahead))
    params = TabularParams(alpha=float(alpha), alpha_decay=0.0, gamma=float(gamma), epsilon=0.0)
    traces = make_traces(q.shape[1], q.shape[0], 1, float(gamma) * float(lam), n_steps + 1)
    for t in range(n_steps):
        state, action, next_state = int(states[t]), int(actions[t]), int(states[t + 1])
        terminal = t == n_steps - 1
        reward = float(rewards[t]) + (last_bonus(q0, prior, next_state) if terminal and last_bonus else 0.0)
        q_lambda_update(q, traces, prior, params, use, state, action, reward, next_state,
                        -1 if terminal else int(actions[t + 1]), terminal)
    return q


def episode_by_the_library(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    """Q after Watkins's Q(λ) with the prior b learns from one recorded episode (the library's step)."""
    return _replay(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead)


def _episode(rng, n_states, n_actions, n_steps):
    """A random walk s₀ … s_T that revisits states and ends in the terminal state n_states − 1."""
    states = np.append(rng.integers(0, n_states - 1, n_steps), n_states - 1)
    actions = rng.integers(0, n_actions, n_steps)
    rewards = np.full(n_steps, -1.0)
    rewards[-1] = 0.0
    return states, actions, rewards


def _prior(rng, n_states, n_actions, terminal_value=None):
    """A prior in [0, 1] on a few levels (so that Q + b ties); its terminal row holds one number, ``terminal_value``."""
    prior = rng.choice([0.0, 0.25, 0.5, 1.0], size=(n_states, n_actions))
    prior[-1] = 0.0 if terminal_value is None else terminal_value
    return prior


def shaped_episodes(rng):
    """Shaping, acting on Q: F = γ b(s′, a′) − b(s, a) with the action a′ taken next; Q₀ = 0 (ties everywhere)."""
    cases = []
    for n_steps, lam in ((6, 0.9), (9, 0.8), (12, 0.5)):
        states, actions, rewards = _episode(rng, 5, 3, n_steps)
        cases.append((np.zeros((5, 3)), _prior(rng, 5, 3), states, actions, rewards, 0.5, 0.9, lam, True, False))
    return cases


def look_ahead_episodes(rng):
    """Shaping and acting on Q + b: the cut and the bootstrap action a* are decided on Q(s′, ·) + b(s′, ·)."""
    cases = []
    for n_steps in (6, 9, 12, 8):
        states, actions, rewards = _episode(rng, 5, 3, n_steps)
        q = np.round(rng.choice([-1.0, -0.5, 0.0], size=(5, 3)), 2)
        q[-1] = 0.0
        cases.append((q, _prior(rng, 5, 3), states, actions, rewards, 0.5, 0.9, 0.9, True, True))
    return cases


def terminal_prior_not_zero(rng):
    """The prior's row of the terminal s_T is not zero (as an un-zeroed Φᴰ is): b(terminal) counts as 0 anyway."""
    cases = []
    for n_steps, look_ahead in ((4, False), (7, True), (5, False), (9, True)):
        states, actions, rewards = _episode(rng, 5, 2, n_steps)
        terminal_value = float(rng.choice([0.5, 0.75, 1.0]))
        cases.append((np.zeros((5, 2)), _prior(rng, 5, 2, terminal_value), states, actions, rewards, 0.5, 0.9, 0.8,
                      True, look_ahead))
    return cases


def terminal_q_not_zero(rng):
    """The table's row of the terminal s_T is not zero: nothing is bootstrapped from it, with or without the prior."""
    cases = []
    for n_steps, shape in ((5, True), (6, False), (8, True)):
        states, actions, rewards = _episode(rng, 5, 2, n_steps)
        q = np.zeros((5, 2))
        q[-1] = float(rng.choice([-2.0, 1.5]))
        cases.append((q, _prior(rng, 5, 2), states, actions, rewards, 0.5, 0.9, 0.8, shape, False))
    return cases


def plain_q_lambda(rng):
    """shape=False: the prior does not enter the update at all (RL; or a method that only initialises)."""
    cases = []
    for n_steps in (6, 10):
        states, actions, rewards = _episode(rng, 5, 3, n_steps)
        q = np.round(rng.choice([-1.0, 0.0], size=(5, 3)), 2)
        q[-1] = 0.0
        cases.append((q, _prior(rng, 5, 3), states, actions, rewards, 0.5, 0.9, 0.9, False, False))
    return cases


def _acts_on_q(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return _replay(q, prior, states, actions, rewards, alpha, gamma, lam, shape, False)


def _no_shaping(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return _replay(q, np.zeros_like(np.asarray(prior, dtype=float)), states, actions, rewards, alpha, gamma, lam,
                   False, False)


def _always_shapes(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return _replay(q, prior, states, actions, rewards, alpha, gamma, lam, True, look_ahead)


def _terminal_potential(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return _replay(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead,
                   last_bonus=lambda q0, b, s_t: gamma * b[s_t, 0] if shape else 0.0)


def _through_the_terminal(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return _replay(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead,
                   last_bonus=lambda q0, b, s_t: gamma * float(np.max(q0[s_t])))


_ACTS_ON_Q = Mistake(_acts_on_q, "with look_ahead the agent acts on Q + b: whether a′ is greedy (the cut) and the "
                                 "bootstrap action a* are decided on Q(s′, ·) + b(s′, ·), not on Q(s′, ·)")
_NO_SHAPING = Mistake(_no_shaping, "with shape=True every TD error adds F = γ b(s′, a′) − b(s, a), the shaping reward "
                                   "of the pair and the action a′ taken next")
_ALWAYS_SHAPES = Mistake(_always_shapes, "with shape=False the prior does not enter the update: δ = r + γ Q(s′, a*) − "
                                         "Q(s, a)")
_TERMINAL_POTENTIAL = Mistake(_terminal_potential,
                              "b(terminal) = 0: on the last step F = −b(s, a), whatever the prior's row of s_T holds")
_THROUGH_THE_TERMINAL = Mistake(_through_the_terminal,
                                "s_T is terminal: the last target bootstraps nothing, δ = r + F − Q(s, a), whatever "
                                "the table holds in the row of s_T")
_PRIOR_MISTAKES = (_ACTS_ON_Q, _NO_SHAPING, _ALWAYS_SHAPES, _TERMINAL_POTENTIAL, _THROUGH_THE_TERMINAL)


def _where_episode(q, prior, states, actions, rewards, alpha, gamma, lam, shape, look_ahead):
    return (f"for the {len(actions)}-step episode s = {list(map(int, states))}, a = {list(map(int, actions))} "
            f"with α = {alpha:g}, γ = {gamma:g}, λ = {lam:g}, shape={bool(shape)}, look_ahead={bool(look_ahead)}")


_EPISODE_TOLERANCE = Tolerance(rtol=1e-6, atol=1e-7)

prior_q_lambda_episode = Task(
    name="prior_q_lambda_episode",
    reference=episode_by_the_library,
    parameters=("q", "prior", "states", "actions", "rewards", "alpha", "gamma", "lam", "shape", "look_ahead"),
    quantity="Q after the episode",
    where=_where_episode,
    may_change=("q",),  # learning in place is what the exercise describes; the prior must stay as it is
    checks=(
        Check("shaping with the action taken next, acting on Q", shaped_episodes, mistakes=_PRIOR_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
        Check("look-ahead: the cut and a* on Q + b", look_ahead_episodes, mistakes=_PRIOR_MISTAKES,
              tolerance=_EPISODE_TOLERANCE, weight=2.0),
        Check("b(terminal) = 0 even when the prior's row of s_T is not", terminal_prior_not_zero,
              mistakes=_PRIOR_MISTAKES, tolerance=_EPISODE_TOLERANCE, weight=2.0),
        Check("nothing is bootstrapped from the terminal s_T, whatever its row holds", terminal_q_not_zero,
              mistakes=_PRIOR_MISTAKES, tolerance=_EPISODE_TOLERANCE),
        Check("without shaping the prior does not enter the update", plain_q_lambda, mistakes=_PRIOR_MISTAKES,
              tolerance=_EPISODE_TOLERANCE),
    ),
)


# -- demo_potential_table ----------------------------------------------------------------------------------------------


def table_by_the_library(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    """Φᴰ(s, a) for every state s (a row of ``cells``) by the library's Φᴰ, then Φᴰ(terminal, ·) = 0."""
    potential = DemoPotential(np.asarray(demo_cells, dtype=np.float64), np.asarray(demo_actions), sigma, int(n_actions))
    table = potential.values(np.asarray(cells, dtype=np.float64))
    return np.where(np.asarray(terminal, dtype=bool)[:, None], 0.0, table)


def _grid(n_rows, n_cols):
    """The cells (row, col) of a grid, scaled into [0, 1] as the notebook does, and its last cell terminal."""
    rows, cols = np.divmod(np.arange(n_rows * n_cols), n_cols)
    cells = np.column_stack([rows / max(n_rows - 1, 1), cols / max(n_cols - 1, 1)])
    terminal = np.zeros(n_rows * n_cols, dtype=bool)
    terminal[-1] = True
    return cells, terminal


def several_widths(rng):
    """A demonstrated path along the top row and down the last column, with several σ (many distances each)."""
    cases = []
    cells, terminal = _grid(3, 4)
    path = np.array([0, 1, 2, 3, 7])  # ends next to the terminal cell 11, so Φᴰ(11, ·) would not be 0
    moves = np.array([1, 1, 1, 2, 2])  # right, right, right, down, down
    for sigma in (0.05, 0.2, 0.5):
        cases.append((cells, cells[path], moves, sigma, 4, terminal))
    return cases


def action_never_demonstrated(rng):
    """Only actions 1 and 2 are demonstrated: the columns of the other actions are 0."""
    cells, terminal = _grid(2, 5)
    demo = rng.choice(len(cells) - 1, 4, replace=False)
    return [(cells, cells[demo], np.array([1, 2, 1, 2]), round(float(sigma), 2), 4, terminal)
            for sigma in rng.uniform(0.05, 0.5, 2)]


def random_demonstrations(rng):
    """Random demonstrations (a state may be demonstrated with two actions) on grids of several sizes."""
    cases = []
    for n_rows, n_cols, n_samples in ((4, 4, 6), (5, 10, 12), (1, 10, 5)):
        cells, terminal = _grid(n_rows, n_cols)
        demo = rng.integers(0, len(cells), n_samples)
        cases.append((cells, cells[demo], rng.integers(0, 4, n_samples), round(float(rng.uniform(0.02, 0.3)), 3), 4,
                      terminal))
    return cases


def _ignores_the_action(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    nearest = table_by_the_library(cells, demo_cells, np.zeros(len(demo_actions), dtype=int), sigma, 1, terminal)
    return np.repeat(nearest, int(n_actions), axis=1)


def _terminal_kept(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    return table_by_the_library(cells, demo_cells, demo_actions, sigma, n_actions, np.zeros(len(cells), dtype=bool))


def _sum_over_samples(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    table = np.zeros((len(cells), int(n_actions)))
    for sample, action in zip(np.asarray(demo_cells), np.asarray(demo_actions)):
        table[:, int(action)] += table_by_the_library(cells, sample[np.newaxis], [0], sigma, 1, terminal)[:, 0]
    return table


_TABLE_MISTAKES = (
    Mistake(lambda cells, demo_cells, demo_actions, sigma, n_actions, terminal:
            table_by_the_library(cells, demo_cells, demo_actions, sigma**2, n_actions, terminal), SIGMA_IS_A_VARIANCE),
    Mistake(_ignores_the_action, "Φᴰ(s, a) takes the max over the samples demonstrated *with action a* only; an "
                                 "action never demonstrated has Φᴰ(s, a) = 0"),
    Mistake(_terminal_kept, "the potential of a terminal state is 0: set the rows where `terminal` is True to 0"),
    Mistake(_sum_over_samples, "Φᴰ(s, a) is the largest similarity to a sample of action a, not the sum over them"),
)


def _where_table(cells, demo_cells, demo_actions, sigma, n_actions, terminal):
    return f"for {len(cells)} states, {len(demo_cells)} demonstrated samples, σ = {sigma:g}"


demo_potential_table = Task(
    name="demo_potential_table",
    reference=table_by_the_library,
    parameters=("cells", "demo_cells", "demo_actions", "sigma", "n_actions", "terminal"),
    quantity="Φᴰ table",
    where=_where_table,
    checks=(
        Check("a demonstrated path, several σ, the terminal cell next to it", several_widths,
              mistakes=_TABLE_MISTAKES, tolerance=Tolerance(rtol=1e-6, atol=1e-9), weight=2.0),
        Check("an action never demonstrated has Φᴰ = 0", action_never_demonstrated, mistakes=_TABLE_MISTAKES,
              tolerance=Tolerance(rtol=1e-6, atol=1e-9)),
        Check("random demonstrations on grids of several sizes", random_demonstrations, mistakes=_TABLE_MISTAKES,
              tolerance=Tolerance(rtol=1e-6, atol=1e-9)),
    ),
)
