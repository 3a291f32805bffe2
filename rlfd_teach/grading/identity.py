"""Who a submission belongs to: the name of the upload it came in, and nothing a student wrote.

An *upload* (:mod:`rlfd_teach.grading.submissions`) is named by the instructor's
side: the notebook, folder or zip archive in the folder passed to the grader, or
the student's folder in nbgrader's ``submitted/<student>/``.  Its id is that
name with the assignment's name taken out (``alice_04_demo_potential.ipynb`` →
``alice``, ``alice.zip`` → ``alice``), or, when nothing else is left, the name of
the folder it is in.  File names inside a folder or archive, and notebook
metadata, are never read for an id: ``alice.zip`` holding
``bob_04_demo_potential.ipynb`` is Alice's.

One upload gives one gradebook row.  Its graded notebook is ``<assignment>.ipynb``
if it holds one (in nbgrader's layout only ``<student>/<assignment>/`` is read;
other assignments and ``timestamp.txt`` are ignored), else one named after the
assignment, else its only notebook; an upload with more than one notebook is
flagged for the instructor to look at.

Claims that conflict are refused, never ranked: when two uploads of one run give
the same id, each is recorded as ``duplicate-id`` under ``<id>#<n>`` and neither
is run (nor does an earlier row of that id stand); an upload whose id the
gradebook already holds from another file is refused the same way.  Ids that
differ only in case (``Alice``, ``alice``) conflict too: on a case-insensitive
file system their feedback files would be one.  ``#`` never occurs in a real
id, so a refusal can never take another student's row; and no id is longer
than 100 characters, so its feedback file's name is one every file system takes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from .submissions import Submission, is_notebook_name

DUPLICATE = "duplicate-id"


@dataclass
class Entry:
    """A submission with the id it is recorded under, and notes for its gradebook row.

    ``flags`` are notes that make an otherwise clean run ``flagged``; ``voids``
    is an id whose earlier gradebook row this entry's refusal replaces.
    """

    student: str
    submission: Submission
    status: str = ""  # "" when it is to be graded; DUPLICATE when it is not
    notes: list = field(default_factory=list)
    flags: list = field(default_factory=list)
    voids: str = ""


def safe_id(text: str) -> str:
    """An id usable as a file name and a spreadsheet cell: letters, digits and ``.@_-``, not starting with ``@-``."""
    return re.sub(r"[^\w.@-]+", "_", text, flags=re.ASCII).strip("._@-")[:100] or "unnamed"


def upload_id(names: tuple[str, str], assignment: str) -> str:
    """The id an upload's name gives (``names``: its own, a file's without suffix, and its folder's).

    The upload's name without the assignment's, else the name of the folder it is in.
    """
    name = names[0]
    pattern = re.compile(rf"(^|[\s_.-]+){re.escape(assignment)}($|[\s_.-]+)", re.IGNORECASE)
    return safe_id(pattern.sub(" ", name).strip(" _.-") or names[1])


def _graded_file(files: list[Submission], assignment: str) -> tuple[Submission | None, list, list]:
    """The file of one upload to grade, the other notebooks in it, and the files ignored."""
    if any(len(f.parts) > 1 and f.parts[0] == assignment for f in files):  # nbgrader's <student>/<assignment>/
        ignored = [f for f in files if not (len(f.parts) > 1 and f.parts[0] == assignment)]
        files = [f for f in files if f not in ignored]
    else:
        ignored = []
    notebooks = [f for f in files if is_notebook_name(f.parts[-1])]
    if not notebooks:
        return (files[0] if files else None), [], ignored + files[1:]
    name = assignment.lower()
    chosen = min(notebooks, key=lambda f: (f.parts[-1].lower() != f"{name}.ipynb", name not in f.parts[-1].lower(),
                                           len(f.parts), f.origin))
    others = [f for f in notebooks if f is not chosen]
    return chosen, others, ignored + [f for f in files if f not in notebooks]


def assign(submissions: list[Submission], assignment: str, recorded: dict | None = None
           ) -> tuple[list[Entry], list[Submission]]:
    """Give each upload its id and graded file; return the entries (by upload) and the files ignored.

    ``recorded`` maps the ids already in the gradebook to the file each came from.
    """
    uploads: dict[str, list[Submission]] = {}
    for submission in submissions:
        uploads.setdefault(submission.upload, []).append(submission)
    claims: dict[str, list[Entry]] = {}
    ignored = []
    for files in uploads.values():
        chosen, others, skipped = _graded_file(files, assignment)
        ignored += skipped
        if chosen is None:
            continue
        entry = Entry(upload_id(chosen.names, assignment), chosen)
        if others:
            entry.flags.append(f"the upload holds {len(others) + 1} notebooks; graded {'/'.join(chosen.parts)}, "
                               f"not {', '.join('/'.join(f.parts) for f in others[:5])}; the instructor should "
                               "look at them")
        claims.setdefault(entry.student.casefold(), []).append(entry)  # Alice and alice: one feedback file
    recorded = dict(recorded or {})
    owners = {student.casefold(): file for student, file in recorded.items() if "#" not in student}
    taken = set(recorded)
    entries = []
    for student, claimants in claims.items():
        owner = owners.get(student)
        if len(claimants) == 1 and owner in (None, claimants[0].submission.origin):
            entries.append(claimants[0])
            continue
        origins = [entry.submission.origin for entry in claimants]
        for entry in claimants:
            entry.student = _refusal_id(student, entry.submission.origin, recorded, taken)
            entry.status = DUPLICATE
            if len(claimants) > 1:
                entry.voids = next((name for name in recorded if name.casefold() == student), "")
                entry.notes.append(f"{len(claimants)} uploads claim the id {student!r} ({', '.join(origins)}); "
                                   "none was graded: give each its own name and grade again")
            else:
                entry.notes.append(f"the gradebook's row {student!r} came from another file ({owner}); this "
                                   "upload was not graded: remove that row, or grade it with --out of its own")
            entries.append(entry)
    return sorted(entries, key=lambda entry: entry.submission.origin), ignored


def _refusal_id(student: str, origin: str, recorded: dict, taken: set) -> str:
    """``<student>#<n>``: the number this file had in the gradebook, else the first one free."""
    for name, file in recorded.items():
        if file == origin and name.startswith(f"{student}#"):
            return name
    number = 1
    while f"{student}#{number}" in taken:
        number += 1
    taken.add(f"{student}#{number}")
    return f"{student}#{number}"
