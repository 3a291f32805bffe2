"""Write the sensitivity study's table and heat map into docs/ from the shipped digest.

Run after ``rlfd-teach reproduce cartpole-sensitivity --ship``: it rewrites the table between the
markers of docs/reproduction.md and docs/figures/cartpole-sensitivity.png.  ``tests/test_sensitivity.py``
fails while the docs' table is not the shipped run's.  The prose around the table is written by hand
(its numbers are checked by the same tests).
"""

from __future__ import annotations

import sys
from pathlib import Path

from rlfd_teach.atomic import write_text
from rlfd_teach.reproduce import shipped
from rlfd_teach.reproduce.outputs import write_figure
from rlfd_teach.reproduce.sensitivity import DOCS_BLOCK, claims_heat_map, docs_block

DOCS = Path(__file__).resolve().parents[1] / "docs" / "reproduction.md"
FIGURE = DOCS.parent / "figures" / "cartpole-sensitivity.png"


def main() -> int:
    text = DOCS.read_text(encoding="utf-8")
    start, end = text.find(DOCS_BLOCK[0]), text.find(DOCS_BLOCK[1])
    if start < 0 or end < start:
        print(f"{DOCS} has no sensitivity table between {DOCS_BLOCK[0]} and {DOCS_BLOCK[1]}", file=sys.stderr)
        return 1
    meta = shipped.load("cartpole-sensitivity")["meta"]
    write_text(DOCS, text[:start] + docs_block(meta) + text[end + len(DOCS_BLOCK[1]):])
    write_figure(claims_heat_map(meta["readings"]), FIGURE.with_suffix(""), suffixes=(".png",))
    print(f"wrote the sensitivity table of {DOCS} and {FIGURE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
