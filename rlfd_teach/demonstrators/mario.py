"""The paper's four MiniMario demonstrators (section 5.2), and single-run demonstrations of them.

"we look at four types of demonstrators, ordered by the quality of their demonstrations":

===================  ===================================================================  ==============
paper                here                                                                  paper's points
===================  ===================================================================  ==============
suboptimal RL agent  :func:`train_rl_demonstrator` ``("suboptimal")``: the paper's Q(λ)       962
                     learner stopped after 100 episodes (a tenth of a learning run)
hand-coded agent     :class:`HandCodedMario`: each tick one of right; right + jump;         1250.4
                     right + jump + run, uniformly at random
human                :class:`SimulatedHuman` -- a *simulated* human, labelled as such       1923.6
                     everywhere (a real one plays :func:`rlfd_teach.widgets.mario_player`
                     and drops in with :func:`replay_points`)
near-optimal RL      :func:`train_rl_demonstrator` ``("near_optimal")``: the best policy      2619.4
                     among checkpoints of 20,000 episodes of the same learner
===================  ===================================================================  ==============

The RL demonstrators "have the same internal representation as the student agent"
(the 7072 abstract states) and act greedily on their Q-table; like the Cart Pole
demonstrator (footnote 3) their demonstrations include 5% random moves.  The
hand-coded agent is random by design; the simulated human by its inconsistency.

"The demonstration consists of a single run in Mario, either ending in death,
time-out or completion of the level": :func:`play_run` plays one episode and
records its (s, a) pairs, s being the six abstract features the learner sees.
A demonstrator sees the whole game (``act(level, game)``), as a human sees the
screen; the RL agents look only at the abstract state.

Examples
--------
>>> from rlfd_teach.demonstrators.mario import HandCodedMario, play_run
>>> from rlfd_teach.domains.mario import SPEC
>>> run = play_run(HandCodedMario(), SPEC.level(), seed=0)
>>> run.demonstration.demonstrator, set(run.demonstration.actions.tolist()) <= {8, 10, 11}
('hand_coded_mario', True)
"""

from __future__ import annotations

import dataclasses
from abc import ABC, abstractmethod
from typing import NamedTuple

import numpy as np

from ..demos.demonstration import Demonstration
from ..demos.recording import PAPER_RANDOM_MOVE_PROB
from ..domains.mario import abstraction, engine
from ..domains.mario.domain import MARIO, SPEC, MarioSpec
from ..domains.mario.levels import Level
from ..domains.mario.render import SCREEN_WIDTH, camera_x
from ..experiments import cache as result_cache
from ..experiments.mario import make_agent
from ..experiments.trial import make_trial
from ..learners.config import PAPER_LEARNER, TabularQLambda
from ..methods import rl
from ..provenance import code_digest
from ..validation import check_choice, check_int, check_interval, check_probability

RIGHT, RIGHT_JUMP, RIGHT_JUMP_RUN = 8, 10, 11  # engine.encode_action(+1, jump, speed)
NONE = 4


class MarioDemonstrator(ABC):
    """A MiniMario demonstrator: ``reset(rng)`` before each run, then ``act(level, game)`` every tick.

    Attributes
    ----------
    name : str
        Stored as the demonstration's ``demonstrator``.
    random_move_prob : float
        Probability with which :func:`play_run` replaces the chosen action by a uniformly random one.
    """

    name: str = "mario_demonstrator"
    random_move_prob: float = 0.0

    def reset(self, rng: np.random.Generator) -> None:
        """Start a run; every random choice of the run is drawn from ``rng``."""
        self.rng = rng

    @abstractmethod
    def act(self, level: Level, game: engine.GameState) -> int:
        """The action (0 .. 11) for the game as it is now."""


class HandCodedMario(MarioDemonstrator):
    """Every tick one of right (8), right + jump (10), right + jump + run (11), uniformly at random.

    Section 5.2: "This agent randomly takes one of three actions in any state: (1) go right,
    (2) go right and jump, and (3) go right, jump and run."
    """

    name = "hand_coded_mario"
    ACTIONS = (RIGHT, RIGHT_JUMP, RIGHT_JUMP_RUN)

    def act(self, level, game) -> int:
        """A uniformly random action among running right, jumping right and jumping right at speed."""
        return self.ACTIONS[int(self.rng.integers(len(self.ACTIONS)))]


