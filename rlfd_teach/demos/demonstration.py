"""``Demonstration``: a teacher's state-action pairs and where they came from.

Section 2.3 of the paper: "demonstrations typically consist of sequences of
state-action pairs {(s₀, a₀), ..., (sₙ, aₙ)}".  We keep them as two arrays plus the
episode boundaries (a recording may run across several episodes) and the metadata
an experiment needs to say what it learned from: the domain, the demonstrator, the
seed and the probability of random moves (section 5.1: "The demonstrations include
5% random moves").  States are stored raw, as the environment returned them; the
priors normalise them (``domain.normalise``).
"""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import dataclass

import numpy as np

from ..validation import check_array, check_int, check_probability
from .storage import ArchiveError, read_archive, write_archive

FILE_FORMAT = "rlfd_teach.Demonstration"
FORMAT_VERSION = 1
ARRAY_NAMES = ("states", "actions", "episode_starts")


def check_actions(actions, n_actions: int, n_samples: int | None = None, name: str = "actions") -> np.ndarray:
    """``actions`` as an int64 array of shape (n_samples,) with values in ``0 .. n_actions - 1``.

    Float or boolean arrays are refused (an action is an index, not a number to round).
    """
    array = np.asarray(actions)
    if not np.issubdtype(array.dtype, np.integer):
        raise TypeError(
            f"{name} must be integer action indices (got an array of dtype {array.dtype}); "
            f"convert with np.asarray({name}, dtype=int) if they are whole numbers"
        )
    shape = (None,) if n_samples is None else (n_samples,)
    array = check_array(name, array, shape=shape, dtype=np.int64, hint="one action per demonstrated state")
    if array.size and (array.min() < 0 or array.max() >= n_actions):
        raise ValueError(
            f"{name} must lie in 0 .. {n_actions - 1} for n_actions={n_actions} "
            f"(got values in {array.min()} .. {array.max()})"
        )
    return array


def _check_episode_starts(episode_starts, n_steps: int) -> np.ndarray:
    starts = np.asarray(episode_starts)
    if starts.ndim != 1 or not np.issubdtype(starts.dtype, np.integer):
        raise TypeError(f"episode_starts must be a 1-D sequence of integer step indices (got {episode_starts!r})")
    if len(starts) == 0 or starts[0] != 0 or np.any(np.diff(starts) <= 0) or starts[-1] >= n_steps:
        raise ValueError(
            f"episode_starts must start at 0, increase strictly and stay below the {n_steps} steps "
            f"(got {starts.tolist()}); list the index of the first step of every episode"
        )
    return starts.astype(np.int64)


def _read_only(array: np.ndarray) -> np.ndarray:
    array = np.array(array)  # our own copy, so nobody else can change it
    array.flags.writeable = False
    return array


