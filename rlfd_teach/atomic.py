r"""Writing a file so that readers see the old content or the new one, never half of it.

The one atomic writer of the package (layer 1: it imports nothing from rlfd_teach).  Every file the
package writes -- gradebooks, feedback, result files, trial caches, demonstrations, notebooks -- goes
through :func:`writing`, so every file gets the same guarantees:

* the data go to a temporary file in the destination's folder, are flushed and ``fsync``-ed, and the
  temporary file is renamed over the destination with ``os.replace`` (atomic on POSIX and Windows);
  the folder is ``fsync``-ed too where the platform allows it, so the rename survives a power cut;
* on any error, the temporary file is removed and the destination is left as it was;
* the file is as readable as any file the user writes: mode ``0o666 & ~umask`` (``mkstemp``'s 0600
  would make result files and saved demonstrations private);
* a destination whose folder does not exist is either created (``make_parents=True``) or reported
  with an error that names the path the caller gave, never the temporary file.

Examples
--------
>>> import pathlib, tempfile
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> _ = write_text(folder / "note.txt", "hello")
>>> (folder / "note.txt").read_text()
'hello'
>>> with writing(folder / "data.bin") as file:
...     _ = file.write(b"\\x00\\x01")
>>> (folder / "data.bin").read_bytes()
b'\\x00\\x01'
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

__all__ = ["file_mode", "writing", "write_bytes", "write_text"]


def file_mode() -> int:
    """The mode a file the user writes would get: ``0o666`` masked by the process's umask."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


@contextlib.contextmanager
def writing(path, *, make_parents: bool = True) -> Iterator[BinaryIO]:
    """Open a binary file that replaces ``path`` atomically when the ``with`` block ends without error.

    Parameters
    ----------
    path : str or os.PathLike
        The destination.
    make_parents : bool, default True
        Create missing parent folders.  With False, a missing folder raises ``FileNotFoundError``
        naming ``path`` and its folder.

    Yields
    ------
    BinaryIO
        A file open for binary writing; write the whole content to it.
    """
    path = Path(path)
    folder = path.parent
    if make_parents:
        folder.mkdir(parents=True, exist_ok=True)
    elif not folder.is_dir():
        raise FileNotFoundError(
            f"cannot write {str(path)!r}: its folder {str(folder)!r} does not exist; create it first")
    descriptor, temporary = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(temporary, file_mode())
        with os.fdopen(descriptor, "wb") as file:
            yield file
            file.flush()
            os.fsync(file.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    _fsync_folder(folder)


def write_bytes(path, data: bytes, *, make_parents: bool = True) -> Path:
    """Write ``data`` to ``path`` atomically (see :func:`writing`); returns ``path`` as a ``Path``."""
    with writing(path, make_parents=make_parents) as file:
        file.write(data)
    return Path(path)


def write_text(path, text: str, *, make_parents: bool = True) -> Path:
    """:func:`write_bytes` of ``text`` encoded as UTF-8."""
    return write_bytes(path, text.encode("utf-8"), make_parents=make_parents)


def _fsync_folder(folder: Path) -> None:
    """Make the rename durable; folders cannot be opened on every platform, so failing is harmless."""
    try:
        descriptor = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(descriptor)
    except OSError:
        pass
    finally:
        os.close(descriptor)
