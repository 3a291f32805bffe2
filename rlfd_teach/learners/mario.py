"""Tabular Watkins's Q(λ) on MiniMario, with the paper's prior b(s, a) (section 5.2).

The game's compiled step (:func:`rlfd_teach.domains.mario.engine.step`) and the
paper's state abstraction (:func:`~rlfd_teach.domains.mario.abstraction.abstract_index`,
7072 states) composed with the tabular primitives (the same replacing traces, ε-greedy
and target-action rule) and the one prior step :mod:`rlfd_teach.priors.prior_step`.
One learning step, next to Sutton & Barto's Figure 7.14::

    take a, observe r and the game's next state; s' ← abstract_index(game)
    v ← Q(s', ·)  (+ b(s', ·) with look-ahead advice)         (the values the agent acts on)
    a' ← ε-greedy(v);  a* ← argmax v  (a* = a' when a' ties)
    δ ← r + γ Q(s', a*) − Q(s, a)       (Q(s', ·) = 0 when the game is won or lost)
    δ ← δ + γ b(s', a'') − b(s, a)      (shaping only; a'' = a* or a'; b(terminal, ·) = 0)
    e(s, a) ← 1;  Q ← Q + αδe
    e ← γλe if a' = a*, else e ← 0

*Initialising* is Q₀ = b (section 3: "Q₀(s, a) = Φᴰ(s, a)"), done by the caller
before the first episode (:func:`~rlfd_teach.priors.prior_step.initial_q_table`).
A win or a death *terminates* the episode; the time-out *truncates* it: its last
update still bootstraps from s', because the clock is not part of the state and the
game itself would go on.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..domains.mario import engine
from ..domains.mario.abstraction import abstract_index
from ..domains.mario.levels import Level
from ..methods import PriorUse
from ..priors.prior_step import acting_values_into, shaped_target
from .policy import epsilon_greedy, is_greedy, target_action
from .traces import Traces, apply_traces, clear_traces, visit


@njit(cache=True)
def mario_q_lambda(level: Level, q: np.ndarray, prior: np.ndarray, traces: Traces, use: PriorUse, learn: bool,
                   alpha: float, gamma: float, epsilon: float, n_episodes: int, seed: int,
                   points_out: np.ndarray, ticks_out: np.ndarray) -> None:
    """Play ``n_episodes`` of ``level``, learning the Q-table ``q`` (7072 × 12) in place.

    Parameters
    ----------
    level : Level
        The level, replayed from its start every episode.
    q : ndarray (n_states, n_actions)
        Q(s, a), already initialised (zeros, or the prior when ``use.initialise``).
    prior : ndarray (n_states, n_actions)
        b(s, a) as a table (zeros for plain RL).
    traces : Traces
        ``make_traces(n_actions, n_states, 1, γλ, level.time_limit)``; λ lives in their decay.
    use : PriorUse
        Whether to shape, with which a', and whether to act on Q + b.
    learn : bool
        ``False`` only acts (how the LfD policy and evaluations run).
    alpha, gamma, epsilon : float
    n_episodes, seed : int
        The kernel calls ``np.random.seed(seed)`` once.
    points_out, ticks_out : ndarray (n_episodes,)
        Receive each episode's points (the undiscounted return, without F) and length in ticks.
    """
    np.random.seed(seed)
    n_actions = q.shape[1]
    values = np.empty(n_actions)
    visited = np.empty(1, np.int64)
    for episode in range(n_episodes):
        clear_traces(traces)
        game = engine.new_game(level)
        state = abstract_index(game)
        action = epsilon_greedy(acting_values_into(q[state], prior[state], use, values), epsilon)
        for tick in range(level.time_limit):  # the time-out ends every episode by then
            reward, terminated, truncated = engine.step(level, game, action)
            next_state = abstract_index(game)
            next_action = best = 0
            if not terminated:
                acting_values_into(q[next_state], prior[next_state], use, values)
                next_action = epsilon_greedy(values, epsilon)
                best = target_action(values, next_action)
            keep_traces = not terminated and is_greedy(values, next_action)
            if learn:
                target = shaped_target(reward, gamma, terminated, q[next_state], prior[state, action],
                                       prior[next_state], next_action, best, use)
                visited[0] = state
                visit(traces, visited, action)
                # traces store weights as [action, feature]; Q[s, a] is q.T[a, s]
                apply_traces(traces, q.T, alpha * (target - q[state, action]))
            if terminated or truncated:
                break
            if not keep_traces:
                clear_traces(traces)
            state, action = next_state, next_action
        points_out[episode] = game.game[engine.SCORE]  # the sum of the episode's rewards
        ticks_out[episode] = game.game[engine.TICK]
