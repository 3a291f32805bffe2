"""Tabular Q-learning and Watkins's Q(λ), to be read next to Sutton & Barto's boxed pseudo-code.

Watkins's Q(λ) with replacing traces (Sutton & Barto 1998, Figure 7.14; 2018, section 12.10),
with the paper's prior b(s, a) (Brys et al. 2015, section 3)::

    Initialise Q(s, a) = 0, or Q₀(s, a) = b(s, a) when initialising       (initial_q_table)
    Repeat (for each episode):
        e ← 0;  initialise s;  a ← ε-greedy(v(s, ·))                      (run_episodes)
        Repeat (for each step of the episode):
            take a, observe r, s'                                          (sample_step)
            a' ← ε-greedy(v(s', ·))
            a* ← argmax_b v(s', b)   (a* ← a' if a' ties for the max)      (bootstrap_action)
            δ ← r + F + γ Q(s', a*) − Q(s, a)                              (td_error)
                with F = γ b(s', a') − b(s, a) when shaping                (shaped_target)
            e(s, a) ← 1                                                    (replacing trace)
            For all s, a:  Q(s, a) ← Q(s, a) + α δ e(s, a)
                           e(s, a) ← γλ e(s, a) if a' = a*, else 0        (the cut)
            s ← s';  a ← a'
        until s is terminal (Q(terminal, ·) = 0, b(terminal, ·) = 0)

where v = Q, or v = Q + b with look-ahead advice (acting_values).  One-step Q-learning
(paper, section 2.1; Sutton & Barto 2018, section 6.5) is the same loop without traces:
Q(s, a) ← Q(s, a) + α δ.  With λ = 0 the two coincide exactly.

The learning step of each algorithm is one kernel -- :func:`q_learning_update` and
:func:`q_lambda_update` -- built from :func:`td_error`, the replacing traces of
:mod:`rlfd_teach.learners.traces` (a tabular state is a binary feature vector with one
active feature, its index; traces that fell below 1e-8 are dropped, which is the only
departure from the box) and the prior step shared by every learner,
:mod:`rlfd_teach.priors.prior_step` (initialisation, acting values, shaped target).
:func:`run_episodes` is the agent-environment loop over a gridworld; another domain
composes the same pieces with its own step function, e.g.::

    @njit(cache=True)
    def my_episodes(env, q, prior, params, use, traces, n_episodes, max_steps, seed):
        np.random.seed(seed)
        for episode in range(n_episodes):
            clear_traces(traces)
            state = my_reset(env)
            action = epsilon_greedy(acting_values(q, prior, use, state), params.epsilon)
            for t in range(max_steps):
                next_state, reward, terminal = my_step(env, state, action)
                next_action = -1 if terminal else epsilon_greedy(acting_values(q, prior, use, next_state),
                                                                 params.epsilon)
                q_lambda_update(q, traces, prior, params, use, state, action, reward,
                                next_state, next_action, terminal)
                if terminal:
                    break
                state, action = next_state, next_action

with ``traces = make_traces(n_actions, n_states, 1, gamma * lam, max_steps)``,
``params = TabularParams(alpha, 0.0, gamma, epsilon)`` and ``use = prior_use(...)``
(:func:`rlfd_teach.methods.prior_use`).

Off-policy shaping: F needs the next action a', and Q(λ) learns about the greedy policy
while it follows ε-greedy, so the paper leaves open which a' enters F.
``next_action="taken"`` uses the action actually taken next (Wiewiora's look-ahead
advice), ``"greedy"`` uses a*, the action the target bootstraps from.  For a state
potential b(s, a) = Φ(s) the two agree, and shaping is exactly Ng's F = γΦ(s') − Φ(s):
the learned Q tends to Q* − Φ(s), with the same greedy policy.  For a state-action
prior neither rule keeps that guarantee for an agent that acts greedily on its own Q --
Wiewiora's look-ahead advice is policy-invariant only when actions are chosen on
Q + b (``look_ahead=True``) -- and the learned policy can be sub-optimal
(``tests/test_shaping_theory.py``).

References
----------
Sutton, R. S. & Barto, A. G. (1998). *Reinforcement Learning: An Introduction*, Figure 7.14.
Sutton, R. S. & Barto, A. G. (2018). *Reinforcement Learning: An Introduction*, 2nd ed., sections 6.5, 12.10.
Watkins, C. J. C. H. & Dayan, P. (1992). Q-learning. *Machine Learning* 8, 279-292.
Wiewiora, E. (2003). Potential-based shaping and Q-value initialization are equivalent. *JAIR* 19, 205-208.
Wiewiora, E., Cottrell, G. & Elkan, C. (2003). Principled methods for advising reinforcement learning agents. ICML.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..domains.gridworld import TabularMDP, as_mdp, sample_start, sample_step
from ..methods import PriorUse, prior_use
from ..priors.prior_step import acting_values_into, initial_q_table, shaped_target
from ..validation import check_array, check_int, check_interval
from .parameters import check_learning_parameters
from .policy import epsilon_greedy, is_greedy, target_action
from .traces import Traces, apply_traces, clear_traces, make_traces, visit


class TabularParams(NamedTuple):
    """The learning parameters a tabular kernel reads (λ lives in the traces' decay (γλ)^k).

    How the prior enters is a separate :class:`~rlfd_teach.methods.PriorUse`.

    Attributes
    ----------
    alpha : float
        Step size α (the first step size when decaying).
    alpha_decay : float
        ω of the decaying step size α / n(s, a)^ω (Q-learning only; 0 = constant α).
    gamma : float
        Discount factor γ.
    epsilon : float
        Exploration probability of ε-greedy.
    """

    alpha: float
    alpha_decay: float
    gamma: float
    epsilon: float


class TabularResult(NamedTuple):
    """What a tabular learner returns.

    Attributes
    ----------
    q : ndarray, shape (n_states, n_actions)
        The learned Q(s, a) after the last episode.
    returns : ndarray, shape (n_episodes,)
        Undiscounted sum of the environment's rewards of each episode (without F).
    steps : ndarray of int, shape (n_episodes,)
        Number of steps of each episode (``max_steps`` when it was truncated).
    """

    q: np.ndarray
    returns: np.ndarray
    steps: np.ndarray


# --------------------------------------------------------------------------- primitives


@njit(cache=True)
def acting_values(q: np.ndarray, prior: np.ndarray, use: PriorUse, state: int) -> np.ndarray:
    """The values the agent acts on in s: Q(s, ·), or Q(s, ·) + b(s, ·) with look-ahead advice (a new array)."""
    return acting_values_into(q[state], prior[state], use, np.empty(q.shape[1]))


@njit(cache=True)
def bootstrap_action(q: np.ndarray, prior: np.ndarray, use: PriorUse, next_state: int, next_action: int) -> int:
    """a* = argmax_b of the acting values in s', and a* = a' when a' ties for the max (Figure 7.14)."""
    return target_action(acting_values(q, prior, use, next_state), next_action)


@njit(cache=True)
def td_error(q: np.ndarray, prior: np.ndarray, params: TabularParams, use: PriorUse, state: int, action: int,
             reward: float, next_state: int, next_action: int, terminal: bool) -> float:
    """δ = r + F + γ Q(s', a*) − Q(s, a), with Q(s', ·) = 0 when s' is terminal (paper, section 2.1).

    The target is :func:`~rlfd_teach.priors.prior_step.shaped_target`: F = γ b(s', a') − b(s, a)
    when ``use.shape``, else 0.  Call it before Q changes.
    """
    best = 0 if terminal else bootstrap_action(q, prior, use, next_state, next_action)
    target = shaped_target(reward, params.gamma, terminal, q[next_state], prior[state, action], prior[next_state],
                           next_action, best, use)
    return target - q[state, action]


@njit(cache=True)
def q_learning_update(q: np.ndarray, visits: np.ndarray, prior: np.ndarray, params: TabularParams, use: PriorUse,
                      state: int, action: int, reward: float, next_state: int, next_action: int,
                      terminal: bool) -> None:
    """One Q-learning step: Q(s, a) ← Q(s, a) + α_n δ, with α_n = α / n(s, a)^ω.

    ``visits[s, a]`` counts n(s, a), the visits including this one; with ω = 0 the step
    size is the constant α.  ``next_action`` only matters for shaping (F needs a').
    """
    delta = td_error(q, prior, params, use, state, action, reward, next_state, next_action, terminal)
    visits[state, action] += 1
    # float(n) ** ω is C's pow() both compiled and interpreted (NumPy's integer power rounds differently)
    step_size = params.alpha / float(visits[state, action]) ** params.alpha_decay
    q[state, action] += step_size * delta


@njit(cache=True)
def q_lambda_update(q: np.ndarray, traces: Traces, prior: np.ndarray, params: TabularParams, use: PriorUse,
                    state: int, action: int, reward: float, next_state: int, next_action: int,
                    terminal: bool) -> None:
    """One step of Watkins's Q(λ): δ, e(s, a) ← 1, Q ← Q + αδe, then decay the traces or cut them.

    The cut is decided on the acting values before this step's update, as in Figure 7.14:
    traces survive (decayed by γλ) only when a' is greedy, a' = a*.  On a terminal s' they
    are cleared.
    """
    keep_traces = not terminal and is_greedy(acting_values(q, prior, use, next_state), next_action)
    delta = td_error(q, prior, params, use, state, action, reward, next_state, next_action, terminal)
    # A tabular state is a binary feature vector whose one active feature is s; the traces
    # module stores weights as [action, feature], so Q[s, a] is its weights q.T[a, s].
    visit(traces, np.full(1, state), action)
    apply_traces(traces, q.T, params.alpha * delta)
    if not keep_traces:
        clear_traces(traces)


@njit(cache=True)
def run_episodes(mdp: TabularMDP, q: np.ndarray, prior: np.ndarray, params: TabularParams, use: PriorUse,
                 traces: Traces, n_episodes: int, max_steps: int, seed: int, use_traces: bool):
    """Run ``n_episodes`` on ``mdp``, learning ``q`` in place: Q(λ) with ``use_traces``, else Q-learning.

    An episode that reaches ``max_steps`` is truncated: its last update still bootstraps from s'.

    Returns
    -------
    returns : ndarray, shape (n_episodes,)
        Undiscounted sum of R of each episode (the environment's reward, without F).
    steps : ndarray of int64, shape (n_episodes,)
    """
    np.random.seed(seed)
    visits = np.zeros(q.shape, dtype=np.int64)
    returns = np.zeros(n_episodes)
    steps = np.zeros(n_episodes, dtype=np.int64)
    for episode in range(n_episodes):
        clear_traces(traces)
        state = sample_start(mdp)
        action = epsilon_greedy(acting_values(q, prior, use, state), params.epsilon)
        for t in range(max_steps):
            next_state, reward, terminal = sample_step(mdp, state, action)
            next_action = -1 if terminal else epsilon_greedy(acting_values(q, prior, use, next_state), params.epsilon)
            if use_traces:
                q_lambda_update(q, traces, prior, params, use, state, action, reward, next_state, next_action,
                                terminal)
            else:
                q_learning_update(q, visits, prior, params, use, state, action, reward, next_state, next_action,
                                  terminal)
            returns[episode] += reward
            steps[episode] = t + 1
            if terminal:
                break
            state, action = next_state, next_action
    return returns, steps


# --------------------------------------------------------------------------- public wrappers


def _learn(mdp, *, alpha, alpha_decay, gamma, epsilon, lam, n_episodes, seed, prior, initialise, shape,
           next_action, look_ahead, max_steps, use_traces) -> TabularResult:
    """Validate the arguments of :func:`run_q_learning` / :func:`run_q_lambda` and run the kernel."""
    mdp = as_mdp(mdp)
    n_states, n_actions = mdp.transition.shape[:2]
    gamma = mdp.gamma if gamma is None else gamma
    check_learning_parameters(alpha, gamma, epsilon, lam)
    alpha_decay = check_interval("alpha_decay", alpha_decay, 0.0, 1.0,
                                 hint="alpha_decay is ω of the step size α / n(s, a)^ω; 0 keeps α constant, "
                                      "ω ∈ (0.5, 1] satisfies the convergence conditions")
    n_episodes = check_int("n_episodes", n_episodes, low=1)
    seed = check_int("seed", seed, low=0, high=2**32 - 1, hint="seed feeds np.random.seed")
    max_steps = check_int("max_steps", max_steps, low=1, hint="max_steps truncates an episode")
    use = prior_use(initialise=initialise, shape=shape, next_action=next_action, look_ahead=look_ahead)
    if prior is None:
        if use.initialise or use.shape:
            raise ValueError("initialise=True or shape=True needs a prior b(s, a); pass prior=<array of shape "
                             f"({n_states}, {n_actions})> or set initialise=shape=False")
        prior = np.zeros((n_states, n_actions))
    else:
        prior = check_array("prior", prior, shape=(n_states, n_actions), hint="prior is b(s, a), one value per "
                            "state and action")
        if not (use.initialise or use.shape):
            raise ValueError("a prior was given but initialise=shape=False, so it would be ignored; "
                             "set initialise=True (Q₀ = b) and/or shape=True (F = γ b(s', a') − b(s, a))")
        prior = np.where(mdp.terminal[:, None], 0.0, prior)  # b(terminal, ·) = 0
    q = initial_q_table(prior, use)
    params = TabularParams(alpha=float(alpha), alpha_decay=alpha_decay, gamma=float(gamma), epsilon=float(epsilon))
    traces = make_traces(n_actions, n_states, 1, float(gamma) * float(lam), max_steps)
    returns, steps = run_episodes(mdp, q, prior, params, use, traces, n_episodes, max_steps, seed, use_traces)
    return TabularResult(q=q, returns=returns, steps=steps)


def run_q_lambda(mdp, *, alpha: float, epsilon: float, lam: float, n_episodes: int, seed: int,
                 gamma: float | None = None, prior=None, initialise: bool = False, shape: bool = False,
                 next_action: str = "taken", look_ahead: bool = False, max_steps: int = 1000) -> TabularResult:
    """Watkins's Q(λ) with replacing traces on a tabular MDP (see the module docstring for the loop).

    Parameters
    ----------
    mdp : TabularMDP or Gridworld
    alpha : float
        Step size α > 0 (constant).
    epsilon : float
        ε ∈ [0, 1] of ε-greedy exploration (random tie-breaking).
    lam : float
        Trace decay λ ∈ [0, 1].
    n_episodes : int
    seed : int
        Seed of the kernel's ``np.random`` stream, in [0, 2³² − 1].
    gamma : float, optional
        Discount factor γ ∈ (0, 1]; the MDP's γ by default.
    prior : array_like, shape (n_states, n_actions), optional
        The prior b(s, a); b(terminal, ·) is taken as 0.
    initialise : bool
        Q₀(s, a) = b(s, a) (paper, section 3).
    shape : bool
        Add F = γ b(s', a') − b(s, a) to every reward (paper, section 3).
    next_action : {"taken", "greedy"}
        Which a' enters F: the action taken next, or the greedy a*.
    look_ahead : bool
        Act (and pick a*) on Q + b instead of Q: Wiewiora et al. (2003)'s look-ahead
        advice, which keeps the optimal policy with a state-action prior; needs ``shape``.
    max_steps : int
        Episodes are truncated after this many steps (the last update bootstraps).

    Returns
    -------
    TabularResult

    Examples
    --------
    >>> from rlfd_teach.domains.gridworld import make_gridworld
    >>> result = run_q_lambda(make_gridworld("corridor"), alpha=0.5, epsilon=0.1, lam=0.9, n_episodes=20, seed=0)
    >>> result.q.shape, result.steps.shape
    ((10, 4), (20,))
    """
    return _learn(mdp, alpha=alpha, alpha_decay=0.0, gamma=gamma, epsilon=epsilon, lam=lam, n_episodes=n_episodes,
                  seed=seed, prior=prior, initialise=initialise, shape=shape, next_action=next_action,
                  look_ahead=look_ahead, max_steps=max_steps, use_traces=True)


def run_q_learning(mdp, *, alpha: float, epsilon: float, n_episodes: int, seed: int, gamma: float | None = None,
                   alpha_decay: float = 0.0, prior=None, initialise: bool = False, shape: bool = False,
                   next_action: str = "taken", look_ahead: bool = False, max_steps: int = 1000) -> TabularResult:
    """One-step Q-learning, Q(s, a) ← Q(s, a) + α δ (paper, section 2.1), on a tabular MDP.

    Parameters are those of :func:`run_q_lambda` without λ, plus

    alpha_decay : float
        ω ∈ [0, 1] of the step size α_n(s, a) = α / n(s, a)^ω, n(s, a) the number of
        updates of (s, a) so far.  0 keeps α constant; ω ∈ (0.5, 1] meets the conditions
        Σ α_n = ∞, Σ α_n² < ∞ under which Q-learning converges to Q* (Watkins & Dayan 1992;
        Even-Dar & Mansour 2003 show ω < 1 converges much faster than 1/n).

    Returns
    -------
    TabularResult

    Examples
    --------
    >>> from rlfd_teach.domains.gridworld import make_gridworld
    >>> result = run_q_learning(make_gridworld("corridor"), alpha=0.5, epsilon=0.1, n_episodes=20, seed=0)
    >>> int(result.steps[0]) >= 9
    True
    """
    return _learn(mdp, alpha=alpha, alpha_decay=alpha_decay, gamma=gamma, epsilon=epsilon, lam=0.0,
                  n_episodes=n_episodes, seed=seed, prior=prior, initialise=initialise, shape=shape,
                  next_action=next_action, look_ahead=look_ahead, max_steps=max_steps, use_traces=False)