@dataclass(frozen=True, eq=False, repr=False)
class Demonstration:
    """Demonstrated state-action pairs (sᵢ, aᵢ), i = 0 .. n − 1, with their metadata.

    Parameters
    ----------
    states : array_like of shape (n, d)
        Raw states, as the environment returned them (stored as float64).
    actions : array_like of int, shape (n,)
        The action actually taken in each state (after any random move).
    n_actions : int
        Size of the action set; every action lies in ``0 .. n_actions - 1``.
    episode_starts : array_like of int, default ``[0]``
        Index of the first step of each episode, strictly increasing from 0.
    domain, demonstrator : str
        Where the demonstration comes from, e.g. ``"cartpole"``, ``"hand_coded_cartpole"``.
    seed : int or None
        The seed it was recorded with (``None`` for, e.g., a human demonstration).
    random_move_prob : float in [0, 1]
        Probability with which a uniformly random action replaced the demonstrator's.

    Examples
    --------
    >>> demo = Demonstration(states=[[0.0, 0.1], [0.2, 0.3]], actions=[1, 0], n_actions=2)
    >>> len(demo), demo.n_dims, demo.n_episodes
    (2, 2, 1)
    """

    states: np.ndarray
    actions: np.ndarray
    n_actions: int
    episode_starts: np.ndarray = (0,)
    domain: str = "unknown"
    demonstrator: str = "unknown"
    seed: int | None = None
    random_move_prob: float = 0.0

    def __post_init__(self):
        n_actions = check_int("n_actions", self.n_actions, 1)
        states = check_array("states", self.states, ndim=2,
                             hint="one row per demonstrated step, one column per state variable")
        if len(states) == 0:
            raise ValueError("states is empty; a demonstration needs at least one state-action pair")
        if states.shape[1] == 0:
            raise ValueError(
                f"states must have at least one column (got shape {states.shape}); one column per state variable"
            )
        actions = check_actions(self.actions, n_actions, len(states))
        starts = _check_episode_starts(self.episode_starts, len(states))
        for name in ("domain", "demonstrator"):
            if not isinstance(getattr(self, name), str):
                raise TypeError(f"{name} must be a string (got {getattr(self, name)!r})")
        if self.seed is not None:
            object.__setattr__(self, "seed", check_int("seed", self.seed, 0))
        object.__setattr__(self, "random_move_prob", check_probability("random_move_prob", self.random_move_prob))
        object.__setattr__(self, "n_actions", n_actions)
        object.__setattr__(self, "states", _read_only(states))
        object.__setattr__(self, "actions", _read_only(actions))
        object.__setattr__(self, "episode_starts", _read_only(starts))

    def __len__(self) -> int:
        return len(self.actions)

    def __eq__(self, other) -> bool:
        if not isinstance(other, Demonstration):
            return NotImplemented
        return self.metadata == other.metadata and all(
            np.array_equal(mine, theirs) for mine, theirs in zip(self._arrays().values(), other._arrays().values())
        )

    __hash__ = None  # equality compares arrays; a Demonstration is not a dict key

    def __repr__(self) -> str:
        fields = ", ".join(f"{key}={value!r}" for key, value in self.metadata.items())
        return f"Demonstration(n_steps={len(self)}, n_dims={self.n_dims}, n_episodes={self.n_episodes}, {fields})"

    @property
    def n_dims(self) -> int:
        """Number of state variables d."""
        return self.states.shape[1]

    @property
    def n_episodes(self) -> int:
        """Number of episodes the recording spans."""
        return len(self.episode_starts)

    @property
    def metadata(self) -> dict:
        """The non-array fields: n_actions, domain, demonstrator, seed, random_move_prob."""
        return {
            "n_actions": self.n_actions,
            "domain": self.domain,
            "demonstrator": self.demonstrator,
            "seed": self.seed,
            "random_move_prob": self.random_move_prob,
        }

    @functools.cached_property
    def digest(self) -> str:
        """SHA-256 (hex) of the metadata and the arrays: what a trial built on this demonstration depends on.

        Equal demonstrations have equal digests; the arrays are read-only, so it never goes stale.
        """
        digest = hashlib.sha256(json.dumps(self.metadata, sort_keys=True).encode())
        for array in (self.states, self.actions, self.episode_starts):
            digest.update(np.ascontiguousarray(array).tobytes())
        return digest.hexdigest()

    def episodes(self) -> list[slice]:
        """One slice of the step axis per episode, e.g. ``demo.states[demo.episodes()[0]]``."""
        bounds = [*self.episode_starts.tolist(), len(self)]
        return [slice(start, stop) for start, stop in zip(bounds[:-1], bounds[1:])]

    def save(self, path) -> None:
        """Write the demonstration to the ``.npz`` file ``path`` (atomically: nothing is half-written).

        The arrays are stored as they are and the metadata as JSON, so a round trip
        through :meth:`load` gives back an equal demonstration, bit for bit.
        """
        write_archive(path, FILE_FORMAT, FORMAT_VERSION, self.metadata, self._arrays())

    @classmethod
    def load(cls, path) -> Demonstration:
        """Read a demonstration written by :meth:`save`.

        Raises
        ------
        ArchiveError
            The file is truncated, not a demonstration, of another format version, or
            holds an invalid demonstration; the message names the file and the problem.
        """
        metadata, arrays = read_archive(path, FILE_FORMAT, FORMAT_VERSION, ARRAY_NAMES)
        try:
            return cls(**arrays, **metadata)
        except (TypeError, ValueError) as error:
            raise ArchiveError(f"{path}: holds an invalid demonstration ({error})") from None

    def _arrays(self) -> dict:
        return {name: getattr(self, name) for name in ARRAY_NAMES}