@dataclasses.dataclass(eq=False)
class GreedyTabularMario(MarioDemonstrator):
    """Acts greedily on a Q-table over the abstract states (ties broken at random).

    Attributes
    ----------
    q : ndarray (7072, 12)
    name : str
    random_move_prob : float
    training : dict
        How the table was learned.
    """

    q: np.ndarray
    name: str = "rl_mario"
    random_move_prob: float = PAPER_RANDOM_MOVE_PROB
    training: dict = dataclasses.field(default_factory=dict)

    def act(self, level, game) -> int:
        """The greedy action of the Q-table in the current abstract state, ties broken at random."""
        values = self.q[abstraction.abstract_index(game)]
        best = np.flatnonzero(values == values.max())
        return int(best[self.rng.integers(len(best))]) if len(best) > 1 else int(best[0])


# ================================================================================
# The simulated human
# ================================================================================


@dataclasses.dataclass(eq=False)
class SimulatedHuman(MarioDemonstrator):
    """A simulated human player: competent intent, slow responses, pauses, inconsistency.

    The paper: "Humans are very different from the student agent in internal representation
    and capabilities. Humans are less responsive, and often take time to asses the situation
    in this domain, resulting in very inconsistent demonstrations."  This is a model of that
    description, not of any person's play, and it is labelled "simulated human" everywhere.
    Its settings are round numbers in human units, not fitted to a score; a tick is taken as a
    frame of the Mario AI benchmark, 1/24 s (walking at 4 px/tick is then 6 tiles/s, about the
    NES game's pace):

    - **intent** (it sees the screen, not the abstract state): run to the right and jump
      over what is ahead -- a wall (pipe, staircase), a gap, or an enemy; hold the jump key
      while rising, let go of it once falling (so that it can jump again on landing);
    - **slow to respond**: it decides, then keeps that action for a reaction time of
      ``reaction_ticks`` (uniform, 4..8 ticks = 0.17..0.33 s, around the 0.25 s of a
      human's choice reaction) before it decides again.  It anticipates: it jumps if, at the
      speeds it sees now, Mario would come within a margin of 0..2 tiles of a wall, a gap or
      an enemy before its next decision;
    - **assesses the situation**: when a new enemy appears on the screen, it stops and
      watches with probability ``pause_prob`` = 0.5, for ``pause_ticks`` (uniform,
      6..24 ticks = 0.25..1 s);
    - **inconsistent**: the margin is drawn anew at each decision, and so is holding the
      run key (probability ``run_prob`` = 0.5).
    """

    reaction_ticks: tuple = (4, 8)
    pause_prob: float = 0.5
    pause_ticks: tuple = (6, 24)
    margin_tiles: tuple = (0.0, 2.0)
    run_prob: float = 0.5
    name: str = "simulated_human_mario"
    random_move_prob: float = 0.0

    def __post_init__(self):
        for name in ("reaction_ticks", "pause_ticks"):
            low, high = getattr(self, name)
            check_int(f"{name}[0]", low, 1, hint=f"{name} is a (shortest, longest) range of ticks")
            check_int(f"{name}[1]", high, low, hint=f"{name} is a (shortest, longest) range of ticks")
        low, high = self.margin_tiles
        check_interval("margin_tiles[0]", low, 0.0, hint="margin_tiles is a (smallest, largest) range of tiles")
        check_interval("margin_tiles[1]", high, low, hint="margin_tiles is a (smallest, largest) range of tiles")
        check_probability("pause_prob", self.pause_prob)
        check_probability("run_prob", self.run_prob)

    def reset(self, rng) -> None:
        """Forget the last reaction before a new run (and reseed the random moves)."""
        super().reset(rng)
        self.action, self.hold, self.seen = NONE, 0, set()

    def act(self, level, game) -> int:
        """The simulated human's action: hold the last one while reacting, else react to what is ahead."""
        if self.hold > 0:  # still reacting: keep the last action
            self.hold -= 1
            return self.action
        rng = self.rng
        new_enemies = enemies_on_screen(level, game) - self.seen
        self.seen |= new_enemies
        if new_enemies and rng.random() < self.pause_prob:  # stop and look
            self.hold = int(rng.integers(self.pause_ticks[0], self.pause_ticks[1] + 1)) - 1
            self.action = NONE
            return self.action
        self.hold = int(rng.integers(self.reaction_ticks[0], self.reaction_ticks[1] + 1)) - 1
        mario = game.mario
        margin = rng.uniform(*self.margin_tiles) * engine.TILE
        run = int(rng.random() < self.run_prob)
        if mario[engine.ON_GROUND]:
            jump = int(hazard_ahead(level, game, self.hold + 1, margin))
        else:
            jump = int(mario[engine.VY] < 0)
        self.action = int(engine.encode_action(1, jump, run))
        return self.action


