"""Finding the submissions: one *upload* per student, read within fixed bounds.

An upload is what the instructor received from one student: each entry of a
folder passed to the grader (a notebook, a folder, a zip archive), or a file
passed itself.  In nbgrader's ``submitted/`` tree (passed itself, or at the top
of a passed folder) each student's folder is one upload.  Who an upload belongs
to is decided from its name alone, in :mod:`rlfd_teach.grading.identity`;
nothing inside it (a file name, a folder, notebook metadata) names anyone.

Every file of an upload is a :class:`Submission` (hidden files and
``__MACOSX`` are skipped).  Reading is bounded: a file or archive member larger
than :data:`MAX_BYTES` is refused, and a zip archive is read from its central
directory and streamed, member by member, only when a member is graded, under
caps on its members (:data:`MAX_MEMBERS`), its total size
(:data:`MAX_ARCHIVE_BYTES`) and each member's compression ratio
(:data:`MAX_RATIO`), whatever its headers claim.  An archive over a cap, or with
a member whose path leaves the archive (``../x.ipynb``, ``/etc/x``), is
``rejected``.  Reading never raises: whatever is wrong with a file (bad JSON,
nesting deep enough to exhaust the recursion limit, a cell whose ``source`` is
a number) becomes its :class:`SubmissionProblem`.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass, field, replace
from pathlib import Path, PurePosixPath

import nbformat

from .safe_text import printable

NOT_A_NOTEBOOK, EMPTY, CORRUPT, REJECTED = "not-a-notebook", "empty", "corrupt", "rejected"
#: The largest notebook (or archive member) read, in bytes.
MAX_BYTES = 50 << 20
#: The most members a zip archive may have.
MAX_MEMBERS = 1000
#: The most bytes all members of one zip archive may unpack to.
MAX_ARCHIVE_BYTES = 200 << 20
#: The highest compression ratio of a zip member (a notebook compresses about 5:1; a zip bomb 1000:1).
MAX_RATIO = 100
#: nbgrader's folder of hand-ins: ``submitted/<student>/<assignment>/``.
NBGRADER_SUBMITTED = "submitted"
_CHUNK = 1 << 20


class SubmissionProblem(Exception):
    """A submission that cannot be run: ``status`` is its gradebook status."""

    def __init__(self, status: str, detail: str):
        super().__init__(detail)
        self.status, self.detail = status, detail


@dataclass(frozen=True)
class Submission:
    """One file of an upload: where it is, which upload it came in, and how to read it.

    Attributes
    ----------
    origin : str
        The file's path, or ``archive.zip:member``.
    upload : str
        The path of the upload it came in (every file of one upload shares it).
    names : tuple of str
        The upload's own name (a file's without its suffix) and the name of the folder it is in: what its id
        is made of.
    parts : tuple of str
        The file's path inside the upload (its own name for a notebook uploaded alone).
    path, member : str
        The file to read, and the member of it when it is a zip archive (``""`` otherwise).
    data : bytes or None
        The file's bytes, once :meth:`loaded` (to be graded where the file cannot be read).

    ``origin`` and ``parts`` are shown to the instructor, so they hold no control
    or bidirectional character (:func:`~rlfd_teach.grading.safe_text.printable`);
    ``path`` and ``member`` are what is read.
    """

    origin: str
    upload: str
    names: tuple[str, str]
    parts: tuple[str, ...]
    path: str = ""
    member: str = ""
    problem: str = ""
    problem_status: str = NOT_A_NOTEBOOK
    data: bytes | None = field(default=None, repr=False)

    def loaded(self) -> Submission:
        """A copy holding its bytes (``self`` when they cannot be read: its problem stays to be found)."""
        try:
            return replace(self, data=self.content())
        except SubmissionProblem:
            return self

    def content(self) -> bytes:
        """The file's bytes, at most :data:`MAX_BYTES` (:class:`SubmissionProblem` otherwise)."""
        if self.problem:
            raise SubmissionProblem(self.problem_status, self.problem)
        if self.data is not None:
            return self.data
        try:
            if self.member:
                with zipfile.ZipFile(self.path) as archive:
                    info = archive.getinfo(self.member)
                    with archive.open(info) as stream:
                        return _read_capped(stream, self.parts[-1], info.compress_size)
            with open(self.path, "rb") as stream:
                return _read_capped(stream, self.parts[-1], None)
        except (OSError, zipfile.BadZipFile, KeyError, RuntimeError, ValueError, EOFError) as error:
            raise SubmissionProblem(NOT_A_NOTEBOOK, f"{self.parts[-1]} cannot be read ({type(error).__name__})"
                                    ) from None

    def notebook(self) -> nbformat.NotebookNode:
        """The submission as a notebook, or :class:`SubmissionProblem` saying why it is not one."""
        try:
            return self._notebook()
        except SubmissionProblem:
            raise
        except Exception as error:  # noqa: BLE001 -- RecursionError, MemoryError, ...: one file, one status
            raise SubmissionProblem(CORRUPT, f"the notebook cannot be read ({type(error).__name__}: "
                                             f"{str(error)[:120]})") from None

    def _notebook(self) -> nbformat.NotebookNode:
        if self.problem:
            raise SubmissionProblem(self.problem_status, self.problem)
        if not is_notebook_name(self.parts[-1]):
            raise SubmissionProblem(NOT_A_NOTEBOOK, f"{self.parts[-1]} is not a notebook (.ipynb)")
        content = self.content()
        if not content.strip():
            raise SubmissionProblem(EMPTY, "the file is empty")
        try:
            data = json.loads(content.decode("utf-8"))
        except (UnicodeDecodeError, ValueError) as error:
            raise SubmissionProblem(CORRUPT, f"the file is not valid JSON ({str(error)[:120]})") from None
        if not isinstance(data, dict) or "cells" not in data or "nbformat" not in data:
            raise SubmissionProblem(NOT_A_NOTEBOOK, "the file is JSON but not a Jupyter notebook")
        try:
            notebook = nbformat.reads(content.decode("utf-8"), as_version=4)
            nbformat.validate(notebook)
        except Exception as error:  # nbformat raises many kinds of errors for malformed notebooks
            raise SubmissionProblem(CORRUPT, f"the notebook is malformed ({str(error)[:120]})") from None
        if not any(cell.get("cell_type") == "code" and "".join(cell.get("source", "")).strip()
                   for cell in notebook.cells):
            raise SubmissionProblem(EMPTY, "the notebook has no code")
        return notebook


