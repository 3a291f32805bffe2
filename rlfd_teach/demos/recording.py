"""Recording a demonstrator: run its policy in the environment and keep every (s, a).

Section 5.1, footnote 3: "The demonstrations include 5% random moves": at every step,
with probability ``random_move_prob``, a uniformly random action replaces the
demonstrator's, and the demonstration records the action actually taken.

Randomness comes from one ``seed``: ``numpy.random.SeedSequence(seed)`` spawns one
stream for the environment's resets and one for the random moves (a random
demonstrator brings its own seed, see :class:`~rlfd_teach.demos.RandomPolicy`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from itertools import islice

import gymnasium
import numpy as np

from ..validation import check_int, check_probability
from .demonstration import Demonstration

Policy = Callable[[np.ndarray], int]

#: The paper's share of random moves in a demonstration: "The demonstrations include 5% random moves"
#: (footnote 3), in Cart Pole and in Mario alike.
PAPER_RANDOM_MOVE_PROB = 0.05


def record(env_or_domain, policy: Policy, n_steps: int, random_move_prob: float = PAPER_RANDOM_MOVE_PROB, *,
           seed: int,
           demonstrator: str | None = None) -> Demonstration:
    """Record a contiguous demonstration of exactly ``n_steps`` state-action pairs.

    When an episode ends (the pole falls or the step cap is reached) the environment
    is reset and recording goes on; ``episode_starts`` marks where each episode begins.

    Parameters
    ----------
    env_or_domain : gymnasium.Env, str or domain
        A Gymnasium env with a ``Discrete`` action space, a registered env id, or a
        domain object with ``make_env()``, ``name`` and ``n_actions``.  An env we
        create is closed afterwards; an env you pass stays open.
    policy : callable
        ``policy(observation) -> action``, the demonstrator.
    n_steps : int >= 1
        Length of the demonstration.
    random_move_prob : float in [0, 1], default 0.05
        Probability of replacing the demonstrator's action by a uniformly random one.
    seed : int >= 0
        Seeds the environment's resets and the random moves.
    demonstrator : str, optional
        Name stored in the metadata; by default the policy's ``name`` attribute or
        its function name.

    Returns
    -------
    Demonstration
        Raw states, the actions actually taken, episode starts and metadata.

    Examples
    --------
    >>> import gymnasium
    >>> from rlfd_teach.demos import hand_coded_cartpole, record
    >>> env = gymnasium.make("CartPole-v1", sutton_barto_reward=True, max_episode_steps=500)
    >>> demo = record(env, hand_coded_cartpole, n_steps=128, seed=0)
    >>> len(demo), demo.demonstrator, demo.random_move_prob
    (128, 'hand_coded_cartpole', 0.05)
    """
    n_steps = check_int("n_steps", n_steps, 1)
    random_move_prob = check_probability("random_move_prob", random_move_prob, hint="the paper uses 0.05")
    seed = check_int("seed", seed, 0)
    with _opened(env_or_domain) as (env, domain, n_actions):
        steps = list(islice(_play(env, policy, n_actions, random_move_prob, seed), n_steps))
    states = np.array([observation for observation, _, _ in steps], dtype=np.float64)
    actions = np.array([action for _, action, _ in steps], dtype=np.int64)
    ended = [i + 1 for i, (_, _, done) in enumerate(steps[:-1]) if done]
    return Demonstration(
        states=states,
        actions=actions,
        n_actions=n_actions,
        episode_starts=np.array([0, *ended], dtype=np.int64),
        domain=domain,
        demonstrator=demonstrator or _name_of(policy),
        seed=seed,
        random_move_prob=random_move_prob,
    )


def episode_lengths(env_or_domain, policy: Policy, n_episodes: int, random_move_prob: float = 0.0, *,
                    seed: int) -> np.ndarray:
    """The number of steps of each of ``n_episodes`` episodes of ``policy``.

    In Cart Pole this is the number of steps the pole stayed up (at most the cap),
    the paper's performance measure.  Same randomness as :func:`record`.

    Returns
    -------
    ndarray of int64, shape (n_episodes,)
    """
    n_episodes = check_int("n_episodes", n_episodes, 1)
    random_move_prob = check_probability("random_move_prob", random_move_prob)
    seed = check_int("seed", seed, 0)
    lengths = np.zeros(n_episodes, dtype=np.int64)
    with _opened(env_or_domain) as (env, _, n_actions):
        episode = 0
        for _, _, done in _play(env, policy, n_actions, random_move_prob, seed):
            lengths[episode] += 1
            if done:
                episode += 1
                if episode == n_episodes:
                    break
    return lengths


def _play(env: gymnasium.Env, policy: Policy, n_actions: int, random_move_prob: float,
          seed: int) -> Iterator[tuple[np.ndarray, int, bool]]:
    """Endless (observation, action taken, episode ended) triples, resetting after each episode."""
    reset_seeds, move_seeds = np.random.SeedSequence(seed).spawn(2)
    moves = np.random.default_rng(move_seeds)
    observation, _ = env.reset(seed=int(reset_seeds.generate_state(1)[0]))
    step = 0
    while True:
        action = _checked_action(policy(observation), n_actions, step)
        if moves.random() < random_move_prob:
            action = int(moves.integers(n_actions))
        next_observation, _, terminated, truncated, _ = env.step(action)
        done = terminated or truncated
        yield _as_state(observation), action, done
        observation = env.reset()[0] if done else next_observation
        step += 1


def _as_state(observation) -> np.ndarray:
    try:
        state = np.array(observation, dtype=np.float64)
    except (TypeError, ValueError):
        state = None
    if state is None or state.ndim != 1:
        raise TypeError(
            f"demonstrations store each observation as a flat vector of numbers (got {type(observation).__name__}); "
            "use an env whose observations are arrays, e.g. MiniMario with observation='abstract'"
        )
    return state


def _checked_action(action, n_actions: int, step: int) -> int:
    if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)) or not 0 <= action < n_actions:
        raise ValueError(
            f"the policy returned {action!r} at step {step}; a policy must return an int action in 0 .. {n_actions - 1}"
        )
    return int(action)


@contextmanager
def _opened(env_or_domain):
    """Yield (env, domain name, number of actions); close the env if we made it."""
    if isinstance(env_or_domain, gymnasium.Env):
        env, owned = env_or_domain, False
        name = env.spec.id if env.spec is not None else type(env.unwrapped).__name__
        n_actions = None
    elif isinstance(env_or_domain, str):
        env, owned, name, n_actions = gymnasium.make(env_or_domain), True, env_or_domain, None
    elif all(hasattr(env_or_domain, attribute) for attribute in ("make_env", "name", "n_actions")):
        env, owned = env_or_domain.make_env(), True
        name, n_actions = env_or_domain.name, env_or_domain.n_actions
    else:
        raise TypeError(
            f"env_or_domain must be a gymnasium.Env, a registered env id or a domain with make_env(), name and "
            f"n_actions (got {env_or_domain!r})"
        )
    try:
        space = env.action_space
        if not isinstance(space, gymnasium.spaces.Discrete) or space.start != 0:
            raise ValueError(f"demonstrations need a Discrete action space starting at 0 (got {space} for {name})")
        if n_actions is not None and n_actions != space.n:
            raise ValueError(f"the domain {name!r} says n_actions={n_actions} but its env has {space.n} actions")
        yield env, name, int(space.n)
    finally:
        if owned:
            env.close()


def _name_of(policy) -> str:
    return getattr(policy, "name", None) or getattr(policy, "__name__", None) or type(policy).__name__