def enemies_on_screen(level: Level, game: engine.GameState) -> set:
    """The indices of the living enemies the screen shows (see :func:`~rlfd_teach.domains.mario.render.camera_x`)."""
    left = camera_x(level, game)
    enemies = game.enemies
    return {i for i in range(enemies.shape[0]) if enemies[i, engine.E_STATUS] != engine.DEAD
            and left - engine.ENEMY_WIDTH < enemies[i, engine.E_X] < left + SCREEN_WIDTH}


def hazard_ahead(level: Level, game: engine.GameState, ticks: int, margin: float) -> bool:
    """Tell whether Mario, for ``ticks`` ticks at today's speeds, comes within ``margin`` px of a hazard ahead.

    Hazards are a wall (a solid tile at the height of his body), a gap (no ground under a
    column) and a living enemy on his level, which walks on as it walks now.
    """
    mario, tiles = game.mario, game.tiles
    x, y, vx = int(mario[engine.X]), int(mario[engine.Y]), abs(int(mario[engine.VX]))
    height = engine.SMALL_HEIGHT if mario[engine.MODE] == engine.SMALL else engine.BIG_HEIGHT
    front, feet_row = x + engine.MARIO_WIDTH, (y + height) // engine.TILE
    body_rows = slice(max(y // engine.TILE, 0), max((y + height - 1) // engine.TILE + 1, 0))
    last_col = min(int(front + vx * ticks + margin) // engine.TILE, tiles.shape[1] - 1)
    for col in range(front // engine.TILE, last_col + 1):
        solid = (tiles[:, col] >= engine.FIRST_SOLID) & (tiles[:, col] <= engine.LAST_SOLID)
        if solid[body_rows].any() or not solid[feet_row:].any():
            return True
    enemies = game.enemies
    for i in range(enemies.shape[0]):
        if enemies[i, engine.E_STATUS] == engine.DEAD:
            continue
        speed = engine.WALKER_SPEED if enemies[i, engine.E_KIND] == engine.WALKER else engine.SPIKY_SPEED
        moving = enemies[i, engine.E_DIRECTION] * speed if enemies[i, engine.E_STATUS] == engine.ACTIVE else 0
        gap = enemies[i, engine.E_X] - front
        level_with = abs(int(enemies[i, engine.E_Y]) + engine.ENEMY_HEIGHT - (y + height)) <= 2 * engine.TILE
        if level_with and -engine.ENEMY_WIDTH <= gap <= (vx - moving) * ticks + margin:
            return True
    return False


# ================================================================================
# Playing and recording one run
# ================================================================================
class MarioRun(NamedTuple):
    """One run of a level: its demonstration, the points scored and how it ended."""

    demonstration: Demonstration
    points: float
    outcome: str


def play_run(demonstrator: MarioDemonstrator, level: Level, seed: int,
             random_move_prob: float | None = None) -> MarioRun:
    """Play one episode of ``level`` with ``demonstrator`` and record every (s, a).

    The run ends in a win, a death or the time-out.  ``SeedSequence(seed)`` spawns the
    demonstrator's stream and the stream of random moves: with probability
    ``random_move_prob`` (default: the demonstrator's own) a uniformly random action
    replaces the chosen one, and the demonstration records the action actually taken.

    Parameters
    ----------
    demonstrator : MarioDemonstrator
    level : Level
    seed : int
    random_move_prob : float, optional

    Returns
    -------
    MarioRun
        The demonstration (``domain="mario"``, states = the six abstract features), its points and outcome.
    """
    if not isinstance(demonstrator, MarioDemonstrator):
        raise TypeError(f"demonstrator must be a MarioDemonstrator (got {type(demonstrator).__name__}), "
                        "e.g. HandCodedMario() or SimulatedHuman()")
    if not isinstance(level, Level):
        raise TypeError(f"level must be a Level, e.g. MarioSpec().level() (got {type(level).__name__})")
    seed = check_int("seed", seed, 0)
    random_move_prob = check_probability(
        "random_move_prob", demonstrator.random_move_prob if random_move_prob is None else random_move_prob)
    acting, moving = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    demonstrator.reset(acting)
    game = engine.new_game(level)
    features = np.empty(abstraction.N_FEATURES, np.int64)
    states, actions = [], []
    terminated = truncated = False
    while not (terminated or truncated):
        states.append(abstraction.abstract_features(game, features).copy())
        action = demonstrator.act(level, game)
        if moving.random() < random_move_prob:
            action = int(moving.integers(engine.N_ACTIONS))
        actions.append(action)
        _, terminated, truncated = engine.step(level, game, action)
    demonstration = Demonstration(states=np.array(states, np.float64), actions=np.array(actions, np.int64),
                                  n_actions=engine.N_ACTIONS, domain=MARIO.name, demonstrator=demonstrator.name,
                                  seed=seed, random_move_prob=random_move_prob)
    return MarioRun(demonstration, float(game.game[engine.SCORE]), engine.outcome_name(game))


def demonstrations(demonstrator: MarioDemonstrator, level: Level, n: int, seed: int) -> list[MarioRun]:
    """``n`` distinct single-run demonstrations, run i seeded with ``SeedSequence([seed, i])``."""
    n = check_int("n", n, 1)
    seed = check_int("seed", seed, 0)
    return [play_run(demonstrator, level, int(np.random.SeedSequence([seed, i]).generate_state(1)[0]))
            for i in range(n)]


def mean_points(demonstrator: MarioDemonstrator, level: Level, n_runs: int = 100, seed: int = 0) -> np.ndarray:
    """The points of ``n_runs`` seeded runs (the paper reports each demonstrator's mean)."""
    return np.array([run.points for run in demonstrations(demonstrator, level, n_runs, seed)])


def replay_points(demonstration: Demonstration, level: Level) -> np.ndarray:
    """Replay a demonstration's actions on ``level``: the points of each of its episodes.

    The game is deterministic, so the replayed states must be the recorded ones; if they
    are not, the demonstration was recorded on another level (or edited), and a
    ``ValueError`` says so.  This is how a real human's demonstration from
    :func:`rlfd_teach.widgets.mario_player` is scored.  An episode the player stopped
    before its end counts the points scored so far.
    """
    if not isinstance(demonstration, Demonstration):
        raise TypeError(f"demonstration must be a Demonstration (got {type(demonstration).__name__})")
    if demonstration.n_dims != abstraction.N_FEATURES or demonstration.n_actions != engine.N_ACTIONS:
        raise ValueError(f"a MiniMario demonstration has 6 state variables and 12 actions (got "
                         f"{demonstration.n_dims} and {demonstration.n_actions}); "
                         "record one with play_run or mario_player")
    features = np.empty(abstraction.N_FEATURES, np.int64)
    points = []
    for episode, steps in enumerate(demonstration.episodes()):
        game = engine.new_game(level)
        for i in range(steps.start, steps.stop):
            if not np.array_equal(abstraction.abstract_features(game, features), demonstration.states[i]):
                raise ValueError(f"step {i} (episode {episode}) of the demonstration does not match the level: the "
                                 "replayed state differs from the recorded one, so it was recorded on another level")
            engine.step(level, game, int(demonstration.actions[i]))
        points.append(float(game.game[engine.SCORE]))
    return np.array(points)


# ================================================================================
# The RL demonstrators: the paper's learner, trained on the level (cached)
# ================================================================================
RL_DEMONSTRATORS = {  # kind: (learning episodes, score a checkpoint every ... episodes, name)
    "suboptimal": (100, 100, "suboptimal_rl_mario"),
    "near_optimal": (20_000, 500, "near_optimal_rl_mario"),
}
CHECKPOINT_RUNS = 20


def train_rl_demonstrator(kind: str, env: MarioSpec = SPEC, seed: int = 0, *,
                          learner: TabularQLambda = PAPER_LEARNER["mario"],
                          random_move_prob: float = PAPER_RANDOM_MOVE_PROB) -> GreedyTabularMario:
    """The paper's Q(λ) learner (plain RL) trained on the level of ``env``; deterministic and cached.

    Its checkpoints are scored, and its demonstrations recorded, with ``random_move_prob``
    random moves (the paper's 5%, footnote 3: the same ε the agents explore with).

    - ``"suboptimal"``: the learner after 100 episodes, a tenth of a learning run;
    - ``"near_optimal"``: 20,000 episodes; every 500 episodes the greedy policy is scored by
      the mean points of 20 runs with the demonstrations' random moves, and the best
      checkpoint is kept (the abstract state is not Markov, so learning with a constant α
      does not settle on its best policy: a greedy policy can get stuck behind a pipe).

    Returns
    -------
    GreedyTabularMario
        ``training`` records the kind, seed, the episodes of the checkpoint kept and its score.
    """
    check_choice("kind", kind, RL_DEMONSTRATORS, hint="the paper's RL demonstrators are suboptimal and near-optimal")
    seed = check_int("seed", seed, 0)
    if not isinstance(env, MarioSpec):
        raise TypeError(f"env must be a MarioSpec (got {type(env).__name__}), e.g. rlfd_teach.domains.mario.SPEC")
    random_move_prob = check_probability("random_move_prob", random_move_prob)
    n_episodes, every, name = RL_DEMONSTRATORS[kind]
    config = {"what": "mario-rl-demonstrator", "kind": kind, "seed": seed, "env": dataclasses.asdict(env),
              "env semantics": env.semantics, "learner": dataclasses.asdict(learner),
              "random_move_prob": random_move_prob, "n_episodes": n_episodes, "every": every,
              "checkpoint_runs": CHECKPOINT_RUNS}
    key = result_cache.config_key(config, code_digest(__name__))
    expected = {"q": (MARIO.n_states, MARIO.n_actions), "episodes": (), "score": ()}
    best = result_cache.load(key, expected)
    if best is None:
        agent = make_agent(make_trial("mario", rl(), env=env, learner=learner, n_episodes=n_episodes))
        chunk_seeds, score_seed = np.random.SeedSequence([seed, n_episodes]).spawn(2)
        for chunk, chunk_seed in enumerate(chunk_seeds.spawn(n_episodes // every)):
            agent.episodes(every, int(chunk_seed.generate_state(1)[0]))
            runs = agent.episodes(CHECKPOINT_RUNS, int(score_seed.generate_state(1)[0]), learn=False,
                                  epsilon=random_move_prob)
            if best is None or runs.mean() > best["score"]:
                best = {"q": agent.q.copy(), "episodes": np.int64((chunk + 1) * every),
                        "score": np.float64(runs.mean())}
        result_cache.store(key, best)
    training = {"kind": kind, "seed": seed, "episodes": int(best["episodes"]), "trained_episodes": n_episodes,
                "checkpoint_score": float(best["score"])}
    return GreedyTabularMario(q=best["q"], name=name, random_move_prob=random_move_prob, training=training)


#: The four demonstrator types of Figure 4, in the paper's order (worst to best).
DEMONSTRATOR_TYPES = ("suboptimal RL", "hand-coded", "simulated human", "near-optimal RL")


def paper_demonstrators(env: MarioSpec = SPEC, seed: int = 0) -> dict[str, MarioDemonstrator]:
    """The four demonstrators of section 5.2, by label (``DEMONSTRATOR_TYPES``)."""
    return {"suboptimal RL": train_rl_demonstrator("suboptimal", env, seed), "hand-coded": HandCodedMario(),
            "simulated human": SimulatedHuman(), "near-optimal RL": train_rl_demonstrator("near_optimal", env, seed)}
