"""Text from a submission made safe to print or write: no control or bidirectional characters.

A submission chooses much of what the grader shows: zip member and file names,
exception messages, the first line of a cell.  Printed on the instructor's
terminal, an escape sequence in such text can erase lines and draw a fake
summary; in a gradebook or a feedback page, a bidirectional override (U+202E)
can make ``0`` read as ``7``.  :func:`printable` replaces every character of
Unicode's control (``Cc``), format (``Cf``: the bidirectional marks,
overrides and isolates, zero-width characters), line and paragraph separator
(``Zl``, ``Zp``) and surrogate (``Cs``) categories with ``?``; newlines may be kept.
"""

from __future__ import annotations

import unicodedata

_UNSAFE = frozenset({"Cc", "Cf", "Zl", "Zp", "Cs"})


def printable(text, keep_newlines: bool = False) -> str:
    """``text`` with every control and bidirectional character replaced by ``?`` (tabs become spaces)."""
    text = str(text)
    if text.isascii() and text.isprintable():
        return text
    return "".join(" " if c == "\t" else c if (c == "\n" and keep_newlines) or unicodedata.category(c) not in _UNSAFE
                   else "?" for c in text)
