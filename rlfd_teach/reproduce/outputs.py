"""Result files that are identical byte for byte when the numbers are: figures, arrays, tables, summaries.

Every file goes through the package's one atomic writer, :mod:`rlfd_teach.atomic`, so an
interrupted run never leaves half a file.  NumPy's ``savez`` stamps the current
time into its zip members and matplotlib stamps dates into SVG, so we write the
zip ourselves with a fixed timestamp and strip the dates from the figures.
"""

from __future__ import annotations

import csv
import io
import json
import zipfile
from pathlib import Path

import matplotlib
import numpy as np

from ..atomic import write_bytes

FIXED_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def write_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """A ``.npz`` that ``np.load`` reads, with fixed member timestamps (deterministic bytes)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name in sorted(arrays):
            member = io.BytesIO()
            np.lib.format.write_array(member, np.asarray(arrays[name], order="C"), allow_pickle=False)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=FIXED_ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, member.getvalue())
    write_bytes(path, buffer.getvalue())


def write_csv(path: Path, header: list[str], rows: list[list]) -> None:
    """A tidy CSV (one observation per row); floats with 6 significant digits."""
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(header)
    for row in rows:
        writer.writerow([f"{value:.6g}" if isinstance(value, float) else value for value in row])
    write_bytes(path, text.getvalue().encode())


def write_json(path: Path, data) -> None:
    """``data`` as indented JSON with sorted keys (NumPy numbers and arrays as plain JSON)."""
    write_bytes(path, (json.dumps(data, indent=2, sort_keys=True, default=_jsonable) + "\n").encode())


def write_text(path: Path, text: str) -> None:
    """``text`` as UTF-8."""
    write_bytes(path, text.encode())


#: What each figure format must not carry, so that a rerun writes the same bytes.
FIGURE_METADATA = {".png": {"Software": None}, ".svg": {"Date": None, "Creator": None}}


def write_figure(figure, stem: Path, suffixes=(".png", ".svg")) -> list[Path]:
    """Save ``figure`` as ``stem.png`` and ``stem.svg`` (or the ``suffixes`` given) without dates or random ids."""
    paths = []
    with matplotlib.rc_context({"svg.hashsalt": "rlfd-teach", "svg.fonttype": "path"}):
        for suffix in suffixes:
            metadata = FIGURE_METADATA[suffix]
            buffer = io.BytesIO()
            figure.savefig(buffer, format=suffix[1:], dpi=110, metadata=metadata, bbox_inches="tight")
            path = Path(f"{stem}{suffix}")
            write_bytes(path, buffer.getvalue())
            paths.append(path)
    return paths


def _jsonable(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"cannot write {type(value).__name__} to JSON")