def is_notebook_name(name: str) -> bool:
    """Whether a file name is a notebook's (``.ipynb``)."""
    return PurePosixPath(name).suffix.lower() == ".ipynb"


def _read_capped(stream, name: str, compressed: int | None) -> bytes:
    """At most :data:`MAX_BYTES` of ``stream``, and at most :data:`MAX_RATIO` times ``compressed``."""
    limit = MAX_BYTES if compressed is None else min(MAX_BYTES, max(compressed, 1) * MAX_RATIO)
    chunks, size = [], 0
    while chunk := stream.read(min(_CHUNK, limit + 1 - size)):
        chunks.append(chunk)
        size += len(chunk)
        if size > limit:
            why = f"larger than {MAX_BYTES >> 20} MB" if limit == MAX_BYTES else \
                f"compressed more than {MAX_RATIO}:1 (a zip bomb?)"
            raise SubmissionProblem(REJECTED, f"{name} is {why}; it was not read")
    return b"".join(chunks)


def _visible(parts) -> bool:
    return not any(part.startswith(".") or part == "__MACOSX" for part in parts)


def _shown(parts) -> tuple[str, ...]:
    return tuple(printable(part) for part in parts)


def _refused(path: Path, upload: str, names, why: str) -> list[Submission]:
    return [Submission(printable(path), upload, names, _shown((path.name,)), problem=printable(why),
                       problem_status=REJECTED)]


def _from_zip(path: Path, names: tuple[str, str]) -> list[Submission]:
    """The archive's files (one upload), from its central directory; nothing is unpacked here."""
    upload = str(path)
    try:
        with zipfile.ZipFile(path) as archive:
            members = archive.infolist()
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as error:
        return [Submission(printable(upload), upload, names, _shown((path.name,)),
                           problem=f"{path.name} is not a readable zip ({type(error).__name__})")]
    if len(members) > MAX_MEMBERS:
        return _refused(path, upload, names, f"the archive has {len(members)} members, more than {MAX_MEMBERS}")
    if sum(member.file_size for member in members) > MAX_ARCHIVE_BYTES:
        return _refused(path, upload, names, f"the archive unpacks to more than {MAX_ARCHIVE_BYTES >> 20} MB")
    found = []
    for member in sorted(members, key=lambda m: m.filename):
        inside = tuple(PurePosixPath(member.filename).parts)
        if PurePosixPath(member.filename).is_absolute() or ".." in inside or "\\" in member.filename:
            return _refused(path, upload, names, f"the archive member {member.filename!r} points outside the "
                                                 "archive; nothing of it was extracted")
        if member.is_dir() or not inside or not _visible(inside):
            continue
        problem = f"{member.filename} is larger than {MAX_BYTES >> 20} MB" if member.file_size > MAX_BYTES else ""
        found.append(Submission(printable(f"{path}:{member.filename}"), upload, names, _shown(inside), str(path),
                                member.filename, problem=problem, problem_status=REJECTED))
    return found


def _from_upload(path: Path, folder_name: str) -> list[Submission]:
    """The files of the upload at ``path`` (a file, a folder or a zip archive) in a folder named ``folder_name``."""
    names = (path.name if path.is_dir() else path.stem, folder_name)
    if path.is_symlink():
        return _refused(path, str(path), names, f"{path.name} is a symbolic link; it was not followed")
    if path.is_dir():
        files = sorted(Path(top, name) for top, _, names in os.walk(path) for name in names)  # links not followed
        files = [file for file in files if _visible(file.relative_to(path).parts) and not file.is_symlink()
                 and file.is_file()]
        return [Submission(printable(file), str(path), names, _shown(file.relative_to(path).parts), str(file))
                for file in files]
    if path.suffix.lower() == ".zip":
        return _from_zip(path, names)
    problem = f"{path.name} is larger than {MAX_BYTES >> 20} MB" if path.stat().st_size > MAX_BYTES else ""
    return [Submission(printable(path), str(path), names, _shown((path.name,)), str(path), problem=problem)]


def _uploads(folder: Path) -> list[tuple[Path, str]]:
    """The uploads in a folder passed to the grader: its entries, or nbgrader's student folders."""
    uploads = []
    for entry in sorted(folder.iterdir()):
        if not _visible([entry.name]):
            continue
        if folder.name != NBGRADER_SUBMITTED and entry.name == NBGRADER_SUBMITTED and entry.is_dir() \
                and not entry.is_symlink():
            uploads += _uploads(entry)
        else:
            uploads.append((entry, folder.resolve().name))
    return uploads


def collect(paths) -> list[Submission]:
    """Every file of every upload in ``paths`` (files, folders of uploads, zip archives), sorted by origin."""
    found = []
    for path in map(Path, paths):
        if path.is_dir():
            for upload, folder_name in _uploads(path):
                found += _from_upload(upload, folder_name)
        elif path.is_file():
            found += _from_upload(path, path.resolve().parent.name)
        else:
            raise FileNotFoundError(f"no submission file or folder at {path}")
    return sorted(found, key=lambda submission: submission.origin)
