"""The paper's Cart Pole demonstrator: an RL agent that learned a near-optimal policy.

Footnote 3 of the paper: "The demonstrator is an RL agent that learned a
near-optimal policy with the same setup as the RL baseline agent. The
demonstrations include 5% random moves."  We train plain Q(λ) with the paper's
parameters, seed after seed, until the greedy policy of a trained agent balances
the pole for at least ``target_fraction`` of the step cap on average over
``eval_episodes`` greedy episodes.  Training is deterministic and its result is
cached on disk, so every run of the course uses the same demonstrator.  The 5%
random moves are added when recording (:func:`rlfd_teach.demos.record`).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..domains.cartpole import SPEC, CartPoleSpec, normalise
from ..experiments import cache as result_cache
from ..experiments.cartpole import make_agent
from ..experiments.trial import make_trial
from ..learners.config import PAPER_LEARNER, TileCodedQLambda
from ..methods import rl
from ..provenance import code_digest
from ..tiles import TileCoder, active_tiles, make_tile_coder


@dataclasses.dataclass(frozen=True, eq=False)
class GreedyLinearPolicy:
    """``policy(observation) -> argmax_a θ[a]ᵀφ(s)``, a trained tile-coded agent acting greedily."""

    weights: np.ndarray
    coder: TileCoder
    name: str = "near_optimal_rl_cartpole"
    training: dict = dataclasses.field(default_factory=dict)

    def __call__(self, observation) -> int:
        """The greedy action of the trained Q(λ) agent for ``observation``."""
        tiles = active_tiles(self.coder, normalise(observation))
        return int(np.argmax(self.weights[:, tiles].sum(axis=1)))


def train_cartpole_demonstrator(seed: int = 0, env: CartPoleSpec = SPEC,
                                learner: TileCodedQLambda = PAPER_LEARNER["cartpole"], n_episodes: int = 1000,
                                eval_episodes: int = 100, target_fraction: float = 0.99,
                                max_attempts: int = 20) -> GreedyLinearPolicy:
    """Train Q(λ) agents (seeds ``seed``, ``seed + 1``, ...) until one is near-optimal; cached.

    "The same setup as the RL baseline agent" (footnote 3): the paper's learner on the paper's
    episodes.  Returns the first agent whose greedy policy averages at least
    ``target_fraction · max_steps`` steps over ``eval_episodes`` evaluation episodes.
    """
    config = {"what": "cartpole-rl-demonstrator", "seed": seed, "env": dataclasses.asdict(env),
              "env semantics": env.semantics, "learner": dataclasses.asdict(learner), "n_episodes": n_episodes,
              "eval_episodes": eval_episodes, "target_fraction": target_fraction, "max_attempts": max_attempts}
    key = result_cache.config_key(config, code_digest(__name__))
    coder = make_tile_coder(4, learner.n_tilings, learner.tiles_per_dim)
    expected = {"weights": (2, coder.n_features), "attempt": (), "eval_mean": ()}
    stored = result_cache.load(key, expected)
    if stored is None:
        for attempt in range(max_attempts):
            agent = make_agent(make_trial("cartpole", rl(), env=env, learner=learner, n_episodes=n_episodes))
            train_seed, eval_seed = np.random.SeedSequence([seed, attempt]).generate_state(2)
            agent.episodes(n_episodes, train_seed)
            eval_mean = agent.episodes(eval_episodes, eval_seed, learn=False, epsilon=0.0).mean()
            if eval_mean >= target_fraction * env.max_steps:
                break
        else:
            raise RuntimeError(f"no near-optimal Cart Pole agent in {max_attempts} attempts "
                               f"(last greedy mean {eval_mean:.1f} steps); raise n_episodes or max_attempts")
        stored = {"weights": agent.weights, "attempt": np.int64(attempt), "eval_mean": np.float64(eval_mean)}
        result_cache.store(key, stored)
    training = {"seed": seed, "attempt": int(stored["attempt"]), "greedy_mean_steps": float(stored["eval_mean"]),
                "n_episodes": n_episodes}
    return GreedyLinearPolicy(weights=stored["weights"], coder=coder, training=training)
