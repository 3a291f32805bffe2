"""Write the sensitivity study's table into docs/reproduction.md from the shipped digest.

Run after ``rlfd-teach reproduce cartpole-sensitivity --ship``; ``tests/test_sensitivity.py`` fails
while the docs' table is not the shipped run's.  The prose around the table is written by hand.
"""

from __future__ import annotations

import sys
from pathlib import Path

from rlfd_teach.atomic import write_text
from rlfd_teach.reproduce import shipped
from rlfd_teach.reproduce.sensitivity import DOCS_BLOCK, docs_block

DOCS = Path(__file__).resolve().parents[1] / "docs" / "reproduction.md"


def main() -> int:
    text = DOCS.read_text(encoding="utf-8")
    start, end = text.find(DOCS_BLOCK[0]), text.find(DOCS_BLOCK[1])
    if start < 0 or end < start:
        print(f"{DOCS} has no sensitivity table between {DOCS_BLOCK[0]} and {DOCS_BLOCK[1]}", file=sys.stderr)
        return 1
    block = docs_block(shipped.load("cartpole-sensitivity")["meta"])
    write_text(DOCS, text[:start] + block + text[end + len(DOCS_BLOCK[1]):])
    print(f"wrote the sensitivity table of {DOCS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
