"""Versioned ``.npz`` archives: arrays stored exactly, metadata as a JSON header.

An archive holds the named arrays plus one string array ``header`` with
``{"format": ..., "version": ..., "metadata": {...}}``.  Writing goes through
:func:`rlfd_teach.atomic.writing` (a temporary file in the same folder, renamed over
the target), so a crash never leaves a half-written file.  Reading
checks the archive is whole, of the expected format and version, and complete,
and otherwise raises :class:`ArchiveError` naming the file and the problem.
"""

from __future__ import annotations

import json
import zipfile
import zlib
from pathlib import Path

import numpy as np

from ..atomic import writing

HEADER = "header"


class ArchiveError(ValueError):
    """A file that cannot be read as the expected archive (truncated, foreign, wrong version)."""


def write_archive(path, file_format: str, version: int, metadata: dict, arrays: dict) -> None:
    """Write ``arrays`` and a JSON header with ``metadata`` to ``path``, atomically.

    Parameters
    ----------
    path : str or Path
        The target file (written exactly there; no suffix is added).  Its folder must exist.
    file_format : str
        Name of what the archive holds, checked on reading.
    version : int
        Version of the layout, checked on reading.
    metadata : dict
        JSON-serialisable values.
    arrays : dict of str to ndarray

    Raises
    ------
    FileNotFoundError
        The folder of ``path`` does not exist; the message names ``path``.
    """
    header = json.dumps({"format": file_format, "version": version, "metadata": metadata})
    with writing(path, make_parents=False) as file:
        np.savez(file, **{HEADER: np.array(header)}, **arrays)


def read_archive(path, file_format: str, version: int, array_names) -> tuple[dict, dict]:
    """Read an archive written by :func:`write_archive`.

    Returns
    -------
    metadata : dict
    arrays : dict of str to ndarray
        Exactly the arrays named in ``array_names``.

    Raises
    ------
    FileNotFoundError
        No file at ``path``.
    ArchiveError
        Truncated or not an ``.npz`` archive, another format, another version, or missing arrays.
    """
    path = Path(path)
    contents = _read_npz(path, file_format)
    if HEADER not in contents:
        raise ArchiveError(f"{path}: not a {file_format} file (it holds arrays {sorted(contents)} but no {HEADER!r})")
    try:
        header = json.loads(str(contents.pop(HEADER)))
        found_format, found_version, metadata = header["format"], header["version"], header["metadata"]
    except (json.JSONDecodeError, KeyError, TypeError) as error:
        raise ArchiveError(f"{path}: its {HEADER!r} is not a valid header ({error})") from None
    if found_format != file_format:
        raise ArchiveError(f"{path}: holds a {found_format!r}, not a {file_format!r}")
    if type(found_version) is not int or found_version != version:  # not True, 1.0 or "1"
        raise ArchiveError(
            f"{path}: stored {file_format} format version {json.dumps(found_version)} "
            f"({type(found_version).__name__}); this rlfd-teach reads integer version {version}; "
            "record the file again or use the rlfd-teach release that wrote it"
        )
    missing = [name for name in array_names if name not in contents]
    if missing:
        raise ArchiveError(f"{path}: the {file_format} is missing the arrays {missing}")
    return metadata, {name: contents[name] for name in array_names}


def _read_npz(path: Path, file_format: str) -> dict:
    """Every array of the ``.npz`` file at ``path``, or an ``ArchiveError`` saying why not."""
    unreadable = (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error)
    try:
        archive = np.load(path, allow_pickle=False)
    except FileNotFoundError:
        raise
    except unreadable as error:
        raise ArchiveError(f"{path}: not a readable .npz archive, the file may be truncated or of another kind "
                           f"({error})") from None
    if not isinstance(archive, np.lib.npyio.NpzFile):
        raise ArchiveError(f"{path}: a single .npy array, not an .npz archive of a {file_format}")
    try:
        with archive:
            return {name: archive[name] for name in archive.files}
    except unreadable as error:
        raise ArchiveError(f"{path}: the .npz archive is damaged ({error})") from None
