"""Splitting a class into shards: ``rlfd-teach grade --shard I/N``, one shard per array job.

A SLURM array job (``--array=0-3``, ``--shard $SLURM_ARRAY_TASK_ID/4``) or a
Kubernetes indexed job (``completions: 4``, ``--shard $JOB_COMPLETION_INDEX/4``)
grades a class without a long-lived scheduler: every shard reads all the
submissions, gives every one its id exactly as an unsharded run would
(:func:`~rlfd_teach.grading.identity.assign`, so duplicates are resolved the
same way in every shard), and grades only the students whose id falls in it.
Each shard writes a gradebook of its own; ``rlfd-teach grade-merge`` joins them
(:mod:`~rlfd_teach.grading.merge`).

The partition is by a stable hash of the student id, the same on every machine,
Python version and run (Python's ``hash`` of a string is salted per process, so
it is not used): the student with id ``s`` belongs to shard
``int.from_bytes(hashlib.sha256(s.encode("utf-8")).digest()[:8], "big") % N``, the
first 8 bytes of the SHA-256 digest of its UTF-8 bytes, read as a big-endian
integer, modulo N.  A duplicate claim recorded as ``s#2``
(:data:`~rlfd_teach.grading.identity.DUPLICATE`) goes with ``s``: its shard is
that of the id before the ``#``, so the shard that holds a student decides every
claim on that student's id, against the rows of its own gradebook.

Shards are numbered from 0, as ``$JOB_COMPLETION_INDEX`` and SLURM's
``--array=0-(N-1)`` are.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

_FORM = re.compile(r"\s*(\d+)\s*/\s*(\d+)\s*")


def shard_of(student: str, count: int) -> int:
    """The shard (``0 ≤ shard < count``) of the student with id ``student`` (``alice#2`` goes with ``alice``).

    Examples
    --------
    >>> shard_of("alice", 1)
    0
    >>> shard_of("alice#2", 4) == shard_of("alice", 4)
    True
    """
    digest = hashlib.sha256(student.partition("#")[0].encode("utf-8")).digest()
    return int.from_bytes(digest[:8], "big") % count


@dataclass(frozen=True)
class Shard:
    """Shard ``index`` of ``count``: the students whose :func:`shard_of` is ``index``.

    Parameters
    ----------
    index : int
        This shard's number, ``0 ≤ index < count``.
    count : int
        How many shards the class is split into.
    """

    index: int
    count: int

    def __post_init__(self):
        if not (isinstance(self.count, int) and isinstance(self.index, int) and 0 <= self.index < self.count):
            raise ValueError(f"shard must be I/N with 0 ≤ I < N (got {self.index}/{self.count}); shards are "
                             "numbered from 0, like $JOB_COMPLETION_INDEX and SLURM's --array=0-(N-1)")

    @classmethod
    def parse(cls, text: str) -> Shard:
        """``"I/N"`` as a :class:`Shard`; a clear error naming ``--shard`` otherwise.

        Examples
        --------
        >>> Shard.parse("2/8")
        Shard(index=2, count=8)
        """
        match = _FORM.fullmatch(str(text))
        if not match:
            raise ValueError(f"--shard must be I/N, e.g. --shard 0/4 for the first of 4 shards (got {text!r})")
        try:
            return cls(int(match[1]), int(match[2]))
        except ValueError as error:
            raise ValueError(f"--shard {text}: {error}") from None

    def holds(self, student: str) -> bool:
        """Whether the student with id ``student`` is graded in this shard."""
        return shard_of(student, self.count) == self.index

    def __str__(self) -> str:
        return f"{self.index}/{self.count}"
