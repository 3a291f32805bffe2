"""Write docs/reproduction.md's generated tables and the sensitivity heat map from the shipped digests.

Run after any ``rlfd-teach reproduce NAME --ship``: it rewrites, between their markers in
docs/reproduction.md, the sensitivity table, the hold-out table, the per-claim table, the power table, and the
Figure 1 and ablation tables (every claim judged per demonstration, :mod:`rlfd_teach.reproduce.verdicts`), and
docs/figures/cartpole-sensitivity.png.  ``tests/test_sensitivity.py`` and ``tests/test_verdicts.py`` fail
while a table in the docs is not the shipped data's.  The prose around the tables is written by hand (its
numbers are checked by the same tests).
"""

from __future__ import annotations

import sys
from pathlib import Path

from rlfd_teach.atomic import write_text
from rlfd_teach.reproduce import holdout, shipped
from rlfd_teach.reproduce.outputs import write_figure
from rlfd_teach.reproduce.sensitivity import DOCS_BLOCK, claims_heat_map, docs_block
from rlfd_teach.reproduce.verdicts import (
    BLOCKS,
    ablation_block,
    claims_block,
    figure1_block,
    power_block,
    powered_block,
    replication_block,
    shipped_claims,
)

DOCS = Path(__file__).resolve().parents[1] / "docs" / "reproduction.md"
FIGURE = DOCS.parent / "figures" / "cartpole-sensitivity.png"


def replace_block(text: str, markers: tuple[str, str], block: str) -> str:
    """``text`` with everything from the first marker to the second replaced by ``block`` (which carries both)."""
    start, end = text.find(markers[0]), text.find(markers[1])
    if start < 0 or end < start:
        raise SystemExit(f"{DOCS} has no block between {markers[0]} and {markers[1]}")
    return text[:start] + block + text[end + len(markers[1]):]


def main() -> int:
    meta = shipped.load("cartpole-sensitivity")["meta"]
    claims = shipped_claims()
    text = DOCS.read_text(encoding="utf-8")
    for markers, block in ((DOCS_BLOCK, docs_block(meta)), (BLOCKS["claims"], claims_block(claims)),
                           (holdout.DOCS_BLOCK, holdout.docs_block(shipped.load("cartpole-holdout")["meta"])),
                           (BLOCKS["power"], power_block(claims)), (BLOCKS["ablation"], ablation_block()),
                           (BLOCKS["figure1"], figure1_block()), (BLOCKS["replications"], replication_block()),
                           (BLOCKS["powered"], powered_block())):
        text = replace_block(text, markers, block)
    write_text(DOCS, text)
    write_figure(claims_heat_map(meta["readings"]), FIGURE.with_suffix(""), suffixes=(".png",))
    print(f"wrote the generated tables of {DOCS} and {FIGURE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
