"""Who a submission belongs to: one id per student, never another student's.

The id comes, in this order of trust, from

1. nbgrader's layout ``<student>/<assignment>/<assignment>.ipynb`` (as in
   ``submitted/``): the student's folder.  Notebooks of *other* assignments in
   that layout, and nbgrader's ``timestamp.txt``, are ignored;
2. the file name, with the assignment's name taken out
   (``alice_04_demo_potential.ipynb`` → ``alice``);
3. the folder (or zip archive) when the file is named after the assignment
   (``alice/04_demo_potential.ipynb``, ``alice.zip``);
4. only for a file named after the assignment with nothing around it, the
   notebook's metadata (``metadata.rlfd_teach.student_id``), which the student
   wrote and is trusted least.

Ids are unique against this run *and* the existing gradebook (whose rows say
which file they came from).  A second file claiming a taken id is recorded as
``duplicate-id`` under ``<id>#<n>`` — ``#`` never occurs in a real id, so a
duplicate can never take, or overwrite, another student's row — and is not run;
the first owner's row notes the clash.  Path ids claim before metadata ids, so a
notebook whose metadata names ``bob`` can never push the real bob aside.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import PurePosixPath

from .submissions import Submission

DUPLICATE = "duplicate-id"
NBGRADER_TIMESTAMP = "timestamp.txt"


@dataclass
class Entry:
    """A submission with the id it is recorded under, and notes for its gradebook row."""

    student: str
    submission: Submission
    status: str = ""  # "" when it is to be graded; DUPLICATE when it is not
    notes: list = field(default_factory=list)


@dataclass(frozen=True)
class _Claim:
    student: str
    from_metadata: bool


def safe_id(text: str) -> str:
    """An id usable as a file name and a spreadsheet cell: letters, digits and ``.@_-``, not starting with ``@-``."""
    return re.sub(r"[^\w.@-]+", "_", text, flags=re.ASCII).strip("._@-") or "unnamed"


def _nbgrader_folders(submissions: list[Submission]) -> set[tuple[str, ...]]:
    """Folders ``.../<student>/<X>/`` holding ``X.ipynb`` or nbgrader's ``timestamp.txt``."""
    all_parts = {submission.parts for submission in submissions}
    return {parts[:-1] for parts in all_parts
            if len(parts) >= 3 and (parts[-1] == NBGRADER_TIMESTAMP or parts[-1] == f"{parts[-2]}.ipynb")}


def _claim(submission: Submission, assignment: str, nbgrader_folders) -> _Claim | None:
    """The id ``submission`` claims, or ``None`` for a file that is not this assignment's submission."""
    parts = submission.parts
    if parts[:-1] in nbgrader_folders:
        if parts[-2] != assignment or parts[-1] != f"{assignment}.ipynb":
            return None
        return _Claim(safe_id(parts[-3]), False)
    stem = PurePosixPath(parts[-1]).stem
    pattern = re.compile(rf"(^|[\s_.-]+){re.escape(assignment)}($|[\s_.-]+)", re.IGNORECASE)
    from_name = pattern.sub(" ", stem).strip(" _.-")
    if from_name:
        return _Claim(safe_id(from_name), False)
    if len(parts) > 1:
        return _Claim(safe_id(parts[-2]), False)
    try:
        metadata_id = str(json.loads(submission.content)["metadata"]["rlfd_teach"]["student_id"])
    except Exception:  # noqa: BLE001 -- anything unreadable simply names no one
        metadata_id = ""
    return _Claim(safe_id(metadata_id), True) if metadata_id.strip() else _Claim(safe_id(stem), False)


def assign(submissions: list[Submission], assignment: str, recorded: dict | None = None
           ) -> tuple[list[Entry], list[Submission]]:
    """Give each submission its id; return the entries (in the submissions' order) and the ignored files.

    ``recorded`` maps the ids already in the gradebook to the file each came from.
    """
    submissions = list({submission.origin: submission for submission in submissions}.values())  # once each
    folders = _nbgrader_folders(submissions)
    claims, ignored = [], []
    for submission in submissions:
        claim = _claim(submission, assignment, folders)
        if claim is None:
            ignored.append(submission)
        else:
            claims.append((claim, submission))
    owners = dict(recorded or {})  # id -> origin
    entries: dict[str, Entry] = {}
    by_origin = {}
    for claim, submission in sorted(claims, key=lambda pair: pair[0].from_metadata):  # stable: path ids first
        origin = submission.origin
        owner = owners.get(claim.student)
        if owner is None or owner == origin:
            owners[claim.student] = origin
            by_origin[origin] = entries[claim.student] = Entry(claim.student, submission)
            continue
        number = 2
        while owners.get(f"{claim.student}#{number}", origin) != origin:
            number += 1
        name = f"{claim.student}#{number}"
        owners[name] = origin
        how = "its notebook's metadata names" if claim.from_metadata else "it claims"
        note = (f"{how} the id {claim.student!r}, which belongs to {owner}; it was not graded (rename the file, "
                "or grade it alone with --out of its own)")
        by_origin[origin] = Entry(name, submission, DUPLICATE, [note])
        if claim.student in entries:
            entries[claim.student].notes.append(f"{origin} also claims this id (recorded as {name})")
    return [by_origin[submission.origin] for _, submission in claims], ignored
