"""Finding the submissions: notebooks, folders of them, and zip archives of them.

Every file found is a submission, whatever it is: a ``.ipynb`` is read as a
notebook, anything else is graded ``not-a-notebook`` (hidden files are ignored);
a zip member whose path leaves the archive (``../x.ipynb``, ``/etc/x``) is
``rejected``.  Reading never raises: whatever is wrong with a file (bad JSON,
nesting deep enough to exhaust the recursion limit, a cell whose ``source`` is a
number) becomes its :class:`SubmissionProblem`.  Who a submission belongs to is
decided in :mod:`rlfd_teach.grading.identity`.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import nbformat

NOT_A_NOTEBOOK, EMPTY, CORRUPT, REJECTED = "not-a-notebook", "empty", "corrupt", "rejected"
MAX_BYTES = 50 << 20


class SubmissionProblem(Exception):
    """A submission that cannot be run: ``status`` is its gradebook status."""

    def __init__(self, status: str, detail: str):
        super().__init__(detail)
        self.status, self.detail = status, detail


@dataclass(frozen=True)
class Submission:
    """One submitted file: where it came from (``origin``), its id parts and its bytes."""

    origin: str
    parts: tuple[str, ...]  # the path inside the folder or archive it was found in
    content: bytes | None  # None when it could not be read (see ``problem``)
    problem: str = ""
    problem_status: str = NOT_A_NOTEBOOK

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
        if PurePosixPath(self.parts[-1]).suffix.lower() != ".ipynb":
            raise SubmissionProblem(NOT_A_NOTEBOOK, f"{self.parts[-1]} is not a notebook (.ipynb)")
        if not self.content.strip():
            raise SubmissionProblem(EMPTY, "the file is empty")
        try:
            data = json.loads(self.content.decode("utf-8"))
        except (UnicodeDecodeError, ValueError) as error:
            raise SubmissionProblem(CORRUPT, f"the file is not valid JSON ({str(error)[:120]})") from None
        if not isinstance(data, dict) or "cells" not in data or "nbformat" not in data:
            raise SubmissionProblem(NOT_A_NOTEBOOK, "the file is JSON but not a Jupyter notebook")
        try:
            notebook = nbformat.reads(self.content.decode("utf-8"), as_version=4)
            nbformat.validate(notebook)
        except Exception as error:  # nbformat raises many kinds of errors for malformed notebooks
            raise SubmissionProblem(CORRUPT, f"the notebook is malformed ({str(error)[:120]})") from None
        if not any(cell.get("cell_type") == "code" and "".join(cell.get("source", "")).strip()
                   for cell in notebook.cells):
            raise SubmissionProblem(EMPTY, "the notebook has no code")
        return notebook


def _visible(parts) -> bool:
    return not any(part.startswith(".") or part == "__MACOSX" for part in parts)


def _from_zip(path: Path) -> list[Submission]:
    """The archive's files, each with the archive's name as its outermost folder."""
    try:
        archive = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError) as error:
        return [Submission(str(path), (path.name,), None, f"{path.name} is not a readable zip ({error})")]
    found = []
    with archive:
        for member in sorted(archive.infolist(), key=lambda m: m.filename):
            inside = tuple(PurePosixPath(member.filename).parts)
            origin = f"{path}:{member.filename}"
            if not member.is_dir() and (PurePosixPath(member.filename).is_absolute() or ".." in inside):
                found.append(Submission(origin, (path.stem, inside[-1]), None,
                                        f"the archive member {member.filename!r} points outside the archive; "
                                        "it was not extracted", REJECTED))
                continue
            if member.is_dir() or not inside or not _visible(inside):
                continue
            parts = (path.stem, *inside)
            if member.file_size > MAX_BYTES:
                found.append(Submission(origin, parts, None, f"{member.filename} is larger than {MAX_BYTES >> 20} MB"))
                continue
            try:
                found.append(Submission(origin, parts, archive.read(member)))
            except (zipfile.BadZipFile, OSError, RuntimeError, ValueError) as error:
                found.append(Submission(origin, parts, None, f"{member.filename} cannot be extracted ({error})"))
    return found


def _from_file(path: Path, parts: tuple[str, ...]) -> list[Submission]:
    if path.suffix.lower() == ".zip":
        return _from_zip(path)
    if path.stat().st_size > MAX_BYTES:
        return [Submission(str(path), parts, None, f"{path.name} is larger than {MAX_BYTES >> 20} MB")]
    return [Submission(str(path), parts, path.read_bytes())]


def collect(paths) -> list[Submission]:
    """Every submission in ``paths`` (files, folders searched recursively, zip archives), sorted by origin."""
    found = []
    for path in map(Path, paths):
        if path.is_dir():
            for file in sorted(p for p in path.rglob("*") if p.is_file()):
                parts = file.relative_to(path).parts
                if _visible(parts):
                    found += _from_file(file, parts)
        elif path.is_file():
            found += _from_file(path, (path.resolve().parent.name, path.name))
        else:
            raise FileNotFoundError(f"no submission file or folder at {path}")
    return sorted(found, key=lambda submission: submission.origin)
